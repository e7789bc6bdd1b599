#include "ikb/runner/figure_eight.hpp"

#include <cmath>

namespace ikb {

// s = sin²(kt), ṡ = k sin 2kt, s̈ = 2k² cos 2kt.

Eigen::Vector3d FigureEight::position(double t) const {
  const double s = std::pow(std::sin(k * t), 2);
  return {A * std::sin(s), A * std::cos(s), C + D * std::sin(4 * k * t)};  // eq. 29
}

Eigen::Vector3d FigureEight::velocity(double t) const {
  const double s = std::pow(std::sin(k * t), 2);
  const double sd = k * std::sin(2 * k * t);
  return {A * std::cos(s) * sd, -A * std::sin(s) * sd, 4 * k * D * std::cos(4 * k * t)};
}

Eigen::Vector3d FigureEight::acceleration(double t) const {
  const double s = std::pow(std::sin(k * t), 2);
  const double sd = k * std::sin(2 * k * t);
  const double sdd = 2 * k * k * std::cos(2 * k * t);
  return {A * (std::cos(s) * sdd - std::sin(s) * sd * sd),
          -A * (std::sin(s) * sdd + std::cos(s) * sd * sd),
          -16 * k * k * D * std::sin(4 * k * t)};
}

}  // namespace ikb
