#pragma once
// Reading a YAML mapping with messages that name the file, the line, the field and what is
// allowed, and with unknown keys rejected (finish()). Used by every file format of the runner.
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "ikb/core/error.hpp"

namespace ikb {

// While set (scenario_keys.hpp's keys_read_by_loader), every key a YamlFields asks for, dotted
// from the top of the file: the drift test of docs/scenarios.md.
inline std::set<std::string>*& yaml_key_log() {
  static thread_local std::set<std::string>* log = nullptr;
  return log;
}

// Logs into `keys` for its lifetime (the thread's earlier log, if any, back when it ends, on a
// throw as on a return).
class YamlKeyLogScope {
 public:
  explicit YamlKeyLogScope(std::set<std::string>& keys) : previous_(yaml_key_log()) { yaml_key_log() = &keys; }
  ~YamlKeyLogScope() { yaml_key_log() = previous_; }
  YamlKeyLogScope(const YamlKeyLogScope&) = delete;
  YamlKeyLogScope& operator=(const YamlKeyLogScope&) = delete;

 private:
  std::set<std::string>* previous_;
};

class YamlFields {
 public:
  // `prefix` is the dotted path of this mapping inside the file ("" at the top, "trajectory.").
  YamlFields(const YAML::Node& node, std::string file, std::string prefix)
      : node_(node), file_(std::move(file)), prefix_(std::move(prefix)) {
    if (!node_.IsMap()) {  // named by the prefix itself ("trajectory.orientation"), not prefix + key
      std::string where = file_;
      if (node_.Mark().line >= 0) where += ":" + std::to_string(node_.Mark().line + 1);
      throw InputError(where + ": " + (prefix_.empty() ? "(document)" : prefix_.substr(0, prefix_.size() - 1)) +
                       ": must be a mapping of keys to values");
    }
  }

  bool has(const std::string& key) {
    note(key);
    return static_cast<bool>(get(key));
  }

  // A finite double; `allowed` is checked by `ok` and quoted in the message.
  template <class Pred>
  void number(const std::string& key, double& out, Pred ok, const char* allowed) {
    if (!has(key)) return;
    const YAML::Node n = get(key);
    double v = 0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v))
      fail(n, key, std::string("must be ") + allowed + ", got '" + text(n) + "'");
    if (!std::isfinite(v) || !ok(v))
      fail(n, key, std::string("must be ") + allowed + ", got " + text(n));
    out = v;
  }

  void integer(const std::string& key, long long& out, long long lo, long long hi) {
    if (!has(key)) return;
    const YAML::Node n = get(key);
    long long v = 0;
    if (!n.IsScalar() || !YAML::convert<long long>::decode(n, v) || v < lo || v > hi)
      fail(n, key, "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                       "], got '" + text(n) + "'");
    out = v;
  }

  void string(const std::string& key, std::string& out, const std::vector<std::string>& choices = {}) {
    if (!has(key)) return;
    const YAML::Node n = get(key);
    if (!n.IsScalar() || n.Scalar().empty()) fail(n, key, "must be a non-empty string");
    if (!choices.empty() && std::find(choices.begin(), choices.end(), n.Scalar()) == choices.end())
      fail(n, key, "must be one of " + list(choices) + ", got '" + n.Scalar() + "'");
    out = n.Scalar();
  }

  // A list of exactly `size` finite doubles.
  template <class Vec, class Pred>
  void vector(const std::string& key, Vec& out, Pred ok, const char* allowed) {
    if (!has(key)) return;
    const YAML::Node n = get(key);
    const auto size = static_cast<std::size_t>(out.size());
    if (!n.IsSequence() || n.size() != size)
      fail(n, key, "must be a list of " + std::to_string(size) + " numbers (" + allowed + ")");
    for (std::size_t i = 0; i < size; ++i) {
      double v = 0;
      if (!n[i].IsScalar() || !YAML::convert<double>::decode(n[i], v) || !std::isfinite(v) || !ok(v))
        fail(n[i], key + "[" + std::to_string(i) + "]",
             std::string("must be ") + allowed + ", got '" + text(n[i]) + "'");
      out(static_cast<Eigen::Index>(i)) = v;
    }
  }

  void string_list(const std::string& key, std::vector<std::string>& out) {
    if (!has(key)) return;
    const YAML::Node n = get(key);
    if (!n.IsSequence() || n.size() == 0) fail(n, key, "must be a non-empty list of names");
    out.clear();
    for (const auto& item : n) {
      if (!item.IsScalar()) fail(item, key, "must be a list of names");
      out.push_back(item.Scalar());
    }
  }

  YAML::Node child(const std::string& key) {
    note(key);
    return get(key);
  }

  // Rejects keys that were never asked for, listing the valid ones.
  void finish() const {
    for (const auto& kv : node_) {
      const std::string key = kv.first.Scalar();  // keys are scalars (yaml_load.hpp)
      if (!known_.count(key))
        fail(kv.first, key, "unknown key; valid keys here: " +
                                list(std::vector<std::string>(known_.begin(), known_.end())));
    }
  }

  [[noreturn]] void fail(const YAML::Node& n, const std::string& key, const std::string& what) const {
    std::string where = file_;
    if (n.Mark().line >= 0) where += ":" + std::to_string(n.Mark().line + 1);
    const auto named = key_names_ ? key_names_->find(prefix_ + key) : std::map<std::string, std::string>::const_iterator();
    throw InputError(where + ": " + (key_names_ && named != key_names_->end() ? named->second : prefix_ + key) + ": " +
                     what);
  }

  // Messages name these keys (dotted from the top of the file) so instead ("ee_link" ->
  // "--ee-link": a file written from command-line options); `names` outlives this object.
  void name_keys(const std::map<std::string, std::string>& names) { key_names_ = &names; }

  const std::string& prefix() const { return prefix_; }
  const std::string& file() const { return file_; }

 private:
  void note(const std::string& key) {
    known_.insert(key);
    if (yaml_key_log()) yaml_key_log()->insert(prefix_ + key);
  }
  YAML::Node get(const std::string& key) const {
    const YAML::Node& n = node_;  // const lookup: never inserts
    return n[key];
  }
  static std::string text(const YAML::Node& n) { return n.IsScalar() ? n.Scalar() : "(not a scalar)"; }
  static std::string list(const std::vector<std::string>& v) {
    std::string out;
    for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
    return out;
  }

  YAML::Node node_;
  std::string file_;
  std::string prefix_;
  std::set<std::string> known_;
  const std::map<std::string, std::string>* key_names_ = nullptr;
};

}  // namespace ikb
