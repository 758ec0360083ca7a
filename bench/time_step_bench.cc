// One time step of the body-linear time-domain solver on the influence tables of an 800-panel
// hull (core/bem/influence_tables.h), against the memory-bandwidth bound (issue 4,
// "Performance": within 1.5 x the bytes of tables read per step divided by a copy bandwidth
// measured in the same run).
//
// Hull and tables: "phf" (the FAST 2009 parent hull, 800 panels, wetted half mesh with the
// y-image, 398 stored panels), dt = 0.05 s, K = 100, at U = 0 and 25 kn (12.86 m/s), built once
// per speed in a static (size and build time printed on stderr), 2 threads.
//
// The step: core/bem/source_time_stepper.h, the solver's own, for each symmetry class (2 on
// the half mesh) with cols = 4 right-hand sides (the class's 3 modes and the wave), in steady
// state n > K so every lag 1..K has a history: the memory sum of kind N, the LU solve, the
// potential (kind P: the issue asks for it on every panel and the Ogilvie-Tuck force form
// needs phi for its m-terms) and the pressure rate (kind P_t), then the forces.
//
// Bytes per step: what the AccumulateMemory calls stream from the tables, per class K lags x
// 3 kinds x 2 images (direct + image) x N^2 x 4 bytes (both classes read the same blocks, so a
// step reads each block twice). Not counted: the history (K x N x 4 doubles per class and call,
// 1.3 MB, from cache) and the Rankine matrices (about 3 % of the table bytes).
//
// Bandwidth: in the same run, best of 5 over a 1 GiB buffer with 2 threads: a streaming
// read (sum of doubles; read_GBps) and memcpy (copy_GBps, counted STREAM-style as read +
// written bytes / s). bound_s = table bytes / copy_GBps; ratio = step time / bound_s (the
// issue's figure; the target is <= 1.5). ratio_read uses the read bandwidth instead.
//
// Measured on SourceTimeStepper (2-core AMD EPYC, AVX-512, 2.1 GHz, 2 threads, quiet machine,
// load average 1.1; best of 20 steps, mean about 20 % above):
//   tables: 506.9 MB memory + 12.7 MB Rankine per speed; built in 39.2 s (U = 0) and 27.2 s
//   (25 kn, waterline integral included) wall
//   bandwidth: copy 55.4 GB/s (read + write), read 47.6 GB/s
//   step, 760.3 MB of tables:  U = 0: best 21.9 ms (34.7 GB/s), bound 13.7 ms, ratio 1.60
//                                      (1.37 against the read bandwidth); mean 25.0 ms
//                              25 kn: best 20.3 ms (37.4 GB/s), ratio 1.48 (1.27); mean 25.9 ms
// Earlier, under load average 6-9 with the step re-implemented here: 78.6 ms, ratio 1.89 at a
// copy bandwidth of 18.3 GB/s; before the vectorised core/bem/memory_convolution.cc 217 ms.
// Full run: about 75 s, mostly the two table builds.
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <random>
#include <thread>
#include <vector>

#include "core/bem/influence_tables.h"
#include "core/bem/memory_convolution.h"
#include "core/bem/source_time_stepper.h"
#include "core/lifting/transom_lifting_surface.h"
#include "core/lifting/unsteady_lifting.h"
#include "core/motion/transom_hydrodynamics.h"
#include "core/motion/transom_radiation.h"
#include "core/mesh/clip.h"
#include "core/mesh/parametric/builtin_hull.h"

namespace {

namespace bem = seaway::bem;
using bem::ConvolutionTerm;
using bem::MemoryKernel;

constexpr double kTimeStep_s = 0.05;
constexpr int kLags = 100;
constexpr int kThreads = 2;
constexpr double kSpeeds_m_s[] = {0.0, 25.0 * 1852.0 / 3600.0};  // 0 and 25 kn (12.86 m/s)
constexpr int kCols = 4;                                         // 3 modes + the wave

const seaway::mesh::PanelMesh& Hull() {
  static const seaway::mesh::PanelMesh mesh = [] {
    auto hull = seaway::mesh::MakeBuiltinHull("phf");
    if (!hull.ok()) std::exit(1);
    auto wetted = seaway::mesh::ClipAtWaterplane(hull->surface, seaway::mesh::Attitude{});
    if (!wetted.ok()) std::exit(1);
    std::fprintf(stderr, "%s: %d stored wetted panels (half, about_y0 = %d)\n",
                 hull->canonical_spec.c_str(), wetted->panel_count(),
                 wetted->symmetry().about_y0 ? 1 : 0);
    return *wetted;
  }();
  return mesh;
}

const bem::InfluenceTables& Tables(int speed_index) {
  static std::unique_ptr<bem::InfluenceTables> tables[2];
  if (!tables[speed_index]) {
    bem::InfluenceTableOptions o;
    o.speed_m_s = kSpeeds_m_s[speed_index];
    o.time_step_s = kTimeStep_s;
    o.lags = kLags;
    o.threads = kThreads;
    const auto start = std::chrono::steady_clock::now();
    auto t = bem::InfluenceTables::Build(Hull(), o);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!t.ok()) {
      std::fprintf(stderr, "InfluenceTables::Build: %s\n",
                   std::string(t.status().message()).c_str());
      std::exit(1);
    }
    std::fprintf(stderr,
                 "tables U = %.2f m/s, dt %.2f s, K %d: built in %.1f s wall (memory %.1f s, "
                 "rankine %.2f s), memory tables %.1f MB, rankine %.1f MB\n",
                 o.speed_m_s, o.time_step_s, o.lags, wall, t->memory_summary().build_seconds,
                 t->rankine_seconds(), t->memory_bytes() / 1e6, t->rankine_bytes() / 1e6);
    tables[speed_index] = std::make_unique<bem::InfluenceTables>(*std::move(t));
  }
  return *tables[speed_index];
}

struct Bandwidth {
  double read_GBps = 0.0;
  double copy_GBps = 0.0;  // (read + written) bytes / s
};

// Runs body(t) on kThreads std::threads (t = 0..kThreads-1) and returns the wall seconds.
template <typename Body>
double Parallel(const Body& body) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::thread> pool;
  for (int t = 0; t < kThreads; ++t) pool.emplace_back(body, t);
  for (std::thread& th : pool) th.join();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Best of 5 over a 1 GiB buffer, kThreads threads (each on its own contiguous half, first-
// touched by the same thread). Thread start-up (~0.1 ms) is inside the timing: < 0.1 %.
Bandwidth MeasureBandwidth() {
  const std::size_t bytes = std::size_t{1} << 30;
  const std::size_t count = bytes / sizeof(double);
  std::unique_ptr<double[]> a(new double[count]), b(new double[count]);
  auto lo = [&](int t) { return count * static_cast<std::size_t>(t) / kThreads; };
  Parallel([&](int t) {
    for (std::size_t i = lo(t); i < lo(t + 1); ++i) {
      a[i] = 1e-9 * static_cast<double>(i & 1023);
      b[i] = 0.0;
    }
  });
  Bandwidth bw;
  double sums[kThreads] = {};
  for (int rep = 0; rep < 5; ++rep) {
    const double s = Parallel([&](int t) {
      // 4 independent partial sums so the add latency does not bound the stream
      double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
      for (std::size_t i = lo(t); i + 3 < lo(t + 1); i += 4) {
        s0 += a[i];
        s1 += a[i + 1];
        s2 += a[i + 2];
        s3 += a[i + 3];
      }
      sums[t] += s0 + s1 + s2 + s3;
    });
    bw.read_GBps = std::max(bw.read_GBps, bytes / s / 1e9);
  }
  for (int rep = 0; rep < 5; ++rep) {
    const double s = Parallel([&](int t) {
      std::memcpy(b.get() + lo(t), a.get() + lo(t), (lo(t + 1) - lo(t)) * sizeof(double));
    });
    bw.copy_GBps = std::max(bw.copy_GBps, 2.0 * bytes / s / 1e9);
  }
  benchmark::DoNotOptimize(sums);
  benchmark::DoNotOptimize(b[count / 2]);
  std::fprintf(stderr,
               "bandwidth (1 GiB, %d threads, best of 5): read %.1f GB/s, copy %.1f GB/s "
               "(read + write)\n",
               kThreads, bw.read_GBps, bw.copy_GBps);
  return bw;
}

// The solver's own time step (core/bem/source_time_stepper.h) for both symmetry classes, kCols
// right-hand sides each, marched past K steps first so every lag has a history, plus the
// forces of the Ogilvie-Tuck form (-rho n_k dS)^T phi and of the pressure rate per class.
class Stepper {
 public:
  explicit Stepper(const bem::InfluenceTables& tables) : tables_(tables) {
    const int n = tables.stored_panels();
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int c = 0; c < 2; ++c) {
      const auto cls = static_cast<bem::SymmetryClass>(c);
      steppers_.push_back(std::make_unique<bem::SourceTimeStepper>(tables, cls, kCols, true));
      rhs_[c] = Eigen::MatrixXd::NullaryExpr(n, kCols, [&] { return u(rng); });
      weighted_[c] = Eigen::MatrixXd::NullaryExpr(n, 6, [&] { return u(rng); });
    }
    for (int k = 0; k <= kLags; ++k) Step();
  }
  void Step() {
    for (int c = 0; c < 2; ++c) {
      steppers_[static_cast<std::size_t>(c)]->Step(rhs_[c]);
      const bem::SourceTimeStepper& s = *steppers_[static_cast<std::size_t>(c)];
      forces_[c].noalias() = weighted_[c].transpose() * s.potential();
      forces_[c].noalias() += weighted_[c].transpose() * s.pressure_rate();
    }
  }
  // Table bytes one step streams: per class K lags x 3 kinds (N, P, P_t) x 2 images x N^2 x 4.
  double TableBytes() const {
    const double n = tables_.stored_panels();
    return 2.0 * kLags * 3.0 * 2.0 * n * n * 4.0;
  }
  double checksum() const { return forces_[0].sum() + forces_[1].sum(); }

 private:
  const bem::InfluenceTables& tables_;
  std::vector<std::unique_ptr<bem::SourceTimeStepper>> steppers_;
  Eigen::MatrixXd rhs_[2], weighted_[2], forces_[2];
};

const Bandwidth& SharedBandwidth() {
  static const Bandwidth bw = MeasureBandwidth();
  return bw;
}

// Arg: speed index (0: U = 0, 1: 25 kn).
void BM_TimeStep(benchmark::State& state) {
  const int speed = static_cast<int>(state.range(0));
  const bem::InfluenceTables& tables = Tables(speed);
  const Bandwidth& bw = SharedBandwidth();
  Stepper stepper(tables);  // marches K + 1 steps first
  double best = 1e30;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    stepper.Step();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    best = std::min(best, s);
    state.SetIterationTime(s);
  }
  benchmark::DoNotOptimize(stepper.checksum());
  const double bytes = stepper.TableBytes();
  const double bound = bytes / (bw.copy_GBps * 1e9);
  state.counters["table_MB"] = bytes / 1e6;
  state.counters["copy_GBps"] = bw.copy_GBps;
  state.counters["read_GBps"] = bw.read_GBps;
  state.counters["best_ms"] = best * 1e3;
  state.counters["bound_ms"] = bound * 1e3;
  state.counters["ratio_best"] = best / bound;
  state.counters["ratio_read_best"] = best / (bytes / (bw.read_GBps * 1e9));
  std::fprintf(stderr,
               "step U=%.2f: best %.2f ms, %.1f MB of tables -> %.1f GB/s; "
               "bound %.2f ms at copy %.1f GB/s: ratio %.2f (vs read %.1f GB/s: %.2f)\n",
               kSpeeds_m_s[speed], best * 1e3, bytes / 1e6,
               bytes / best / 1e9, bound * 1e3, bw.copy_GBps, best / bound, bw.read_GBps,
               best / (bytes / (bw.read_GBps * 1e9)));
}
BENCHMARK(BM_TimeStep)
    ->Name("TimeStep")
    ->ArgName("speed")
    ->Arg(0)
    ->Arg(1)
    ->Iterations(20)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

// The time step of the source-doublet (Morino) solver with the transom wake
// (core/lifting/unsteady_lifting.h) on the same hull with its transom face dry, 25 kn: the
// symmetric class, one right-hand side (the lifting flow's own problem), marched past K steps.
// Bytes per step: K lags x 2 kinds (source P and doublet DP potentials) x 2 images x N^2 x 4
// (the closing rows, the wake rows' Rankine and memory products, N x n x K doubles, are
// counted separately as wake_MB). The tables come from one build (BuildMemoryTables with the
// doublet potentials as its second output), printed with the stepper's own set-up time (the
// Rankine matrices and the wake rows' memory).
void BM_LiftingStep(benchmark::State& state) {
  static std::unique_ptr<seaway::lifting::TransomLiftingSurface> surface;
  static std::unique_ptr<bem::MemoryTables> sources, doublets;
  static std::unique_ptr<seaway::lifting::UnsteadyLiftingStepper> stepper;
  static bem::MemoryTableView source_view, doublet_view;
  const double u = kSpeeds_m_s[1];
  if (!stepper) {
    auto t = seaway::lifting::MakeTransomLiftingSurface(Hull());
    if (!t.ok()) std::exit(1);
    surface = std::make_unique<seaway::lifting::TransomLiftingSurface>(*std::move(t));
    bem::MemoryTableOptions mo;
    mo.speed_m_s = u;
    mo.time_step_s = kTimeStep_s;
    mo.lags = kLags;
    mo.time_derivatives = false;
    mo.threads = kThreads;
    doublets = std::make_unique<bem::MemoryTables>();
    const auto t0 = std::chrono::steady_clock::now();
    auto built = bem::BuildMemoryTables(surface->surface.body, mo, {}, doublets.get());
    const auto t1 = std::chrono::steady_clock::now();
    if (!built.ok()) std::exit(1);
    sources = std::make_unique<bem::MemoryTables>(*std::move(built));
    source_view = sources->view();
    doublet_view = doublets->view();
    seaway::lifting::UnsteadyLiftingOptions lo;
    lo.speed_m_s = u;
    lo.time_step_s = kTimeStep_s;
    lo.wake_rows = kLags;
    lo.source_memory = &source_view;
    lo.doublet_memory = &doublet_view;
    lo.threads = kThreads;
    auto st = seaway::lifting::UnsteadyLiftingStepper::Create(surface->surface, lo);
    const auto t2 = std::chrono::steady_clock::now();
    if (!st.ok()) std::exit(1);
    stepper = std::make_unique<seaway::lifting::UnsteadyLiftingStepper>(*std::move(st));
    std::fprintf(stderr,
                 "lifting: dry-transom body %d panels, %d strips; source + doublet potential "
                 "tables %.1f MB each in %.1f s; stepper set-up %.1f s\n",
                 surface->surface.body.panel_count(), stepper->strips(),
                 sources->data().size() * 4.0 / 1e6,
                 std::chrono::duration<double>(t1 - t0).count(),
                 std::chrono::duration<double>(t2 - t1).count());
  }
  const int n = surface->surface.body.panel_count();
  Eigen::VectorXd sigma(n);
  for (int j = 0; j < n; ++j) sigma[j] = u * surface->surface.body.geometry()[static_cast<std::size_t>(j)].normal.x();
  const Eigen::VectorXd extra = surface->HydrostaticClosingTerm(u, 9.81);
  while (stepper->steps() <= kLags) {
    if (!stepper->Step(sigma, extra).ok()) std::exit(1);
  }
  const Bandwidth& bw = SharedBandwidth();
  double best = 1e30;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    if (!stepper->Step(sigma, extra).ok()) std::exit(1);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    best = std::min(best, s);
    state.SetIterationTime(s);
  }
  benchmark::DoNotOptimize(stepper->mu().data());
  const double bytes = kLags * 2.0 * 2.0 * static_cast<double>(n) * n * 4.0;
  const double wake_bytes = 2.0 * kLags * static_cast<double>(n) * stepper->strips() * 8.0;
  const double bound = bytes / (bw.copy_GBps * 1e9);
  state.counters["table_MB"] = bytes / 1e6;
  state.counters["wake_MB"] = wake_bytes / 1e6;
  state.counters["best_ms"] = best * 1e3;
  state.counters["bound_ms"] = bound * 1e3;
  state.counters["ratio_best"] = best / bound;
  std::fprintf(stderr,
               "lifting step 25 kn: best %.2f ms, %.1f MB of tables (+ %.1f MB wake products) "
               "-> %.1f GB/s; bound %.2f ms at copy %.1f GB/s: ratio %.2f\n",
               best * 1e3, bytes / 1e6, wake_bytes / 1e6, bytes / best / 1e9, bound * 1e3,
               bw.copy_GBps, best / bound);
}
BENCHMARK(BM_LiftingStep)
    ->Name("LiftingStep")
    ->Iterations(20)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

// The transom flow of the runs and coefficients (core/motion/transom_hydrodynamics.h,
// transom_radiation.h) on the same hull at 25 kn: its set-up (own tables and stepper), the
// radiation marches of surge, heave and pitch (K + 1 steps each) and one diffraction
// (a complex (N + n) assembly over the K lags and its LU) per wave frequency; printed on
// stderr next to the non-lifting tables' build time.
void BM_TransomFlow(benchmark::State& state) {
  static std::shared_ptr<const seaway::motion::TransomHydrodynamics> flow;
  static double setup_s = 0.0, radiation_s = 0.0;
  if (!flow) {
    const bem::InfluenceTables& tables = Tables(1);
    const auto t0 = std::chrono::steady_clock::now();
    auto f = seaway::motion::TransomHydrodynamics::Create(Hull(), tables.options());
    const auto t1 = std::chrono::steady_clock::now();
    if (!f.ok()) std::exit(1);
    flow = *f;
    auto source = bem::ComputeRadiationImpulseResponse(tables);
    if (!source.ok()) std::exit(1);
    const auto t2 = std::chrono::steady_clock::now();
    auto r = seaway::motion::ComputeTransomRadiationImpulse(*flow, *source);
    const auto t3 = std::chrono::steady_clock::now();
    if (!r.ok()) std::exit(1);
    setup_s = std::chrono::duration<double>(t1 - t0).count();
    radiation_s = std::chrono::duration<double>(t3 - t2).count();
  }
  double best = 1e30;
  double omega = 0.6;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    auto x = flow->Diffraction(omega, 180.0);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!x.ok()) std::exit(1);
    benchmark::DoNotOptimize(x->data());
    best = std::min(best, s);
    state.SetIterationTime(s);
    omega += 0.1;
  }
  state.counters["setup_s"] = setup_s;
  state.counters["radiation_s"] = radiation_s;
  state.counters["diffraction_best_s"] = best;
  std::fprintf(stderr,
               "transom flow 25 kn: set-up %.1f s, radiation marches %.1f s, diffraction best %.3f s "
               "per frequency\n", setup_s, radiation_s, best);
}
BENCHMARK(BM_TransomFlow)
    ->Name("TransomFlow")
    ->Iterations(5)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

// One AccumulateMemory call alone (kind N, one class, K terms, direct + image), cols columns:
// the kernel without the solve and the Rankine products.
void BM_Convolution(benchmark::State& state) {
  const int cols = static_cast<int>(state.range(0));
  const bem::InfluenceTables& tables = Tables(0);
  const Bandwidth& bw = SharedBandwidth();
  const int n = tables.stored_panels();
  std::vector<double> x(static_cast<std::size_t>(kLags) * n * cols, 0.5), y(n * cols, 0.0);
  std::vector<ConvolutionTerm> terms;
  for (int m = 1; m <= kLags; ++m) {
    terms.push_back({tables.memory().Block(m, MemoryKernel::kNormalVelocity, 0),
                     tables.memory().Block(m, MemoryKernel::kNormalVelocity, 1), 0.05,
                     x.data() + static_cast<std::size_t>(m - 1) * n * cols});
  }
  double best = 1e30;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    bem::AccumulateMemory(terms, n, cols, -1.0, y.data());
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    best = std::min(best, s);
    state.SetIterationTime(s);
  }
  benchmark::DoNotOptimize(y.data());
  const double bytes = 2.0 * kLags * 4.0 * n * n;
  state.counters["table_MB"] = bytes / 1e6;
  state.counters["GBps_best"] = bytes / best / 1e9;
  state.counters["ratio_best"] = best / (bytes / (bw.copy_GBps * 1e9));
}
BENCHMARK(BM_Convolution)
    ->Name("Convolution")
    ->ArgName("cols")
    ->Arg(1)
    ->Arg(4)
    ->Arg(8)
    ->Iterations(20)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
