// Declared parameters (core/param_spec): the fixes made with the trajectory catalog — values of
// the wrong shape are the key's ParamError, an empty text default is no default, default_text().
#include <gtest/gtest.h>

#include "ikb/core/param_spec.hpp"

namespace ikb {
namespace {

std::string param_error(const std::vector<ParamSpec>& specs, const ParamSet& set, std::string& key) {
  try {
    check_params(specs, set);
  } catch (const ParamError& e) {
    key = e.key();
    return e.what();
  }
  return "";
}

TEST(ParamSpec, ValueOfTheWrongShapeIsTheKeysError) {
  const std::vector<ParamSpec> specs = {number_param("gamma", 50, "1/s", "gain", above(0)),
                                        choice_param("integrator", "euler", {"euler", "rk4"}, "integrator")};
  std::string key;
  ParamSet set(specs);
  set.set_text("gamma", "fast");
  EXPECT_EQ(param_error(specs, set, key), "must be a finite number > 0 (1/s), got 'fast'");
  EXPECT_EQ(key, "gamma");
  set = ParamSet(specs);
  set.set_values("gamma", {1, 2});
  EXPECT_EQ(param_error(specs, set, key), "must be a finite number > 0 (1/s), got a list of 2 numbers");
  set = ParamSet(specs);
  set.set_values("integrator", {4});
  EXPECT_EQ(param_error(specs, set, key), "must be one of euler, rk4, got a number or list");
  EXPECT_EQ(key, "integrator");
}

TEST(ParamSpec, PointsNotInTriplesSaySo) {
  const std::vector<ParamSpec> specs = {points_param("points", 2, "m", "points")};
  ParamSet set(specs);
  set.set_values("points", {0, 0, 0, 1, 1, 1, 2});
  std::string key;
  EXPECT_EQ(param_error(specs, set, key),
            "must be a list of at least 2 points [x, y, z] (m), got 7 numbers, not a multiple of 3");
}

TEST(ParamSpec, EmptyTextDefaultIsNoDefault) {
  const std::vector<ParamSpec> specs = {text_param("weights", "", "optional file")};
  const ParamSet set(specs);
  EXPECT_FALSE(set.has("weights"));
  EXPECT_NO_THROW(check_params(specs, set));
}

TEST(ParamSpec, DefaultTextAsAScenarioSpellsIt) {
  EXPECT_EQ(number_param("k", 0.4, "1/s", "rate").default_text(), "0.4");
  EXPECT_EQ(integer_param("n", 10, "", "count", at_least(1).at_most(100)).default_text(), "10");
  EXPECT_EQ(boolean_param("clamp", true, "clamp").default_text(), "true");
  EXPECT_EQ(choice_param("integrator", "rk4", {"euler", "rk4"}, "i").default_text(), "rk4");
  EXPECT_EQ(vector_param("centre", {0, 0.5, 1e-7}, 3, "m", "c").default_text(), "[0, 0.5, 1e-07]");
  EXPECT_EQ(vector_param("times", {}, -1, "s", "t").default_text(), "");
  ParamSpec pts = points_param("points", 2, "m", "p");
  EXPECT_EQ(pts.default_text(), "");
  pts.def = {0, 1, 2, 3, 4, 5};
  EXPECT_EQ(pts.default_text(), "[[0, 1, 2], [3, 4, 5]]");
  EXPECT_EQ(number_text(0.1 + 0.2), "0.30000000000000004");
}

}  // namespace
}  // namespace ikb
