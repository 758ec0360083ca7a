// The source-doublet (Morino) solver of core/lifting/unsteady_lifting.h against the source
// method of core/bem/rankine_influence.h on surface-piercing hulls without a wake: both solve
// the same Neumann problem (d phi/dn = U n_x, the impulsive image phi = 0 on z = 0), so the
// potentials on the body must agree to discretisation error. Independent references: the two
// formulations share only the panel integrals of core/green (the source route's potential is
// P K^-1 (U n_x); Morino's mu solves the Dirichlet condition inside the body).
//
// The hulls' panels are WARPED quads (0.8-0.9 % of the diameter); before the own-panel limit was
// taken from behind explicitly (lifting::IntegrateOwnSourceDoubletPanel) the Morino potential
// of the classic Wigley was 0.35-0.48 of the source method's.
//
// Measured (U = 1 m/s; RMS of the difference over RMS of the source potential):
//   classic Wigley L 1.8 m, 396 panels: 0.0084;  PHF, 398 panels: 0.0398;  hemisphere (flat
//   panels), 200 panels: 0.0159.
// Bounds: 0.03 for the Wigley and the hemisphere, 0.06 for the PHF (chines and a transom
// knuckle: the two formulations' errors at sharp edges differ most; a closed box of 400 panels
// measured 0.066, not tested). The heave force of the linear pressure rho U dphi/dx integrated
// on the Wigley (source route: its Rankine velocity; Morino: the surface gradient of mu,
// core/lifting/surface_gradient.h) agrees within 4 % (measured 3.6 %, -2.632 vs -2.540 N at
// Fn 0.4); bound 8 % (the surface gradient is first order).
//
// With the free surface (the calm-water steady force, motion/calm_water.h CalmWaterSteadyForce
// against motion/transom_steady_flow.h on the same hull without a transom, with its waterline
// line term; classic Wigley L 1.8 m, 100 stored panels, Fn 0.4, dt 0.05 s, K 100, fresh
// water; both with the full-Bernoulli steady pressure, calm-water code version 6), measured:
// heave force source -15.18 N, Morino -15.06 N (-0.8 %); pitch moment -3.042 N m against
// -2.658 N m (-12.6 %). Linear pressure alone: -13.44 / -13.17 N (-2.0 %), -2.930 / -2.561 N m.
// (Until version 6 the source route's steady pressure counted its Rankine term twice, -15.80 N:
// the "13-18 % gap between its pressure forms" of earlier notes. The surface gradient of the
// source route's own potential gives -13.59 N, 1.1 % from its direct form.) Without the
// Morino waterline line term the moment is -0.245 N m, 0.08 of the source route's.
// Bounds: heave 5 % (the two routes' linear heave forces agree within 2 % here and within 3.6 %
// in the Rankine problem above; the quadratic term uses the same surface gradient), moment 20 %
// (the waterline term's discretisation: 100 -> 396 panels moved it 10 %, docs/theory.md 9.2.1).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "core/bem/rankine_influence.h"
#include "core/lifting/lifting_pressure.h"
#include "core/lifting/morino_waterline_term.h"
#include "core/lifting/surface_gradient.h"
#include "core/lifting/unsteady_lifting.h"
#include "core/mesh/clip.h"
#include "core/mesh/parametric/builtin_hull.h"
#include "core/motion/calm_water.h"
#include "core/motion/transom_steady_flow.h"
#include "tests/support/wetted_builtin.h"

namespace seaway::lifting {
namespace {

struct Potentials {
  mesh::PanelMesh wetted;
  Eigen::VectorXd sigma, morino, source, source_vx;
};

// Both solutions of the Rankine problem d phi/dn = U n_x on the hull clipped at rest (the whole
// wetted hull as the Morino body, no strips).
Potentials Solve(const std::string& spec, double u) {
  absl::StatusOr<mesh::BuiltinHull> hull = mesh::MakeBuiltinHull(spec);
  EXPECT_TRUE(hull.ok()) << hull.status();
  absl::StatusOr<mesh::PanelMesh> wetted = mesh::ClipAtWaterplane(hull->surface, mesh::Attitude{});
  EXPECT_TRUE(wetted.ok()) << wetted.status();
  Potentials out;
  out.wetted = *wetted;
  const int n = wetted->panel_count();
  out.sigma.resize(n);
  for (int j = 0; j < n; ++j) out.sigma[j] = u * wetted->geometry()[static_cast<std::size_t>(j)].normal.x();
  const LiftingSurface surface = WithoutStrips(*wetted);
  UnsteadyLiftingOptions lo;
  lo.speed_m_s = u;
  lo.wake_rows = 1;
  absl::StatusOr<UnsteadyLiftingStepper> stepper = UnsteadyLiftingStepper::Create(surface, lo);
  EXPECT_TRUE(stepper.ok()) << stepper.status();
  absl::StatusOr<Eigen::VectorXd> mu = stepper->SolveSteady(out.sigma, Eigen::VectorXd(0));
  EXPECT_TRUE(mu.ok()) << mu.status();
  out.morino = *mu;
  absl::StatusOr<bem::RankineSourceSystem> rankine = bem::RankineSourceSystem::Create(*wetted, {});
  EXPECT_TRUE(rankine.ok()) << rankine.status();
  const Eigen::MatrixXd s = rankine->SolveSources(bem::SymmetryClass::kSymmetric, out.sigma);
  out.source = rankine->potential(bem::SymmetryClass::kSymmetric) * s;
  out.source_vx = rankine->velocity_x(bem::SymmetryClass::kSymmetric) * s;
  return out;
}

double RelativeRms(const Eigen::VectorXd& a, const Eigen::VectorXd& reference) {
  return (a - reference).norm() / reference.norm();
}

TEST(MorinoSourceAgreementTest, PotentialsAgreeOnSurfacePiercingHulls) {
  struct Case {
    const char* spec;
    double bound;
  };
  for (const Case& c : {Case{"wigley:model=classic,length=1.8,panels=800", 0.03},
                        Case{"hemisphere:radius=1,panels=400", 0.03}, Case{"phf:panels=800", 0.06}}) {
    const Potentials p = Solve(c.spec, 1.0);
    const double rms = RelativeRms(p.morino, p.source);
    std::printf("%s (%d panels): RMS(Morino - source) / RMS(source) = %.4f\n", c.spec,
                p.wetted.panel_count(), rms);
    EXPECT_LT(rms, c.bound) << c.spec;
  }
}

TEST(MorinoSourceAgreementTest, WigleyRankineHeaveForceAgrees) {
  const double g = 9.81, rho = 1000.0, u = 0.4 * std::sqrt(g * 1.8);
  const Potentials p = Solve("wigley:model=classic,length=1.8,panels=800", u);
  const Eigen::VectorXd source_pressure = rho * u * p.source_vx;
  const LiftingSurface surface = WithoutStrips(p.wetted);
  const SurfaceGradient gradient(p.wetted);
  const Eigen::VectorXd morino_pressure = SteadyDynamicPressure(surface, gradient, p.morino, p.sigma, u, rho);
  const double fs = motion::HeaveForceAndPitchMoment(p.wetted, source_pressure, 0.0)(0);
  const double fm = motion::HeaveForceAndPitchMoment(p.wetted, morino_pressure, 0.0)(0);
  std::printf("Wigley Fn 0.4, Rankine heave force: source %.4f N, Morino %.4f N (%+.2f%%)\n", fs, fm,
              100.0 * (fm / fs - 1.0));
  EXPECT_LT(std::abs(fm / fs - 1.0), 0.08);
}

TEST(MorinoSourceAgreementTest, WigleySteadyForceWithTheFreeSurfaceAgrees) {
  constexpr double kG = 9.81, kRho = 1000.0;
  const double u = 0.4 * std::sqrt(kG * 1.8);
  absl::StatusOr<mesh::PanelMesh> wetted = test_support::WettedBuiltinAtRest(test_support::kClassicWigley100);
  ASSERT_TRUE(wetted.ok()) << wetted.status();
  motion::CalmWaterOptions co;
  co.density_kg_m3 = kRho;
  co.gravity_m_s2 = kG;
  absl::StatusOr<Eigen::Vector2d> source = motion::CalmWaterSteadyForce(*wetted, mesh::Attitude{}, u, co);
  ASSERT_TRUE(source.ok()) << source.status();
  motion::TransomSteadyOptions to;
  to.density_kg_m3 = kRho;
  to.gravity_m_s2 = kG;
  absl::StatusOr<motion::TransomSteadyFlow> morino = motion::SolveTransomSteadyFlow(*wetted, 0.0, u, to);
  ASSERT_TRUE(morino.ok()) << morino.status();
  EXPECT_EQ(morino->strips, 0);
  EXPECT_GT(morino->waterline_segments, 0);
  std::printf("Wigley Fn 0.4 with the free surface: heave force source %.4f N, Morino %.4f N (%+.2f%%); "
              "pitch moment source %.4f N m, Morino %.4f N m (%+.2f%%)\n",
              (*source)(0), morino->heave_force_n, 100.0 * (morino->heave_force_n / (*source)(0) - 1.0),
              (*source)(1), morino->pitch_moment_nm, 100.0 * (morino->pitch_moment_nm / (*source)(1) - 1.0));
  EXPECT_LT(std::abs(morino->heave_force_n / (*source)(0) - 1.0), 0.05);
  EXPECT_LT(std::abs(morino->pitch_moment_nm / (*source)(1) - 1.0), 0.20);
  // The half hull's waterline is one chain, stern to bow, both ends on the centreline.
  MorinoWaterlineOptions wo;
  wo.speed_m_s = u;
  wo.gravity_m_s2 = kG;
  wo.lags = 2;
  absl::StatusOr<MorinoWaterlineTerm> term = MorinoWaterlineTerm::Build(*wetted, wo);
  ASSERT_TRUE(term.ok()) << term.status();
  EXPECT_EQ(term->chain_ends(), 2);
  EXPECT_EQ(term->segments(), morino->waterline_segments);
  // Weights of another length are refused, not read past their end.
  EXPECT_FALSE(term->SteadyDoubletMatrix(std::vector<double>(2, 1.0)).ok());
}

// The quadratic Bernoulli term of the two routes (calm-water code version 6): on minus off, the
// same Wigley as above. Measured: source -1.74 N, Morino -1.89 N (8 %); both routes' linear
// forces as above. Bound 15 % (both take grad phi from the same first-order surface gradient,
// of two potentials that agree within the 3 % of the Rankine problem and the 2 % of the linear
// forces above; squared, those differences roughly double).
TEST(MorinoSourceAgreementTest, WigleyQuadraticPressureTermsAgree) {
  constexpr double kG = 9.81, kRho = 1000.0;
  const double u = 0.4 * std::sqrt(kG * 1.8);
  absl::StatusOr<mesh::PanelMesh> wetted = test_support::WettedBuiltinAtRest(test_support::kClassicWigley100);
  ASSERT_TRUE(wetted.ok()) << wetted.status();
  motion::CalmWaterOptions co;
  co.density_kg_m3 = kRho;
  co.gravity_m_s2 = kG;
  motion::TransomSteadyOptions to;
  to.density_kg_m3 = kRho;
  to.gravity_m_s2 = kG;
  double source[2], morino[2];
  for (const bool quadratic : {true, false}) {
    co.quadratic_pressure = quadratic;
    to.quadratic_pressure = quadratic;
    absl::StatusOr<Eigen::Vector2d> s = motion::CalmWaterSteadyForce(*wetted, mesh::Attitude{}, u, co);
    ASSERT_TRUE(s.ok()) << s.status();
    absl::StatusOr<motion::TransomSteadyFlow> m = motion::SolveTransomSteadyFlow(*wetted, 0.0, u, to);
    ASSERT_TRUE(m.ok()) << m.status();
    source[quadratic ? 0 : 1] = (*s)(0);
    morino[quadratic ? 0 : 1] = m->heave_force_n;
  }
  const double qs = source[0] - source[1], qm = morino[0] - morino[1];
  std::printf("Wigley Fn 0.4 quadratic term of the heave force: source %.4f N, Morino %.4f N (%+.1f%%); linear "
              "%.4f / %.4f N\n", qs, qm, 100.0 * (qm / qs - 1.0), source[1], morino[1]);
  EXPECT_LT(qs, 0.0);
  EXPECT_LT(std::abs(qm / qs - 1.0), 0.15);
}

}  // namespace
}  // namespace seaway::lifting
