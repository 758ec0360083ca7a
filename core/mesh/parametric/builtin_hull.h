#pragma once
// Built-in hulls named by a short text spec, as a request or the command line gives them:
//
//   NAME[:KEY=VALUE[,KEY=VALUE]...]        e.g. "wigley:model=III,panels=3200"
//
// Names and keys are case-insensitive; whitespace around the name, keys, values and separators
// is ignored; every key is optional, may appear once, and takes the default below. Lengths are
// metres; `panels` is the target panel count of the full (both halves) wetted hull.
//
// | NAME       | hull (generator)                         | KEYS and defaults                    |
// |------------|------------------------------------------|--------------------------------------|
// | hemisphere | floating hemisphere (MakeHemisphere)     | radius = 1, panels = 600             |
// | cylinder   | vertical cylinder (MakeVerticalCylinder) | radius = 1, draft = 1, panels = 600  |
// | box        | box barge (MakeBoxBarge)                 | length = 10, beam = 4, draft = 2,    |
// |            |                                          | panels = 600                         |
// | wigley     | Wigley hull (MakeWigley)                 | model = III (or I, II, IV, classic), |
// |            |                                          | length = the model's (3),            |
// |            |                                          | panels = 800, freeboard = 0.5 T      |
// | phf        | FAST 2009 parent hull (MakeFastMonohull) | panels = 800, freeboard = 2          |
// | axe        | FAST 2009 Axe Bow hull (same)            | panels = 800, freeboard = 2          |
//
// Note that "wigley" alone is Journee's Wigley III (CB 0.462), not the classic parabolic hull
// (model=classic, CB 0.444). As in WigleySpec, length=0 selects the model's length and a
// negative freeboard the default; the canonical spec shows the values they resolve to.
// Ranges are those of the generators, whose messages are passed on.

#include <optional>
#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "core/mesh/panel_mesh.h"

namespace seaway::mesh {

struct BuiltinHull {
  // As the generator returns it: the hull surface (up to the deck for wigley, phf and axe; the
  // wetted surface for hemisphere, cylinder and box), half mesh y >= 0, normals into the fluid.
  PanelMesh surface;
  // Lower-case name and every key with its (resolved) value, keys in alphabetical order,
  // numbers as %.17g, integers as %d, e.g. "wigley:freeboard=0.09375,length=3,model=III,
  // panels=800". Equal hulls have equal canonical specs; it parses back to the same hull.
  std::string canonical_spec;
  // The lower-case NAME ("wigley", "phf", ...).
  std::string kind;
  // phf and axe: the published GM_T (m), which fixes the default KG; empty for the others.
  std::optional<double> target_gm_t_m;
};

// Parses `spec` and builds the hull. Errors (InvalidArgument, the message quoting the spec):
// empty spec; unknown hull 'foo' (allowed: ...); missing '=' in an item; empty key or item;
// unknown key 'radus' for hemisphere (allowed: panels, radius); duplicate key; missing value;
// bad number 'abc' for key 'radius'; unknown Wigley model; and the generator's own range
// errors (e.g. "radius = -1 m: must be finite and in (0, 1e5]").
absl::StatusOr<BuiltinHull> MakeBuiltinHull(std::string_view spec);

}  // namespace seaway::mesh
