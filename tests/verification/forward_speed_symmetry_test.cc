// Timman & Newman (1962): at forward speed U the radiation coefficients satisfy
// A_jk(U) = A_kj(-U), B_jk(U) = B_kj(-U). For a body symmetric fore and aft, reversing U is
// mirroring x, which flips the sign of the pitch mode about a midship reference point, so
//   A35(U) = -A53(U),   B35(U) = -B53(U).
// For a SUBMERGED body the relations are exact for the linear (Neumann-Kelvin) problem: the
// forward-speed Green function is reciprocal, G(p, q; U) = G(q, p; -U), and there is no
// waterline. This tests the memory tables at speed (offset U t, reciprocity of the panel
// integrals), the impulse responses, the m-terms and the Ogilvie-Tuck force form together: a
// wrong offset sign, a missing m-term row or the direct force form break it (measured: the
// direct form gives A35 = -1.42e4 against A53 = +7.10e3 at omega' = 1, taper 0.5).
// (For a surface-piercing hull the relations carry a waterline line integral, docs/theory.md
// section 5.5; wigley_timman_newman_test.cc checks the Wigley III against that form.)
//
// Body: a prolate spheroid, semi-axes 4 x 1 x 1 m (L = 8 m), centre 2 m below the calm surface,
// from `hemisphere:radius=1,panels=200` (200 stored panels), dt 0.05 s, K = 100, Fn 0.3 on L.

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "core/bem/influence_tables.h"
#include "core/bem/radiation_impulse.h"
#include "core/mesh/parametric/builtin_hull.h"
#include "tests/support/submerged_body.h"

namespace seaway::bem {
namespace {

constexpr double kG = 9.81;
constexpr double kLength = 8.0;
constexpr double kDepth = 2.0;

// Measured (taper 0.5), |A35 + A53| / max(|A35|, |A53|) at omega' = 1, 1.5, .., 4: 0 to 0.21%,
// and 0.82% at omega' = 3 near the zero crossing of A35 (-178.0 against 179.5, of a 1.2e4 A33);
// the same for B: at most 0.053%. The relation holds to the discretisation's asymmetry. Bound: the 3%.
constexpr double kSymmetryBound = 0.03;

TEST(ForwardSpeedSymmetryTest, SubmergedSpheroidSatisfiesTimmanNewman) {
  absl::StatusOr<mesh::BuiltinHull> h = mesh::MakeBuiltinHull("hemisphere:radius=1,panels=200");
  ASSERT_TRUE(h.ok()) << h.status();
  const mesh::PanelMesh body = test_support::SubmergedBodyFromHemisphere(h->surface, 4.0, kDepth);
  InfluenceTableOptions o;
  o.speed_m_s = 0.3 * std::sqrt(kG * kLength);
  o.time_step_s = 0.05;
  o.lags = 100;
  o.reference_point_m = Eigen::Vector3d(0.0, 0.0, -kDepth);
  absl::StatusOr<InfluenceTables> t = InfluenceTables::Build(body, o);
  ASSERT_TRUE(t.ok()) << t.status();
  absl::StatusOr<RadiationImpulseResponse> r = ComputeRadiationImpulseResponse(*t);
  ASSERT_TRUE(r.ok()) << r.status();
  std::vector<double> omega;
  for (double wn = 1.0; wn <= 4.01; wn += 0.5) omega.push_back(wn / std::sqrt(kLength / kG));
  const RadiationCoefficients c = RadiationCoefficientsFromImpulse(*r, omega, kDefaultTaperFraction);
  double worst_a = 0.0, worst_b = 0.0;
  for (std::size_t i = 0; i < omega.size(); ++i) {
    const double a35 = c.added_mass[i](2, 4), a53 = c.added_mass[i](4, 2);
    const double b35 = c.damping[i](2, 4), b53 = c.damping[i](4, 2);
    const double ea = std::abs(a35 + a53) / std::max(std::abs(a35), std::abs(a53));
    const double eb = std::abs(b35 + b53) / std::max(std::abs(b35), std::abs(b53));
    std::printf("  omega' %.1f  A35 %+.5g A53 %+.5g (%.3f%%)  B35 %+.5g B53 %+.5g (%.3f%%)\n",
                omega[i] * std::sqrt(kLength / kG), a35, a53, 100 * ea, b35, b53, 100 * eb);
    worst_a = std::max(worst_a, ea);
    worst_b = std::max(worst_b, eb);
  }
  EXPECT_LT(worst_a, kSymmetryBound);
  EXPECT_LT(worst_b, kSymmetryBound);
}

}  // namespace
}  // namespace seaway::bem
