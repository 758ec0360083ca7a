#pragma once
// A registered hull as the hydrodynamics and run services need it: the stored record, its
// summary, the whole hull surface as registered (above the waterline too, for the nonlinear
// hydrostatic and Froude-Krylov pressure of runs), the wetted mesh (the surface clipped at z = 0,
// exactly the mesh its hydrostatics were computed on at registration) and its environment.

#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "core/appendages/appendage_set.h"
#include "core/bem/memory_table_file.h"
#include "core/mesh/attitude.h"
#include "core/mesh/hydrostatics.h"
#include "core/appendages/hydrofoil.h"
#include "core/mesh/panel_mesh.h"
#include "seaway/v1/hull.pb.h"
#include "storage/hull_store.h"

namespace seaway::server {

struct StoredHull {
  std::string id;                         // full id, 64 hex characters
  v1::Hull hull;                          // the summary stored at registration
  mesh::PanelMesh surface;                // mesh frame, the hull as registered (not clipped)
  mesh::PanelMesh wetted;                 // mesh frame, panels below z = 0, normals into the fluid
  mesh::HydrostaticsOptions environment;  // rho, g of the hull
  bem::HullHash hash{};                   // the id as raw SHA-256 bytes
  appendages::AppendageSet appendages;    // trim flaps and interceptors (body frame)
};

// By full id or unique prefix (errors of HullStore::Get: NOT_FOUND, INVALID_ARGUMENT); DATA_LOSS
// for a damaged record.
absl::StatusOr<StoredHull> LoadStoredHull(storage::HullStore& store, std::string_view id_or_prefix);

// The hull's hydrostatics with the mass properties resolved at registration (mass, G, radii of
// gyration as stored in hull.hydrostatics; mass_assumed as recorded): the restoring matrix is
// about the mesh origin.
absl::StatusOr<mesh::Hydrostatics> StoredHydrostatics(const StoredHull& hull);

// The hull placed at a running attitude (mesh/attitude.h, heel 0), for runs at that attitude
// (runs.proto RunAttitude). Zero attitude: exactly the registered surface, mass properties and
// StoredHydrostatics, bit for bit. Otherwise the earth-aligned running frame (origin on the calm
// waterplane, fixed to the placed hull):
//   - SurfaceAtAttitude: every vertex p -> BodyToEarth(attitude, p); y symmetry kept;
//   - PlacedMassProperties: G -> BodyToEarth(attitude, G); k_y unchanged (the trim is about y);
//     k_x, k_z (when both given) the diagonal of the rotated inertia, k_x'^2 = k_x^2 cos^2 t +
//     k_z^2 sin^2 t, k_z'^2 = k_x^2 sin^2 t + k_z^2 cos^2 t; the product of inertia the trim
//     creates, I_xz' = m (k_z^2 - k_x^2) sin t cos t, is dropped (MassProperties has none): exact
//     for surge, heave and pitch, wrong for roll and yaw, which runs refuse at a trim;
//   - HydrostaticsAtAttitude: of `wetted` (the surface placed and clipped, WettedAtAttitude)
//     with those mass properties; mass_assumed as recorded.
mesh::PanelMesh SurfaceAtAttitude(const StoredHull& hull, const mesh::Attitude& attitude);
// The hull's hydrofoils panelled and placed with it at `attitude` (appendages/hydrofoil.h
// PlaceHydrofoils, for the y symmetry of its surface): the wings are the foils of
// SeakeepingModelOptions and TransomModelIfAny. Empty without hydrofoils. Errors: its.
absl::StatusOr<appendages::PlacedHydrofoils> FoilsAtAttitude(const StoredHull& hull, const mesh::Attitude& attitude);
mesh::MassProperties PlacedMassProperties(const mesh::MassProperties& mass,
                                          const mesh::Attitude& attitude);
absl::StatusOr<mesh::Hydrostatics> HydrostaticsAtAttitude(const StoredHull& hull,
                                                          const mesh::PanelMesh& wetted,
                                                          const mesh::Attitude& attitude);
bool IsZeroAttitude(const mesh::Attitude& attitude);

// True when the hull was registered with all three radii of gyration (> 0): the rotational
// inertia RAOs need.
bool HasRadiiOfGyration(const StoredHull& hull);

}  // namespace seaway::server
