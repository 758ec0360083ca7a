// A panelled hydrofoil on a hull (core/appendages/hydrofoil.h, core/lifting/foil_on_body.h):
// its lift and the damping it adds come out of the hull's source-doublet problem (the same
// tables, steady flow and radiation as the hull's), and must approach those of the isolated foil
// (the same wing alone under the free surface, same U, dt and K, its lift by the unsteady
// Kutta-Joukowski form of core/lifting/thin_wing_lift.h, an independent force formula) as the
// foil moves away from the hull. Near the hull they differ by the interaction: in heave the hull
// pushes the water at the foil the way it moves, so the foil sees less incidence.
// Case: the classic Wigley (L 1.8 m, draught 0.1125 m) at Fn 0.3, a NACA 0012 foil of chord
// 0.1 m and span 0.4 m (AR 4) at x = -0.5 m, set at 4 deg, with its quarter chord 0.3 m
// (gap 1.9 chords) or 0.7 m (5.9 chords) below the waterplane.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <memory>
#include <vector>

#include "core/appendages/appendage_set.h"
#include "core/appendages/hydrofoil.h"
#include "core/bem/doublet_memory_table.h"
#include "core/bem/hydrodynamic_coefficients.h"
#include "core/bem/influence_tables.h"
#include "core/bem/memory_table.h"
#include "core/bem/radiation_impulse.h"
#include "core/lifting/foil_deflection.h"
#include "core/lifting/foil_on_body.h"
#include "core/lifting/thin_wing_lift.h"
#include "core/lifting/unsteady_lifting.h"
#include "core/mesh/clip.h"
#include "core/mesh/parametric/builtin_hull.h"
#include "core/motion/transom_hydrodynamics.h"
#include "core/motion/transom_radiation.h"
#include "core/motion/transom_steady_flow.h"
#include "tests/support/wetted_builtin.h"

namespace seaway::motion {
namespace {

using cd = std::complex<double>;
constexpr double kG = 9.81, kRho = 1000.0, kDt = 0.05;
constexpr int kLags = 100;
constexpr double kFoilX = -0.5;

appendages::Hydrofoil Foil(double z) {
  appendages::Hydrofoil f;
  f.name = "tfoil";
  f.geometry.span_m = 0.4;
  f.geometry.chord_m = 0.1;
  f.geometry.thickness_ratio = 0.12;
  f.geometry.x_m = kFoilX;
  f.geometry.z_m = z;
  f.geometry.setting_deg = 4.0;
  f.geometry.chordwise_panels = 6;
  f.geometry.spanwise_panels = 4;
  return f;
}

double Speed() { return 0.3 * std::sqrt(kG * 1.8); }

bem::InfluenceTableOptions TableOptions() {
  bem::InfluenceTableOptions o;
  o.speed_m_s = Speed();
  o.time_step_s = kDt;
  o.lags = kLags;
  o.gravity_m_s2 = kG;
  o.water_density_kg_m3 = kRho;
  return o;
}

// The isolated foil: steady lift (N) and the heave added mass and damping it would have alone
// (kg, kg/s) at the frequencies given.
struct Isolated {
  double steady_lift_n = 0.0;
  std::vector<double> a33, b33;
  // Per radian of harmonic deflection about the quarter chord at DeflectionOmegas(): lift N
  // and pitch moment N m about the origin (bow down).
  std::vector<cd> deflection_lift, deflection_moment;
};

const std::vector<double>& DeflectionOmegas() {
  static const std::vector<double> w = {0.0, 3.0};
  return w;
}

double wing_z_ = 0.0;  // the quarter chord's z of the foil being solved (its deflection pivot)

Isolated SolveIsolated(const lifting::RectangularFoil& wing, const std::vector<double>& omegas) {
  const lifting::LiftingSurface& s = wing.surface;
  const int n = s.body.panel_count(), m = static_cast<int>(s.strips.size());
  bem::MemoryTableOptions mo;
  mo.speed_m_s = Speed();
  mo.time_step_s = kDt;
  mo.lags = kLags;
  mo.gravity_m_s2 = kG;
  mo.time_derivatives = false;
  absl::StatusOr<bem::MemoryTables> sources = bem::BuildMemoryTables(s.body, mo);
  absl::StatusOr<bem::MemoryTables> doublets = bem::BuildDoubletMemoryTables(s.body, mo);
  EXPECT_TRUE(sources.ok() && doublets.ok());
  const bem::MemoryTableView sv = sources->view(), dv = doublets->view();
  lifting::UnsteadyLiftingOptions lo;
  lo.speed_m_s = Speed();
  lo.time_step_s = kDt;
  lo.wake_rows = kLags;
  lo.gravity_m_s2 = kG;
  lo.source_memory = &sv;
  lo.doublet_memory = &dv;
  absl::StatusOr<lifting::UnsteadyLiftingStepper> stepper = lifting::UnsteadyLiftingStepper::Create(s, lo);
  EXPECT_TRUE(stepper.ok()) << stepper.status();
  const std::vector<lifting::PanelPair> pairs = lifting::FoilSidePairs(wing);
  Isolated out;
  Eigen::VectorXd stream(n);
  Eigen::VectorXcd nz(n);
  for (int j = 0; j < n; ++j) {
    stream[j] = Speed() * s.body.geometry()[static_cast<std::size_t>(j)].normal.x();
    nz[j] = s.body.geometry()[static_cast<std::size_t>(j)].normal.z();
  }
  // The steady state with the same lag taper as the hull's steady flow.
  absl::StatusOr<Eigen::VectorXd> steady =
      stepper->SolveSteady(stream, Eigen::VectorXd::Zero(m), bem::kDefaultTaperFraction);
  EXPECT_TRUE(steady.ok()) << steady.status();
  out.steady_lift_n = lifting::HarmonicThinWingLift(s, pairs, steady->head(n).cast<cd>(), steady->tail(m).cast<cd>(),
                                                    Speed(), 0.0, kRho).real();
  for (const double w : omegas) {
    // Heave of unit amplitude: d phi/dn = i w n_z; force F = (w^2 A - i w B) per metre.
    absl::StatusOr<Eigen::VectorXcd> x = stepper->SolveHarmonic(cd(0.0, w) * nz, Eigen::VectorXcd::Zero(m), w);
    EXPECT_TRUE(x.ok()) << x.status();
    const cd f = lifting::HarmonicThinWingLift(s, pairs, x->head(n), x->tail(m), Speed(), w, kRho);
    out.a33.push_back(f.real() / (w * w));
    out.b33.push_back(-f.imag() / w);
  }
  const lifting::FoilDeflectionCondition c = lifting::MakeFoilDeflectionCondition(
      s.body, 0, n, Eigen::Vector3d(kFoilX, 0.0, wing_z_), Speed());
  for (const double w : DeflectionOmegas()) {
    absl::StatusOr<Eigen::VectorXcd> x =
        stepper->SolveHarmonic(lifting::DeflectionConditionAmplitude(c, w), Eigen::VectorXcd::Zero(m), w);
    EXPECT_TRUE(x.ok()) << x.status();
    const lifting::ThinWingLoad load =
        lifting::HarmonicThinWingLoad(s, pairs, 0, m, x->head(n), x->tail(m), Speed(), w, kRho, 0.0);
    out.deflection_lift.push_back(load.lift_n);
    out.deflection_moment.push_back(load.pitch_moment_nm);
  }
  return out;
}

struct OnHull {
  double steady_heave_n = 0.0, steady_pitch_nm = 0.0;  // with minus without the foil
  double foil_panels_heave_n = 0.0;                     // the foil's own load (foil_force)
  std::vector<double> a33, b33, b53;                    // with minus without the foil
  std::vector<bem::Vector6cd> deflection;               // DeflectionForce at DeflectionOmegas()
};

class HydrofoilOnHullTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    absl::StatusOr<mesh::BuiltinHull> hull = mesh::MakeBuiltinHull(test_support::kClassicWigley100);
    ASSERT_TRUE(hull.ok()) << hull.status();
    mesh::ClipOptions co;
    co.waterline_snap_fraction = 1e-3;
    absl::StatusOr<mesh::PanelMesh> wetted = mesh::ClipAtWaterplane(hull->surface, mesh::Attitude{}, co);
    ASSERT_TRUE(wetted.ok()) << wetted.status();
    wetted_ = new mesh::PanelMesh(*std::move(wetted));
    absl::StatusOr<bem::InfluenceTables> t = bem::InfluenceTables::Build(*wetted_, TableOptions());
    ASSERT_TRUE(t.ok()) << t.status();
    tables_ = new bem::InfluenceTables(*std::move(t));
    absl::StatusOr<bem::RadiationImpulseResponse> r = bem::ComputeRadiationImpulseResponse(*tables_);
    ASSERT_TRUE(r.ok()) << r.status();
    source_ = new bem::RadiationImpulseResponse(*std::move(r));
    bare_ = Solve({});
  }
  static void TearDownTestSuite() {
    delete wetted_;
    delete tables_;
    delete source_;
  }

  // Coefficients and steady force of the hull with `foils` (absolute values).
  static OnHull Solve(const std::vector<lifting::RectangularFoil>& foils) {
    OnHull out;
    absl::StatusOr<std::shared_ptr<const TransomHydrodynamics>> flow =
        TransomHydrodynamics::Create(*wetted_, TableOptions(), true, foils);
    EXPECT_TRUE(flow.ok()) << flow.status();
    absl::StatusOr<bem::RadiationImpulseResponse> r = ComputeTransomRadiationImpulse(**flow, *source_);
    EXPECT_TRUE(r.ok()) << r.status();
    const bem::RadiationCoefficients c = bem::RadiationCoefficientsFromImpulse(*r, Omegas(), bem::kDefaultTaperFraction);
    if (!foils.empty()) {
      for (const double w : DeflectionOmegas()) {
        absl::StatusOr<bem::Vector6cd> d = (*flow)->DeflectionForce(0, Eigen::Vector3d(kFoilX, 0.0, wing_z_), w);
        EXPECT_TRUE(d.ok()) << d.status();
        out.deflection.push_back(*d);
      }
      EXPECT_FALSE((*flow)->DeflectionForce(1, Eigen::Vector3d::Zero(), 1.0).ok());  // one foil only
    }
    for (std::size_t i = 0; i < Omegas().size(); ++i) {
      out.a33.push_back(c.added_mass[i](2, 2));
      out.b33.push_back(c.damping[i](2, 2));
      out.b53.push_back(c.damping[i](4, 2));
    }
    TransomSteadyOptions so;
    so.gravity_m_s2 = kG;
    so.density_kg_m3 = kRho;
    absl::StatusOr<TransomSteadyFlow> steady = SolveTransomSteadyFlow(*wetted_, 0.0, Speed(), so, foils);
    EXPECT_TRUE(steady.ok()) << steady.status();
    out.steady_heave_n = steady->heave_force_n;
    out.steady_pitch_nm = steady->pitch_moment_nm;
    if (!steady->foil_force.empty()) out.foil_panels_heave_n = steady->foil_force[0](0);
    return out;
  }

  static const std::vector<double>& Omegas() {
    static const std::vector<double> w = {1.0, 3.0, 6.0};
    return w;
  }

  static mesh::PanelMesh* wetted_;
  static bem::InfluenceTables* tables_;
  static bem::RadiationImpulseResponse* source_;
  static OnHull bare_;
};

mesh::PanelMesh* HydrofoilOnHullTest::wetted_ = nullptr;
bem::InfluenceTables* HydrofoilOnHullTest::tables_ = nullptr;
bem::RadiationImpulseResponse* HydrofoilOnHullTest::source_ = nullptr;
OnHull HydrofoilOnHullTest::bare_;

TEST_F(HydrofoilOnHullTest, FoilLiftAndDampingApproachTheIsolatedFoilAwayFromTheHull) {
  std::vector<double> steady_gap, damping_gap, deflection_gap;
  for (const double z : {-0.3, -0.7}) {
    wing_z_ = z;
    absl::StatusOr<std::vector<lifting::RectangularFoil>> placed =
        appendages::PlaceHydrofoil(Foil(z), mesh::Attitude{}, wetted_->symmetry().about_y0);
    ASSERT_TRUE(placed.ok()) << placed.status();
    ASSERT_EQ(placed->size(), 1u);
    const Isolated alone = SolveIsolated(placed->front(), Omegas());
    const OnHull with = Solve(*placed);
    const double d_heave = with.steady_heave_n - bare_.steady_heave_n;
    const double d_pitch = with.steady_pitch_nm - bare_.steady_pitch_nm;
    std::printf("foil at z = %.1f m (%d + %d panels): steady heave force +%.3f N (the foil's own load %.3f N), "
                "isolated foil lift %.3f N (%+.1f %%); pitch moment %+.3f N m (-x_f dF3 = %+.3f)\n",
                z, wetted_->panel_count(), placed->front().surface.body.panel_count(), d_heave,
                with.foil_panels_heave_n, alone.steady_lift_n, 100.0 * (d_heave / alone.steady_lift_n - 1.0),
                d_pitch, -kFoilX * d_heave);
    steady_gap.push_back(std::abs(d_heave / alone.steady_lift_n - 1.0));
    double worst = 0.0;
    for (std::size_t i = 0; i < Omegas().size(); ++i) {
      const double db33 = with.b33[i] - bare_.b33[i], db53 = with.b53[i] - bare_.b53[i];
      const double da33 = with.a33[i] - bare_.a33[i];
      std::printf("  omega_e %.1f: dB33 %.3f kg/s (isolated %.3f, %+.1f %%), dA33 %.4f kg (isolated %.4f); "
                  "dB53 %.3f (-x_f dB33 %.3f)\n", Omegas()[i], db33, alone.b33[i],
                  100.0 * (db33 / alone.b33[i] - 1.0), da33, alone.a33[i], db53, -kFoilX * db33);
      worst = std::max(worst, std::abs(db33 / alone.b33[i] - 1.0));
      // The foil's lift acts near its quarter chord: the pitch coupling is its heave damping
      // times the lever -x_f, within the chord's share of the lever (0.1 / 0.5 = 20 %).
      EXPECT_NEAR(db53, -kFoilX * db33, 0.2 * std::abs(kFoilX * db33)) << "omega_e " << Omegas()[i];
      EXPECT_GT(db33, 0.0);  // a foil damps heave
    }
    damping_gap.push_back(worst);
    // A deflection that changes in time (lifting/foil_deflection.h): the force on the hull per
    // radian against the isolated foil's lift and moment.
    double worst_deflection = 0.0;
    for (std::size_t i = 0; i < DeflectionOmegas().size(); ++i) {
      const cd f3 = with.deflection[i](2), f5 = with.deflection[i](4);
      const cd l = alone.deflection_lift[i], mo = alone.deflection_moment[i];
      std::printf("  deflection, omega_e %.1f: F3 %.2f %+.2fi N/rad (isolated %.2f %+.2fi, %.1f %%), "
                  "F5 %.2f %+.2fi N m/rad (isolated %.2f %+.2fi)\n", DeflectionOmegas()[i], f3.real(), f3.imag(),
                  l.real(), l.imag(), 100.0 * std::abs(f3 - l) / std::abs(l), f5.real(), f5.imag(), mo.real(),
                  mo.imag());
      worst_deflection = std::max(worst_deflection, std::abs(f3 - l) / std::abs(l));
      EXPECT_LT(std::abs(f5 - mo), 0.2 * std::abs(mo) + 0.1 * std::abs(kFoilX * f3)) << "omega_e " << DeflectionOmegas()[i];
    }
    deflection_gap.push_back(worst_deflection);
    // The steady lift's moment about the origin, with the same lever.
    EXPECT_NEAR(d_pitch, -kFoilX * d_heave, 0.2 * std::abs(kFoilX * d_heave));
  }
  // Away from the hull (5.9 chords below the keel) the foil on the hull is the isolated foil.
  // Measured: steady heave force +2.5 % (1.9 chords) and -0.4 % (5.9 chords; the foil's own
  // load +4.3 %, the hull's pressure carrying -0.45 N of interaction); heave damping -9.8..-5.0 %
  // and -3.3..+2.2 %; the pitch coupling within 3.5 % of -x_f dB33. Bounds: 5 % (steady) and
  // 8 % (damping) at 5.9 chords, and the damping's interaction must shrink with the distance.
  EXPECT_LT(steady_gap[1], 0.05);
  EXPECT_LT(damping_gap[1], 0.08);
  EXPECT_LT(damping_gap[1], damping_gap[0]);
  // The deflection's force: bound 8 % at 5.9 chords, as the damping. Measured: F3 within 0.4 %
  // (steady) and 1.6 % / 4.2 % (omega_e 3 rad/s, 1.9 / 5.9 chords; the phase differs most);
  // F5 within 4 % (steady) and 2-10 % (3 rad/s).
  EXPECT_LT(deflection_gap[1], 0.08);
}

// Bad foils are refused with the field named, and nothing is appended (no tables needed).
TEST(HydrofoilPlacementTest, BadFoilsAreRefused) {
  absl::StatusOr<mesh::BuiltinHull> hull = mesh::MakeBuiltinHull(test_support::kClassicWigley100);
  ASSERT_TRUE(hull.ok()) << hull.status();
  absl::StatusOr<mesh::PanelMesh> wetted_mesh = mesh::ClipAtWaterplane(hull->surface, mesh::Attitude{});
  ASSERT_TRUE(wetted_mesh.ok()) << wetted_mesh.status();
  const mesh::PanelMesh* const wetted_ = &*wetted_mesh;
  appendages::Hydrofoil f = Foil(-0.02);
  absl::StatusOr<std::vector<lifting::RectangularFoil>> placed = appendages::PlaceHydrofoil(f, {}, true);
  ASSERT_FALSE(placed.ok());
  EXPECT_NE(placed.status().message().find("z_m"), std::string::npos) << placed.status();
  mesh::Attitude heeled;
  heeled.heel_rad = 0.01;  // a half foil has no mirror image when heeled
  placed = appendages::PlaceHydrofoil(Foil(-0.3), heeled, true);
  ASSERT_FALSE(placed.ok());
  EXPECT_NE(placed.status().message().find("heel"), std::string::npos) << placed.status();
  mesh::Attitude raised;
  raised.heave_m = 0.3;  // the foil at z = -0.3 m surfaces
  placed = appendages::PlaceHydrofoil(Foil(-0.3), raised, true);
  ASSERT_FALSE(placed.ok());
  EXPECT_NE(placed.status().message().find("hydrofoil tfoil: at heave 0.3 m"), std::string::npos) << placed.status();
  f = Foil(-0.3);
  f.geometry.y_m = 0.1;  // a fin pair reaching the centreline
  placed = appendages::PlaceHydrofoil(f, {}, true);
  ASSERT_FALSE(placed.ok());
  EXPECT_NE(placed.status().message().find("y_m"), std::string::npos) << placed.status();
  // A full (unflagged) wing across y = 0 on a half body.
  placed = appendages::PlaceHydrofoil(Foil(-0.3), {}, /*symmetric_half=*/false);
  ASSERT_TRUE(placed.ok()) << placed.status();
  absl::StatusOr<lifting::TransomLiftingSurface> body = lifting::MakeTransomOrWholeBody(*wetted_);
  ASSERT_TRUE(body.ok());
  const int panels = body->surface.body.panel_count();
  const absl::Status s = lifting::AppendFoil(placed->front(), &*body);
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument) << s;
  EXPECT_NE(s.message().find("y = "), std::string::npos) << s;
  EXPECT_EQ(body->surface.body.panel_count(), panels);
  EXPECT_TRUE(body->foils.empty());
  // A foil inside the hull (draught 0.1125 m, beam 0.18 m at midship) is refused; the test's
  // foils below it are not.
  appendages::Hydrofoil inside = Foil(-0.06);
  inside.geometry.x_m = 0.0;
  inside.geometry.span_m = 0.1;
  const absl::Status cut = appendages::CheckHydrofoilClearsHull(inside, *wetted_);
  EXPECT_EQ(cut.code(), absl::StatusCode::kInvalidArgument) << cut;
  EXPECT_NE(cut.message().find("lies inside the hull"), std::string::npos) << cut;
  EXPECT_TRUE(appendages::CheckHydrofoilClearsHull(Foil(-0.3), *wetted_).ok());
  EXPECT_TRUE(appendages::CheckHydrofoilClearsHull(Foil(-0.7), *wetted_).ok());
  // With a dry transom, a foil in the hollow behind it and above its edge is refused.
  const appendages::TransomReference transom{-0.9, -0.1, 0.18, 1.8};
  appendages::Hydrofoil aft = Foil(-0.06);
  aft.geometry.x_m = -1.0;
  aft.geometry.span_m = 0.1;
  const absl::Status dry = appendages::CheckHydrofoilClearsTransomHollow(aft, transom);
  EXPECT_EQ(dry.code(), absl::StatusCode::kInvalidArgument) << dry;
  EXPECT_NE(dry.message().find("dry hollow"), std::string::npos) << dry;
  EXPECT_TRUE(appendages::CheckHydrofoilClearsTransomHollow(Foil(-0.3), transom).ok());
  // Too many panels in all.
  appendages::AppendageSet set;
  f = Foil(-0.3);
  f.geometry.chordwise_panels = 40;
  f.geometry.spanwise_panels = 40;
  set.foils = {f};
  const absl::Status many = set.Validate();
  EXPECT_NE(many.message().find("6480 panels in all"), std::string::npos) << many;
}

}  // namespace
}  // namespace seaway::motion
