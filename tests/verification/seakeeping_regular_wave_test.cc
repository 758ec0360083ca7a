// Small regular waves: the steady-state heave and pitch of a time-domain run (core/motion,
// Runge-Kutta 4 with the radiation memory convolution) against the frequency-domain RAO built
// independently from the same hydrodynamics (issue 5: within 2%); also with the transom flow in
// the radiation (issue 6, second test).
//
// Frequency-domain reference: A(w_e), B(w_e) from the radiation impulse responses
// (RadiationCoefficientsFromImpulse, the same taper as the run), FK + diffraction excitation
// (ComputeWaveExcitation), the mass and restoring matrices, solved over heave and pitch only
// ([-w_e^2 (M + A) + i w_e B + C] xi = X). The run integrates the same physics in the time
// domain, so what is tested is the integrator, the memory convolution (integrated by parts,
// trapezoid in the lag, interpolated across the step), the m-term rows and the excitation
// superposition. With the nonlinear hydrostatic/Froude-Krylov model at a small amplitude the
// run must land on the same RAO too (the actual-hull pressure integral linearises to C and the
// linear Froude-Krylov force).
//
// Case: Journee's Wigley III (L = 3 m, fresh water; wigley:model=III,panels=400, 196 stored
// panels), Fn 0.3, head seas, amplitude 5 mm (kA <= 0.01), dt 0.05 s, K = 100, G at (LCB, 0,
// 0), k_yy = 0.75 m; 40 s runs with a 5 s ramp; the response's complex amplitude fitted by least
// squares (mean, cos, sin at w_e) over the last 15 s.

#include <cmath>
#include <complex>
#include <cstdio>

#include <Eigen/QR>
#include <gtest/gtest.h>

#include "core/appendages/hydrofoil.h"
#include "core/bem/harmonic_response.h"
#include "core/bem/influence_tables.h"
#include "core/bem/radiation_impulse.h"
#include "core/bem/rigid_body.h"
#include "core/bem/wave_excitation.h"
#include "core/mesh/clip.h"
#include "core/mesh/hydrostatics.h"
#include "core/mesh/parametric/builtin_hull.h"
#include "core/motion/seakeeping_model.h"
#include "core/motion/seakeeping_run.h"
#include "core/waves/wave_component.h"
#include "tests/support/run_channel.h"
#include "tests/support/wigley_seakeeping_case.h"

namespace seaway::motion {
namespace {

using cd = std::complex<double>;
constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.81;
constexpr double kL = test_support::kWigleyLength_m;
constexpr double kAmplitude = 0.005;

// Measured (40 s and 70 s runs gave the same figures to 4 digits: the fit sees the steady state):
//   linear model:    amplitude within 0.15%, phase within 0.06 deg (the residual is the
//                    mid-step interpolation of the memory sums, O((w_e dt)^3));
//   nonlinear model: amplitude within 0.93%, phase within 1.4 deg, both at the heave-pitch
//                    resonance lambda/L = 1.25, where pitch reaches 0.023 rad and the bow moves
//                    35 mm against 94 mm of freeboard, so the actual-hull pressure is no longer
//                    quite linear; elsewhere within 0.55% and 0.26 deg.
// Bounds: the 2% on the amplitude for both; phase 0.02 rad (1.1 deg) for the linear
// model and 0.035 rad (2 deg) for the nonlinear one.
constexpr double kAmplitudeBound = 0.02;
constexpr double kLinearPhaseBoundRad = 0.02;
constexpr double kNonlinearPhaseBoundRad = 0.035;

// Complex amplitude of column c at omega_e over t >= t0 (least squares on 1, cos, sin).
cd FitAmplitude(const RunResult& r, int c, double we, double t0) {
  Eigen::MatrixXd a(0, 3);
  std::vector<double> rows_t, rows_y;
  for (int n = 0; n <= r.steps; ++n) {
    const double t = n * r.time_step_s;
    if (t < t0) continue;
    rows_t.push_back(t);
    rows_y.push_back(r.values(n, c));
  }
  a.resize(static_cast<Eigen::Index>(rows_t.size()), 3);
  Eigen::VectorXd y(a.rows());
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    const double t = rows_t[static_cast<std::size_t>(i)];
    a(i, 0) = 1.0;
    a(i, 1) = std::cos(we * t);
    a(i, 2) = std::sin(we * t);
    y(i) = rows_y[static_cast<std::size_t>(i)];
  }
  const Eigen::Vector3d c3 = a.colPivHouseholderQr().solve(y);
  return cd(c3(1), -c3(2));  // Re{X e^{i w t}} = X_r cos - X_i sin
}

int Column(const RunResult& r, const std::string& name) {
  return static_cast<int>(test_support::RunChannelColumn(r, name));
}

// Runs in regular waves of amplitude `amplitude` at each lambda / L against the RAO of the
// same model, heave and pitch free.
void CompareRunsWithRaos(const SeakeepingModel& model, const mesh::Hydrostatics& hs, double length,
                         double amplitude, const std::vector<double>& lambdas_over_l,
                         const std::vector<FroudeKrylovModel>& fks) {
  const bem::InfluenceTables& tables = model.tables();
  const double speed = tables.options().speed_m_s;
  const absl::StatusOr<bem::RigidBodyMatrices> rb = bem::MakeRigidBodyMatrices(hs, Eigen::Vector3d::Zero());
  ASSERT_TRUE(rb.ok());
  for (const double lambda_over_l : lambdas_over_l) {
    const double omega = std::sqrt(kG * 2.0 * kPi / (lambda_over_l * length));
    const double we = bem::EncounterFrequency(omega, 180.0, speed, kG);
    // Frequency domain, heave and pitch free.
    const bem::RadiationCoefficients rc =
        bem::RadiationCoefficientsFromImpulse(model.radiation(), {we}, bem::kDefaultTaperFraction);
    const bem::HarmonicSolver solver(tables, we);
    bem::WaveExcitation x = bem::ComputeWaveExcitation(tables, solver, omega, 180.0);
    if (const TransomHydrodynamics* transom = model.transom_hydrodynamics(); transom != nullptr) {
      absl::StatusOr<bem::Vector6cd> d = transom->Diffraction(omega, 180.0);
      ASSERT_TRUE(d.ok()) << d.status();
      for (const int q : transom->modes()) x.diffraction(q) = (*d)(q);
    }
    Eigen::Matrix<cd, 6, 6> z;
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) {
        z(i, j) = -we * we * (rb->mass(i, j) + rc.added_mass[0](i, j)) + cd(0.0, we) * rc.damping[0](i, j) +
                  hs.restoring(i, j);
      }
    }
    const bem::Vector6cd rao = bem::SolveFreeModes(z, x.froude_krylov + x.diffraction,
                                                   {false, false, true, false, true, false});
    for (const FroudeKrylovModel fk : fks) {
      absl::StatusOr<waves::WaveComponent> wave = waves::RegularWaveFromPeriod(amplitude, 2 * kPi / omega, 180.0);
      ASSERT_TRUE(wave.ok()) << wave.status();
      RunSettings s;
      s.duration_s = 40.0;
      s.ramp_s = 5.0;
      s.froude_krylov = fk;
      s.cross_flow_cd = 0.0;  // the frequency-domain RAOs are potential flow only
      absl::StatusOr<RunResult> r = RunSeakeeping(model, {*wave}, s, nullptr);
      ASSERT_TRUE(r.ok()) << r.status();
      const cd h = FitAmplitude(*r, Column(*r, "heave"), we, 25.0) / amplitude;
      const cd p = FitAmplitude(*r, Column(*r, "pitch"), we, 25.0) / amplitude;
      const double eh = std::abs(h) / std::abs(rao(2)) - 1.0, ep = std::abs(p) / std::abs(rao(4)) - 1.0;
      const double ph = std::arg(h / rao(2)), pp = std::arg(p / rao(4));
      std::printf("  lambda/L %.2f %-9s heave %.4f / %.4f (%+.2f%%, %+.2f deg)  pitch %.4f / %.4f rad/m (%+.2f%%, %+.2f deg)\n",
                  lambda_over_l, fk == FroudeKrylovModel::kLinear ? "linear" : "nonlinear", std::abs(h),
                  std::abs(rao(2)), 100 * eh, ph * 180 / kPi, std::abs(p), std::abs(rao(4)), 100 * ep,
                  pp * 180 / kPi);
      EXPECT_LT(std::abs(eh), kAmplitudeBound) << lambda_over_l;
      EXPECT_LT(std::abs(ep), kAmplitudeBound) << lambda_over_l;
      const double phase_bound =
          fk == FroudeKrylovModel::kLinear ? kLinearPhaseBoundRad : kNonlinearPhaseBoundRad;
      EXPECT_LT(std::abs(ph), phase_bound) << lambda_over_l;
      EXPECT_LT(std::abs(pp), phase_bound) << lambda_over_l;
    }
  }
}

TEST(SeakeepingRegularWaveTest, SteadyStateMatchesFrequencyDomainRao) {
  const test_support::WigleySeakeepingCase wigley = test_support::MakeWigleySeakeepingCase(0.3);
  ASSERT_TRUE(wigley.ok());
  std::printf("Wigley III Fn 0.3 head seas, a = %.3f m: run / RAO (heave, pitch)\n", kAmplitude);
  CompareRunsWithRaos(*wigley.model, wigley.hydrostatics, kL, kAmplitude, {1.0, 1.25, 1.5, 2.0},
                      {FroudeKrylovModel::kLinear, FroudeKrylovModel::kNonlinear});
}

// The same with the transom flow in the radiation and the diffraction
// (core/motion/transom_radiation.h, transom_hydrodynamics.h): the run's line-term memory (its
// own convolution with the effective velocities, the lag-0 share in the damping) and its
// excitation series against the frequency-domain transform of the same responses. PHF at 25 kn, level,
// mass = displacement, G at (LCB, 0, 0), k_yy 13.75 m; amplitude 0.05 m (k a <= 0.006);
// linear model only (the nonlinear one is the Wigley case's). Measured at lambda / L 1, 1.5,
// 2, 3: heave and pitch within 0.01 %, phases within 0.01 deg (before the run took the
// trapezoid's lag-0 share (dt/2) f(0) into A_inf, the transom route's f(0) being non-zero:
// heave 1.53 % off at lambda / L 1); the bounds are those of the Wigley case.
TEST(SeakeepingRegularWaveTest, RunWithTheTransomFlowMatchesItsRao) {
  constexpr double kRho = 1025.0;
  absl::StatusOr<mesh::BuiltinHull> hull = mesh::MakeBuiltinHull("phf");
  ASSERT_TRUE(hull.ok()) << hull.status();
  absl::StatusOr<mesh::PanelMesh> wetted = mesh::ClipAtWaterplane(hull->surface, mesh::Attitude{});
  ASSERT_TRUE(wetted.ok()) << wetted.status();
  bem::InfluenceTableOptions o;
  o.speed_m_s = 25.0 * 1852.0 / 3600.0;
  o.gravity_m_s2 = kG;
  o.water_density_kg_m3 = kRho;
  absl::StatusOr<bem::InfluenceTables> tables = bem::InfluenceTables::Build(*wetted, o);
  ASSERT_TRUE(tables.ok()) << tables.status();
  mesh::HydrostaticsOptions ho;
  ho.water_density_kg_m3 = kRho;
  ho.gravity_m_s2 = kG;
  absl::StatusOr<mesh::Hydrostatics> free = mesh::ComputeHydrostatics(*wetted, ho, std::nullopt);
  ASSERT_TRUE(free.ok()) << free.status();
  mesh::MassProperties mp;
  mp.mass_kg = free->displacement_kg;
  mp.centre_of_gravity_m = Eigen::Vector3d(free->centre_of_buoyancy_m.x(), 0.0, 0.0);
  mp.radii_of_gyration_m = Eigen::Vector3d(3.4, 13.75, 13.75);
  absl::StatusOr<mesh::Hydrostatics> hs = mesh::ComputeHydrostatics(*wetted, ho, mp);
  ASSERT_TRUE(hs.ok()) << hs.status();
  SeakeepingModelOptions mo;
  mo.transom_model = true;
  absl::StatusOr<std::shared_ptr<const SeakeepingModel>> model =
      SeakeepingModel::Create(*tables, hull->surface, *hs, mo);
  ASSERT_TRUE(model.ok()) << model.status();
  ASSERT_TRUE((*model)->transom_flow());
  {  // the dry transom face carries no actual-hull pressure (SeakeepingModel::pressure_surface)
    int face = 0;
    for (const mesh::Panel& p : (*model)->hull_surface().panels()) face += p.tag == mesh::PanelTag::kTransom;
    EXPECT_GT(face, 0);
    EXPECT_EQ((*model)->pressure_surface().panel_count(), (*model)->hull_surface().panel_count() - face);
  }
  {  // the direct route cannot carry the transom flow: refused, naming the field
    RunSettings s;
    s.duration_s = 1.0;
    s.ramp_s = 0.0;
    s.route = DisturbanceRoute::kDirect;
    absl::StatusOr<RunResult> r = RunSeakeeping(**model, {}, s, nullptr);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.status().code(), absl::StatusCode::kInvalidArgument);
    EXPECT_NE(r.status().message().find("route"), std::string::npos) << r.status();
  }
  std::printf("PHF 25 kn head seas, transom flow, a = 0.05 m: run / RAO (heave, pitch)\n");
  CompareRunsWithRaos(**model, *hs, wetted->LengthX(), 0.05, {1.0, 1.5, 2.0, 3.0},
                      {FroudeKrylovModel::kLinear});
}

// The same with a panelled hydrofoil in the radiation and the diffraction (core/appendages/
// hydrofoil.h: the hull's source-doublet problem with the foil and its wake, for surge, heave
// and pitch): the Wigley III case with a NACA 0012 foil of chord 0.125 m and span 0.5 m at
// x = -0.5 m, 0.45 m down (2 chords below the keel). Linear model; the bounds of the Wigley case.
// Measured at lambda / L 1, 1.25, 1.5, 2: heave within 0.14 %, pitch within 0.02 %, phases
// within 0.04 deg.
TEST(SeakeepingRegularWaveTest, RunWithAHydrofoilMatchesItsRao) {
  const test_support::WigleySeakeepingCase wigley = test_support::MakeWigleySeakeepingCase(0.3);
  ASSERT_TRUE(wigley.ok());
  appendages::Hydrofoil foil;
  foil.name = "tfoil";
  foil.geometry.span_m = 0.5;
  foil.geometry.chord_m = 0.125;
  foil.geometry.x_m = -0.5;
  foil.geometry.z_m = -0.45;
  foil.geometry.chordwise_panels = 6;
  foil.geometry.spanwise_panels = 4;
  absl::StatusOr<std::vector<lifting::RectangularFoil>> placed =
      appendages::PlaceHydrofoil(foil, mesh::Attitude{}, wigley.surface.symmetry().about_y0);
  ASSERT_TRUE(placed.ok()) << placed.status();
  SeakeepingModelOptions mo;
  mo.foils = *placed;
  absl::StatusOr<std::shared_ptr<const SeakeepingModel>> model =
      SeakeepingModel::Create(*wigley.tables, wigley.surface, wigley.hydrostatics, mo);
  ASSERT_TRUE(model.ok()) << model.status();
  ASSERT_TRUE((*model)->transom_flow());
  ASSERT_TRUE((*model)->transom_hydrodynamics()->has_foils());
  {  // the foil is in the model: it adds heave damping. Lifting-line estimate of its quasi-steady
     // damping 1/2 rho U S 2 pi AR / (AR + 2) = 213 kg/s; measured +104 kg/s at omega_e 7 rad/s
     // (the unsteady lift and the hull's interaction lower it); bound: a quarter of the estimate.
    const double u = wigley.tables->options().speed_m_s, we = 7.0, ar = 4.0;
    const double estimate = 0.5 * 1000.0 * u * 0.5 * 0.125 * 2.0 * kPi * ar / (ar + 2.0);
    const double b_foil = bem::RadiationCoefficientsFromImpulse((*model)->radiation(), {we}, bem::kDefaultTaperFraction).damping[0](2, 2);
    const double b_bare = bem::RadiationCoefficientsFromImpulse(wigley.model->radiation(), {we}, bem::kDefaultTaperFraction).damping[0](2, 2);
    std::printf("B33 at omega_e %.0f rad/s: %.1f kg/s with the foil, %.1f without (estimate of the foil's %.0f)\n", we,
                b_foil, b_bare, estimate);
    EXPECT_GT(b_foil - b_bare, 0.25 * estimate);
  }
  std::printf("Wigley III Fn 0.3 head seas with a hydrofoil, a = %.3f m: run / RAO (heave, pitch)\n", kAmplitude);
  CompareRunsWithRaos(**model, wigley.hydrostatics, kL, kAmplitude, {1.0, 1.25, 1.5, 2.0},
                      {FroudeKrylovModel::kLinear});
}

}  // namespace
}  // namespace seaway::motion
