#pragma once
// Conversions between core's mesh/hydrostatics types and the wire messages of hull.proto.

#include <optional>

#include "absl/status/statusor.h"
#include "core/mesh/hydrostatics.h"
#include "core/mesh/io/mesh_format.h"
#include "core/mesh/particulars.h"
#include "seaway/v1/hull.pb.h"

namespace seaway::server {

void ToProto(const mesh::Hydrostatics& h, v1::Hydrostatics* out);
void ToProto(const mesh::MainDimensions& d, double lcb_m, v1::Particulars* out);

// Wire mesh format -> core file format. For export: GDF, NEMOH, VTK, VTP (STL is read but not
// written: it cannot carry the symmetry flag). For upload: GDF, NEMOH, STL.
absl::StatusOr<mesh::MeshFileFormat> FromProto(v1::MeshFormat format, bool for_export);

// Environment with defaults filled in (0 -> 1025 kg/m^3, 9.81 m/s^2), validated.
absl::StatusOr<mesh::HydrostaticsOptions> ResolveEnvironment(const v1::Environment& env);

}  // namespace seaway::server
