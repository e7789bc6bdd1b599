#include "ikb/runner/robots.hpp"

#include <algorithm>
#include <fstream>

namespace ikb {

std::vector<RobotFolder> robot_folders(const std::filesystem::path& models) {
  std::vector<RobotFolder> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(models, ec)) {
    if (!std::filesystem::is_regular_file(e.path() / "robot.yaml", ec)) continue;
    RobotFolder r{e.path().filename().string(), e.path().filename().string(), e.path()};
    std::ifstream readme(e.path() / "README.md");
    std::string line;
    if (std::getline(readme, line) && line.rfind("# ", 0) == 0) {
      std::string t = line.substr(2);
      const std::string suffix = " model";
      if (t.size() > suffix.size() && t.compare(t.size() - suffix.size(), suffix.size(), suffix) == 0)
        t.resize(t.size() - suffix.size());
      if (!t.empty()) r.title = t;
    }
    out.push_back(std::move(r));
  }
  std::sort(out.begin(), out.end(), [](const RobotFolder& a, const RobotFolder& b) { return a.name < b.name; });
  return out;
}

}  // namespace ikb
