#include <gtest/gtest.h>

#include <cmath>

#include "ikb/runner/figure_eight.hpp"

namespace ikb {
namespace {

TEST(FigureEight, Eq29AtKnownTimes) {
  const FigureEight f;  // A = 0.5, C = 0.6, D = 0.2, k = 0.4
  EXPECT_LT((f.position(0.0) - Eigen::Vector3d(0, 0.5, 0.6)).norm(), 1e-15);
  const double t = M_PI / (2 * 0.4);  // sin²kt = 1, sin 4kt = 0
  EXPECT_LT((f.position(t) - Eigen::Vector3d(0.5 * std::sin(1.0), 0.5 * std::cos(1.0), 0.6)).norm(), 1e-12);
  // period π/k
  EXPECT_LT((f.position(1.3) - f.position(1.3 + M_PI / 0.4)).norm(), 1e-12);
}

TEST(FigureEight, DerivativesMatchFiniteDifferences) {
  const FigureEight f{0.5, 0.6, 0.2, 0.7};
  const double h = 1e-5;
  for (double t = -3.0; t < 20.0; t += 0.37) {
    const Eigen::Vector3d v = (f.position(t + h) - f.position(t - h)) / (2 * h);
    const Eigen::Vector3d a = (f.velocity(t + h) - f.velocity(t - h)) / (2 * h);
    EXPECT_LT((f.velocity(t) - v).norm(), 1e-8) << t;
    EXPECT_LT((f.acceleration(t) - a).norm(), 1e-8) << t;
  }
}

}  // namespace
}  // namespace ikb
