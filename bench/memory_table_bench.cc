// Build time and size of the memory tables (core/bem/memory_table.h) of the PHF
// ("phf:panels=800", the 55 m fast monohull, wetted half mesh with the y-image), dt = 0.05 s,
// 2 threads, at U = 0 and Fn = 0.3 (U = 0.3 sqrt(g L), L = 55 m):
//
//   Build/<lags>/<fn x 10>   one build (wall seconds as the benchmark time); counters:
//       bytes, evals_per_pair (kernel evaluations per panel integral), capped,
//       last_lag_rel (summary.last_lag_relative_magnitude)
//   Tolerance/<-log10 tol>   dt = 0.5 s, K = 10 (lags to 5 s, where the kernel oscillates most),
//       U = 0: max over entries of |T(tol) - T(1e-8)| / (max |T(1e-8)| of the same block),
//       over all blocks (err_max) and the mean of the per-block maxima (err_mean), and the
//       evaluations per pair; the basis of the default MemoryTableOptions::panel_tolerance.
//
// The target: K = 100 at both speeds within 60 s wall on the 2-core machine.
// Measured (2-core test machine, shared, 2 threads, default options: tolerance 1e-5, with the
// time-derivative kinds; 398 stored panels + images = 316,808 integrals per lag):
//   K = 10,  U = 0:        4.8 s,  50.7 MB, 10.4 evals/integral,    6 capped
//   K = 10,  Fn 0.3:       4.3 s,  50.7 MB, 10.0 evals/integral,    0 capped
//   K = 100, U = 0:       42.1 s, 506.9 MB, 16.6 evals/integral, 1295 capped (4e-5), last-lag
//                         relative magnitude 0.066
//   K = 100, Fn 0.3:      26.3 s, 506.9 MB, 10.5 evals/integral,    0 capped, 0.073
// (later lags cost more at U = 0: the kernel oscillates faster; without time_derivatives the
// size halves; the time should barely change, the kernel calls being the same: not measured.)
// Doublet tables (issue 6), same machine idle, Fn 0.3, with the time-derivative kinds, measured
// at 607a2d4: Build/10/3 2.48 s, Build/100/3 26.73 s; SourceAndDoubletPotentialBuild/10/3
// 2.46 s, /100/3 27.38 s (the doublet potentials from the same integrals: 1.02 x);
// DoubletBuild/10/3 (with the velocity kinds' edge integrals) 9.95 s, 42.4 evaluations per
// pair (4.0 x).
// Run only the short ones with --benchmark_filter='Build/10/|Tolerance'.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/bem/doublet_memory_table.h"
#include "core/bem/memory_table.h"
#include "core/mesh/clip.h"
#include "core/mesh/parametric/builtin_hull.h"

namespace {

using seaway::bem::BuildDoubletMemoryTables;
using seaway::bem::BuildMemoryTables;
using seaway::bem::MemoryKernel;
using seaway::bem::MemoryTableOptions;
using seaway::bem::MemoryTables;

constexpr double kGravity = 9.81;  // m/s^2
constexpr double kLength_m = 55.0;
constexpr double kTimeStep_s = 0.05;
constexpr int kThreads = 2;

const seaway::mesh::PanelMesh& Hull() {
  static const seaway::mesh::PanelMesh mesh = [] {
    auto hull = seaway::mesh::MakeBuiltinHull("phf:panels=800");
    if (!hull.ok()) std::exit(1);
    auto wetted = seaway::mesh::ClipAtWaterplane(hull->surface, seaway::mesh::Attitude{});
    if (!wetted.ok()) std::exit(1);
    std::fprintf(stderr, "phf:panels=800: %d stored wetted panels (half, about_y0 = %d)\n",
                 wetted->panel_count(), wetted->symmetry().about_y0 ? 1 : 0);
    return *wetted;
  }();
  return mesh;
}

// Which tables a Build case makes.
enum class Kind { kSource, kDoublet, kSourceAndDoubletPotential };

absl::StatusOr<MemoryTables> BuildKind(Kind kind, const seaway::mesh::PanelMesh& mesh,
                                       const MemoryTableOptions& options) {
  switch (kind) {
    case Kind::kSource:
      return BuildMemoryTables(mesh, options);
    case Kind::kDoublet:
      return BuildDoubletMemoryTables(mesh, options);
    case Kind::kSourceAndDoubletPotential: {
      MemoryTables doublets;
      return BuildMemoryTables(mesh, options, {}, &doublets);
    }
  }
  return absl::InternalError("unknown kind");
}

template <Kind kKind>
void BM_Build(benchmark::State& state) {
  MemoryTableOptions options;
  options.lags = static_cast<int>(state.range(0));
  options.speed_m_s = 0.1 * static_cast<double>(state.range(1)) * std::sqrt(kGravity * kLength_m);
  options.time_step_s = kTimeStep_s;
  options.threads = kThreads;
  const seaway::mesh::PanelMesh& mesh = Hull();
  for (auto _ : state) {
    absl::StatusOr<MemoryTables> t = BuildKind(kKind, mesh, options);
    if (!t.ok()) {
      state.SkipWithError(std::string(t.status().message()).c_str());
      return;
    }
    const auto& s = t->summary();
    state.SetIterationTime(s.build_seconds);
    state.counters["bytes"] = static_cast<double>(s.bytes);
    state.counters["evals_per_pair"] =
        static_cast<double>(s.kernel_evaluations) / static_cast<double>(s.panel_integrals);
    state.counters["capped"] = static_cast<double>(s.capped_integrals);
    state.counters["last_lag_rel"] = s.last_lag_relative_magnitude;
    std::fprintf(stderr,
                 "%s K=%d U=%.3f m/s: %.2f s, %zu bytes, %lld integrals, %.2f evals/pair, "
                 "%lld capped, last-lag rel %.3g\n",
                 kKind == Kind::kSource ? "Build" : kKind == Kind::kDoublet ? "DoubletBuild" : "SourceAndDoubletPotentialBuild", options.lags, options.speed_m_s, s.build_seconds, s.bytes,
                 static_cast<long long>(s.panel_integrals),
                 static_cast<double>(s.kernel_evaluations) / s.panel_integrals,
                 static_cast<long long>(s.capped_integrals), s.last_lag_relative_magnitude);
  }
}
BENCHMARK(BM_Build<Kind::kSource>)
    ->Name("Build")
    ->Args({10, 0})
    ->Args({10, 3})
    ->Args({100, 0})
    ->Args({100, 3})
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kSecond);

// The doublet tables of the same hull (issue 6: the combined source-doublet panels): surface
// integrals as the source tables plus one line integral per mesh edge (evals_per_pair counts
// both per panel integral).
BENCHMARK(BM_Build<Kind::kDoublet>)
    ->Name("DoubletBuild")
    ->Args({10, 0})
    ->Args({10, 3})
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kSecond);
// The source tables with the doublet potentials from the same integrals (what the Morino
// solver of a transom hull needs, lifting/unsteady_lifting.h): against Build/<K>/<fn>, the
// cost of storing the second table.
BENCHMARK(BM_Build<Kind::kSourceAndDoubletPotential>)
    ->Name("SourceAndDoubletPotentialBuild")
    ->Args({10, 3})
    ->Args({100, 3})
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kSecond);

void BM_Tolerance(benchmark::State& state) {
  MemoryTableOptions options;
  options.lags = 10;
  options.time_step_s = 0.5;
  options.threads = kThreads;
  options.time_derivatives = true;
  const seaway::mesh::PanelMesh& mesh = Hull();
  static const MemoryTables reference = [&] {
    MemoryTableOptions o = options;
    o.panel_tolerance = 1e-8;
    auto t = BuildMemoryTables(mesh, o);
    if (!t.ok()) std::exit(1);
    return *std::move(t);
  }();
  options.panel_tolerance = std::pow(10.0, -static_cast<double>(state.range(0)));
  for (auto _ : state) {
    auto t = BuildMemoryTables(mesh, options);
    if (!t.ok()) std::exit(1);
    state.SetIterationTime(t->summary().build_seconds);
    const int n = t->panel_count();
    double err_max = 0.0, err_sum = 0.0;
    int blocks = 0;
    for (int m = 1; m <= t->lags(); ++m) {
      for (int k = 0; k < t->kinds(); ++k) {
        for (int s = 0; s < t->images(); ++s) {
          const float* a = t->Block(m, static_cast<MemoryKernel>(k), s);
          const float* b = reference.Block(m, static_cast<MemoryKernel>(k), s);
          double scale = 0.0, err = 0.0;
          for (int q = 0; q < n * n; ++q) {
            scale = std::max(scale, std::abs(static_cast<double>(b[q])));
            err = std::max(err, std::abs(static_cast<double>(a[q]) - b[q]));
          }
          const double rel = scale > 0.0 ? err / scale : 0.0;
          err_max = std::max(err_max, rel);
          err_sum += rel;
          ++blocks;
        }
      }
    }
    const auto& s = t->summary();
    const double ref_evals = static_cast<double>(reference.summary().kernel_evaluations) /
                             reference.summary().panel_integrals;
    state.counters["err_max"] = err_max;
    state.counters["err_mean"] = err_sum / blocks;
    state.counters["evals_per_pair"] =
        static_cast<double>(s.kernel_evaluations) / static_cast<double>(s.panel_integrals);
    state.counters["capped"] = static_cast<double>(s.capped_integrals);
    std::fprintf(stderr,
                 "Tolerance %.0e (dt 0.5 s, K 10, U 0): block-relative error vs 1e-8 max %.3g "
                 "mean %.3g; %.2f evals/pair (1e-8: %.2f), %lld capped, %.2f s\n",
                 options.panel_tolerance, err_max, err_sum / blocks,
                 static_cast<double>(s.kernel_evaluations) / s.panel_integrals, ref_evals,
                 static_cast<long long>(s.capped_integrals), s.build_seconds);
  }
}
BENCHMARK(BM_Tolerance)
    ->Name("Tolerance")
    ->Arg(4)
    ->Arg(5)
    ->Arg(6)
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kSecond);

}  // namespace
