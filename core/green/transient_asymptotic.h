#pragma once
// Large-time asymptotic expansion of the nondimensional transient kernel F(mu, beta)
// (core/green/transient_green_function.h; docs/theory.md "Transient Green function"):
//
//   F = F_alg + F_wave.
//
// F_alg, the end-point (non-oscillatory) part, from the Taylor expansion of e^(-mu x) J0(s x):
//   F_alg = -4 sum_{n >= 0} (2n+2)!/n! P_n(mu) beta^-(2n+3) = -8/beta^3 - 96 mu/beta^5 - ...
// It diverges; the sum stops at its smallest term (n <= beta^2/4) or once the terms are below
// 1e-17 of the leading one. Its derivatives are taken term by term (mu-derivatives through
// P'_n), and F_R, F_Z follow from the chain rule.
//
// F_wave, the saddle-point part: with theta = acos(mu), q = mu - i s = e^(-i theta),
//   F_wave = 2 Im W,  W = e^(i(3 pi/4 - 3 theta/2)) / sqrt(2 s) e^(-q beta^2/4) beta S(beta),
//   S = sum_{k+m < N} C_km a^k b^m beta^(-2(k+m)),  a = -4i/(s q^2),  b = -4/q,
//   C_km = c_k D_km,  c_k = ((2k-1)!!)^2/(k! 8^k)  (Hankel coefficients of J0),
//   D_k0 = 1,  D_0m = 0 (m >= 1),  D_km = prod_{j=0}^{2m-1} (2k-1+j) / (4^m m!),
// which is the expansion of ../shared/docs/green-function-notes.md section 3 with the powers of
// the saddle point u* = (beta/2) i q collected. Its beta-derivatives (up to the third) are taken
// term by term; its spatial derivatives follow from the free-surface condition F_Z = -F_bb and
// from s F_R = -[(3/2) F + (beta/2) F_b + mu F_bb], both exact for the kernel and satisfied by the
// truncated expansion to its truncation order. The wave part is dropped when
// mu beta^2/4 > kWaveDropExponent (its factor e^(-mu beta^2/4) is then below 3e-20) or s = 0.
//
// Accuracy (measured against tests/data/reference; see docs/theory.md): depends on beta and on
// the number of wave orders N; valid for beta >= 12 with N = 15 and for beta >= kTableBetaMax with
// WaveOrdersFor(beta). Thread-safe, allocation-free.

#include "core/green/transient_green_function.h"

namespace seaway::green {

// Largest number of wave orders the expansion supports.
inline constexpr int kMaxWaveOrders = 16;
// The wave part is skipped when mu beta^2 / 4 exceeds this.
inline constexpr double kWaveDropExponent = 45.0;

// Nondimensional kernel (all fields of TransientKernel) from the expansion with `wave_orders`
// (1..kMaxWaveOrders) total orders k + m < N in the wave part. mu in [0, 1], s = R/r' in [0, 1],
// beta > 0 (meaningful for beta >~ 10).
TransientKernel EvaluateTransientAsymptotic(double mu, double s, double beta, int wave_orders);

}  // namespace seaway::green
