#include "yaml_load.hpp"

#include <yaml-cpp/eventhandler.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <set>
#include <vector>

#include "ikb/core/error.hpp"

namespace ikb {
namespace {

namespace fs = std::filesystem;

std::string where(const std::string& file, const YAML::Node& n) {
  return n.Mark().line >= 0 ? file + ":" + std::to_string(n.Mark().line + 1) : file;
}

// Walks the document as its readers will (aliases expanded), with a bound on the work.
class Checker {
 public:
  // `in_file`: `where` is a file name and messages quote the line; else `where` already names
  // the file and the key of the value (its marks are not lines of the file).
  Checker(std::string where, bool in_file) : where_(std::move(where)), in_file_(in_file) {}

  void visit(const YAML::Node& n, const std::string& field, int depth) {
    if (++nodes_ > kMaxYamlNodes)
      fail(n, field, "the document has more than " + std::to_string(kMaxYamlNodes) +
                         " values once its aliases are expanded; write it out without nested aliases");
    if (depth > kMaxYamlDepth)
      fail(n, field, "nested more than " + std::to_string(kMaxYamlDepth) + " levels deep");
    if (!n.IsMap() && !n.IsSequence()) return;
    for (const auto& open : open_)
      if (open.is(n))
        fail(n, field, "an alias refers to a mapping or list that contains it (a cycle); an alias may "
                       "only repeat a node that is complete before it");
    open_.push_back(n);
    if (n.IsSequence()) {
      std::size_t i = 0;
      for (const auto& item : n) visit(item, field + "[" + std::to_string(i++) + "]", depth + 1);
    } else {
      std::set<std::string> seen;
      for (const auto& kv : n) {
        const YAML::Node& key = kv.first;
        if (!key.IsScalar())
          fail(key, field.empty() ? "(key)" : field,
               "keys must be plain names (scalars), not a list, a mapping or null");
        const std::string name = field.empty() ? key.Scalar() : field + "." + key.Scalar();
        if (!seen.insert(key.Scalar()).second)
          fail(key, name, "duplicate key: given twice in the same mapping (the second would be ignored); "
                          "keep one");
        visit(kv.second, name, depth + 1);
      }
    }
    open_.pop_back();
  }

 private:
  [[noreturn]] void fail(const YAML::Node& n, const std::string& field, const std::string& what) const {
    if (!in_file_) throw InputError(where_ + (field.empty() ? "" : ": " + field) + ": " + what);
    throw InputError(where(where_, n) + ": " + (field.empty() ? "(document)" : field) + ": " + what);
  }

  std::string where_;
  bool in_file_;
  long nodes_ = 0;
  std::vector<YAML::Node> open_;  // the mappings and lists being visited, outermost first
};

// Records where the last document parsed starts (for "a second document" messages).
struct DocumentStart : YAML::EventHandler {
  bool seen = false;
  YAML::Mark mark;
  void OnDocumentStart(const YAML::Mark& m) override { seen = true, mark = m; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

// `extends:` — the other file's mappings, with this file's keys laid over them (recursively for
// mappings; lists and scalars are replaced whole). This file's nodes are shared, not cloned
// (YAML::Clone drops the marks: messages would quote line 1); the base's are unmarked, so that a
// message about one names no line of this file.
YAML::Node merged(const YAML::Node& base, const YAML::Node& over) {
  if (!base.IsMap() || !over.IsMap()) return over;
  YAML::Node out(YAML::NodeType::Map);
  const YAML::Node& b = base;
  for (const auto& kv : base)
    if (!over[kv.first.Scalar()]) out[kv.first.Scalar()] = kv.second;
  for (const auto& kv : over) {
    const std::string key = kv.first.Scalar();
    out[key] = b[key] ? merged(b[key], kv.second) : kv.second;
  }
  return out;
}

std::string chain_text(const std::vector<std::string>& chain, const std::string& last) {
  std::string out;
  for (const auto& f : chain) out += fs::path(f).filename().string() + " -> ";
  return out + fs::path(last).filename().string();
}

YAML::Node load_chain(const std::string& path, std::vector<std::string>& chain) {
  YAML::Node root = load_yaml_file(path, "scenario");
  const YAML::Node& croot = root;  // const lookups never insert keys
  if (!croot.IsMap() || !croot["extends"]) return root;
  const YAML::Node ext = croot["extends"];
  const std::string at = where(path, ext) + ": extends: ";
  if (!ext.IsScalar() || ext.Scalar().empty())
    throw InputError(at + "must be one scenario file name (a string, relative to this file), not a list, "
                          "a mapping or empty");
  const fs::path base_path = (fs::path(path).parent_path() / ext.Scalar()).lexically_normal();
  std::error_code ec;
  if (!fs::is_regular_file(base_path, ec))
    throw InputError(at + "file '" + base_path.string() + "' not found or not a file (paths are relative "
                          "to this file)");
  const std::string canonical = fs::weakly_canonical(base_path, ec).string();
  for (const auto& seen : chain)
    if (seen == canonical)
      throw InputError(at + "cycle " + chain_text(chain, canonical) +
                       ": a scenario cannot extend itself or a file that extends it");
  if (static_cast<int>(chain.size()) > kMaxExtendsDepth)
    throw InputError(at + "more than " + std::to_string(kMaxExtendsDepth) + " files in the extends chain " +
                     chain_text(chain, canonical));
  chain.push_back(canonical);
  YAML::Node base = load_chain(base_path.string(), chain);
  // paths in the base file stay relative to the base file
  const YAML::Node& cbase = base;
  if (cbase.IsDefined() && !cbase.IsNull() && !cbase.IsMap())
    throw InputError(at + "file '" + base_path.string() + "' holds a " + (cbase.IsSequence() ? "list" : "single value") +
                     " at its top level; a scenario file is a mapping of keys (dt: 0.001, ...)");
  if (cbase.IsMap()) {
    for (const char* key : {"model", "urdf", "robot"})
      if (cbase[key] && cbase[key].IsScalar() && !croot[key])
        base[key] = fs::absolute(base_path.parent_path() / cbase[key].Scalar()).lexically_normal().string();
    // The robot is one unit: a file naming it by `robot:` (a URDF) replaces the base's
    // `model:`/`urdf:`, and one naming `model:` replaces the base's `robot:` keys.
    if (croot["robot"])
      for (const char* key : {"model", "urdf"}) base.remove(key);
    if (croot["model"])
      for (const char* key : {"robot", "ee_link", "ee_offset"}) base.remove(key);
    // So is the path: another trajectory.type replaces the base's trajectory whole (its keys
    // belong to its type).
    const auto type_of = [](const YAML::Node& t) {
      return t && t.IsMap() && t["type"] && t["type"].IsScalar() ? t["type"].Scalar() : std::string("figure_eight");
    };
    if (croot["trajectory"] && cbase["trajectory"] && type_of(croot["trajectory"]) != type_of(cbase["trajectory"]))
      base.remove("trajectory");
    base.remove("name");  // a scenario is named after its own file unless it says otherwise
  }
  root.remove("extends");
  return merged(unmarked(base), root);
}

}  // namespace

YAML::Node unmarked(const YAML::Node& n) {
  if (n.IsScalar()) return YAML::Node(n.Scalar());
  YAML::Node out;
  if (n.IsSequence())
    for (const auto& item : n) out.push_back(unmarked(item));
  else if (n.IsMap())
    for (const auto& kv : n) out[kv.first.Scalar()] = unmarked(kv.second);
  return out;
}

void check_yaml_value(const YAML::Node& node, const std::string& where_prefix) {
  Checker(where_prefix, false).visit(node, "", 0);
}

YAML::Node load_yaml_file(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw InputError(path + ": " + what + " file not found or not a file");
  std::ifstream in(path, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) throw InputError(path + ": cannot read the " + what + " file");
  int line = 1;
  for (const char ch : text) {  // yaml-cpp 0.7 can loop forever on some control bytes
    const auto c = static_cast<unsigned char>(ch);
    if (c == '\n') ++line;
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02x", c);
      throw InputError(path + ":" + std::to_string(line) + ": (document): control character " + hex +
                       " is not allowed in a YAML text file");
    }
  }
  YAML::Node root;
  try {
    root = YAML::Load(text);
    // a second document (after ---) would be ignored by Load: at most two documents are looked at,
    // and only in files that have a document marker at all (parsing is the cost of loading)
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    DocumentStart second;
    const bool markers = text.find("---") != std::string::npos || text.find("...") != std::string::npos;
    if (markers && parser.HandleNextDocument(second) && (second.seen = false, parser.HandleNextDocument(second)) && second.seen)
      throw InputError(path + ":" + std::to_string(second.mark.line + 1) + ": (document): a second YAML document "
                       "(after ---): a " + what + " file holds one document");
  } catch (const YAML::Exception& e) {
    throw InputError(path + (e.mark.line >= 0 ? ":" + std::to_string(e.mark.line + 1) : std::string()) +
                     ": malformed YAML: " + e.msg);
  }
  if (!root || root.IsNull()) throw InputError(path + ": empty " + what + " file");
  Checker(path, true).visit(root, "", 0);
  return root;
}

YAML::Node load_scenario_yaml(const std::string& path) {
  std::error_code ec;
  std::vector<std::string> chain{fs::weakly_canonical(path, ec).string()};
  return load_chain(path, chain);
}

}  // namespace ikb
