#pragma once
// The Wigley hull family of Journee (1992), models I-IV, and the classic parabolic Wigley hull.
//
// Hull surface (Journee 1992, TU Delft report 0909), half-breadth y >= 0 at (x, z):
//   eta = 2y/B = (1 - zeta^2)(1 - xi^2)(1 + a2 xi^2 + a4 xi^4)
//                + alpha zeta^2 (1 - zeta^8)(1 - xi^2)^4,
//   xi = 2x/L in [-1, 1] (x from midship, forward), zeta = z/T in [-1, 0] (keel .. waterline).
// Stem (xi = +1), stern (xi = -1) and keel (zeta = -1) lie in the centreplane y = 0.
//
// | model   | L (m) | B (m) | T (m)  | a2  | a4 | alpha | CB     |
// |---------|-------|-------|--------|-----|----|-------|--------|
// | I       | 3.0   | 0.3   | 0.1875 | 0.2 | 0  | 1     | 0.5607 |
// | II      | 3.0   | 0.6   | 0.1875 | 0.2 | 0  | 1     | 0.5607 |
// | III     | 3.0   | 0.3   | 0.1875 | 0.2 | 0  | 0     | 0.4622 |
// | IV      | 3.0   | 0.6   | 0.1875 | 0.2 | 0  | 0     | 0.4622 |
// | classic | 3.0   | 0.3   | 0.1875 | 0   | 0  | 0     | 0.4444 |
//
// "classic" is the parabolic Wigley hull of the ITTC and of Insel (1990), y = (B/2)(1 - xi^2)
// (1 - zeta^2), with the ITTC proportions L/B = 10, B/T = 1.6. Its default length is 3 m, the
// length of Journee's models, so that classic and III differ only in a2; Insel's model C2
// (L = 1.8 m, B = 0.18 m, T = 0.1125 m) is {kClassic, length_m = 1.8}. Do not confuse the
// classic hull (CB 0.444) with Journee's Wigley III (CB 0.462).
//
// Frame: ship axes, metres; x forward from midship, y to port, z up, z = 0 the calm waterplane.

#include <string_view>

#include "absl/status/statusor.h"
#include "core/mesh/panel_mesh.h"

namespace seaway::mesh {

enum class WigleyModel { kI, kII, kIII, kIV, kClassic };

// "I", "II", "III", "IV" or "classic".
std::string_view WigleyModelName(WigleyModel model);
// Inverse of WigleyModelName, case-insensitive ("iii", "Classic"); error names the allowed set.
absl::StatusOr<WigleyModel> ParseWigleyModel(std::string_view name);

// Shape coefficients of the formula above (dimensionless).
struct WigleyCoefficients {
  double a2 = 0.0;
  double a4 = 0.0;
  double alpha = 0.0;
};

// Main dimensions and shape of one hull.
struct WigleyHullForm {
  double length_m = 0.0;  // L, waterline length
  double beam_m = 0.0;    // B, waterline beam at midship
  double draft_m = 0.0;   // T
  WigleyCoefficients coefficients;
};

// The model as published (table above).
WigleyHullForm WigleyModelForm(WigleyModel model);

struct WigleySpec {
  WigleyModel model = WigleyModel::kIII;
  // 0 = the model's own length; otherwise B and T are scaled by length_m / L. (0, 1e5] m.
  double length_m = 0.0;
  // Target panel count of the full (both halves) WETTED hull, [8, 200000]; the stored half
  // mesh holds about half of it, plus the rows above the waterline.
  int panels = 800;
  // Height of the surface above the waterline, metres. Any finite negative value selects the
  // default 0.5 T (of the scaled hull); 0 gives the wetted hull only; at most L.
  double freeboard_m = -1.0;
};

// Validates `spec` and returns it with length_m and freeboard_m resolved to their values
// (never the 0 / negative "default" markers). Errors name the field and its allowed range.
absl::StatusOr<WigleySpec> ResolveWigleySpec(const WigleySpec& spec);

// The (scaled) hull form of a spec; validates as ResolveWigleySpec.
absl::StatusOr<WigleyHullForm> WigleyFormOf(const WigleySpec& spec);

// Half-breadth y(x, z) >= 0 of the formula, metres. Below the waterline (-T <= z <= 0) the
// formula; above it the wall-sided continuation y(x, 0). Zero for |x| > L/2 or z < -T.
double WigleyHalfBreadth(const WigleyHullForm& form, double x_m, double z_m);

// Particulars of the hull formula below z = 0, by exact integration of its polynomials (no
// mesh involved). Frame as above; the waterplane moments are about the centreline (y = 0) and
// midship (x = 0) axes.
struct WigleyParticulars {
  double volume_m3 = 0.0;
  double block_coefficient = 0.0;       // CB = V / (L B T)
  double midship_coefficient = 0.0;     // CM = A_M / (B T)
  double prismatic_coefficient = 0.0;   // CP = CB / CM
  double waterplane_coefficient = 0.0;  // CW = Awp / (L B)
  double midship_area_m2 = 0.0;         // A_M, the full section at x = 0
  double waterplane_area_m2 = 0.0;      // Awp
  double lcb_m = 0.0;                   // x of the centre of buoyancy (0: fore-aft symmetric)
  double vcb_m = 0.0;                   // z of the centre of buoyancy (negative)
  double kb_m = 0.0;                    // VCB above the keel, = vcb_m + T
  double lcf_m = 0.0;                   // x of the waterplane centroid (0)
  double waterplane_y2_m4 = 0.0;        // int y^2 dA = I_T (the waterplane is y-symmetric)
  double waterplane_x2_m4 = 0.0;        // int x^2 dA about midship
  double waterplane_il_m4 = 0.0;        // I_L about the transverse axis through the centroid
  double bm_t_m = 0.0;                  // I_T / V
  double bm_l_m = 0.0;                  // I_L / V
};

WigleyParticulars ComputeWigleyParticulars(const WigleyHullForm& form);

// The hull surface from the keel up to z = +freeboard as a structured half mesh (y >= 0,
// MeshSymmetry{false, true}), normals into the fluid. Columns run along x from stern to stem,
// cosine-blended towards both ends; rows run down in z, z = 0 is a row boundary (so clipping at
// the design attitude, or keeping the panels with all corners at z <= 0, gives exactly the
// wetted hull, closed by the centreplane image and the waterplane), cosine-blended towards the
// waterline and the keel. Above z = 0 the sides are vertical (wall-sided, y = y(x, 0)). The
// stem, keel and stern are lines of the centreplane; their panels stay quadrilaterals with
// corners on y = 0. On average over the wetted hull a panel is 3 times as long (along x) as it
// is high (along the girth); the rows above the waterline have the mean wetted panel height.
// The column count is even, so midship (x = 0) is a column boundary, and the quads of the
// forward half are split along the mirror images of the aft diagonals: the mesh and its
// triangulation are fore-aft symmetric to round-off.
absl::StatusOr<PanelMesh> MakeWigley(const WigleySpec& spec);

}  // namespace seaway::mesh
