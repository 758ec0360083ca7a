#pragma once
// A built-in hull's wetted surface at rest (mesh attitude, clipped at z = 0), for tests that
// need the same hull in several places.

#include <string>

#include "absl/status/statusor.h"
#include "core/mesh/clip.h"
#include "core/mesh/parametric/builtin_hull.h"

namespace seaway::test_support {

// The errors of MakeBuiltinHull (unknown or bad spec) and ClipAtWaterplane, unchanged.
inline absl::StatusOr<mesh::PanelMesh> WettedBuiltinAtRest(const std::string& spec) {
  absl::StatusOr<mesh::BuiltinHull> hull = mesh::MakeBuiltinHull(spec);
  if (!hull.ok()) return hull.status();
  return mesh::ClipAtWaterplane(hull->surface, mesh::Attitude{});
}

// The classic Wigley of Insel (1990) as the calm-water tests use it: L 1.8 m, 100 stored panels.
inline constexpr char kClassicWigley100[] = "wigley:model=classic,length=1.8,panels=200";

}  // namespace seaway::test_support
