#pragma once
// Declared parameters: what a solver or a trajectory accepts, with its default, range, unit and
// meaning, written once beside the code that uses it (docs/design.md "Seams"). The scenario
// loader reads a YAML section against a list of ParamSpec (unknown keys rejected with the list
// of valid ones, values checked against kind and range) and hands the factory a ParamSet; the
// docs and `ikbench list` print the same list. Nothing here knows YAML.
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "ikb/core/error.hpp"

namespace ikb {

enum class ParamKind {
  number,   // a finite double in [lo, hi] (open ends with lo_open / hi_open)
  integer,  // an integer in [lo, hi]
  boolean,  // true | false
  choice,   // one of `choices`
  text,     // a non-empty string (a path is resolved against the scenario file by the loader)
  vector,   // `size` finite doubles (size −1: any length ≥ 1), each in [lo, hi]
  points,   // a list of ≥ `size` points of 3 finite doubles, flattened x0 y0 z0 x1 ...
};

struct ParamSpec {
  std::string key;
  ParamKind kind = ParamKind::number;
  std::string unit;         // "1/s", "m", "rad", "" for dimensionless
  std::string description;  // one line, with the paper's equation where there is one
  std::vector<double> def;  // default: one value (number, integer, boolean 0/1), a vector, or
                            // flattened points; empty = required (no default)
  std::string def_text;     // default of choice / text ("" with required = true: required)
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  std::vector<std::string> choices;  // choice
  int size = -1;                     // vector: exact length (−1: any); points: minimum count
  bool required = false;

  // "a finite number > 0", "an integer in [1, 100000]", "one of euler, rk4", ...
  std::string allowed() const;
  // The default as a scenario would spell it: "0.5", "[0, 0.5, 0.6]", "euler", "" when none.
  std::string default_text() const;
  bool in_range(double v) const {
    return std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
};

// A number as describe(), allowed() and error messages print it: the shortest text that reads
// back to the same double ("0.5", "1e-07").
std::string number_text(double v);

// `text` as a cell of a Markdown table ('|' escaped), for the generated docs pages.
std::string markdown_cell(const std::string& text);

// The range of a number, an integer or each element of a vector, named rather than positional:
// above(0) is (0, ∞), at_least(0) is [0, ∞), at_least(0).below(1) is [0, 1),
// at_least(1).at_most(100) is [1, 100]; Range{} is unbounded.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;

  constexpr Range below(double v) const { return {lo, v, lo_open, true}; }
  constexpr Range at_most(double v) const { return {lo, v, lo_open, false}; }
};
constexpr Range above(double v) { return {.lo = v, .lo_open = true}; }
constexpr Range at_least(double v) { return {.lo = v}; }

// Shorthands for declaring specs in a table.
ParamSpec number_param(std::string key, double def, std::string unit, std::string description,
                       Range range = {});
ParamSpec integer_param(std::string key, long long def, std::string unit, std::string description,
                        Range range);
ParamSpec boolean_param(std::string key, bool def, std::string description);
ParamSpec choice_param(std::string key, std::string def, std::vector<std::string> choices,
                       std::string description);
ParamSpec text_param(std::string key, std::string def, std::string description);
ParamSpec vector_param(std::string key, std::vector<double> def, int size, std::string unit,
                       std::string description, Range each = {});
ParamSpec points_param(std::string key, int min_count, std::string unit, std::string description);

// A cross-field or semantic error found by a factory ("times: must increase strictly"): the
// loader turns it into "FILE:LINE: section.KEY: what".
class ParamError : public InputError {
 public:
  ParamError(std::string key, const std::string& what) : InputError(what), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

// The values of one section, defaults filled in: every declared key is present.
class ParamSet {
 public:
  ParamSet() = default;
  // Every spec at its default (required ones absent).
  explicit ParamSet(const std::vector<ParamSpec>& specs);

  double number(std::string_view key) const;        // number, integer, boolean (0/1)
  long long integer(std::string_view key) const;
  bool boolean(std::string_view key) const;
  const std::string& text(std::string_view key) const;  // choice, text
  const std::vector<double>& values(std::string_view key) const;  // vector, points (flattened)
  bool has(std::string_view key) const;
  bool is_text(std::string_view key) const;  // set by set_text (choice, text), not set_values
  bool given(std::string_view key) const;  // set explicitly (not a default)

  void set_values(const std::string& key, std::vector<double> v, bool given = true);
  void set_text(const std::string& key, std::string v, bool given = true);

  // "gamma=50, iterations=1, integrator=euler": for summaries and messages (shortest round-trip).
  std::string describe() const;

 private:
  struct Value {
    std::vector<double> values;
    std::string text;
    bool is_text = false, given = false;
  };
  const Value& at(std::string_view key) const;
  std::map<std::string, Value, std::less<>> values_;
  std::vector<std::string> order_;
};

// Checks the values in `set` against `specs` (kind, size, range, choices, required): throws
// ParamError naming the key and what is allowed. The loader calls it after reading YAML; tests
// and factories built by hand may call it too.
void check_params(const std::vector<ParamSpec>& specs, const ParamSet& set);

}  // namespace ikb
