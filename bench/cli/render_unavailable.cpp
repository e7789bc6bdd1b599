// Built instead of ikb::render when the configure left the renderer out (IKB_WITH_RENDER off:
// OSMesa or zlib missing): `ikbench render` and `ikbench report` stop at their option checks
// with one line saying so, before anything runs.
#include "ikb/core/error.hpp"
#include "ikb/render/render.hpp"

namespace ikb::render {

namespace {
[[noreturn]] void unavailable() {
  throw InputError("this ikbench was built without the renderer (IKB_WITH_RENDER was off at configure, by "
                   "choice or because OSMesa or zlib was missing: apt-get install libosmesa6-dev zlib1g-dev, "
                   "reconfigure and rebuild)");
}
}  // namespace

void validate(const RenderOptions&) { unavailable(); }
std::string find_ffmpeg() { return {}; }
RenderResult render_run(const Scenario&, const RobotModel&, const RunResult&, const std::string&,
                        const std::filesystem::path&, const RenderOptions&) {
  unavailable();
}

}  // namespace ikb::render
