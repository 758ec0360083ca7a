// The unsteady lift of the time-domain source-doublet solver (core/lifting/unsteady_lifting.h)
// on a deeply submerged heaving wing against unsteady thin-aerofoil theory: Theodorsen's
// function (Theodorsen 1935, NACA Report 496). For a 2D flat plate of semichord b heaving as
// h(t) = Re{h0 exp(i w t)} (z up) in a stream U, the lift per unit span is
//   L = -pi rho b^2 h'' - 2 pi rho U b C(k) h',   k = w b / U,
// so L / (L_qs) = C(k) + i k / 2 with L_qs = -2 pi rho U b h' the quasi-steady lift of the
// same effective incidence -h'/U. The solver's counterpart: its harmonic solution
// (SolveHarmonic, the periodic state of the march) for the body condition d phi/dn = h' n_z,
// lift by the unsteady Kutta-Joukowski form (core/lifting/thin_wing_lift.h), per unit h' (the
// condition n_z), divided by its own steady lift under that condition (w = 0, same wing): the
// ratio R(k), 1 at
// k = 0 on every wing. A finite wing is 3D, so R tends to Theodorsen's value as the aspect
// ratio grows; the test follows R over AR 24, 48, 100 and extrapolates linearly in 1/AR.
// Unbounded fluid (no free surface: the deep-submergence limit), NACA 0002 sections. The same
// for a wing pitching about its quarter chord (a deflection that changes in time).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <functional>
#include <vector>

#include "core/lifting/foil_deflection.h"
#include "core/lifting/rectangular_foil.h"
#include "core/lifting/thin_wing_lift.h"
#include "core/lifting/unsteady_lifting.h"

namespace seaway::lifting {
namespace {

using cd = std::complex<double>;

// Theodorsen's function from Hankel functions of the second kind:
// C(k) = H1(k) / (H1(k) + i H0(k)), H_n = J_n - i Y_n.
cd Theodorsen(double k) {
  const cd h1(std::cyl_bessel_j(1.0, k), -std::cyl_neumann(1.0, k));
  const cd h0(std::cyl_bessel_j(0.0, k), -std::cyl_neumann(0.0, k));
  return h1 / (h1 + cd(0.0, 1.0) * h0);
}

// The formula above against the values tabulated in Bisplinghoff, Ashley & Halfman,
// Aeroelasticity (1955), table 5-1 (F = Re C, G = Im C, four decimals): tolerance half a unit
// of the last tabulated digit plus rounding.
TEST(TheodorsenHeavingWingTest, TheodorsenFunctionMatchesItsTable) {
  struct Row { double k, f, g; };
  for (const Row& r : {Row{0.1, 0.8319, -0.1723}, Row{0.5, 0.5979, -0.1507}, Row{1.0, 0.5394, -0.1003}}) {
    const cd c = Theodorsen(r.k);
    EXPECT_NEAR(c.real(), r.f, 1e-4) << "k = " << r.k;
    EXPECT_NEAR(c.imag(), r.g, 1e-4) << "k = " << r.k;
  }
}

struct Wing {
  RectangularFoil foil;
  std::vector<PanelPair> pairs;
};

Wing MakeWing(double aspect_ratio) {
  RectangularFoilOptions o;
  o.chord_m = 1.0;
  o.aspect_ratio = aspect_ratio;
  o.thickness_ratio = 0.02;
  o.angle_of_attack_rad = 0.0;  // the problem is linear: the heave part alone
  o.submergence_m = 100.0;
  o.chordwise_panels = 16;
  o.spanwise_panels = 12;
  auto foil = MakeRectangularFoil(o);
  EXPECT_TRUE(foil.ok()) << foil.status();
  Wing w{*std::move(foil), {}};
  w.pairs = FoilSidePairs(w.foil);
  return w;
}

Eigen::VectorXcd HeaveNormals(const LiftingSurface& s) {
  Eigen::VectorXcd n(s.body.panel_count());
  for (int j = 0; j < s.body.panel_count(); ++j) n[j] = s.body.geometry()[static_cast<std::size_t>(j)].normal.z();
  return n;
}

// The solver's R(k) = L(w) / L(0) for the body condition `condition(surface, w)` (amplitude per
// unit input) on wings of AR 24, 48 and 100, extrapolated linearly in 1/AR, against the 2D
// reference(k): each longer wing closer to it, the limit within 4 % in amplitude and 2 deg in
// phase (the tolerances and their measured causes are stated at the two tests below).
void ExpectRatioTendsToTheodorsen(
    const char* motion, const std::function<Eigen::VectorXcd(const LiftingSurface&, double)>& condition,
    const std::function<cd(double)>& reference) {
  const double u = 1.0, chord = 1.0, rho = 1000.0;
  const double dt = 0.05;  // U dt / c = 0.05: w dt = 0.1 at k = 1
  const int rows = 1200;   // a wake of 60 chords: R moved < 0.1 % when doubled (measured, AR 64)
  const std::vector<double> ks = {0.1, 0.2, 0.5, 1.0};
  const std::vector<double> aspect_ratios = {24.0, 48.0, 100.0};
  std::vector<std::vector<cd>> ratio(aspect_ratios.size());
  for (std::size_t a = 0; a < aspect_ratios.size(); ++a) {
    const Wing wing = MakeWing(aspect_ratios[a]);
    const LiftingSurface& s = wing.foil.surface;
    UnsteadyLiftingOptions o;
    o.speed_m_s = u;
    o.time_step_s = dt;
    o.wake_rows = rows;
    o.image = bem::FreeSurfaceImage::kNone;
    auto stepper = UnsteadyLiftingStepper::Create(s, o);
    ASSERT_TRUE(stepper.ok()) << stepper.status();
    const int n = s.body.panel_count(), m = static_cast<int>(s.strips.size());
    const Eigen::VectorXcd none = Eigen::VectorXcd::Zero(m);
    auto lift = [&](double omega) {
      auto x = stepper->SolveHarmonic(condition(s, omega), none, omega);
      EXPECT_TRUE(x.ok()) << x.status();
      return HarmonicThinWingLift(s, wing.pairs, x->head(n), x->tail(m), u, omega, rho);
    };
    const cd steady = lift(0.0);
    std::printf("AR %5.1f %s, %d panels, %d strips: steady lift %.4f per unit input (rho U S / 2 = %.1f)\n",
                aspect_ratios[a], motion, n, m, steady.real(), 0.5 * rho * u * wing.foil.planform_area_m2);
    for (const double k : ks) {
      const cd r = lift(2.0 * k * u / chord) / steady;
      ratio[a].push_back(r);
      const cd t = reference(k);
      std::printf("  k %.2f  R = %.4f %+.4fi  (2D: %.4f %+.4fi)  |R - 2D| / |2D| = %.2f %%\n", k, r.real(),
                  r.imag(), t.real(), t.imag(), 100.0 * std::abs(r - t) / std::abs(t));
    }
  }
  const double x1 = 1.0 / aspect_ratios[1], x2 = 1.0 / aspect_ratios[2];
  for (std::size_t i = 0; i < ks.size(); ++i) {
    const cd t = reference(ks[i]);
    for (std::size_t a = 1; a < aspect_ratios.size(); ++a) {
      EXPECT_LT(std::abs(ratio[a][i] - t), std::abs(ratio[a - 1][i] - t)) << motion << ", k = " << ks[i];
    }
    const cd limit = ratio[2][i] - (ratio[1][i] - ratio[2][i]) * x2 / (x1 - x2);
    const double amplitude = std::abs(limit) / std::abs(t) - 1.0;
    const double phase_deg = std::arg(limit / t) * 180.0 / M_PI;
    std::printf("k %.2f %s: AR -> infinity (linear in 1/AR from AR 48, 100): %.4f %+.4fi, amplitude %+.2f %%, "
                "phase %+.2f deg against Theodorsen\n", ks[i], motion, limit.real(), limit.imag(),
                100.0 * amplitude, phase_deg);
    EXPECT_LT(std::abs(amplitude), 0.04) << motion << ", k = " << ks[i];
    EXPECT_LT(std::abs(phase_deg), 2.0) << motion << ", k = " << ks[i];
  }
}

// Heave, per unit upward velocity h' (d phi/dn = n_z): R(k) -> C(k) + i k / 2.
// Tolerances: measured +1.6..+2.9 % in amplitude and under 0.6 deg in phase. The amplitude
// excess is the scheme's (it grew by 1-2 % when the chordwise panels went from 16 to 24 or dt
// halved, AR 64) plus the extrapolation's (the 1/AR slope of R still grows between AR 48 and
// 100, so the linear limit stops short of the 2D value). Bounds: 4 % and 2 deg.
TEST(TheodorsenHeavingWingTest, HeavingWingLiftTendsToTheodorsenAsTheSpanGrows) {
  ExpectRatioTendsToTheodorsen(
      "heaving", [](const LiftingSurface& s, double) { return HeaveNormals(s); },
      [](double k) { return Theodorsen(k) + cd(0.0, 0.5 * k); });
}

// A wing pitching about its quarter chord (a deflection that changes in time,
// core/lifting/foil_deflection.h) against Theodorsen's pitching lift. For a 2D plate pitching
// nose up by alpha = Re{exp(i w t)} about the point a semichords aft of mid-chord,
//   L = pi rho b^2 (U alpha' - b a alpha'') + 2 pi rho U b C(k) [U alpha + b (1/2 - a) alpha'];
// at the quarter chord (a = -1/2), divided by the quasi-steady 2 pi rho U^2 b alpha:
//   R(k) = C(k) (1 + i k) + i k / 2 - k^2 / 4.
// The solver's R: its lift under the body condition of a unit harmonic deflection divided by its
// own steady lift per radian. Measured: amplitude +1.5, +1.9, +1.5, -0.2 % and phase +0.2, 0.0,
// -0.8, -0.8 deg at k = 0.1, 0.2, 0.5, 1; the bounds of the heaving case.
TEST(TheodorsenHeavingWingTest, PitchingWingLiftTendsToTheodorsenAsTheSpanGrows) {
  ExpectRatioTendsToTheodorsen(
      "pitching about the quarter chord",
      [](const LiftingSurface& s, double omega) {
        // The quarter chord of MakeRectangularFoil is on the y axis at z = -submergence.
        const FoilDeflectionCondition c =
            MakeFoilDeflectionCondition(s.body, 0, s.body.panel_count(), Eigen::Vector3d(0.0, 0.0, -100.0), 1.0);
        return DeflectionConditionAmplitude(c, omega);
      },
      [](double k) { return Theodorsen(k) * cd(1.0, k) + cd(-0.25 * k * k, 0.5 * k); });
}

// The harmonic solution is the periodic state of the time march itself: the march under
// sigma^n = Re{S exp(i w t_n)} reaches Re{W exp(i w t_n)} in its newest wake row once the start
// has left the wake (rows older than K are dropped, so after K steps only the backward
// difference's start remains, decaying geometrically).
TEST(TheodorsenHeavingWingTest, MarchReachesTheHarmonicSolution) {
  RectangularFoilOptions fo;
  fo.aspect_ratio = 6.0;
  fo.thickness_ratio = 0.04;
  fo.chordwise_panels = 8;
  fo.spanwise_panels = 4;
  auto foil = MakeRectangularFoil(fo);
  ASSERT_TRUE(foil.ok()) << foil.status();
  const LiftingSurface& s = foil->surface;
  UnsteadyLiftingOptions o;
  o.speed_m_s = 1.0;
  o.time_step_s = 0.1;
  o.wake_rows = 100;
  o.image = bem::FreeSurfaceImage::kNone;
  auto stepper = UnsteadyLiftingStepper::Create(s, o);
  ASSERT_TRUE(stepper.ok()) << stepper.status();
  const double omega = 1.0;  // k = 0.5
  const int m = static_cast<int>(s.strips.size());
  const Eigen::VectorXcd sigma = cd(0.0, omega) * HeaveNormals(s);
  auto harmonic = stepper->SolveHarmonic(sigma, Eigen::VectorXcd::Zero(m), omega);
  ASSERT_TRUE(harmonic.ok()) << harmonic.status();
  const Eigen::VectorXcd w = harmonic->tail(m);
  double worst = 0.0;
  for (int step = 1; step <= 600; ++step) {
    const cd e = std::exp(cd(0.0, omega * step * o.time_step_s));
    ASSERT_TRUE(stepper->Step((sigma * e).real(), Eigen::VectorXd::Zero(m)).ok());
    if (step > 500) worst = std::max(worst, (stepper->wake(0) - (w * e).real()).cwiseAbs().maxCoeff());
  }
  std::printf("march against harmonic solution, steps 501-600: worst |w - Re{W e^iwt}| = %.2e of max |W| %.3e\n",
              worst, w.cwiseAbs().maxCoeff());
  // Bound: 1e-8 of the amplitude. Measured: 1.9e-5 relative over steps 201-300 (the start still
  // decaying), 1.1e-11 over steps 501-600.
  EXPECT_LT(worst, 1e-8 * w.cwiseAbs().maxCoeff());
}

}  // namespace
}  // namespace seaway::lifting
