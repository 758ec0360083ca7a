#pragma once
// The heave-pitch block of the hydrostatic restoring matrix of a hull at an attitude, for the
// calm-water tests' linear-hydrostatics reference: `surface` (the whole hull, body frame) clipped
// at `attitude`, its centre of gravity placed with it (rows and columns heave, pitch: N/m,
// N/rad, N m/m, N m/rad). Failures are test failures (a zero matrix is returned then).

#include <optional>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "core/mesh/attitude.h"
#include "core/mesh/clip.h"
#include "core/mesh/hydrostatics.h"

namespace seaway::test_support {

inline Eigen::Matrix2d HeavePitchRestoringAt(const mesh::PanelMesh& surface, const mesh::MassProperties& mass,
                                             const mesh::HydrostaticsOptions& water, const mesh::Attitude& attitude) {
  Eigen::Matrix2d c = Eigen::Matrix2d::Zero();
  absl::StatusOr<mesh::PanelMesh> wetted = mesh::ClipAtWaterplane(surface, attitude);
  EXPECT_TRUE(wetted.ok()) << wetted.status();
  if (!wetted.ok()) return c;
  absl::StatusOr<mesh::Hydrostatics> h = mesh::ComputeHydrostatics(*wetted, water, std::nullopt);
  EXPECT_TRUE(h.ok()) << h.status();
  if (!h.ok()) return c;
  mesh::MassProperties placed = mass;
  placed.centre_of_gravity_m = mesh::BodyToEarth(attitude, mass.centre_of_gravity_m);
  mesh::ApplyMassProperties(placed, water, *h);
  c << h->restoring(2, 2), h->restoring(2, 4), h->restoring(4, 2), h->restoring(4, 4);
  return c;
}

}  // namespace seaway::test_support
