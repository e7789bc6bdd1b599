#include "ikb/core/param_spec.hpp"

#include <algorithm>
#include <charconv>

namespace ikb {
namespace {

std::string num(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

// "[1 2 3]" (describe) or "[1, 2, 3]" (docs).
std::string list_text(const std::vector<double>& v, const char* sep) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? sep : "") + num(v[i]);
  return out + "]";
}

std::string range_text(const ParamSpec& s) {
  const bool has_lo = std::isfinite(s.lo), has_hi = std::isfinite(s.hi);
  if (has_lo && has_hi)
    return std::string("in ") + (s.lo_open ? "(" : "[") + num(s.lo) + ", " + num(s.hi) + (s.hi_open ? ")" : "]");
  if (has_lo) return (s.lo_open ? "> " : ">= ") + num(s.lo);
  if (has_hi) return (s.hi_open ? "< " : "<= ") + num(s.hi);
  return "";
}

}  // namespace

std::string markdown_cell(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string number_text(double v) { return num(v); }

std::string ParamSpec::allowed() const {
  const std::string range = range_text(*this);
  const std::string unit_text = unit.empty() ? "" : " (" + unit + ")";
  switch (kind) {
    case ParamKind::number: return "a finite number" + (range.empty() ? "" : " " + range) + unit_text;
    case ParamKind::integer: return "an integer" + (range.empty() ? "" : " " + range);
    case ParamKind::boolean: return "true or false";
    case ParamKind::choice: return "one of " + join(choices);
    case ParamKind::text: return "a non-empty string";
    case ParamKind::vector:
      return "a list of " + (size < 0 ? std::string("finite numbers") : std::to_string(size) + " finite numbers") +
             (range.empty() ? "" : " " + range) + unit_text;
    case ParamKind::points:
      return "a list of at least " + std::to_string(std::max(size, 1)) + " points [x, y, z]" + unit_text;
  }
  return "";
}

std::string ParamSpec::default_text() const {
  switch (kind) {
    case ParamKind::choice:
    case ParamKind::text: return def_text;
    case ParamKind::boolean: return def.empty() ? "" : def[0] != 0.0 ? "true" : "false";
    case ParamKind::number:
    case ParamKind::integer: return def.empty() ? "" : num(def[0]);
    case ParamKind::vector: return def.empty() ? "" : list_text(def, ", ");
    case ParamKind::points: {
      std::string out;
      for (std::size_t i = 0; i + 2 < def.size(); i += 3)
        out += (out.empty() ? "" : ", ") + list_text({def[i], def[i + 1], def[i + 2]}, ", ");
      return def.empty() ? "" : "[" + out + "]";
    }
  }
  return "";
}

ParamSpec number_param(std::string key, double def, std::string unit, std::string description, Range range) {
  ParamSpec s;
  s.key = std::move(key);
  s.kind = ParamKind::number;
  s.def = {def};
  s.unit = std::move(unit);
  s.description = std::move(description);
  s.lo = range.lo, s.lo_open = range.lo_open, s.hi = range.hi, s.hi_open = range.hi_open;
  return s;
}

ParamSpec integer_param(std::string key, long long def, std::string unit, std::string description,
                        Range range) {
  ParamSpec s;
  s.key = std::move(key);
  s.kind = ParamKind::integer;
  s.def = {static_cast<double>(def)};
  s.lo = range.lo, s.lo_open = range.lo_open, s.hi = range.hi, s.hi_open = range.hi_open;
  s.unit = std::move(unit);
  s.description = std::move(description);
  return s;
}

ParamSpec boolean_param(std::string key, bool def, std::string description) {
  ParamSpec s;
  s.key = std::move(key);
  s.kind = ParamKind::boolean;
  s.def = {def ? 1.0 : 0.0};
  s.description = std::move(description);
  return s;
}

ParamSpec choice_param(std::string key, std::string def, std::vector<std::string> choices,
                       std::string description) {
  ParamSpec s;
  s.key = std::move(key);
  s.kind = ParamKind::choice;
  s.def_text = std::move(def);
  s.choices = std::move(choices);
  s.description = std::move(description);
  return s;
}

ParamSpec text_param(std::string key, std::string def, std::string description) {
  ParamSpec s;
  s.key = std::move(key);
  s.kind = ParamKind::text;
  s.def_text = std::move(def);
  s.description = std::move(description);
  return s;
}

ParamSpec vector_param(std::string key, std::vector<double> def, int size, std::string unit,
                       std::string description, Range each) {
  ParamSpec s;
  s.key = std::move(key);
  s.kind = ParamKind::vector;
  s.def = std::move(def);
  s.size = size;
  s.unit = std::move(unit);
  s.description = std::move(description);
  s.lo = each.lo, s.lo_open = each.lo_open, s.hi = each.hi, s.hi_open = each.hi_open;
  s.required = s.def.empty();
  return s;
}

ParamSpec points_param(std::string key, int min_count, std::string unit, std::string description) {
  ParamSpec s;
  s.key = std::move(key);
  s.kind = ParamKind::points;
  s.size = min_count;
  s.unit = std::move(unit);
  s.description = std::move(description);
  s.required = true;
  return s;
}

ParamSet::ParamSet(const std::vector<ParamSpec>& specs) {
  for (const auto& s : specs) {
    const bool text = s.kind == ParamKind::choice || s.kind == ParamKind::text;
    if (text) {
      // An empty def_text is no default (a default "" would fail check_params' non-empty rule).
      if (!s.required && !s.def_text.empty()) set_text(s.key, s.def_text, false);
    } else if (!s.required && !s.def.empty()) {
      set_values(s.key, s.def, false);
    }
  }
}

const ParamSet::Value& ParamSet::at(std::string_view key) const {
  const auto it = values_.find(key);
  if (it == values_.end()) throw InputError(std::string(key) + ": required parameter not given");
  return it->second;
}

double ParamSet::number(std::string_view key) const {
  const Value& v = at(key);
  if (v.is_text || v.values.size() != 1) throw InputError(std::string(key) + ": not a single number");
  return v.values[0];
}

long long ParamSet::integer(std::string_view key) const { return static_cast<long long>(number(key)); }
bool ParamSet::boolean(std::string_view key) const { return number(key) != 0.0; }

const std::string& ParamSet::text(std::string_view key) const {
  const Value& v = at(key);
  if (!v.is_text) throw InputError(std::string(key) + ": not a string");
  return v.text;
}

const std::vector<double>& ParamSet::values(std::string_view key) const { return at(key).values; }
bool ParamSet::has(std::string_view key) const { return values_.find(key) != values_.end(); }
bool ParamSet::is_text(std::string_view key) const { return has(key) && at(key).is_text; }

bool ParamSet::given(std::string_view key) const {
  const auto it = values_.find(key);
  return it != values_.end() && it->second.given;
}

void ParamSet::set_values(const std::string& key, std::vector<double> v, bool given) {
  if (!has(key)) order_.push_back(key);
  values_[key] = Value{std::move(v), {}, false, given};
}

void ParamSet::set_text(const std::string& key, std::string v, bool given) {
  if (!has(key)) order_.push_back(key);
  values_[key] = Value{{}, std::move(v), true, given};
}

std::string ParamSet::describe() const {
  std::string out;
  for (const auto& key : order_) {
    const Value& v = values_.find(key)->second;
    out += (out.empty() ? "" : ", ") + key + "=";
    if (v.is_text) {
      out += v.text;
    } else if (v.values.size() == 1) {
      out += num(v.values[0]);
    } else {
      out += list_text(v.values, " ");
    }
  }
  return out;
}

void check_params(const std::vector<ParamSpec>& specs, const ParamSet& set) {
  for (const auto& s : specs) {
    if (!set.has(s.key)) {
      if (s.required) throw ParamError(s.key, "required: " + s.description + "; " + s.allowed());
      continue;
    }
    auto bad = [&](const std::string& got) { throw ParamError(s.key, "must be " + s.allowed() + ", got " + got); };
    // A value of the wrong shape (a string for a number, a list for a choice) is the key's error,
    // not the accessor's keyless InputError.
    const bool wants_text = s.kind == ParamKind::choice || s.kind == ParamKind::text;
    if (set.is_text(s.key) != wants_text) bad(wants_text ? "a number or list" : "'" + set.text(s.key) + "'");
    if ((s.kind == ParamKind::number || s.kind == ParamKind::integer || s.kind == ParamKind::boolean) &&
        set.values(s.key).size() != 1)
      bad("a list of " + std::to_string(set.values(s.key).size()) + " numbers");
    switch (s.kind) {
      case ParamKind::choice:
        if (std::find(s.choices.begin(), s.choices.end(), set.text(s.key)) == s.choices.end())
          bad("'" + set.text(s.key) + "'");
        break;
      case ParamKind::text:
        if (set.text(s.key).empty()) bad("''");
        break;
      case ParamKind::number:
      case ParamKind::integer:
      case ParamKind::boolean: {
        const double v = set.number(s.key);
        if (!s.in_range(v) || (s.kind == ParamKind::integer && v != std::floor(v)) ||
            (s.kind == ParamKind::boolean && v != 0.0 && v != 1.0))
          bad(num(v));
        break;
      }
      case ParamKind::vector: {
        const auto& v = set.values(s.key);
        if (v.empty() || (s.size >= 0 && static_cast<int>(v.size()) != s.size))
          bad(std::to_string(v.size()) + " numbers");
        for (double x : v)
          if (!s.in_range(x)) bad(num(x));
        break;
      }
      case ParamKind::points: {
        const auto& v = set.values(s.key);
        if (v.size() % 3 != 0) bad(std::to_string(v.size()) + " numbers, not a multiple of 3");
        if (static_cast<int>(v.size() / 3) < std::max(s.size, 1)) bad(std::to_string(v.size() / 3) + " points");
        for (double x : v)
          if (!std::isfinite(x)) bad(num(x));
        break;
      }
    }
  }
}

}  // namespace ikb
