#pragma once
// Parametric test bodies with closed-form hydrostatics: a floating hemisphere, a vertical
// circular cylinder and a rectangular box barge. Each returns the mean wetted surface below
// z = 0 as a half mesh (y >= 0, symmetric about y = 0), normals into the fluid.
//
// `panels` is the target panel count of the FULL wetted surface (both halves); the stored
// half mesh holds about half of it. Allowed range: [8, 200000].

#include "absl/status/statusor.h"
#include "core/mesh/panel_mesh.h"

namespace seaway::mesh {

struct HemisphereSpec {
  double radius_m = 1.0;
  int panels = 600;
};
struct VerticalCylinderSpec {
  double radius_m = 1.0;
  double draft_m = 1.0;
  int panels = 600;
};
struct BoxBargeSpec {
  double length_m = 10.0;
  double beam_m = 4.0;
  double draft_m = 2.0;
  int panels = 600;
};

absl::StatusOr<PanelMesh> MakeHemisphere(const HemisphereSpec& spec);
absl::StatusOr<PanelMesh> MakeVerticalCylinder(const VerticalCylinderSpec& spec);
absl::StatusOr<PanelMesh> MakeBoxBarge(const BoxBargeSpec& spec);

// Shared validation of parametric inputs: a finite length in (0, 1e5] m and a panel count in
// [8, 200000]; the error names `field` and the allowed range.
absl::Status ValidateLength(const char* field, double value_m);
absl::Status ValidatePanelCount(int panels);

}  // namespace seaway::mesh
