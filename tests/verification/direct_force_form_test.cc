// The direct force form of the radiation coefficients (ForceForm::kDirect, F_k = -int p n_k dS
// with p = -rho (d/dt - U d/dx) phi), two independent evaluations of the same discrete problem:
//   impulse route: the radiation impulse response's pressure-rate record transformed
//     (bem::RadiationCoefficientsFromImpulse, core/bem/radiation_impulse.h);
//   harmonic route: the periodic steady state of the same march in one complex solve per
//     frequency (bem::HarmonicSolver, core/bem/harmonic_response.h), its pressure potential
//     R S = (i w - U d/dx) Phi integrated over the hull, with the m-terms in the body condition
//     (d phi/dn = n_j + m_j / (i w) per unit velocity, m_5 = U n_3).
// The harmonic route has no impulse, so nothing of the impulsive part can be counted twice in
// it: until session 10 the impulse route's b at step 0 held the discrete delta of -U V sigma_inf
// on top of direct_damping_inf, and B53 of this hull came out 0.12 rho V L sqrt(L/g) off at every
// frequency (B35 0.055).
//
// Hull and settings: Journee's Wigley III, `wigley:model=III,panels=400` (196 stored panels),
// L 3 m, fresh water, Fn 0.3, dt 0.05 s, K 100. The impulse record is 4 K long with the memory
// truncated at K (so it dies out like the harmonic state's truncated memory; section 6 of
// docs/theory.md), transformed with a 0.2 taper: then the two routes are the same discrete
// problem. Measured, max over omega_e sqrt(L/g) = 2.22, 3.34, 4.45 of |impulse - harmonic| over
// the largest |entry| of the nondimensional heave-pitch block: A 2.2e-7, B 5.8e-8 (the record's
// residual at 4 K). Before the step-0 fix B was off by 6.5-8.7 % of the largest entry (B53' by
// +0.121 on B33' = 1.40-1.85). Bound 1e-4.

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>

#include "core/bem/harmonic_response.h"
#include "core/bem/hydrodynamic_coefficients.h"
#include "core/bem/influence_tables.h"
#include "core/bem/radiation_impulse.h"
#include "core/mesh/clip.h"
#include "core/mesh/parametric/builtin_hull.h"

namespace seaway::bem {
namespace {

constexpr double kG = 9.81, kRho = 1000.0, kL = 3.0, kVolume = 0.078;

TEST(DirectForceFormTest, ImpulseAndHarmonicRoutesAgreeOnTheWigleyAtSpeed) {
  absl::StatusOr<mesh::BuiltinHull> hull = mesh::MakeBuiltinHull("wigley:model=III,panels=400");
  ASSERT_TRUE(hull.ok()) << hull.status();
  absl::StatusOr<mesh::PanelMesh> wetted = mesh::ClipAtWaterplane(hull->surface, mesh::Attitude{});
  ASSERT_TRUE(wetted.ok()) << wetted.status();
  InfluenceTableOptions o;
  o.speed_m_s = 0.3 * std::sqrt(kG * kL);
  o.time_step_s = 0.05;
  o.lags = 100;
  o.water_density_kg_m3 = kRho;
  o.gravity_m_s2 = kG;
  absl::StatusOr<InfluenceTables> t = InfluenceTables::Build(*wetted, o);
  ASSERT_TRUE(t.ok()) << t.status();
  RadiationImpulseOptions ro;
  ro.steps = 4 * o.lags;
  absl::StatusOr<RadiationImpulseResponse> r = ComputeRadiationImpulseResponse(*t, ro);
  ASSERT_TRUE(r.ok()) << r.status();
  const double u = o.speed_m_s;
  const RankineSourceSystem& system = t->rankine();
  const auto& normals = system.generalized_normals();
  const Eigen::VectorXd& areas = system.areas();
  const double halves = system.y_symmetric() ? 2.0 : 1.0;
  const int modes[2] = {2, 4};  // heave, pitch (the symmetric class)
  // Nondimensional entries: A_kj / (rho V L^p), B_kj / (rho V L^p) sqrt(L/g), p = pitch indices.
  auto scale = [](int k, int j) { return kRho * kVolume * std::pow(kL, (k == 1) + (j == 1)); };
  double worst_a = 0.0, worst_b = 0.0;
  for (const double w_nd : {2.22, 3.34, 4.45}) {
    const double w = w_nd * std::sqrt(kG / kL);
    const RadiationCoefficients imp = RadiationCoefficientsFromImpulse(*r, {w}, 0.2, ForceForm::kDirect);
    const HarmonicSolver solver(*t, w, /*with_pressure_potential=*/true);
    const std::complex<double> iw(0.0, w);
    Eigen::MatrixXcd v(wetted->panel_count(), 2);
    v.col(0) = normals.col(2).cast<std::complex<double>>();
    v.col(1) = normals.col(4).cast<std::complex<double>>() + (u / iw) * normals.col(2).cast<std::complex<double>>();
    const Eigen::MatrixXcd s = solver.Sources(SymmetryClass::kSymmetric, v);
    const Eigen::MatrixXcd rs = solver.PressurePotential(SymmetryClass::kSymmetric, s);
    double max_a = 0.0, max_b = 0.0, da = 0.0, db = 0.0;
    double ha[2][2], hb[2][2];
    for (int k = 0; k < 2; ++k) {
      for (int j = 0; j < 2; ++j) {
        // F_k = -int p n_k dS = rho int (R S) n_k dS per unit velocity; i w A + B = -F.
        std::complex<double> f = 0.0;
        for (int i = 0; i < wetted->panel_count(); ++i) f += rs(i, j) * normals(i, modes[k]) * areas[i];
        f *= kRho * halves;
        ha[k][j] = -f.imag() / w / scale(k, j);
        hb[k][j] = -f.real() / scale(k, j) * std::sqrt(kL / kG);
        const double ia = imp.added_mass[0](modes[k], modes[j]) / scale(k, j);
        const double ib = imp.damping[0](modes[k], modes[j]) / scale(k, j) * std::sqrt(kL / kG);
        max_a = std::max(max_a, std::abs(ha[k][j]));
        max_b = std::max(max_b, std::abs(hb[k][j]));
        da = std::max(da, std::abs(ia - ha[k][j]));
        db = std::max(db, std::abs(ib - hb[k][j]));
      }
    }
    std::printf("omega' %.2f harmonic (nondimensional): A33 %.4f A35 %.4f A53 %.4f A55 %.4f B33 %.4f B35 %.4f "
                "B53 %.4f B55 %.4f; impulse - harmonic: A %.2e, B %.2e of the largest\n",
                w_nd, ha[0][0], ha[0][1], ha[1][0], ha[1][1], hb[0][0], hb[0][1], hb[1][0], hb[1][1],
                da / max_a, db / max_b);
    worst_a = std::max(worst_a, da / max_a);
    worst_b = std::max(worst_b, db / max_b);
  }
  EXPECT_LT(worst_a, 1e-4);
  EXPECT_LT(worst_b, 1e-4);
}

}  // namespace
}  // namespace seaway::bem
