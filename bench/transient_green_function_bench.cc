// Cost of the transient free-surface Green function (core/green/transient_green_function.h):
// ns per evaluation of EvaluateTransientGreenFunction (one point per call) and of the batch form
// EvaluateTransientGreenFunctions, and of the nondimensional EvaluateTransientKernel, on
//
//   hull_U0, hull_Fn0.6  the (R, Z, t) that the memory integrals of an 800-panel hull at
//                        time step 0.05 s with 100 lags produce, at zero and at forward speed;
//   uniform, uniform_*    (mu, beta) uniform in mu in [0.001, 1] and beta in [0, 60] (all of it,
//                        the table part beta <= kTableBetaMax, the asymptotic part above it).
//
// The hull: the PHF ("phf:panels=800", docs/hulls.md), the 55 m fast monohull of de Jong & van
// Walree (FAST 2009), at full scale. It is the paper's parent hull and the main job's default,
// and full scale is where the solver runs; the cost depends on the points only through
// (mu, beta), and beta = t sqrt(g / r') grows as 1/sqrt(scale), so a model-scale hull (a 3 m
// Wigley, a 1:20 PHF) at the same 0.05 s would put far more of the points in the asymptotic
// region (4.5x larger beta at 1:20). Its wetted surface is the built surface clipped at the calm
// waterplane (zero attitude) and mirrored to both halves (shell and transom face, about 800
// panels); the points are panel centroids.
//
// The samples: kPoints random triples (field panel i, source panel j, lag m in 1..kLags) with a
// fixed seed, i = j allowed, t = m * kTimeStep_s, Z = z_i + z_j and
//   R = sqrt((x_i - x_j + U t)^2 + (y_i - y_j)^2),
// the horizontal distance from the field point now to where the source point was t earlier in
// the earth frame (the ship advances at U in +x, so that point lies U t aft). Variants U = 0 and
// U = Fn sqrt(g L) with Fn = 0.6 on the waterline length (13.9 m/s = 27 kn for L = 55 m, the
// top of the PHF's speed range). Pairs with r' = 0 are redrawn (none occur: centroids lie
// below z = 0).
//
// Each benchmark iteration evaluates kChunk consecutive samples, cycling through the set, so
// the points come in random order (table lookups jump around the table; a solver looping over
// source panels for one field panel and lag would see more locality). Counters:
// items_per_second (evaluations per CPU second) and ns_per_eval (CPU ns per evaluation).
// The table info and each set's statistics are printed once, to stderr, before the first
// benchmark runs.
#include <benchmark/benchmark.h>
#include <time.h>  // clock_gettime (POSIX)

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "core/green/transient_green_function.h"
#include "core/mesh/clip.h"
#include "core/mesh/panel_mesh.h"
#include "core/mesh/parametric/builtin_hull.h"

namespace {

using seaway::green::EvaluateTransientGreenFunction;
using seaway::green::EvaluateTransientGreenFunctions;
using seaway::green::EvaluateTransientKernel;
using seaway::green::kTableBetaMax;
using seaway::green::TransientGreen;
using seaway::green::TransientKernel;

constexpr char kHullSpec[] = "phf:panels=800";
constexpr double kGravity = 9.81;      // m/s^2
constexpr double kTimeStep_s = 0.05;   // s
constexpr int kLags = 100;             // memory lags 1..kLags
constexpr double kFroudeNumber = 0.6;  // on the waterline length
constexpr std::size_t kPoints = 1 << 20;
constexpr std::size_t kChunk = 1024;  // samples per benchmark iteration; divides kPoints
constexpr std::uint64_t kSeed = 20091001;
constexpr double kUniformMuMin = 0.001;
constexpr double kUniformBetaMax = 60.0;
constexpr double kUniformRPrime_m = 1.0;  // r' of the uniform sets (only mu and beta matter)

// A sample set, dimensional and nondimensional (the same points).
struct PointSet {
  std::string name;
  std::vector<double> R, Z, t;      // m, m, s
  std::vector<double> mu, s, beta;  // -Z / r', R / r', t sqrt(g / r')
  void Add(double R_m, double Z_m, double t_s) {
    const double r = std::hypot(R_m, Z_m);
    R.push_back(R_m);
    Z.push_back(Z_m);
    t.push_back(t_s);
    mu.push_back(-Z_m / r);
    s.push_back(R_m / r);
    beta.push_back(t_s * std::sqrt(kGravity / r));
  }
};

enum SetId { kHullU0, kHullFn, kUniformAll, kUniformTable, kUniformAsymptotic, kSetCount };
constexpr const char* kSetNames[kSetCount] = {"hull_U0", "hull_Fn0.6", "uniform", "uniform_table",
                                              "uniform_asymptotic"};

struct Data {
  std::vector<PointSet> sets;
};

[[noreturn]] void Fail(const std::string& what) {
  std::fprintf(stderr, "transient_green_function_bench: %s\n", what.c_str());
  std::exit(1);
}

PointSet MakeHullSet(const std::string& name, const std::vector<Eigen::Vector3d>& centroids,
                     double speed_mps, std::uint64_t seed) {
  PointSet set;
  set.name = name;
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> panel(0, centroids.size() - 1);
  std::uniform_int_distribution<int> lag(1, kLags);
  while (set.R.size() < kPoints) {
    const Eigen::Vector3d& p = centroids[panel(rng)];
    const Eigen::Vector3d& q = centroids[panel(rng)];
    const double t = lag(rng) * kTimeStep_s;
    const double R = std::hypot(p.x() - q.x() + speed_mps * t, p.y() - q.y());
    const double Z = p.z() + q.z();
    if (std::hypot(R, Z) == 0.0) continue;  // r' = 0: no limit
    set.Add(R, Z, t);
  }
  return set;
}

PointSet MakeUniformSet(const std::string& name, double beta_min, double beta_max,
                        std::uint64_t seed) {
  PointSet set;
  set.name = name;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> mu_dist(kUniformMuMin, 1.0);
  std::uniform_real_distribution<double> beta_dist(beta_min, beta_max);
  const double r = kUniformRPrime_m;
  while (set.R.size() < kPoints) {
    const double mu = mu_dist(rng);
    const double beta = beta_dist(rng);
    set.Add(r * std::sqrt((1.0 - mu) * (1.0 + mu)), -mu * r, beta / std::sqrt(kGravity / r));
  }
  return set;
}

double Quantile(std::vector<double> v, double q) {
  const std::size_t k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

void PrintStats(const PointSet& set) {
  const double above = static_cast<double>(
      std::count_if(set.beta.begin(), set.beta.end(), [](double b) { return b > kTableBetaMax; }));
  std::fprintf(stderr,
               "  %-20s beta > kTableBetaMax: %5.1f%%   beta p50 %7.3f p90 %7.3f max %7.3f   "
               "mu p50 %.4f p90 %.4f   R/r' p50 %.4f\n",
               set.name.c_str(), 100.0 * above / static_cast<double>(set.beta.size()),
               Quantile(set.beta, 0.5), Quantile(set.beta, 0.9),
               *std::max_element(set.beta.begin(), set.beta.end()), Quantile(set.mu, 0.5),
               Quantile(set.mu, 0.9), Quantile(set.s, 0.5));
}

Data Build() {
  // The table is built at first use; do that here, outside every timed loop, and report it.
  benchmark::DoNotOptimize(EvaluateTransientGreenFunction(1.0, -1.0, 1.0, kGravity));
  const seaway::green::TransientTableInfo table = seaway::green::GetTransientTableInfo();
  std::fprintf(stderr,
               "transient table: built in %.3f s, %zu bytes (%.2f MiB), %d mu x %d beta patches, "
               "degree %d, kTableBetaMax = %g\n",
               table.build_seconds, table.bytes, static_cast<double>(table.bytes) / (1 << 20),
               table.mu_patches, table.beta_patches, table.degree, kTableBetaMax);

  absl::StatusOr<seaway::mesh::BuiltinHull> hull = seaway::mesh::MakeBuiltinHull(kHullSpec);
  if (!hull.ok()) Fail(std::string(hull.status().message()));
  absl::StatusOr<seaway::mesh::PanelMesh> wetted =
      seaway::mesh::ClipAtWaterplane(hull->surface, seaway::mesh::Attitude{});
  if (!wetted.ok()) Fail(std::string(wetted.status().message()));
  const seaway::mesh::PanelMesh full = wetted->Mirrored();
  std::vector<Eigen::Vector3d> centroids;
  double x_min = 0.0, x_max = 0.0;
  for (const seaway::mesh::PanelGeometry& g : full.geometry()) centroids.push_back(g.centroid);
  for (const Eigen::Vector3d& v : full.vertices()) {
    x_min = std::min(x_min, v.x());
    x_max = std::max(x_max, v.x());
  }
  const double length_m = x_max - x_min;  // waterline length (the wetted hull's x extent)
  const double speed_mps = kFroudeNumber * std::sqrt(kGravity * length_m);
  std::fprintf(stderr,
               "hull %s: %d wetted panels (both halves), L = %.2f m; dt = %g s, lags 1..%d; "
               "Fn %.2f -> U = %.2f m/s\n",
               hull->canonical_spec.c_str(), full.panel_count(), length_m, kTimeStep_s, kLags,
               kFroudeNumber, speed_mps);

  Data data;
  data.sets.resize(kSetCount);
  data.sets[kHullU0] = MakeHullSet(kSetNames[kHullU0], centroids, 0.0, kSeed);
  data.sets[kHullFn] = MakeHullSet(kSetNames[kHullFn], centroids, speed_mps, kSeed + 1);
  data.sets[kUniformAll] = MakeUniformSet(kSetNames[kUniformAll], 0.0, kUniformBetaMax, kSeed + 2);
  data.sets[kUniformTable] = MakeUniformSet(kSetNames[kUniformTable], 0.0,
                                            std::min(kTableBetaMax, kUniformBetaMax), kSeed + 3);
  data.sets[kUniformAsymptotic] =
      MakeUniformSet(kSetNames[kUniformAsymptotic], std::min(kTableBetaMax, kUniformBetaMax),
                     kUniformBetaMax, kSeed + 4);
  std::fprintf(stderr, "sample sets (%zu points each):\n", kPoints);
  for (const PointSet& set : data.sets) PrintStats(set);
  std::fflush(stderr);
  return data;
}

const PointSet& Set(int id) {
  static const Data data = Build();
  return data.sets[static_cast<std::size_t>(id)];
}

// Process CPU time in s, the clock the benchmark library's CPU column uses for one thread.
double CpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

// items_per_second, and ns_per_eval measured over the timed loop (a kIsRate | kInvert counter
// would print the same number with a misleading unit "s").
void SetCounters(benchmark::State& state, double cpu_seconds) {
  const double evals = static_cast<double>(state.iterations()) * static_cast<double>(kChunk);
  state.SetItemsProcessed(static_cast<std::int64_t>(evals));
  state.counters["ns_per_eval"] = benchmark::Counter(1e9 * cpu_seconds / evals);
}

void BM_GreenFunction(benchmark::State& state, int id) {
  const PointSet& set = Set(id);
  std::size_t offset = 0;
  const double cpu_start = CpuSeconds();
  for (auto _ : state) {
    for (std::size_t k = offset; k < offset + kChunk; ++k) {
      TransientGreen value = EvaluateTransientGreenFunction(set.R[k], set.Z[k], set.t[k], kGravity);
      benchmark::DoNotOptimize(value);
    }
    offset = (offset + kChunk) % kPoints;
  }
  SetCounters(state, CpuSeconds() - cpu_start);
}

void BM_GreenFunctionsBatch(benchmark::State& state, int id) {
  const PointSet& set = Set(id);
  std::vector<TransientGreen> out(kChunk);
  std::size_t offset = 0;
  const double cpu_start = CpuSeconds();
  for (auto _ : state) {
    EvaluateTransientGreenFunctions(set.R.data() + offset, set.Z.data() + offset,
                                    set.t.data() + offset, kGravity, kChunk, out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    offset = (offset + kChunk) % kPoints;
  }
  SetCounters(state, CpuSeconds() - cpu_start);
}

void BM_Kernel(benchmark::State& state, int id) {
  const PointSet& set = Set(id);
  std::size_t offset = 0;
  const double cpu_start = CpuSeconds();
  for (auto _ : state) {
    for (std::size_t k = offset; k < offset + kChunk; ++k) {
      TransientKernel value = EvaluateTransientKernel(set.mu[k], set.s[k], set.beta[k]);
      benchmark::DoNotOptimize(value);
    }
    offset = (offset + kChunk) % kPoints;
  }
  SetCounters(state, CpuSeconds() - cpu_start);
}

// Registered by hand rather than with BENCHMARK_CAPTURE so that names may contain a '.'.
const bool kRegistered = [] {
  using Fn = void (*)(benchmark::State&, int);
  const std::pair<const char*, Fn> functions[] = {
      {"BM_GreenFunction", BM_GreenFunction},
      {"BM_GreenFunctionsBatch", BM_GreenFunctionsBatch},
      {"BM_Kernel", BM_Kernel}};
  for (const auto& [function_name, fn] : functions) {
    for (int id = 0; id < kSetCount; ++id) {
      const std::string name = std::string(function_name) + "/" + kSetNames[id];
      benchmark::RegisterBenchmark(name.c_str(), fn, id);
    }
  }
  return true;
}();

}  // namespace
