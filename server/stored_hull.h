#pragma once
// A registered hull as the hydrodynamics and run services need it: the stored record, its
// summary, the whole hull surface as registered (above the waterline too, for the nonlinear
// hydrostatic and Froude-Krylov pressure of runs), the wetted mesh (the surface clipped at z = 0,
// exactly the mesh its hydrostatics were computed on at registration) and its environment.

#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "core/bem/memory_table_file.h"
#include "core/mesh/hydrostatics.h"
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
};

// By full id or unique prefix (errors of HullStore::Get: NOT_FOUND, INVALID_ARGUMENT); DATA_LOSS
// for a damaged record.
absl::StatusOr<StoredHull> LoadStoredHull(storage::HullStore& store, std::string_view id_or_prefix);

// The hull's hydrostatics with the mass properties resolved at registration (mass, G, radii of
// gyration as stored in hull.hydrostatics; mass_assumed as recorded): the restoring matrix is
// about the mesh origin.
absl::StatusOr<mesh::Hydrostatics> StoredHydrostatics(const StoredHull& hull);

// True when the hull was registered with all three radii of gyration (> 0): the rotational
// inertia RAOs need.
bool HasRadiiOfGyration(const StoredHull& hull);

}  // namespace seaway::server
