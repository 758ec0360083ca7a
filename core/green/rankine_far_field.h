#pragma once
// Far field of the Rankine panel integrals: the four quantities of rankine_panel.h (S, grad S,
// D, grad D) by an n x n tensor Gauss-Legendre rule on the bilinear map of the panel's projected
// corners (a triangle is the quad with corner 3 = corner 2). An n x n rule integrates every
// moment of the panel up to order 2n - 2 exactly (2n - 1 for a parallelogram), so it is a
// multipole expansion of that order (n = 2 already holds monopole, dipole and quadrupole)
// without forming the moments, and it serves all four kernels at once: on a flat panel
// n.(p - q) = z is constant, so sum w/r, w/r^3, w/r^5, w (p - q)/r^3 and w (p - q)/r^5 over the
// nodes give everything.
//
// Where it is used (IntegrateRankinePanel switches by itself): with rho = |p - centre| and
// D = panel diameter (centre = mean of the corners, D = longest corner-to-corner distance), the
// order is that of the first tier below whose rho / D bound is met; nearer points take the
// exact edge sums. Bounds chosen from the worst error measured over 12 shapes (square, tilted
// quad, triangle, trapezoid, strongly skewed convex quad, sliver triangle, quads of aspect 5,
// 10 and 50, triangles stored as quads with each kind of collapsed corner) in 120 directions
// each (16 in the plane; in-plane towards a corner is the worst), each quantity relative to
// max(|reference|, A / max(rho, D)^k), k = 1, 2, 2, 3 for S, grad S, D, grad D, against
// adaptive long-double quadrature (FarFieldTiersAgainstAdaptiveQuadrature prints the table):
//
//   rho / D                 2        3        5        10       50       1e3      1e4      1e5
//   exact edge sums         5e-14    7e-14    1.6e-13  3e-13    1.6e-12  2.3e-11  2.3e-10  2.6e-9
//   Gauss 8 x 8 (64 nodes)  1.1e-12  1.7e-15  1e-15    1e-15    1e-15    1e-15    1e-15    1e-15
//   Gauss 6 x 6 (36 nodes)  2.5e-9   2.0e-11  5.7e-14  1.2e-15  1e-15    1e-15    1e-15    1e-15
//   Gauss 4 x 4 (16 nodes)  4.8e-6   2.3e-7   5.5e-9   3.8e-11  1.4e-15  1e-15    1e-15    1e-15
//   Gauss 2 x 2 (4 nodes)   8.4e-3   2.6e-3   5.7e-4   7.1e-5   5.6e-7   7.0e-11  7.1e-14  1e-15
//
// So each tier is below 4e-11 (the 1e-10 asked, with a factor 2.5) from its bound outwards, and
// the switch between two paths jumps by at most the sum of their errors (measured 2.9e-11). The
// Gauss rules are MORE accurate than the exact sums beyond rho / D ~ 3 (8 x 8), 5 (6 x 6), 20
// (4 x 4): the edge sums lose about log10(rho / D) digits to cancellation (most for thin
// panels) and miss 1e-10 beyond rho / D ~ 1e4. A monopole + quadrupole expansion (the 2 x 2
// rule's order; measured for S alone: 9e-8 at 50, 1e-11 at 1e3) would meet 1e-10 only beyond
// rho / D ~ 500.
//
// Cost, one core, -O3 -march=native (AVX-512), bench/rankine_panel_bench.cc, S + grad S + D +
// grad D together: exact sums 230 ns per call for a quad, 185 ns for a triangle, at any
// distance; 8 x 8 Gauss 135 ns, 6 x 6 118 ns, 4 x 4 105 ns (quad or triangle). The rule is
// latency-bound (node arrays are padded to whole packets; 2 x 2 to 8 x 8 differ by 25 ns), so
// preparing the panel once (IntegrateRankinePanel(frame, p)) matters more: 4 x 4 then takes
// 65 ns and the exact sums 200 ns.
//
// Valid only off the panel's bounding sphere (rho / D >= 1 at the very least): the rule knows
// nothing of the singular limits. Allocation-free, thread-safe.

#include <Eigen/Core>
#include <array>

#include "core/green/rankine_panel.h"
#include "core/green/rankine_panel_frame.h"

namespace seaway::green {

struct RankineFarFieldTier {
  double min_distance_ratio;  // rho / D from which this tier applies
  int gauss_order;            // n of the n x n rule
};

// Tiers from far to near; below the last bound the exact edge sums are used.
inline constexpr std::array<RankineFarFieldTier, 3> kRankineFarFieldTiers = {
    {{10.0, 4}, {3.0, 6}, {2.0, 8}}};

// The switch from the exact edge sums to the Gauss far field, rho / D.
inline constexpr double kRankineFarFieldRatio = 2.0;

// The Gauss order for a point at rho / D = distance_ratio, or 0 for the exact path.
int RankineFarFieldOrder(double distance_ratio);

// S, grad S, D, grad D (rankine_panel.h) by the order x order rule (order clamped to 2..8),
// whatever the distance: for tests and benchmarks; IntegrateRankinePanel picks the order.
RankinePanelIntegrals IntegrateRankinePanelGauss(const std::array<Eigen::Vector3d, 4>& corners,
                                                 int corner_count,
                                                 const Eigen::Vector3d& field_point, int order);
RankinePanelIntegrals IntegrateRankinePanelGauss(const RankinePanelFrame& frame,
                                                 const Eigen::Vector3d& field_point, int order);

}  // namespace seaway::green
