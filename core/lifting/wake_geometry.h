#pragma once
// Small pieces the steady and the time-domain lifting solvers share: the flat wake panel swept
// aft from a shedding-edge strip, the y-mirror, and a parallel loop over matrix rows.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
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
