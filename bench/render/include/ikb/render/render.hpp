#pragma once
// Off-screen renders of the LWR with OSMesa (no display, no GPU): the robot at a posture seen
// from the scene's `overview` camera, with polylines (the desired path, the end-effector's trail)
// drawn as thin capsules; PNG frames, a still and an MP4 (ffmpeg fed raw RGB frames on a pipe).
#include <array>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ikb/runner/run.hpp"
#include "ikb/runner/scenario.hpp"
#include "ikb/sim/robot_model.hpp"
#include "ikb/core/types.hpp"

namespace ikb::render {

// Largest width or height accepted (the OSMesa / offscreen framebuffer limit we allow).
inline constexpr int kMaxSize = 4096;
// Most PNG frames one render writes (--every-s below span / (kMaxFrames - 1) is refused).
inline constexpr int kMaxFrames = 20000;

struct Polyline {
  std::vector<Eigen::Vector3d> points;   // world frame, m
  std::array<float, 4> rgba{1, 1, 1, 1};
  double radius = 0.004;                 // m, of the capsule connectors
  double marker_radius = 0;              // m; > 0: a sphere at the last point
};

// An RGB image, rows top to bottom, 3 bytes per pixel.
struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
};

// Owns an OSMesa context, MuJoCo's scene and rendering context, and its own copy of the model
// (so the offscreen buffer can be sized). One per thread; not copyable.
class Renderer {
 public:
  // Throws InputError for a size outside [1, kMaxSize] or an unknown camera, std::runtime_error
  // if OSMesa cannot create a context. fovy_deg > 0 narrows or widens the fixed camera's field of
  // view (in this renderer's copy of the model only); 0 keeps the scene's.
  Renderer(const RobotModel& model, int width, int height, const std::string& camera = "overview",
           double fovy_deg = 0);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // The robot at θ with the polylines; `top_left`/`bottom_left` are optional text overlays.
  Image render(const JointVec& theta, std::span<const Polyline> lines,
               const std::string& top_left = "", const std::string& bottom_left = "");

  int width() const;
  int height() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// PNG (8-bit RGB, zlib-compressed) of an image, as bytes.
std::string encode_png(const Image& image, int level = 6);
// Writes the PNG to `file`; throws InputError on failure.
void write_png(const std::filesystem::path& file, const Image& image, int level = 6);

struct RenderOptions {
  int width = 640, height = 480;
  double fps = 30;
  double every_s = 1.0 / 15.0;  // simulated seconds between frames (speed-up = every_s × fps)
  bool video = true;
  // Field of view of the `overview` camera for renders, degrees. The scene's 45° leaves the
  // figure-eight small; 32° from the same pose frames the robot and the path.
  double fovy_deg = 32;
};

struct RenderResult {
  int frames = 0;
  double simulated_s = 0;  // span of t rendered, [0, min(T, π/k)]
  double speedup = 0;      // every_s × fps
  std::filesystem::path video;  // empty with --no-video
  std::filesystem::path still;
};

// Checks options before anything is done; throws InputError with one message.
void validate(const RenderOptions& options);
// Absolute path of `ffmpeg` on PATH, or empty.
std::string find_ffmpeg();

// Renders the first period of `run`'s trajectory (rows with t ≥ 0 up to min(T, its period()), π/k
// for the figure-eight) into DIR:
// DIR/frames/frame_00000.png…, DIR/still.png, and DIR/<solver>.mp4 unless options.video is off.
// Everything is written into a temporary folder beside DIR and renamed into place at the end,
// replacing DIR whole (ikb/runner/publish.hpp); on failure the temporary folder is removed and
// DIR is left as it was. Throws InputError for bad options, more than kMaxFrames frames, an
// unwritable DIR or a missing ffmpeg, before anything is written.
RenderResult render_run(const Scenario& scenario, const RobotModel& model, const RunResult& run,
                        const std::string& solver, const std::filesystem::path& dir,
                        const RenderOptions& options);

}  // namespace ikb::render
