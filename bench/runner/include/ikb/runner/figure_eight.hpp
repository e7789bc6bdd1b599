#pragma once
// The paper's desired path, eq. 29: x = A sin(sin²kt), y = A cos(sin²kt), z = C + D sin 4kt,
// period π/k, with its analytic first and second time derivatives.
#include <Eigen/Core>

namespace ikb {

struct FigureEight {
  double A = 0.5;  // m
  double C = 0.6;  // m
  double D = 0.2;  // m
  double k = 0.4;  // 1/s

  Eigen::Vector3d position(double t) const;
  Eigen::Vector3d velocity(double t) const;
  Eigen::Vector3d acceleration(double t) const;
};

}  // namespace ikb
