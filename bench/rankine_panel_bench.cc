// Cost of one Rankine panel integral (S, grad S, D, grad D together) per field point: the
// exact edge sums near the panel, each Gauss far-field tier, the exact sums far away (what the
// switch saves), and the image panel. Field points cycle through 64 directions at a fixed
// distance ratio rho / D (rho from the corner mean, D = panel diameter) so that neither the
// branch predictor nor the cache sees one point only.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <vector>

#include "core/green/rankine_far_field.h"
#include "core/green/rankine_image_panel.h"
#include "core/green/rankine_panel.h"
#include "core/green/rankine_panel_frame.h"

namespace seaway::green {
namespace {

using Corners = std::array<Eigen::Vector3d, 4>;

constexpr int kPointCount = 64;

// A general flat, tilted, non-rectangular quad and a triangle (diameter about 1.3 m and 1.1 m),
// below z = 0 so that the image panel lies above it.
Corners Quad() {
  const Eigen::Vector3d o(0.3, -0.2, -2.5), e1(0.8, 0.3, 0.1), e2(-0.2, 0.7, 0.4);
  return {o, o + 1.1 * e1, o + 0.9 * e1 + 1.2 * e2, o - 0.1 * e1 + 0.8 * e2};
}
Corners Triangle() {
  return {Eigen::Vector3d(0.1, 0.0, -2.2), Eigen::Vector3d(1.0, 0.3, -2.5),
          Eigen::Vector3d(0.4, 0.9, -2.1), Eigen::Vector3d::Zero()};
}

// Points at rho = ratio x D from the corner mean, in golden-angle directions.
std::vector<Eigen::Vector3d> FieldPoints(const Corners& c, int nc, double ratio) {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (int k = 0; k < nc; ++k) centre += c[k];
  centre /= nc;
  double diameter = 0.0;
  for (int i = 0; i < nc; ++i)
    for (int j = 0; j < nc; ++j) diameter = std::max(diameter, (c[i] - c[j]).norm());
  std::vector<Eigen::Vector3d> points;
  for (int k = 0; k < kPointCount; ++k) {
    const double zeta = std::cos(3.14159265358979 * (k + 0.5) / kPointCount);
    const double phi = 2.399963229728653 * k;
    const double s = std::sqrt(1 - zeta * zeta);
    points.push_back(centre + ratio * diameter *
                                  Eigen::Vector3d(s * std::cos(phi), s * std::sin(phi), zeta));
  }
  return points;
}

enum class Path { kDispatch, kExact, kImage };

// state.range(0): rho / D in hundredths; state.range(1): 4 = quad, 3 = triangle. For the
// image panel the points are placed about the image (the mirrored panel).
template <Path path>
void BM_RankinePanel(benchmark::State& state) {
  const int nc = static_cast<int>(state.range(1));
  const Corners c = nc == 3 ? Triangle() : Quad();
  Corners placed = c;
  if (path == Path::kImage) {
    for (Eigen::Vector3d& v : placed) v.z() = -v.z();
  }
  const std::vector<Eigen::Vector3d> points = FieldPoints(placed, nc, state.range(0) / 100.0);
  int i = 0;
  for (auto _ : state) {
    const Eigen::Vector3d& p = points[static_cast<std::size_t>(i)];
    i = (i + 1) % kPointCount;
    RankinePanelIntegrals r;
    if (path == Path::kDispatch) r = IntegrateRankinePanel(c, nc, p);
    if (path == Path::kExact) r = IntegrateRankinePanelExact(c, nc, p);
    if (path == Path::kImage) r = IntegrateRankineImagePanel(c, nc, p);
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(state.iterations());
}

// Near (exact sums at 0.6 and 1.5 diameters), then inside each far tier (8 x 8, 6 x 6, 4 x 4
// Gauss at 2.5, 5 and 20 diameters) and far out (100 diameters).
void Ratios(benchmark::internal::Benchmark* b) {
  for (int nc : {4, 3}) {
    for (int ratio : {60, 150, 250, 500, 2000, 10000}) b->Args({ratio, nc});
  }
}

BENCHMARK_TEMPLATE(BM_RankinePanel, Path::kDispatch)->Apply(Ratios);
BENCHMARK_TEMPLATE(BM_RankinePanel, Path::kExact)->Apply(Ratios);
BENCHMARK_TEMPLATE(BM_RankinePanel, Path::kImage)->Args({60, 4})->Args({2000, 4});

// A panel prepared once (RankinePanelFrame), as an influence-matrix loop over field points
// would use it: near (exact sums) and far (4 x 4 Gauss).
void BM_RankinePanelPrepared(benchmark::State& state) {
  const Corners c = Quad();
  RankinePanelFrame frame;
  MakeRankinePanelFrame(c, 4, &frame);
  const std::vector<Eigen::Vector3d> points = FieldPoints(c, 4, state.range(0) / 100.0);
  int i = 0;
  for (auto _ : state) {
    const Eigen::Vector3d& p = points[static_cast<std::size_t>(i)];
    i = (i + 1) % kPointCount;
    benchmark::DoNotOptimize(IntegrateRankinePanel(frame, p));
  }
}
BENCHMARK(BM_RankinePanelPrepared)->Arg(60)->Arg(2000);

// The far-field rule alone at each order, 20 diameters away.
void BM_RankinePanelGauss(benchmark::State& state) {
  const Corners c = Quad();
  const std::vector<Eigen::Vector3d> points = FieldPoints(c, 4, 20.0);
  const int order = static_cast<int>(state.range(0));
  int i = 0;
  for (auto _ : state) {
    const Eigen::Vector3d& p = points[static_cast<std::size_t>(i)];
    i = (i + 1) % kPointCount;
    benchmark::DoNotOptimize(IntegrateRankinePanelGauss(c, 4, p, order));
  }
}
BENCHMARK(BM_RankinePanelGauss)->DenseRange(2, 8);

}  // namespace
}  // namespace seaway::green
