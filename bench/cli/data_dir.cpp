#include "data_dir.hpp"

#include <system_error>

namespace ikb::cli {

std::filesystem::path data_dir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const auto installed = exe.parent_path().parent_path() / "share" / "ikbench";
    if (std::filesystem::is_directory(installed / "models", ec)) return installed;
  }
  return IKB_SOURCE_DIR;
}

}  // namespace ikb::cli
