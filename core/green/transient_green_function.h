#pragma once
// The transient (memory) part of the deep-water free-surface Green function and its derivatives
// (docs/formulation.md section 3, docs/theory.md "Transient Green function"):
//
//   G^F(R, Z, t) = 2 int_0^inf sqrt(g k) sin(sqrt(g k) t) e^(k Z) J0(k R) dk
//                = sqrt(g / r'^3) F(mu, beta),
//   r' = sqrt(R^2 + Z^2),  mu = -Z / r',  s = R / r',  beta = t sqrt(g / r').
//
// R >= 0 is the horizontal distance between field point p and source point q, Z = z_p + z_q <= 0
// (z up, fluid below z = 0), t >= 0 the time since the source impulse. The gradient with respect
// to the field point is grad_p G^F = G_R (x_p - x_q, y_p - y_q, 0) / R + G_Z e_z; with respect to
// the source point the horizontal part changes sign and the vertical part does not (G^F depends
// on z_p + z_q).
//
// Evaluation by region of beta (details, error map and timings in docs/theory.md):
//   beta <= kTableBetaMax = 13: piecewise Chebyshev table of F / beta in (mu, u = beta^2)
//                          (core/green/transient_table.h), built once at first use from the
//                          Legendre series (beta <= 4) and Taylor steps of Clement's ODE in long
//                          double (4 < beta <= 13);
//   beta >  kTableBetaMax: large-time asymptotic expansion, algebraic part + saddle-point wave
//                          part with 8 to 4 orders by beta (core/green/transient_asymptotic.h).
// Measured worst |error| / max(1, |exact|) of every returned quantity against the independent
// 4000-point reference (tests/verification/transient_green_function_test.cc): see
// docs/theory.md; the bound is 1e-8 for mu >= 0.05 and 1e-6 elsewhere.
//
// Points at the free surface: mu in [0, 0.001) is evaluated by the same formulas, which are
// continuous up to and including mu = 0, where F(0, beta) is the Abel limit mu -> 0+ (finite for
// every beta; it grows like sqrt(2) beta and oscillates like sin(beta^2 / 4)). The result is that
// limit, with the accuracy stated in docs/theory.md for mu = 0. r' = 0 (both points on z = 0 at
// the same horizontal position) has no limit; the dimensional functions return all zeros there
// (documented, never NaN): callers keep collocation points off z = 0.
//
// Thread-safe (the table is built once, under a function-local static) and allocation-free after
// that first call.

#include <cstddef>

namespace seaway::green {

// Nondimensional kernel at one (mu, beta). Derivatives are taken at fixed r' for beta, and with
// respect to the dimensional R and Z scaled by sqrt(g / r'^5) for F_R and F_Z:
//   G   = sqrt(g / r'^3) F          G_t  = (g / r'^2) F_beta      G_tt = g^(3/2) / r'^(5/2) F_betabeta
//   G_R = sqrt(g / r'^5) F_R        G_Z  = sqrt(g / r'^5) F_Z
//   G_Rt = (g / r'^3) F_R_beta      G_Zt = (g / r'^3) F_Z_beta
// The free-surface condition G_tt + g G_Z = 0 makes F_Z = -F_betabeta and F_Z_beta =
// -d3F/dbeta3 (checked by the tests, not imposed).
struct TransientKernel {
  double F = 0.0;
  double F_beta = 0.0;
  double F_betabeta = 0.0;
  double F_R = 0.0;
  double F_Z = 0.0;
  double F_R_beta = 0.0;
  double F_Z_beta = 0.0;
};

// Dimensional values, g in m/s^2, lengths in m, t in s. G^F = sqrt(g / r'^3) F has units
// 1/(m s), so that its time integral has the units of 1/r:
//   G [1/(m s)];  G_R, G_Z [1/(m^2 s)];  G_t [1/(m s^2)];  G_tt [1/(m s^3)];
//   G_Rt, G_Zt [1/(m^2 s^2)].
struct TransientGreen {
  double G = 0.0;     // G^F
  double G_R = 0.0;   // dG^F/dR
  double G_Z = 0.0;   // dG^F/dZ
  double G_t = 0.0;   // dG^F/dt
  double G_tt = 0.0;  // d2G^F/dt2
  double G_Rt = 0.0;  // d2G^F/dR dt
  double G_Zt = 0.0;  // d2G^F/dZ dt
};

// Upper end in beta of the tabulated region.
extern const double kTableBetaMax;

// Nondimensional kernel. mu in [0, 1], s = R / r' in [0, 1] (pass s computed from R, not from
// sqrt(1 - mu^2), which loses digits near mu = 1), beta >= 0. Out-of-range arguments are clamped
// to the domain (hot path, no error reporting).
TransientKernel EvaluateTransientKernel(double mu, double s, double beta);

// Dimensional kernel at R >= 0 (m), Z <= 0 (m), t >= 0 (s), gravity g > 0 (m/s^2). Z > 0 is
// clamped to 0, t < 0 returns zeros (causality: G^F vanishes before the impulse), r' = 0 returns
// zeros.
TransientGreen EvaluateTransientGreenFunction(double R, double Z, double t, double g);

// Batch form over n points (arrays of length n); results written to out[0..n). Same contract as
// the single-point form; the loop is arranged for the compiler to vectorise the arithmetic.
void EvaluateTransientGreenFunctions(const double* R, const double* Z, const double* t, double g,
                                     std::size_t n, TransientGreen* out);

// One-time table construction: wall time (s) and size (bytes) of the table built at first use.
struct TransientTableInfo {
  double build_seconds = 0.0;
  std::size_t bytes = 0;
  int mu_patches = 0;
  int beta_patches = 0;
  int degree = 0;  // polynomial degree per direction
};
TransientTableInfo GetTransientTableInfo();

}  // namespace seaway::green
