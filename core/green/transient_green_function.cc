#include "core/green/transient_green_function.h"

#include <algorithm>
#include <cmath>

#include "core/green/transient_asymptotic.h"
#include "core/green/transient_table.h"

namespace seaway::green {
namespace {

// Wave orders of the large-time expansion by beta, chosen from the measured error against
// tests/data/reference/green_function_dense.csv (docs/theory.md): each keeps the worst scaled
// error of every returned quantity below about 1e-10.
inline int WaveOrdersFor(double beta) {
  if (beta < 15.0) return 8;
  if (beta < 18.0) return 7;
  if (beta < 22.0) return 6;
  if (beta < 30.0) return 5;
  return 4;
}

}  // namespace

const double kTableBetaMax = kTableBetaLimit;

TransientKernel EvaluateTransientKernel(double mu, double s, double beta) {
  mu = std::clamp(mu, 0.0, 1.0);
  s = std::clamp(s, 0.0, 1.0);
  beta = std::max(beta, 0.0);
  if (beta <= kTableBetaLimit) return TransientTable::Instance().Evaluate(mu, s, beta);
  return EvaluateTransientAsymptotic(mu, s, beta, WaveOrdersFor(beta));
}

namespace {

// Nondimensional arguments and scale factors of one dimensional evaluation.
struct Arguments {
  bool valid = false;
  double mu = 0.0, s = 0.0, beta = 0.0;
  double inv_r = 0.0, omega = 0.0;  // 1/r' (1/m), sqrt(g/r') (1/s)
};

inline Arguments MakeArguments(double R, double Z, double t, double g) {
  Arguments a;
  R = std::abs(R);
  Z = std::min(Z, 0.0);
  const double r = std::sqrt(R * R + Z * Z);
  if (!(t >= 0.0) || !(r > 0.0) || !(g > 0.0)) return a;
  a.valid = true;
  a.inv_r = 1.0 / r;
  a.mu = -Z * a.inv_r;
  a.s = R * a.inv_r;
  a.omega = std::sqrt(g * a.inv_r);
  a.beta = t * a.omega;
  return a;
}

inline TransientGreen Dimensional(const Arguments& a, const TransientKernel& k, double g) {
  TransientGreen out;
  const double scale0 = a.omega * a.inv_r;      // sqrt(g / r'^3)
  const double scale1 = scale0 * a.inv_r;       // sqrt(g / r'^5)
  const double scale_t = g * a.inv_r * a.inv_r;  // g / r'^2
  const double scale_tt = scale_t * a.omega;     // g^(3/2) / r'^(5/2)
  const double scale_xt = scale_t * a.inv_r;     // g / r'^3
  out.G = scale0 * k.F;
  out.G_R = scale1 * k.F_R;
  out.G_Z = scale1 * k.F_Z;
  out.G_t = scale_t * k.F_beta;
  out.G_tt = scale_tt * k.F_betabeta;
  out.G_Rt = scale_xt * k.F_R_beta;
  out.G_Zt = scale_xt * k.F_Z_beta;
  return out;
}

// Points per block of the batch form: the table patches of a whole block are prefetched before
// any is evaluated, so that their cache misses overlap (a patch is 1152 bytes, 18 lines).
constexpr std::size_t kBatchBlock = 8;

}  // namespace

TransientGreen EvaluateTransientGreenFunction(double R, double Z, double t, double g) {
  const Arguments a = MakeArguments(R, Z, t, g);
  if (!a.valid) return TransientGreen{};
  return Dimensional(a, EvaluateTransientKernel(a.mu, a.s, a.beta), g);
}

void EvaluateTransientGreenFunctions(const double* R, const double* Z, const double* t, double g,
                                     std::size_t n, TransientGreen* out) {
  const TransientTable& table = TransientTable::Instance();
  Arguments block[kBatchBlock];
  for (std::size_t start = 0; start < n; start += kBatchBlock) {
    const std::size_t count = std::min(kBatchBlock, n - start);
    for (std::size_t i = 0; i < count; ++i) {
      block[i] = MakeArguments(R[start + i], Z[start + i], t[start + i], g);
      if (block[i].valid && block[i].beta <= kTableBetaLimit) {
        table.Prefetch(block[i].mu, block[i].beta);
      }
    }
    for (std::size_t i = 0; i < count; ++i) {
      const Arguments& a = block[i];
      out[start + i] =
          a.valid ? Dimensional(a, EvaluateTransientKernel(a.mu, a.s, a.beta), g) : TransientGreen{};
    }
  }
}

TransientTableInfo GetTransientTableInfo() { return TransientTable::Instance().info(); }

}  // namespace seaway::green
