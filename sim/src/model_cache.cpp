#include "ikb/sim/model_cache.hpp"

#include <filesystem>
#include <map>
#include <mutex>

#include "ikb/sim/urdf_robot.hpp"

namespace ikb {

std::shared_ptr<const RobotModel> shared_model(const std::string& mjcf_path) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const RobotModel>> cache;
  UrdfRobotSpec urdf;
  const bool from_urdf = parse_urdf_model_key(mjcf_path, urdf);
  const std::string key = from_urdf ? mjcf_path : std::filesystem::path(mjcf_path).lexically_normal().string();
  std::lock_guard lock(mutex);
  auto& slot = cache[key];
  if (!slot) {
    try {
      slot = from_urdf
                 ? std::make_shared<const RobotModel>(urdf.urdf, read_urdf_arm(urdf).mjcf)
                 : std::make_shared<const RobotModel>(mjcf_path);
    } catch (...) {
      cache.erase(key);
      throw;
    }
  }
  return slot;
}

}  // namespace ikb
