#include "server/stored_hull.h"

#include <cmath>
#include <utility>

#include "absl/strings/str_format.h"
#include "core/mesh/clip.h"
#include "core/mesh/mesh_codec.h"
#include "server/appendage_conversions.h"
#include "server/hull_conversions.h"
#include "server/hull_transom.h"

namespace seaway::server {

absl::StatusOr<StoredHull> LoadStoredHull(storage::HullStore& store,
                                          std::string_view id_or_prefix) {
  absl::StatusOr<storage::HullRecord> record = store.Get(id_or_prefix);
  if (!record.ok()) return record.status();
  StoredHull out;
  out.id = record->id;
  if (!out.hull.ParseFromString(record->record)) {
    return absl::DataLossError(absl::StrFormat("hull %s: stored record is damaged", record->id));
  }
  if (absl::Status s = FillLegacyTransom(record->surface, &out.hull); !s.ok()) {
    return absl::DataLossError(
        absl::StrFormat("hull %s: stored surface is damaged: %s", record->id, s.message()));
  }
  absl::StatusOr<bem::HullHash> hash = bem::HullHashFromHex(record->id);
  if (!hash.ok()) {
    return absl::DataLossError(absl::StrFormat("hull %s: stored id is not a SHA-256: %s",
                                               record->id, hash.status().message()));
  }
  out.hash = *hash;
  absl::StatusOr<mesh::HydrostaticsOptions> env = ResolveEnvironment(out.hull.environment());
  if (!env.ok()) return env.status();
  out.environment = *env;
  absl::StatusOr<mesh::PanelMesh> surface = mesh::DecodeMesh(record->surface);
  if (!surface.ok()) return surface.status();
  // The same clip as HullRegistry::Register, so the panels are those of the hydrostatics.
  absl::StatusOr<mesh::PanelMesh> wetted = mesh::ClipAtWaterplane(*surface, {});
  if (!wetted.ok()) return wetted.status();
  out.wetted = std::move(*wetted);
  out.surface = std::move(*surface);
  absl::StatusOr<appendages::AppendageSet> set = StoredAppendages(out.hull);
  if (!set.ok()) {
    return absl::DataLossError(absl::StrFormat("hull %s: stored appendages are invalid: %s",
                                               record->id, set.status().message()));
  }
  out.appendages = std::move(*set);
  return out;
}

absl::StatusOr<mesh::Hydrostatics> StoredHydrostatics(const StoredHull& hull) {
  absl::StatusOr<mesh::Hydrostatics> h =
      mesh::ComputeHydrostatics(hull.wetted, hull.environment, std::nullopt);
  if (!h.ok()) return h.status();
  const v1::Hydrostatics& stored = hull.hull.hydrostatics();
  mesh::MassProperties mass;
  mass.mass_kg = stored.mass_kg();
  mass.centre_of_gravity_m = {stored.centre_of_gravity_m().x(), stored.centre_of_gravity_m().y(),
                              stored.centre_of_gravity_m().z()};
  mass.radii_of_gyration_m = {stored.radii_of_gyration_m().x(), stored.radii_of_gyration_m().y(),
                              stored.radii_of_gyration_m().z()};
  if (absl::Status s = mass.Validate(); !s.ok()) return s;
  mesh::ApplyMassProperties(mass, hull.environment, *h);
  h->mass_assumed = stored.mass_assumed();
  return h;
}

bool IsZeroAttitude(const mesh::Attitude& a) {
  return a.heave_m == 0.0 && a.heel_rad == 0.0 && a.trim_rad == 0.0;
}

mesh::PanelMesh SurfaceAtAttitude(const StoredHull& hull, const mesh::Attitude& attitude) {
  if (IsZeroAttitude(attitude)) return hull.surface;
  mesh::MeshSymmetry symmetry = hull.surface.symmetry();
  symmetry.about_x0 = symmetry.about_x0 && attitude.trim_rad == 0.0;
  symmetry.about_y0 = symmetry.about_y0 && attitude.heel_rad == 0.0;
  return hull.surface.Transformed(mesh::BodyToEarthRotation(attitude),
                                  Eigen::Vector3d(0.0, 0.0, attitude.heave_m), symmetry);
}

absl::StatusOr<appendages::PlacedHydrofoils> FoilsAtAttitude(const StoredHull& hull, const mesh::Attitude& attitude) {
  return appendages::PlaceHydrofoils(hull.appendages.foils, attitude, hull.surface.symmetry().about_y0);
}

mesh::MassProperties PlacedMassProperties(const mesh::MassProperties& mass,
                                          const mesh::Attitude& attitude) {
  if (IsZeroAttitude(attitude)) return mass;
  mesh::MassProperties out = mass;
  out.centre_of_gravity_m = mesh::BodyToEarth(attitude, mass.centre_of_gravity_m);
  const double kx = mass.radii_of_gyration_m.x(), kz = mass.radii_of_gyration_m.z();
  if (kx > 0.0 && kz > 0.0) {
    const double c = std::cos(attitude.trim_rad), s = std::sin(attitude.trim_rad);
    out.radii_of_gyration_m.x() = std::sqrt(kx * kx * c * c + kz * kz * s * s);
    out.radii_of_gyration_m.z() = std::sqrt(kx * kx * s * s + kz * kz * c * c);
  }
  return out;
}

absl::StatusOr<mesh::Hydrostatics> HydrostaticsAtAttitude(const StoredHull& hull,
                                                          const mesh::PanelMesh& wetted,
                                                          const mesh::Attitude& attitude) {
  if (IsZeroAttitude(attitude)) return StoredHydrostatics(hull);
  absl::StatusOr<mesh::Hydrostatics> at_rest = StoredHydrostatics(hull);  // the mass as stored
  if (!at_rest.ok()) return at_rest.status();
  absl::StatusOr<mesh::Hydrostatics> h =
      mesh::ComputeHydrostatics(wetted, hull.environment, std::nullopt);
  if (!h.ok()) return h.status();
  const mesh::MassProperties placed = PlacedMassProperties(at_rest->mass, attitude);
  if (absl::Status s = placed.Validate(); !s.ok()) return s;
  mesh::ApplyMassProperties(placed, hull.environment, *h);
  h->mass_assumed = at_rest->mass_assumed;
  return h;
}

bool HasRadiiOfGyration(const StoredHull& hull) {
  const v1::Vector3& k = hull.hull.hydrostatics().radii_of_gyration_m();
  return k.x() > 0.0 && k.y() > 0.0 && k.z() > 0.0;
}

}  // namespace seaway::server
