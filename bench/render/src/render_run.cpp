// `ikbench render`: the frames, the still and the MP4 of one run, written into a temporary
// folder beside DIR and renamed into place (DIR replaced whole) only when everything succeeded.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <sys/wait.h>
#include <system_error>

#include "ikb/core/error.hpp"
#include "ikb/render/render.hpp"
#include "ikb/runner/publish.hpp"

namespace ikb::render {
namespace fs = std::filesystem;
namespace {

constexpr std::array<float, 4> kDesiredColour{0.15f, 0.45f, 1.0f, 1.0f};  // blue
constexpr std::array<float, 4> kTrailColour{0.1f, 0.85f, 0.25f, 1.0f};    // green
constexpr int kPathSamples = 160;   // segments of the desired path
constexpr int kTrailSamples = 160;  // at most this many trail segments over the rendered span

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

// Closes the pipe to ffmpeg on the way out.
struct Cleanup {
  FILE* pipe = nullptr;
  ~Cleanup() {
    if (pipe) pclose(pipe);
  }
};

// Restores SIGPIPE's disposition (ignored while writing to ffmpeg, so a dying ffmpeg is an error
// to report, not a silent exit).
struct IgnoreSigpipe {
  void (*old)(int);
  IgnoreSigpipe() : old(std::signal(SIGPIPE, SIG_IGN)) {}
  ~IgnoreSigpipe() { std::signal(SIGPIPE, old); }
};

}  // namespace

constexpr double kMaxFps = 240;  // a video player's ceiling; more only multiplies the frames

void validate(const RenderOptions& o) {
  if (o.width < 1 || o.width > kMaxSize)
    throw InputError("render: --width: must be an integer in [1, " + std::to_string(kMaxSize) + "], got " +
                     std::to_string(o.width));
  if (o.height < 1 || o.height > kMaxSize)
    throw InputError("render: --height: must be an integer in [1, " + std::to_string(kMaxSize) + "], got " +
                     std::to_string(o.height));
  if (!std::isfinite(o.fps) || !(o.fps > 0) || o.fps > kMaxFps)
    throw InputError("render: --fps: must be a finite number in (0, " + format("%g", kMaxFps) +
                     "] frames per second, got " + format("%g", o.fps));
  if (!std::isfinite(o.every_s) || !(o.every_s > 0))
    throw InputError("render: --every-s: must be a finite number > 0 (simulated seconds per frame), got " +
                     format("%g", o.every_s));
}

std::string find_ffmpeg() {
  const char* path = std::getenv("PATH");
  if (!path) return {};
  std::string p = path;
  std::size_t start = 0;
  while (start <= p.size()) {
    const std::size_t end = std::min(p.find(':', start), p.size());
    const std::string dir = end > start ? p.substr(start, end - start) : ".";
    const fs::path candidate = fs::path(dir) / "ffmpeg";
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0) return candidate.string();
    start = end + 1;
  }
  return {};
}

RenderResult render_run(const Scenario& sc, const RobotModel& model, const RunResult& run,
                        const std::string& solver, const fs::path& dir, const RenderOptions& o) {
  validate(o);
  std::string ffmpeg;
  if (o.video) {
    ffmpeg = find_ffmpeg();
    if (ffmpeg.empty())
      throw InputError("render: ffmpeg not found on PATH (apt-get install ffmpeg), or pass --no-video");
  }
  // Rows with t >= 0 up to the end of the first period (or of the run, if shorter).
  const double period = sc.trajectory->period();
  const auto& trace = run.trace;
  const auto first = std::find_if(trace.begin(), trace.end(), [&](const TraceRow& r) { return r.t > -0.5 * sc.dt; });
  if (first == trace.end())
    throw InputError("render: the run has no rows at t >= 0 (status " + run.summary.status +
                     (run.summary.diverged_reason.empty() ? "" : ": " + run.summary.diverged_reason) + ")");
  const std::size_t i0 = static_cast<std::size_t>(first - trace.begin());
  const double t_last = trace.back().t;
  const double span = std::min(period, t_last);
  auto row_at = [&](double t) {
    const auto it = std::lower_bound(trace.begin() + static_cast<std::ptrdiff_t>(i0), trace.end(), t - 0.5 * sc.dt,
                                     [](const TraceRow& r, double v) { return r.t < v; });
    return static_cast<std::size_t>(std::min<std::ptrdiff_t>(it - trace.begin(), static_cast<std::ptrdiff_t>(trace.size()) - 1));
  };
  const std::size_t i_end = row_at(span);
  const double n_frames = std::floor(span / o.every_s + 1e-9) + 1;
  if (!(n_frames <= kMaxFrames))
    throw InputError("render: --every-s: " + format("%g", o.every_s) + " s per frame gives " + format("%.0f", n_frames) +
                     " frames for " + format("%g", span) + " s, more than " + std::to_string(kMaxFrames) +
                     "; give --every-s >= " + format("%.3g", span / (kMaxFrames - 1)));
  const int frames = static_cast<int>(n_frames);
  const std::size_t trail_step = std::max<std::size_t>(1, (i_end - i0) / kTrailSamples);

  Polyline desired;
  desired.rgba = kDesiredColour;
  desired.rgba[3] = 0.5f;  // translucent tube around the trail: both show when they coincide
  desired.radius = 0.006;
  for (int i = 0; i <= kPathSamples; ++i) desired.points.push_back(sc.trajectory->position(period * i / kPathSamples));

  auto trail_until = [&](std::size_t row) {
    Polyline trail;
    trail.rgba = kTrailColour;
    trail.radius = 0.003;
    trail.marker_radius = 0.015;
    for (std::size_t i = i0; i < row; i += trail_step) trail.points.push_back(trace[i].x);
    trail.points.push_back(trace[row].x);
    return trail;
  };

  // The output folder, built beside DIR and renamed into place at the end.
  PublishedDir pub(dir, "render");
  Cleanup cleanup;  // after pub: ffmpeg has exited before the temporary folder is removed
  const fs::path tmp = pub.path();
  std::error_code ec;
  fs::create_directories(tmp / "frames", ec);
  if (ec) throw InputError(dir.string() + ": cannot write to output folder: " + ec.message());

  Renderer renderer(model, o.width, o.height, "overview", o.fovy_deg);
  const bool labels = o.width >= 320 && o.height >= 240;

  IgnoreSigpipe sigpipe_guard;
  const fs::path video_tmp = tmp / (solver + ".mp4");
  if (o.video) {
    const std::string cmd = shell_quote(ffmpeg) +
                            " -hide_banner -loglevel error -nostdin -y -f rawvideo -pix_fmt rgb24 -s " +
                            std::to_string(o.width) + "x" + std::to_string(o.height) + " -r " + format("%.6g", o.fps) +
                            " -i - -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' -pix_fmt yuv420p -c:v libx264 -preset veryfast"
                            " -crf 23 -movflags +faststart " + shell_quote(video_tmp.string());
    cleanup.pipe = ::popen(cmd.c_str(), "w");
    if (!cleanup.pipe) throw std::runtime_error("render: cannot start ffmpeg");
  }

  const double speedup = o.every_s * o.fps;
  for (int f = 0; f < frames; ++f) {
    const double t = std::min(f * o.every_s, span);
    const std::size_t row = row_at(t);
    Polyline target;  // the desired point now
    target.rgba = kDesiredColour;
    target.rgba[3] = 0.5f;
    target.marker_radius = 0.02;
    target.points.push_back(trace[row].xd);
    const std::array<Polyline, 3> lines{desired, trail_until(row), target};
    const Image img = renderer.render(
        trace[row].q, lines,
        labels ? solver + "   t = " + format("%.2f s", trace[row].t) + "   (" + format("%.3gx", speedup) + ")" : "",
        labels ? "blue: desired path    green: end-effector trail" : "");
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", f);
    write_png(tmp / "frames" / name, img, 3);
    if (cleanup.pipe && std::fwrite(img.rgb.data(), 1, img.rgb.size(), cleanup.pipe) != img.rgb.size())
      throw std::runtime_error("render: ffmpeg stopped reading frames");
  }

  {
    const std::array<Polyline, 2> lines{desired, trail_until(i_end)};
    const Image still = renderer.render(
        trace[i_end].q, lines,
        labels ? solver + "   first period, t = 0 .. " + format("%.2f s", trace[i_end].t) : "",
        labels ? "blue: desired path    green: end-effector trail" : "");
    write_png(tmp / "still.png", still, 6);
  }

  if (cleanup.pipe) {
    const int status = ::pclose(cleanup.pipe);
    cleanup.pipe = nullptr;
    if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
      throw std::runtime_error("render: ffmpeg failed (exit status " +
                               std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
  }

  pub.commit();
  RenderResult result;
  result.frames = frames;
  result.simulated_s = span;
  result.speedup = speedup;
  result.still = dir / "still.png";
  if (o.video) result.video = dir / (solver + ".mp4");
  return result;
}

}  // namespace ikb::render
