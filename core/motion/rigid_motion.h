#pragma once
// The rotation of a rigid-body displacement x (modes surge..yaw: m, m, m, rad, rad, rad) from
// body to earth-aligned axes: R = Rz(x_6) Ry(x_5) Rx(x_4), the mesh/attitude.h rotations (heel,
// then trim: positive pitch puts the bow down) with yaw last. A body point p_b is at
// (x_1, x_2, x_3) + R p_b.

#include <cmath>

#include <Eigen/Core>

namespace seaway::motion {

inline Eigen::Matrix3d BodyToEarthRotation(const Eigen::Matrix<double, 6, 1>& x) {
  const double c4 = std::cos(x(3)), s4 = std::sin(x(3));
  const double c5 = std::cos(x(4)), s5 = std::sin(x(4));
  const double c6 = std::cos(x(5)), s6 = std::sin(x(5));
  Eigen::Matrix3d rx, ry, rz;
  rx << 1, 0, 0, 0, c4, -s4, 0, s4, c4;
  ry << c5, 0, s5, 0, 1, 0, -s5, 0, c5;
  rz << c6, -s6, 0, s6, c6, 0, 0, 0, 1;
  return rz * ry * rx;
}

}  // namespace seaway::motion
