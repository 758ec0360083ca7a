#pragma once
// Small pieces the steady and the time-domain lifting solvers share: the flat wake panel swept
// aft from a shedding-edge strip, the y-mirror, the circulation lift and a parallel loop over
// matrix rows.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <atomic>
#include <thread>
#include <vector>

#include "core/lifting/lifting_surface.h"

namespace seaway::lifting {

// The reflection y -> -y (the stored half's mirror image).
inline Eigen::Vector3d MirrorY(const Eigen::Vector3d& p) { return {p.x(), -p.y(), p.z()}; }

// The wake panel of `strip` between `start` and `end` metres behind its edge (the edge segment
// translated in -x), corners ordered so its normal has z >= 0 (a vertical panel keeps the
// order's normal, proportional to (edge[1] - edge[0]) x e_x).
inline std::array<Eigen::Vector3d, 4> WakePanel(const TrailingEdgeStrip& strip, double start,
                                                double end) {
  const Eigen::Vector3d e0 = strip.edge[0], e1 = strip.edge[1], x = Eigen::Vector3d::UnitX();
  std::array<Eigen::Vector3d, 4> c = {e0 - start * x, e0 - end * x, e1 - end * x, e1 - start * x};
  const Eigen::Vector3d n = (c[2] - c[0]).cross(c[3] - c[1]);
  if (n.z() < 0.0) std::swap(c[1], c[3]);
  return c;
}

// Circulation (Kutta-Joukowski / Trefftz) lift coefficient 2 sum_k w_k dy_k / (U S_ref) of the
// strips' wake strengths w (one per strip, m^2/s), dy the strip's span; mirror: a half span
// whose image carries the same strengths (counted twice).
inline double CirculationLiftCoefficient(const std::vector<TrailingEdgeStrip>& strips,
                                         const Eigen::VectorXd& wake, bool mirror,
                                         double speed_m_s, double reference_area_m2) {
  double circulation_span = 0.0;  // sum w dy, m^3/s
  for (std::size_t k = 0; k < strips.size(); ++k) {
    circulation_span += wake[static_cast<int>(k)] * std::abs(strips[k].edge[1].y() - strips[k].edge[0].y());
  }
  if (mirror) circulation_span *= 2.0;
  return 2.0 * circulation_span / (speed_m_s * reference_area_m2);
}

// Runs fn(i) for i in [0, n) on `threads` threads (independent rows of a matrix).
template <typename Fn>
void ParallelFor(int n, int threads, Fn&& fn) {
  std::atomic<int> next{0};
  auto work = [&]() {
    for (int i = next.fetch_add(1); i < n; i = next.fetch_add(1)) fn(i);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& th : pool) th.join();
}

}  // namespace seaway::lifting
