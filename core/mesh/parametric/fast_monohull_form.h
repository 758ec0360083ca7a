#pragma once
// The parametric form behind MakeFastMonohull (fast_monohull.h): a fast transom monohull given
// by smooth longitudinal distributions of section parameters, and its structured panel mesh.
// docs/hulls.md describes the form, the section family and the fit to Table 1.
//
// Frame: as fast_monohull.h (metres; x forward, origin on the calm waterplane at midships of
// the waterline, y to port, z up). Stations are addressed by xi = (x + L/2) / L in [0, 1]:
// xi = 0 is the transom, xi = 1 the stem's waterline end. The aft body xi <= xi_a is shared by
// the two hulls; each fore body xi >= xi_a is its own (eta = (xi - xi_a) / (1 - xi_a)).
//
// Section (one half, y >= 0), from the keel K = (0, -T) to the waterline W = (b, 0), shaped by
// a "virtual chine" C = (k b, -(1 - r) T): r is the chine-height ratio (C's height above the
// keel over T) and k the chine-breadth ratio (C's half-breadth over b). The side line C-W has
// the flare phi (from the vertical, outward positive), so k = 1 - (1 - r) T tan(phi) / b (kept
// >= kMinChineBreadthRatio: a deep, narrow section cannot carry much flare); the bottom line
// K-C sets the deadrise, tan(beta) = r T / (k b). Between K and W runs a quarter
// superellipse |a|^p + |c|^p = 1 in the affine frame of Q = K + W - C, P = Q + a (K - Q) +
// c (W - Q): p = 1 is the straight chord K-W (a plain V), p > 1 bulges towards C (round bilge;
// tangent to both lines; p -> infinity is a hard chine at C), p < 1 is hollow (concave, towards
// Q). Above the waterline the side continues along the side line, y = b + z tan(phi): smooth
// for p > 1, a knuckle (a hard chine at the waterline) for p <= 1.

#include <Eigen/Core>
#include <vector>

#include "absl/status/statusor.h"
#include "core/mesh/panel_mesh.h"

namespace seaway::mesh {

// The shared aft body, xi in [0, xi_a], u = xi / xi_a. Lengths in metres, ratios as in the
// file comment.
struct AftBodyForm {
  double length_wl_m;                 // L, waterline length (transom to stem)
  double half_beam_max_m;             // B_wl / 2, reached at xi_a with zero slope
  double aft_body_end_xi;             // xi_a, where the fore bodies start
  double transom_half_beam_m;         // b = B/2 - (B/2 - b_0) (1 - u)^2
  double join_keel_depth_m;           // T_j, keel depth at xi_a
  double transom_keel_rise_m;         // d >= 0: straight keel T = T_j - d (1 - u), deepening
                                      // forward from T_0 = T_j - d at the transom
  double transom_chine_height_ratio;  // r = r_a - (r_a - r_0) (1 - u)^2
  double chine_height_ratio;          // r_a at xi_a
  double flare_deg;                   // phi, constant over the aft body
  double transom_section_exponent;    // p = p_a - (p_a - p_0) (1 - u)^2
  double section_exponent;            // p_a at xi_a
};

enum class StemKind {
  kRaked,     // the keel deepens on to keel_depth_max_m at eta_m (a cubic from the aft keel's
              // depth and slope at xi_a to zero slope at eta_m),
              // then rises to the waterline at the stem, T = T_max (1 - e^q), e = (eta - eta_m) /
              // (1 - eta_m); above water the stem rakes forward (a shear of the topside
              // stations, fading aft as eta^2)
  kVertical,  // the keel deepens on to keel_depth_max_m at the stem, T = T_j + s eta + (T_max -
              // T_j - s) eta^q (s: the aft keel's slope); the stem is vertical up to the deck
};

// One hull's fore body, xi in [xi_a, 1], eta = (xi - xi_a) / (1 - xi_a). Every distribution
// joins the aft body with its value and slope at xi_a (the surface is C1 across the join).
struct ForeBodyForm {
  StemKind stem = StemKind::kRaked;
  double waterline_parallel_eta;  // eta_b: b = B/2 for eta <= eta_b (parallel middle body)
  double waterline_exponent;      // m: b = (B/2) (1 - e^m)^s, e = (eta - eta_b) / (1 - eta_b);
                                  // larger = fuller shoulder
  double waterline_hollowness;    // s: 1 = convex entrance, > 1 hollow near the stem
  double keel_depth_max_m;        // T_max, the maximum draft (see StemKind)
  double max_draft_eta;           // eta_m (kRaked only)
  double keel_exponent;           // q (see StemKind)
  double bow_chine_height_ratio;  // r = r_a + (r_bow - r_a) eta^2
  double bow_flare_deg;           // kRaked: tan phi = (1 - eta^8)(tan phi_a + (tan phi_bow -
                                  // tan phi_a) eta^2), flare that dies out at the stem so that
                                  // the stem stays closed above water; kVertical: tan phi =
                                  // tan phi_a (1 - eta^2), wall-sided forward (phi_bow unused)
  double bow_section_exponent;    // p = p_a + (p_bow - p_a) eta^2
};

struct FastMonohullForm {
  AftBodyForm aft;
  ForeBodyForm fore;
};

// The section parameters at one station. Metres and radians.
struct HullSection {
  double x_m = 0.0;                    // station, mesh frame
  double keel_depth_m = 0.0;           // T >= 0, keel at z = -T
  double half_beam_m = 0.0;            // b >= 0, waterline half-beam
  double chine_height_ratio = 0.5;     // r in [0, 1)
  double tan_flare = 0.0;              // tan(phi) >= 0, side slope from the vertical
  double section_exponent = 1.0;       // p > 0
  double rake_dx_dz = 0.0;             // above water the station moves forward by rake_dx_dz * z
  double chine_breadth_ratio() const;  // k (see the file comment); 1 for a section of zero beam
  double tan_deadrise() const;         // r T / (k b); 0 for a section of zero beam
};

HullSection SectionAt(const FastMonohullForm& form, double xi);

// n + 1 points (y, z), metres, evenly spaced in girth along the underwater section from the
// keel (first, exactly (0, -T)) to the waterline (last, exactly (b, 0)). A section with
// T = 0 and b = 0 (a raked stem's end) is n + 1 copies of (0, 0). Errors if the parameters
// are out of range (T < 0, b < 0, r outside [0, 1), tan(phi) < 0, p <= 0, b > 0 = T).
absl::StatusOr<std::vector<Eigen::Vector2d>> SectionPoints(const HullSection& section, int n);

// Panel counts of the half mesh for a full-wetted-hull target of `panels`. They depend on
// `panels` only, so that two hulls with the same aft body share its vertices.
struct FastMonohullGrid {
  int aft_stations = 0;       // intervals over [0, xi_a]
  int fore_stations = 0;      // intervals over [xi_a, 1]
  int girth = 0;              // intervals keel -> waterline
  double panel_size_m = 0.0;  // nominal panel side h, metres (also above water, on the transom)
};
FastMonohullGrid GridFor(int panels, const AftBodyForm& aft);

// The structured mesh of `form` from the keel to z = freeboard_m (half y >= 0, symmetric about
// y = 0, normals into the fluid): the shell (PanelTag::kHull) and the flat transom face at
// x = -L/2 (PanelTag::kTransom), with the shell-transom edge from the keel to the deck
// recorded as the transom edge. z = 0 is a row boundary. Inputs are not range-checked here
// (MakeFastMonohull validates them); errors only for a form that admits no section.
absl::StatusOr<PanelMesh> MeshFastMonohullForm(const FastMonohullForm& form,
                                               const FastMonohullGrid& grid, double freeboard_m);

}  // namespace seaway::mesh
