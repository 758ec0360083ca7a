#include "core/green/transient_table.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include "core/green/transient_ode.h"
#include "core/green/transient_series.h"

namespace seaway::green {
namespace {

constexpr int kN = kTableNodes;
constexpr double kPi = 3.14159265358979323846;

// Chebyshev point of the first kind number k of kN, on [-1, 1] (descending in k).
double ChebyshevNode(int k) { return std::cos(kPi * (k + 0.5) / kN); }

// T_m, T'_m, T''_m at x in [-1, 1], m < kN, by the three-term recurrences
// T_(m+1) = 2x T_m - T_(m-1) differentiated r times: T^(r)_(m+1) = 2r T^(r-1)_m + 2x T^(r)_m -
// T^(r)_(m-1).
struct ChebyshevBasis {
  double t[kN], d1[kN], d2[kN];
};

inline void FillBasis(double x, int derivatives, ChebyshevBasis& b) {
  b.t[0] = 1.0;
  b.t[1] = x;
  b.d1[0] = 0.0;
  b.d1[1] = 1.0;
  b.d2[0] = b.d2[1] = 0.0;
  const double two_x = 2.0 * x;
  for (int m = 1; m + 1 < kN; ++m) {
    b.t[m + 1] = two_x * b.t[m] - b.t[m - 1];
    b.d1[m + 1] = 2.0 * b.t[m] + two_x * b.d1[m] - b.d1[m - 1];
    if (derivatives >= 2) b.d2[m + 1] = 4.0 * b.d1[m] + two_x * b.d2[m] - b.d2[m - 1];
  }
}

}  // namespace

const TransientTable& TransientTable::Instance() {
  static const TransientTable* const table = new TransientTable();
  return *table;
}

TransientTable::TransientTable() {
  const auto start = std::chrono::steady_clock::now();
  // All beta nodes, ascending, with their (patch, node) position.
  struct BetaNode {
    double beta;
    int patch, node;
  };
  std::vector<BetaNode> beta_nodes;
  beta_nodes.reserve(kBetaPatches * kN);
  for (int p = 0; p < kBetaPatches; ++p) {
    for (int k = 0; k < kN; ++k) {
      beta_nodes.push_back({std::sqrt((p + 0.5 * (ChebyshevNode(k) + 1.0)) * kUPatchWidth), p, k});
    }
  }
  std::sort(beta_nodes.begin(), beta_nodes.end(),
            [](const BetaNode& a, const BetaNode& b) { return a.beta < b.beta; });
  const auto first_ode = std::find_if(beta_nodes.begin(), beta_nodes.end(),
                                      [](const BetaNode& n) { return n.beta > kOdeStartBeta; }) -
                         beta_nodes.begin();
  std::vector<double> ode_betas;
  for (std::size_t i = first_ode; i < beta_nodes.size(); ++i) {
    ode_betas.push_back(beta_nodes[i].beta);
  }
  std::vector<double> ode_values(ode_betas.size());

  // values[(mu patch, mu node, beta patch, beta node)]
  const std::size_t patch_size = static_cast<std::size_t>(kN) * kN;
  std::vector<double> values(static_cast<std::size_t>(kMuPatches) * kBetaPatches * patch_size);
  auto value_at = [&](int mp, int mk, int bp, int bk) -> double& {
    return values[((static_cast<std::size_t>(mp) * kBetaPatches + bp) * kN + mk) * kN + bk];
  };
  for (int mp = 0; mp < kMuPatches; ++mp) {
    for (int mk = 0; mk < kN; ++mk) {
      const double mu = (mp + 0.5 * (ChebyshevNode(mk) + 1.0)) / kMuPatches;
      for (std::ptrdiff_t i = 0; i < first_ode; ++i) {
        const BetaNode& n = beta_nodes[i];
        value_at(mp, mk, n.patch, n.node) = EvaluateTransientSeries(mu, n.beta).F / n.beta;
      }
      MarchTransientOde(mu, ode_betas.data(), static_cast<int>(ode_betas.size()),
                        ode_values.data());
      for (std::size_t i = 0; i < ode_betas.size(); ++i) {
        const BetaNode& n = beta_nodes[first_ode + i];
        value_at(mp, mk, n.patch, n.node) = ode_values[i] / n.beta;
      }
    }
  }

  // Chebyshev coefficients per patch: c[a][b] = (2/kN)^2 sum_(j,k) f(x_j, y_k) T_a(x_j) T_b(y_k),
  // halved for a = 0 and for b = 0 (a: mu order, b: beta order).
  double cos_table[kN][kN];  // T_order(x_node)
  for (int order = 0; order < kN; ++order) {
    for (int k = 0; k < kN; ++k) cos_table[order][k] = std::cos(order * kPi * (k + 0.5) / kN);
  }
  coefficients_.assign(values.size(), 0.0);
  for (int mp = 0; mp < kMuPatches; ++mp) {
    for (int bp = 0; bp < kBetaPatches; ++bp) {
      const double* f = &values[(static_cast<std::size_t>(mp) * kBetaPatches + bp) * patch_size];
      double* c = &coefficients_[(static_cast<std::size_t>(mp) * kBetaPatches + bp) * patch_size];
      double partial[kN][kN];  // [mu node][beta order]
      for (int mk = 0; mk < kN; ++mk) {
        for (int b = 0; b < kN; ++b) {
          double sum = 0.0;
          for (int bk = 0; bk < kN; ++bk) sum += f[mk * kN + bk] * cos_table[b][bk];
          partial[mk][b] = sum * (b == 0 ? 1.0 : 2.0) / kN;
        }
      }
      for (int a = 0; a < kN; ++a) {
        for (int b = 0; b < kN; ++b) {
          double sum = 0.0;
          for (int mk = 0; mk < kN; ++mk) sum += partial[mk][b] * cos_table[a][mk];
          c[a * kN + b] = sum * (a == 0 ? 1.0 : 2.0) / kN;
        }
      }
    }
  }
  info_.bytes = coefficients_.size() * sizeof(double);
  info_.mu_patches = kMuPatches;
  info_.beta_patches = kBetaPatches;
  info_.degree = kN - 1;
  info_.build_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

const double* TransientTable::Patch(double mu, double beta, double& y_mu, double& x_u) const {
  const double ym = std::clamp(mu, 0.0, 1.0) * kMuPatches;
  const int mp = std::min(static_cast<int>(ym), kMuPatches - 1);
  const double b = std::min(beta, kTableBetaLimit);
  const double xu = b * b * (1.0 / kUPatchWidth);
  const int up = std::min(static_cast<int>(xu), kBetaPatches - 1);
  y_mu = 2.0 * (ym - mp) - 1.0;
  x_u = 2.0 * (xu - up) - 1.0;
  return &coefficients_[(static_cast<std::size_t>(mp) * kBetaPatches + up) * kN * kN];
}

void TransientTable::Prefetch(double mu, double beta) const {
  double y, x;
  const char* p = reinterpret_cast<const char*>(Patch(mu, std::max(beta, 0.0), y, x));
  constexpr int kBytes = kN * kN * sizeof(double);
  for (int offset = 0; offset < kBytes; offset += 64) __builtin_prefetch(p + offset);
}

TransientKernel TransientTable::Evaluate(double mu, double s, double beta) const {
  mu = std::clamp(mu, 0.0, 1.0);
  beta = std::clamp(beta, 0.0, kTableBetaLimit);
  const double u = beta * beta;
  double y_mu, x_u;
  const double* c = Patch(mu, beta, y_mu, x_u);
  ChebyshevBasis basis_mu, basis_u;
  FillBasis(y_mu, 1, basis_mu);
  FillBasis(x_u, 2, basis_u);
  // Contract the mu direction: rows[b] = sum_a c[a][b] T_a(y), rows_mu[b] = sum_a c[a][b] T'_a(y).
  // Even and odd orders go to separate accumulators, halving the dependency chain of the FMAs.
  static_assert(kN % 2 == 0, "the contraction splits the mu orders in pairs");
  double rows[kN] = {}, rows_mu[kN] = {}, rows_odd[kN] = {}, rows_mu_odd[kN] = {};
  for (int a = 0; a < kN; a += 2) {
    const double t0 = basis_mu.t[a], dt0 = basis_mu.d1[a];
    const double t1 = basis_mu.t[a + 1], dt1 = basis_mu.d1[a + 1];
    const double* c0 = c + a * kN;
    const double* c1 = c0 + kN;
    for (int b = 0; b < kN; ++b) {
      rows[b] += c0[b] * t0;
      rows_mu[b] += c0[b] * dt0;
      rows_odd[b] += c1[b] * t1;
      rows_mu_odd[b] += c1[b] * dt1;
    }
  }
  for (int b = 0; b < kN; ++b) {
    rows[b] += rows_odd[b];
    rows_mu[b] += rows_mu_odd[b];
  }
  double f = 0.0, fu = 0.0, fuu = 0.0, fm = 0.0, fmu = 0.0;
  for (int b = 0; b < kN; ++b) {
    f += rows[b] * basis_u.t[b];
    fu += rows[b] * basis_u.d1[b];
    fuu += rows[b] * basis_u.d2[b];
    fm += rows_mu[b] * basis_u.t[b];
    fmu += rows_mu[b] * basis_u.d1[b];
  }
  // Local to global: d/du = (2 / kUPatchWidth) d/dx, d/dmu = 2 kMuPatches d/dy.
  constexpr double kSu = 2.0 / kUPatchWidth;
  constexpr double kSm = 2.0 * kMuPatches;
  fu *= kSu;
  fuu *= kSu * kSu;
  fm *= kSm;
  fmu *= kSm * kSu;
  // F = beta f(mu, u): F_b = f + 2u f_u, F_bb = beta (6 f_u + 4u f_uu), F_mu = beta f_mu,
  // F_mu_b = f_mu + 2u f_mu_u.
  const double F = beta * f;
  const double F_beta = f + 2.0 * u * fu;
  const double F_betabeta = beta * (6.0 * fu + 4.0 * u * fuu);
  const double F_mu = beta * fm;
  const double F_mu_beta = fm + 2.0 * u * fmu;
  const double half_beta = 0.5 * beta;
  TransientKernel k;
  k.F = F;
  k.F_beta = F_beta;
  k.F_betabeta = F_betabeta;
  k.F_R = -s * (1.5 * F + mu * F_mu + half_beta * F_beta);
  k.F_Z = 1.5 * mu * F - s * s * F_mu + half_beta * mu * F_beta;
  k.F_R_beta = -s * (2.0 * F_beta + mu * F_mu_beta + half_beta * F_betabeta);
  k.F_Z_beta = 2.0 * mu * F_beta - s * s * F_mu_beta + half_beta * mu * F_betabeta;
  return k;
}

}  // namespace seaway::green
