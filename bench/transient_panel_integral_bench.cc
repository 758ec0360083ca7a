// Cost of the adaptive panel integral of the transient kernel
// (core/green/transient_panel_integral.h): ns per call and point-kernel evaluations per call,
//
//   Regime/*   one fixed (panel, field point, lag) per regime of the rule:
//     far_centroid        deep pair, r' = 1000 h, t = 1 s: the 1-point centroid rule
//     gauss_10h           deep pair, r' = 10 h, t = 2 s: one n x n rule
//     gauss_2h            pair at r' = 2 h, 1 m below z = 0, t = 2 s
//     near_surface_t1     panel touching z = 0 and field point 0.01 h below it, 1.5 h apart,
//                         t = 1 s: subdivided towards the near edge
//     near_surface_t5     the same at t = 5 s (many wavelengths over the panel)
//     near_surface_capped the same at t = 20 s: hits the default cap (256 sub-panels)
//     forward_speed       r' ~ 3 h near the surface, U = 8 m/s, t = 3 s
//   Hull/*     the (field centroid, source panel, lag) triples of the memory tables of the PHF
//              ("phf:panels=800", the 55 m fast monohull of de Jong & van Walree, full scale,
//              both halves) at time step 0.05 s with lags 1..100, at U = 0 and at Fn = 0.6,
//              in random order; the share of each rule is printed to stderr first.
//
// Counters: ns_per_call (CPU ns per call), evals_per_call (point-kernel evaluations per call),
// ns_per_eval (ns_per_call / evals_per_call).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include "core/green/transient_panel_integral.h"
#include "core/mesh/clip.h"
#include "core/mesh/panel_mesh.h"
#include "core/mesh/parametric/builtin_hull.h"

namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;
using seaway::green::IntegrateTransientPanel;
using seaway::green::MakeTransientPanel;
using seaway::green::TransientPanel;
using seaway::green::TransientPanelResult;
using seaway::green::TransientPanelRule;

constexpr char kHullSpec[] = "phf:panels=800";
constexpr double kGravity = 9.81;      // m/s^2
constexpr double kTimeStep_s = 0.05;   // s
constexpr int kLags = 100;             // lags 1..kLags
constexpr double kFroudeNumber = 0.6;  // on the waterline length
constexpr std::size_t kHullSamples = 1 << 14;
constexpr std::uint64_t kSeed = 20240611;

double CpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

void SetCounters(benchmark::State& state, double cpu_seconds, double calls, double evals) {
  state.counters["ns_per_call"] = benchmark::Counter(1e9 * cpu_seconds / calls);
  state.counters["evals_per_call"] = benchmark::Counter(evals / calls);
  state.counters["ns_per_eval"] = benchmark::Counter(evals > 0 ? 1e9 * cpu_seconds / evals : 0.0);
}

struct Sample {
  TransientPanel panel;
  Vector3d p;
  Vector2d d;
  double t = 0.0;
};

TransientPanel Panel(const std::array<Vector3d, 4>& corners, int count) {
  TransientPanel panel;
  if (!MakeTransientPanel(corners, count, &panel)) {
    std::fprintf(stderr, "transient_panel_integral_bench: degenerate panel\n");
    std::exit(1);
  }
  return panel;
}

// A 1 m x 0.5 m vertical side panel, top edge at z = top.
TransientPanel SidePanel(double top) {
  return Panel({Vector3d(0, 0, top - 0.5), Vector3d(1, 0, top - 0.5), Vector3d(1, 0, top),
                Vector3d(0, 0, top)},
               4);
}

Sample RegimeSample(int id) {
  Sample s;
  switch (id) {
    case 0:  // far_centroid
      s.panel = SidePanel(-2.0);
      s.p = Vector3d(0.5 + 800.0, 600.0, -2.0);
      s.t = 1.0;
      break;
    case 1:  // gauss_10h
      s.panel = SidePanel(-2.0);
      s.p = Vector3d(0.5 + 8.0, 6.0, -5.0);
      s.t = 2.0;
      break;
    case 2:  // gauss_2h
      s.panel = SidePanel(-1.0);
      s.p = Vector3d(0.5, 0.9, -1.0);
      s.t = 2.0;
      break;
    case 3:  // near_surface_t1
    case 4:  // near_surface_t5
    case 5:  // near_surface_capped
      s.panel = SidePanel(0.0);
      s.p = Vector3d(2.5, 0.3, -0.011);
      s.t = id == 3 ? 1.0 : id == 4 ? 5.0 : 20.0;
      break;
    default:  // forward_speed
      s.panel = SidePanel(-0.1);
      s.p = Vector3d(-1.0, 1.0, -0.2);
      s.t = 3.0;
      s.d = Vector2d(8.0 * s.t, 0.0);
      break;
  }
  if (id != 6) s.d = Vector2d::Zero();
  return s;
}

void BM_Regime(benchmark::State& state, int id) {
  const Sample s = RegimeSample(id);
  double evals = 0.0, calls = 0.0;
  const double cpu_start = CpuSeconds();
  for (auto _ : state) {
    const TransientPanelResult r = IntegrateTransientPanel(s.panel, s.p, s.d, s.t, kGravity);
    benchmark::DoNotOptimize(r);
    evals += r.summary.kernel_evaluations;
    calls += 1.0;
  }
  SetCounters(state, CpuSeconds() - cpu_start, calls, evals);
}

struct HullData {
  std::vector<Sample> sets[2];
};

const char* RuleName(TransientPanelRule rule) {
  switch (rule) {
    case TransientPanelRule::kCentroid:
      return "centroid";
    case TransientPanelRule::kGauss:
      return "gauss";
    case TransientPanelRule::kSubdivided:
      return "subdivided";
    default:
      return "none";
  }
}

HullData BuildHull() {
  absl::StatusOr<seaway::mesh::BuiltinHull> hull = seaway::mesh::MakeBuiltinHull(kHullSpec);
  if (!hull.ok()) std::exit(1);
  absl::StatusOr<seaway::mesh::PanelMesh> wetted =
      seaway::mesh::ClipAtWaterplane(hull->surface, seaway::mesh::Attitude{});
  if (!wetted.ok()) std::exit(1);
  const seaway::mesh::PanelMesh full = wetted->Mirrored();
  std::vector<TransientPanel> panels;
  double x_min = 0.0, x_max = 0.0;
  for (int j = 0; j < full.panel_count(); ++j) {
    std::array<Vector3d, 4> c;
    const int nc = full.panels()[static_cast<std::size_t>(j)].corner_count();
    for (int k = 0; k < nc; ++k) c[k] = full.Corner(j, k);
    if (nc == 3) c[3] = c[2];
    TransientPanel panel;
    MakeTransientPanel(c, nc, &panel);
    panels.push_back(panel);
  }
  for (const Vector3d& v : full.vertices()) {
    x_min = std::min(x_min, v.x());
    x_max = std::max(x_max, v.x());
  }
  const double speed = kFroudeNumber * std::sqrt(kGravity * (x_max - x_min));
  std::fprintf(stderr, "hull %s: %d wetted panels, L = %.2f m, U(Fn %.1f) = %.2f m/s\n",
               hull->canonical_spec.c_str(), full.panel_count(), x_max - x_min, kFroudeNumber,
               speed);
  HullData data;
  for (int v = 0; v < 2; ++v) {
    std::mt19937_64 rng(kSeed + v);
    std::uniform_int_distribution<int> pick(0, full.panel_count() - 1);
    std::uniform_int_distribution<int> lag(1, kLags);
    int counts[4] = {0, 0, 0, 0};
    int capped = 0;
    double evals = 0.0;
    while (data.sets[v].size() < kHullSamples) {
      const int i = pick(rng), j = pick(rng);
      Sample s;
      s.panel = panels[static_cast<std::size_t>(j)];
      s.p = full.geometry()[static_cast<std::size_t>(i)].centroid;
      s.t = lag(rng) * kTimeStep_s;
      s.d = Vector2d((v == 1 ? speed : 0.0) * s.t, 0.0);
      const TransientPanelResult r = IntegrateTransientPanel(s.panel, s.p, s.d, s.t, kGravity);
      ++counts[static_cast<int>(r.summary.rule)];
      capped += r.summary.capped ? 1 : 0;
      evals += r.summary.kernel_evaluations;
      data.sets[v].push_back(s);
    }
    std::fprintf(stderr, "  %s: %zu samples: ", v == 0 ? "U = 0" : "Fn 0.6", kHullSamples);
    for (int k = 1; k < 4; ++k) {
      std::fprintf(stderr, "%s %.2f%%  ", RuleName(static_cast<TransientPanelRule>(k)),
                   100.0 * counts[k] / kHullSamples);
    }
    std::fprintf(stderr, "capped %d, mean %.2f evaluations per call\n", capped,
                 evals / kHullSamples);
  }
  std::fflush(stderr);
  return data;
}

const std::vector<Sample>& HullSet(int v) {
  static const HullData data = BuildHull();
  return data.sets[v];
}

void BM_Hull(benchmark::State& state, int v) {
  const std::vector<Sample>& set = HullSet(v);
  std::size_t k = 0;
  double evals = 0.0, calls = 0.0;
  const double cpu_start = CpuSeconds();
  for (auto _ : state) {
    const Sample& s = set[k];
    const TransientPanelResult r = IntegrateTransientPanel(s.panel, s.p, s.d, s.t, kGravity);
    benchmark::DoNotOptimize(r);
    evals += r.summary.kernel_evaluations;
    calls += 1.0;
    k = (k + 1) % set.size();
  }
  SetCounters(state, CpuSeconds() - cpu_start, calls, evals);
}

BENCHMARK_CAPTURE(BM_Regime, far_centroid, 0);
BENCHMARK_CAPTURE(BM_Regime, gauss_10h, 1);
BENCHMARK_CAPTURE(BM_Regime, gauss_2h, 2);
BENCHMARK_CAPTURE(BM_Regime, near_surface_t1, 3);
BENCHMARK_CAPTURE(BM_Regime, near_surface_t5, 4);
BENCHMARK_CAPTURE(BM_Regime, near_surface_capped, 5);
BENCHMARK_CAPTURE(BM_Regime, forward_speed, 6);
BENCHMARK_CAPTURE(BM_Hull, U0, 0);
BENCHMARK_CAPTURE(BM_Hull, Fn0_6, 1);

}  // namespace
