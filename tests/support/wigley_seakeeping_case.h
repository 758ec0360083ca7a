#pragma once
// The seakeeping test case of core/motion's verification tests: Journee's (1992) Wigley III
// (`wigley:model=III,panels=400`, 196 stored panels, L = 3 m, fresh water rho = 1000 kg/m^3,
// g = 9.81 m/s^2) at a Froude number, tables dt 0.05 s, K = 100, mass = displacement, G at
// (LCB, 0, 0) (KG not in the sources; the waterline), k_yy = k_zz = 0.75 m (Journee), roll
// without a radius of gyration. Failures are test failures (the returned case is then empty).

#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "core/bem/influence_tables.h"
#include "core/mesh/clip.h"
#include "core/mesh/hydrostatics.h"
#include "core/mesh/parametric/builtin_hull.h"
#include "core/motion/seakeeping_model.h"

namespace seaway::test_support {

struct WigleySeakeepingCase {
  mesh::PanelMesh surface;  // the whole hull up to the deck (half mesh)
  std::unique_ptr<bem::InfluenceTables> tables;
  mesh::Hydrostatics hydrostatics;  // with the mass properties above
  std::shared_ptr<const motion::SeakeepingModel> model;
  bool ok() const { return model != nullptr; }
};

inline constexpr double kWigleyLength_m = 3.0;
inline constexpr double kWigleyDensity_kg_m3 = 1000.0;

inline WigleySeakeepingCase MakeWigleySeakeepingCase(double froude) {
  constexpr double kG = 9.81;
  WigleySeakeepingCase c;
  absl::StatusOr<mesh::BuiltinHull> hull = mesh::MakeBuiltinHull("wigley:model=III,panels=400");
  EXPECT_TRUE(hull.ok()) << hull.status();
  if (!hull.ok()) return c;
  absl::StatusOr<mesh::PanelMesh> wetted = mesh::ClipAtWaterplane(hull->surface, mesh::Attitude{});
  EXPECT_TRUE(wetted.ok()) << wetted.status();
  if (!wetted.ok()) return c;
  bem::InfluenceTableOptions o;
  o.speed_m_s = froude * std::sqrt(kG * kWigleyLength_m);
  o.time_step_s = 0.05;
  o.lags = 100;
  o.water_density_kg_m3 = kWigleyDensity_kg_m3;
  o.gravity_m_s2 = kG;
  absl::StatusOr<bem::InfluenceTables> tables = bem::InfluenceTables::Build(*wetted, o);
  EXPECT_TRUE(tables.ok()) << tables.status();
  if (!tables.ok()) return c;
  mesh::HydrostaticsOptions ho;
  ho.water_density_kg_m3 = kWigleyDensity_kg_m3;
  ho.gravity_m_s2 = kG;
  absl::StatusOr<mesh::Hydrostatics> free = mesh::ComputeHydrostatics(*wetted, ho, std::nullopt);
  EXPECT_TRUE(free.ok()) << free.status();
  if (!free.ok()) return c;
  mesh::MassProperties mp;
  mp.mass_kg = free->displacement_kg;
  mp.centre_of_gravity_m = Eigen::Vector3d(free->centre_of_buoyancy_m.x(), 0.0, 0.0);
  mp.radii_of_gyration_m = Eigen::Vector3d(0.0, 0.75, 0.75);
  absl::StatusOr<mesh::Hydrostatics> hs = mesh::ComputeHydrostatics(*wetted, ho, mp);
  EXPECT_TRUE(hs.ok()) << hs.status();
  if (!hs.ok()) return c;
  c.surface = hull->surface;
  c.tables = std::make_unique<bem::InfluenceTables>(*std::move(tables));
  c.hydrostatics = *hs;
  absl::StatusOr<std::shared_ptr<const motion::SeakeepingModel>> model =
      motion::SeakeepingModel::Create(*c.tables, c.surface, c.hydrostatics);
  EXPECT_TRUE(model.ok()) << model.status();
  if (model.ok()) c.model = *model;
  return c;
}

}  // namespace seaway::test_support
