// What `ikbench place` writes (place.yaml) and prints.
#include <cstdio>

#include "ikb/place/placement.hpp"
#include "ikb/trajectories/orientation.hpp"
#include "ikb/trajectories/trajectory.hpp"

namespace ikb {
namespace {

std::string list(const double* v, std::size_t n) {
  std::string out = "[";
  for (std::size_t i = 0; i < n; ++i) out += (i ? ", " : "") + number_text(v[i]);
  return out + "]";
}
std::string vec(const Eigen::Vector3d& v) { return list(v.data(), 3); }
std::string short_vec(const Eigen::Vector3d& v) {
  char b[96];
  std::snprintf(b, sizeof b, "[%.3f, %.3f, %.3f]", v.x(), v.y(), v.z());
  return b;
}

// The keys set explicitly, as a YAML flow mapping: {type: line, from: [..], ...}.
std::string keys_yaml(const std::vector<ParamSpec>& specs, const ParamSet& p, const std::string& type) {
  std::string out = "{";
  if (!type.empty()) out += "type: " + type;
  for (const ParamSpec& s : specs) {
    if (!p.has(s.key) || !p.given(s.key)) continue;
    out += out.size() > 1 ? ", " : "";
    out += s.key + ": ";
    if (p.is_text(s.key)) {
      out += p.text(s.key);
    } else if (s.kind == ParamKind::points) {
      const auto& v = p.values(s.key);
      out += "[";
      for (std::size_t i = 0; i + 2 < v.size(); i += 3) out += (i ? ", " : "") + list(&v[i], 3);
      out += "]";
    } else if (s.kind == ParamKind::vector) {
      out += list(p.values(s.key).data(), p.values(s.key).size());
    } else {
      out += number_text(p.number(s.key));
    }
  }
  return out + "}";
}

}  // namespace

std::string posture_yaml(const JointVec& q) { return list(q.data(), static_cast<std::size_t>(q.size())); }

std::string trajectory_yaml(const PlacedPath& path, std::size_t posture) {
  const bool own = !path.posture_params.empty();
  const ParamSet& keys = own ? path.posture_params.at(posture) : path.params;
  std::string out = keys_yaml(find_trajectory(path.type)->params, keys, path.type);
  if (own) {
    out.pop_back();
    out += ", orientation: " + keys_yaml(orientation_params(), path.posture_orientation.at(posture), "") + "}";
  }
  return out;
}

std::string placement_yaml(const Placement& p) {
  const ArmReach& r = p.reach;
  std::string out = "# ikbench place: where the standard paths go on this robot (docs/benchmark.md, \"Placement\").\n";
  out += "robot: " + p.robot + "\nsite: " + p.site + "\n";
  out += "reach:                 # a target is reachable within radius of the shoulder's arc\n";
  out += "  shoulder: " + vec(r.shoulder) + "   # m: joint 2's anchor at theta = 0\n";
  if (r.revolute_base) {
    const double range[2] = {r.lower, r.upper};
    out += "  joint1_axis: {point: " + vec(r.axis_point) + ", direction: " + vec(r.axis) + ", range: " +
           list(range, 2) + "}\n";
  }
  out += "  radius: " + number_text(r.radius) + "   # m: R, the largest shoulder-to-flange distance\n";
  out += "dexterous_region:      # flange positions of seeded postures (inside the limits, manipulable)\n";
  out += "  samples: " + std::to_string(p.region.sampled) + "\n  kept: " + std::to_string(p.region.points.size()) +
         "\n  seed: " + std::to_string(p.options.seed) + "\n";
  if (!p.region.points.empty())
    out += "  center: " + vec(p.region.center) + "\n  lower: " + vec(p.region.lower) + "\n  upper: " +
           vec(p.region.upper) + "\n";
  out += "paths:\n";
  for (const PlacedPath& path : p.paths) {
    out += "  " + path.name + ":\n    family: " + to_string(path.family) + "\n";
    out += "    scale: " + number_text(path.scale) + "\n    margin: " + number_text(path.margin) + "   # m\n";
    out += "    duration: " + number_text(path.duration) + "\n    approach: " + number_text(path.approach) + "\n";
    if (path.pose_task) out += "    task: pose\n";
    if (!path.note.empty()) out += "    note: \"" + path.note + "\"\n";
    if (path.posture_params.empty()) out += "    trajectory: " + trajectory_yaml(path, 0) + "\n";
    out += "    initial_postures:   # rad\n";
    for (std::size_t i = 0; i < path.postures.size(); ++i) {
      out += "      - " + posture_yaml(path.postures[i]) + "\n";
      if (!path.posture_params.empty()) out += "        # trajectory: " + trajectory_yaml(path, i) + "\n";
    }
  }
  return out;
}

std::string placement_summary(const Placement& p) {
  char line[512];
  std::string out;
  std::snprintf(line, sizeof line, "%s: reach R = %.4f m from the shoulder's arc (shoulder at %s m); dexterous "
                "region: %zu of %d sampled postures\n", p.robot.c_str(), p.reach.radius, short_vec(p.reach.shoulder).c_str(),
                p.region.points.size(), p.region.sampled);
  out += line;
  for (const PlacedPath& path : p.paths) {
    const auto t = make_trajectory(*find_trajectory(path.type),
                                   path.posture_params.empty() ? path.params : path.posture_params.front());
    std::snprintf(line, sizeof line, "  %-13s %-9s scale %-5s margin %6.3f m  start %s  %zu postures%s%s\n",
                  path.name.c_str(), to_string(path.family), number_text(path.scale).c_str(), path.margin,
                  short_vec(t->position(0)).c_str(), path.postures.size(), path.note.empty() ? "" : "  ",
                  path.note.c_str());
    out += line;
  }
  return out;
}

}  // namespace ikb
