#pragma once
// Taylor-series steps of Clement's (1998) fourth-order ODE for the nondimensional transient kernel
// at fixed mu (docs/formulation.md section 3; ../shared/docs/green-function-notes.md 2.3-2.4):
//
//   F'''' + mu (beta F''' + 4 F'') + (beta^2 F'' + 7 beta F' + 9 F) / 4 = 0,   ' = d/dbeta.
//
// Used only to build the interpolation table (core/green/transient_table.h) in the range where the
// double-precision Legendre series has lost digits and the large-time expansion has not yet
// converged. The state (F, F', F'', F''') starts from the Legendre series at beta = kOdeStartBeta,
// summed in long double (its largest term there is about 10^2.7, so about 16 digits survive), and
// is carried by Taylor steps of width kOdeStep with up to kOdeTerms terms, also in long double.
// The ODE has no exponentially growing solution (all solutions behave like beta^-3, beta^-3 ln
// beta or beta e^(-(mu -+ i s) beta^2/4)), so the round-off does not amplify along the march.
// Measured error against tests/data/reference: see docs/theory.md.

namespace seaway::green {

inline constexpr double kOdeStartBeta = 4.0;

// Writes F(mu, betas[i]) to values[i] for i < count. betas must be sorted ascending and
// >= kOdeStartBeta; mu in [0, 1]. Not for the hot path (about 1 us per unit of beta marched).
void MarchTransientOde(double mu, const double* betas, int count, double* values);

}  // namespace seaway::green
