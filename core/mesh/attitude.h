#pragma once
// The attitude of a hull relative to the calm water: heave, heel and trim of the body frame
// (ship axes, origin on the calm waterplane at the reference point) in the earth-aligned frame
// whose z = 0 is the calm free surface.
//
// Body-to-earth map (metres):
//
//     p_e = (0, 0, heave_m) + Ry(trim_rad) Rx(heel_rad) p_b
//
//     Rx(a) = [1 0 0; 0 cos a -sin a; 0 sin a cos a]     right-handed about +x
//     Ry(a) = [cos a 0 sin a; 0 1 0; -sin a 0 cos a]     right-handed about +y
//
// so that, rotating about the mesh origin,
//   heave_m > 0  lifts the body (the draft decreases by heave_m),
//   heel_rad > 0 puts the starboard side (y < 0) down: p_b = (0, -1, 0) -> z_e = -sin(heel),
//   trim_rad > 0 puts the bow (x > 0) down:          p_b = (1, 0, 0)  -> z_e = -sin(trim),
// as the ship-motion modes 3, 4, 5 of docs (positive pitch = bow down). Heel is applied first
// (about the body x axis), then trim about the earth-aligned y axis.

#include <Eigen/Core>
#include <cmath>

namespace seaway::mesh {

struct Attitude {
  double heave_m = 0.0;   // m, rise of the body origin above the calm waterplane
  double heel_rad = 0.0;  // rad, about +x, positive = starboard down
  double trim_rad = 0.0;  // rad, about +y, positive = bow down
};

// Ry(trim) Rx(heel): body axes to earth-aligned axes. For heel = trim = 0 it is exactly the
// identity (cos 0 = 1 and sin 0 = 0 in IEEE arithmetic), so a zero attitude moves nothing.
inline Eigen::Matrix3d BodyToEarthRotation(const Attitude& attitude) {
  const double ch = std::cos(attitude.heel_rad), sh = std::sin(attitude.heel_rad);
  const double ct = std::cos(attitude.trim_rad), st = std::sin(attitude.trim_rad);
  Eigen::Matrix3d rx, ry;
  rx << 1.0, 0.0, 0.0, 0.0, ch, -sh, 0.0, sh, ch;
  ry << ct, 0.0, st, 0.0, 1.0, 0.0, -st, 0.0, ct;
  return ry * rx;
}

// p_e = (0, 0, heave) + Ry(trim) Rx(heel) p_b; metres.
inline Eigen::Vector3d BodyToEarth(const Attitude& attitude, const Eigen::Vector3d& p_body) {
  return BodyToEarthRotation(attitude) * p_body + Eigen::Vector3d(0.0, 0.0, attitude.heave_m);
}

}  // namespace seaway::mesh
