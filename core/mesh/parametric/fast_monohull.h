#pragma once
// The two fast transom monohulls of de Jong & van Walree (FAST 2009), Table 1 (full scale):
// "PHF" (Enlarged Ship Concept, parent hull form) and "AXE" (Axe Bow Concept). Both have the
// same aft body and a flat vertical transom whose lower edge is known to the mesh (tagged
// PanelTag::kTransom panels and PanelMesh::transom_edge(): the shell-transom edge from the keel
// up to the deck, of which clipping keeps the wetted part).
//
// The paper gives particulars, not offsets; these are parametric forms fitted so that every
// listed particular is met within 2% (see docs/hulls.md for the form and the fit).
//
// Frame: x forward, origin on the calm waterplane at midships of the waterline length
// (the transom's waterline at x = -L_wl / 2), y to port, z up. The mesh covers the hull surface
// from the keel up to z = +freeboard_m (z = 0 is a row boundary, so clipping at the design
// attitude returns exactly the wetted panels); it is the half y >= 0, symmetric about y = 0.

#include "absl/status/statusor.h"
#include "core/mesh/panel_mesh.h"
#include "core/mesh/parametric/fast_monohull_form.h"

namespace seaway::mesh {

enum class FastMonohullKind { kPhf, kAxe };

// The published particulars of Table 1 (full scale).
struct FastMonohullParticulars {
  double length_wl_m;
  double beam_wl_m;
  double max_draft_m;
  double volume_m3;
  double wetted_area_m2;  // fitted to the wetted mesh area, transom face included
  double lcb_from_transom_m;
  double gm_t_m;  // fixes the default KG
};

FastMonohullParticulars PublishedParticulars(FastMonohullKind kind);

struct FastMonohullSpec {
  FastMonohullKind kind = FastMonohullKind::kPhf;
  int panels = 800;          // target panel count of the full wetted hull, [8, 200000]
  double freeboard_m = 2.0;  // height of the surface above the waterline, (0, 20]
};

// The full hull surface of `spec.kind` (see the file comment). Errors: panels outside
// [8, 200000], freeboard_m outside (0, 20] (InvalidArgument, naming the field and range).
absl::StatusOr<PanelMesh> MakeFastMonohull(const FastMonohullSpec& spec);

// The parametric form of `kind` with its parameters fitted to Table 1 (fast_monohull_form.h).
FastMonohullForm FittedFastMonohullForm(FastMonohullKind kind);

}  // namespace seaway::mesh
