// The transom route of the radiation (core/motion/transom_radiation.h): the velocity problems
// marched with the source-doublet (Morino) time stepper, its memory from the doublet and source
// tables, the forces in the Ogilvie-Tuck form plus the transom-edge line term.
//
// 1. On a hull WITHOUT a transom the route solves the same problems as the source route
//    (core/bem/radiation_impulse.h) by another formulation (Dirichlet inside the body with the
//    doublet memory tables, against the Neumann source solve with the source tables), sharing
//    only the panel integrals: A and B must agree to discretisation error. Classic Wigley
//    (396 stored panels, L 3 m) at Fn 0.4, dt 0.05 s, K 100, omega_e 0.5 .. 3 rad/s.
//    Measured (max |difference| over the peak of the source route's curve): A33 0.033,
//    B33 0.030, A55 0.018, B55 0.013, A35 0.082, B35 0.072, A53 0.055, B53 0.020; A_inf33 /
//    A_inf55 -1.20 % / -1.78 %. Bounds: 5 % on the diagonal (the steady potentials of the two
//    formulations differ by 0.8 % RMS and their heave force by 3.6 %,
//    morino_source_agreement_test.cc), 10 % on the heave-pitch couplings (differences of
//    larger terms; the surge-heave-pitch coupling at the ends carries most of the two
//    formulations' difference); 3 % on A_inf.
//    Diffraction of head waves (transom_hydrodynamics.h against bem::ComputeWaveExcitation),
//    lambda / L 1.5-4 (omega_e dt <= 0.34): max |X_D - X_D,source| over the peak of the source
//    route's total excitation |X_FK + X_D|: heave 0.018, pitch 0.053; over the peak of X_D
//    alone 0.081 and 0.291 (the pitch diffraction is a difference of the i w_e and m-term parts;
//    at lambda / L 1, omega_e dt 0.45, the heave diffraction differs by 25 %). Bound 8 % of the
//    total (what the motions see). The harmonic state itself is checked against the march in
//    the PHF test.
// 2. The PHF at 25 kn with its dry transom. The transom-edge line term is the 3D form of strip
//    theory's transom terms (Salvesen, Tuck & Faltinsen 1970, "Ship motions and sea loads",
//    Trans. SNAME 78: B_33 = B_33^0 + U a_33^A, A_33 = A_33^0 - U b_33^A / omega^2): its
//    infinite-frequency heave damping B_line33 = rho U oint phi_inf dy must be positive, with
//    B_line33 / U a sectional added mass of the transom between 0.2 and 2 times the Lewis-form
//    estimate pi rho b^2 / 8 of its waterline beam b (the flat-bottomed section: the half-disk
//    value; a section of this beam-draught ratio lies in that range); and the transom's lift
//    raises the low-frequency heave damping (omega_e 0.5 rad/s) above the source route's.
//    A_inf (no wake effect at infinite frequency) stays within 3 % of the closed hull's
//    source-route value. Measured: B_line33 1.977e5 kg/s, a_33^A = 1.54e4 kg/m = 0.53 x the
//    estimate 2.88e4 kg/m (b 8.46 m); A_inf33 +0.09 %, A_inf55 -2.06 %; B33(0.5 rad/s)
//    1.16e6 against 4.67e5 kg/s.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "core/bem/hydrodynamic_coefficients.h"
#include "core/bem/influence_tables.h"
#include "core/bem/radiation_impulse.h"
#include "core/mesh/clip.h"
#include "core/mesh/parametric/builtin_hull.h"
#include "core/mesh/transom_detection.h"
#include "core/bem/harmonic_response.h"
#include "core/bem/wave_excitation.h"
#include "core/motion/transom_hydrodynamics.h"
#include "core/motion/transom_radiation.h"
#include "core/lifting/unsteady_lifting.h"

namespace seaway::motion {
namespace {

constexpr double kG = 9.81;
constexpr double kRho = 1025.0;

struct Case {
  mesh::PanelMesh surface, wetted;
  std::unique_ptr<bem::InfluenceTables> tables;
  bem::RadiationImpulseResponse source;
};

Case Build(const std::string& spec, double speed, double snap) {
  Case c;
  absl::StatusOr<mesh::BuiltinHull> hull = mesh::MakeBuiltinHull(spec);
  EXPECT_TRUE(hull.ok()) << hull.status();
  c.surface = hull->surface;
  mesh::ClipOptions co;
  co.waterline_snap_fraction = snap;
  absl::StatusOr<mesh::PanelMesh> wetted = mesh::ClipAtWaterplane(hull->surface, mesh::Attitude{}, co);
  EXPECT_TRUE(wetted.ok()) << wetted.status();
  c.wetted = *wetted;
  bem::InfluenceTableOptions o;
  o.speed_m_s = speed;
  o.time_step_s = 0.05;
  o.lags = 100;
  o.gravity_m_s2 = kG;
  o.water_density_kg_m3 = kRho;
  absl::StatusOr<bem::InfluenceTables> t = bem::InfluenceTables::Build(*wetted, o);
  EXPECT_TRUE(t.ok()) << t.status();
  c.tables = std::make_unique<bem::InfluenceTables>(*std::move(t));
  absl::StatusOr<bem::RadiationImpulseResponse> r = bem::ComputeRadiationImpulseResponse(*c.tables);
  EXPECT_TRUE(r.ok()) << r.status();
  c.source = *std::move(r);
  return c;
}

std::vector<double> Frequencies() {
  std::vector<double> w;
  for (int i = 0; i <= 10; ++i) w.push_back(0.5 + 0.25 * i);
  return w;
}

// max_w |a(w) - b(w)| / max_w |b(w)| of one coefficient.
double PeakRelativeDifference(const std::vector<bem::Matrix6d>& a, const std::vector<bem::Matrix6d>& b,
                              int k, int j) {
  double diff = 0.0, peak = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    diff = std::max(diff, std::abs(a[i](k, j) - b[i](k, j)));
    peak = std::max(peak, std::abs(b[i](k, j)));
  }
  return diff / peak;
}

TEST(TransomRadiationTest, HullWithoutTransomReproducesTheSourceRoute) {
  const Case c = Build("wigley", 0.4 * std::sqrt(kG * 3.0), 1e-3);
  ASSERT_FALSE(mesh::DescribeTransom(c.wetted).has_transom());
  absl::StatusOr<std::shared_ptr<const TransomHydrodynamics>> flow =
      TransomHydrodynamics::Create(c.wetted, c.tables->options());
  ASSERT_TRUE(flow.ok()) << flow.status();
  absl::StatusOr<bem::RadiationImpulseResponse> morino = ComputeTransomRadiationImpulse(**flow, c.source);
  ASSERT_TRUE(morino.ok()) << morino.status();
  EXPECT_EQ(morino->line_damping_inf, bem::Matrix6d::Zero());
  EXPECT_EQ(morino->line_kernel.cwiseAbs().maxCoeff(), 0.0);
  const std::vector<double> w = Frequencies();
  const bem::RadiationCoefficients a =
      bem::RadiationCoefficientsFromImpulse(*morino, w, bem::kDefaultTaperFraction);
  const bem::RadiationCoefficients b =
      bem::RadiationCoefficientsFromImpulse(c.source, w, bem::kDefaultTaperFraction);
  for (const int k : {2, 4}) {
    const double rel = morino->added_mass_inf(k, k) / c.source.added_mass_inf(k, k) - 1.0;
    std::printf("A_inf%d%d: Morino %.5g, source %.5g (%+.2f %%)\n", k + 1, k + 1,
                morino->added_mass_inf(k, k), c.source.added_mass_inf(k, k), 100.0 * rel);
    EXPECT_LT(std::abs(rel), 0.03);
  }
  // The diffraction of head waves, the same problem by the two formulations.
  const bem::InfluenceTableOptions& to = c.tables->options();
  double diff[6] = {}, peak[6] = {}, peak_total[6] = {};
  for (const double lambda_over_l : {1.5, 2.0, 3.0, 4.0}) {
    const double omega = std::sqrt(kG * 2.0 * 3.14159265358979323846 / (lambda_over_l * 3.0));
    absl::StatusOr<bem::Vector6cd> xm = (*flow)->Diffraction(omega, 180.0);
    ASSERT_TRUE(xm.ok()) << xm.status();
    const double we = bem::EncounterFrequency(omega, 180.0, to.speed_m_s, kG);
    const bem::HarmonicSolver solver(*c.tables, we);
    const bem::WaveExcitation xs = bem::ComputeWaveExcitation(*c.tables, solver, omega, 180.0);
    for (const int q : {2, 4}) {
      diff[q] = std::max(diff[q], std::abs((*xm)(q) - xs.diffraction(q)));
      peak[q] = std::max(peak[q], std::abs(xs.diffraction(q)));
      peak_total[q] = std::max(peak_total[q], std::abs(xs.diffraction(q) + xs.froude_krylov(q)));
      std::printf("lambda/L %.1f: X_D%d Morino %.4g%+.4gi, source %.4g%+.4gi\n", lambda_over_l, q + 1,
                  (*xm)(q).real(), (*xm)(q).imag(), xs.diffraction(q).real(), xs.diffraction(q).imag());
    }
  }
  for (const int q : {2, 4}) {
    std::printf("diffraction %d: max |X_D - X_D,source| / peak of X_D %.3f, / peak of X_FK + X_D %.3f\n",
                q + 1, diff[q] / peak[q], diff[q] / peak_total[q]);
    EXPECT_LT(diff[q] / peak_total[q], 0.08) << "X_D" << q + 1;
  }
  const int pairs[4][2] = {{2, 2}, {4, 4}, {2, 4}, {4, 2}};
  for (const auto& p : pairs) {
    const int k = p[0], j = p[1];
    const double da = PeakRelativeDifference(a.added_mass, b.added_mass, k, j);
    const double db = PeakRelativeDifference(a.damping, b.damping, k, j);
    std::printf("pair %d%d: max |A - A_source| / peak %.3f, max |B - B_source| / peak %.3f\n",
                k + 1, j + 1, da, db);
    const double bound = k == j ? 0.05 : 0.10;
    EXPECT_LT(da, bound) << "A" << k + 1 << j + 1;
    EXPECT_LT(db, bound) << "B" << k + 1 << j + 1;
  }
}

TEST(TransomRadiationTest, PhfTransomTermsHaveTheStripTheorySignAndSize) {
  const double u = 25.0 * 1852.0 / 3600.0;
  const Case c = Build("phf", u, 0.3);
  ASSERT_TRUE(mesh::DescribeTransom(c.wetted).has_transom());
  const bem::InfluenceTableOptions& to = c.tables->options();
  absl::StatusOr<std::shared_ptr<const TransomHydrodynamics>> flow = TransomHydrodynamics::Create(c.wetted, to);
  ASSERT_TRUE(flow.ok()) << flow.status();
  absl::StatusOr<bem::RadiationImpulseResponse> lifting = ComputeTransomRadiationImpulse(**flow, c.source);
  ASSERT_TRUE(lifting.ok()) << lifting.status();

  // The beam of the transom edge: twice the largest |y| of its vertices (half mesh).
  double half_beam = 0.0;
  for (const mesh::Edge& e : c.wetted.transom_edge()) {
    for (const std::int32_t v : e) {
      half_beam = std::max(half_beam, std::abs(c.wetted.vertices()[static_cast<std::size_t>(v)].y()));
    }
  }
  const double lewis = 3.14159265358979323846 * kRho * std::pow(2.0 * half_beam, 2) / 8.0;
  const double a33_transom = lifting->line_damping_inf(2, 2) / u;
  std::printf("B_line33 %.4g kg/s: a_33^A = %.4g kg/m against pi rho b^2 / 8 = %.4g kg/m (b %.3f m)\n",
              lifting->line_damping_inf(2, 2), a33_transom, lewis, 2.0 * half_beam);
  EXPECT_GT(a33_transom, 0.2 * lewis);
  EXPECT_LT(a33_transom, 2.0 * lewis);

  for (const int k : {2, 4}) {
    const double rel = lifting->added_mass_inf(k, k) / c.source.added_mass_inf(k, k) - 1.0;
    std::printf("A_inf%d%d: transom route %.5g, source route %.5g (%+.2f %%)\n", k + 1, k + 1,
                lifting->added_mass_inf(k, k), c.source.added_mass_inf(k, k), 100.0 * rel);
    EXPECT_LT(std::abs(rel), 0.03);
  }
  // The harmonic steady state of the stepper (SolveHarmonic) is where the march settles: heave
  // forced at omega_e 1.5 rad/s for 30 s; and at omega_e = 0 it is SolveSteady's state.
  {
    lifting::UnsteadyLiftingStepper stepper = (*flow)->Stepper();
    const Eigen::VectorXd n3 = (*flow)->normals().col(2);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(stepper.strips());
    const double we = 1.5, dt = to.time_step_s;
    const int steps = 600;
    for (int m = 1; m <= steps; ++m) {
      ASSERT_TRUE(stepper.Step(n3 * std::cos(we * m * dt), zero).ok());
    }
    absl::StatusOr<Eigen::VectorXcd> h =
        stepper.SolveHarmonic(n3.cast<std::complex<double>>(), zero.cast<std::complex<double>>(), we);
    ASSERT_TRUE(h.ok()) << h.status();
    const Eigen::VectorXd settled =
        (h->head(stepper.body_panels()) * std::exp(std::complex<double>(0.0, we * steps * dt))).real();
    const double rel = (stepper.mu() - settled).norm() / settled.norm();
    std::printf("march after %d steps against SolveHarmonic: relative difference %.2e\n", steps, rel);
    EXPECT_LT(rel, 1e-3);
    absl::StatusOr<Eigen::VectorXcd> h0 =
        stepper.SolveHarmonic(n3.cast<std::complex<double>>(), zero.cast<std::complex<double>>(), 0.0);
    absl::StatusOr<Eigen::VectorXd> s0 = stepper.SolveSteady(n3, zero, 0.0);
    ASSERT_TRUE(h0.ok() && s0.ok());
    const double rel0 = (h0->real() - *s0).norm() / s0->norm();
    std::printf("SolveHarmonic at 0 against SolveSteady: %.2e\n", rel0);
    EXPECT_LT(rel0, 1e-10);
  }
  const std::vector<double> w = {0.5};
  const bem::RadiationCoefficients a =
      bem::RadiationCoefficientsFromImpulse(*lifting, w, bem::kDefaultTaperFraction);
  const bem::RadiationCoefficients b =
      bem::RadiationCoefficientsFromImpulse(c.source, w, bem::kDefaultTaperFraction);
  std::printf("B33 at omega_e 0.5 rad/s: transom route %.4g, source route %.4g kg/s\n",
              a.damping[0](2, 2), b.damping[0](2, 2));
  EXPECT_GT(a.damping[0](2, 2), b.damping[0](2, 2));
}

}  // namespace
}  // namespace seaway::motion
