#pragma once
// The flat panel that every Rankine panel integral acts on, prepared once per call and shared
// by the exact edge sums (rankine_panel.cc) and the Gauss far field (rankine_far_field.cc), so
// that both paths integrate over exactly the same polygon.
//
// Corners as in rankine_panel.h: 3 or 4, counter-clockwise seen from the side the unit normal
// n points to; n = normalize((c2 - c0) x (c3 - c1)) for a quad, normalize((c1 - c0) x
// (c2 - c0)) for a triangle. A slightly warped quad is replaced by the projection of its
// corners onto the plane through the mean of its corners with normal n.

#include <Eigen/Core>
#include <array>

namespace seaway::green {

struct RankinePanelFrame {
  int corner_count = 0;     // 3 or 4
  Eigen::Vector3d centre;   // mean of the corners, metres (the input frame)
  Eigen::Vector3d normal;   // unit
  double diameter = 0.0;    // longest corner-to-corner distance, metres
  double twice_area = 0.0;  // |(c2 - c0) x (c3 - c1)| (quad) or |(c1-c0) x (c2-c0)|, m^2
  std::array<Eigen::Vector3d, 4> plane;  // corners projected on the mean plane, relative to
                                         // centre, metres; plane[3] = plane[2] for a triangle
};

// Fills *frame from the first corner_count (3, or anything else meaning 4) corners. Returns
// false for a panel of zero area or zero diameter (then *frame is unusable).
bool MakeRankinePanelFrame(const std::array<Eigen::Vector3d, 4>& corners, int corner_count,
                           RankinePanelFrame* frame);

}  // namespace seaway::green
