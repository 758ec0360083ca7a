#pragma once
// The appendages of a hull: the transom appendages (trim flaps and interceptors) and their
// loads on it, the semi-empirical models of trim_flap.h and interceptor.h placed at the hull's
// transom; and the panelled hydrofoils (hydrofoil.h), whose loads come from the flow solution.
//
// Frame: the hull's body frame (x forward, y to port, z up, origin on the calm waterplane).
// A flap is hinged and an interceptor mounted at the transom edge, at (transom.x_m, 0,
// transom.z_m), symmetric about y = 0. Each load acts at the formula's centre of pressure,
// lever_m forward of the transom on the edge's height, as a vertical lift (up) and a
// horizontal drag (aft) in earth axes. Moments are about the body origin (at heave above the
// calm waterplane), positive bow down, as the calm-water iteration and the runs take them.
//
// In waves (runs), a flap's angle of attack changes with the vertical velocity w of its centre
// of pressure relative to the water at speed U (quasi-steady: delta + (180/pi) (-w / U)), so
// the flap damps heave and pitch; an interceptor's lift is taken at its calm-water value (no
// published model gives its change with the angle of attack). Drag and lift above are the
// total forces; a run subtracts the steady (mean-attitude) part, as it does for the hull.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "absl/status/status.h"
#include "core/appendages/hydrofoil.h"
#include "core/appendages/interceptor.h"
#include "core/appendages/trim_flap.h"
#include "core/mesh/attitude.h"

namespace seaway::appendages {

// Where the transom appendages sit, from the hull (body frame).
struct TransomReference {
  double x_m = 0.0;                 // x of the transom edge
  double z_m = 0.0;                 // z of the transom edge (<= 0: below the waterline)
  double beam_m = 0.0;              // b of the formulas: the beam at the transom, > 0
  double waterline_length_m = 0.0;  // the validity check of the flap chord
};

enum class AppendageKind { kTrimFlap, kInterceptor };

struct Appendage {
  std::string name;  // [A-Za-z0-9_]{1,32}, unique in the set (channel names use it)
  AppendageKind kind = AppendageKind::kTrimFlap;
  TrimFlapGeometry flap;            // kTrimFlap
  InterceptorGeometry interceptor;  // kInterceptor
};

// At most this many appendages on a hull.
inline constexpr int kMaxAppendages = 16;

struct AppendageSet {
  TransomReference transom;       // needed by the items only
  std::vector<Appendage> items;   // trim flaps and interceptors (the loads below)
  // Panelled hydrofoils (hydrofoil.h): not in the loads below; solved with the hull in its
  // source-doublet flow (calm water, radiation, diffraction). They share the items' names.
  std::vector<Hydrofoil> foils;
  bool empty() const { return items.empty() && foils.empty(); }
  // InvalidArgument naming "appendage <name>" / "hydrofoil <name>" (or its index) and the
  // field: bad names or duplicates (over items and foils), more than kMaxAppendages in all,
  // geometry out of range, items without a transom (beam <= 0).
  absl::Status Validate() const;
};

// The flow at the transom.
struct AppendageFlow {
  double speed_m_s = 0.0;
  double density_kg_m3 = 1025.0;
  double gravity_m_s2 = 9.81;
};

struct AppendageLoad {
  std::string name;
  double deflection_deg = 0.0;  // the flap's, or the interceptor's equivalent flap's
  double lift_n = 0.0;          // up
  double drag_n = 0.0;          // aft
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();  // centre of pressure, body frame
  double surge_force_n = 0.0;   // -drag
  double heave_force_n = 0.0;   // lift
  double pitch_moment_nm = 0.0;  // about the body origin, positive bow down
  std::vector<std::string> warnings;  // validity ranges left
};

// The loads at `attitude` (its trim is the running trim of the drag: tau = -trim, bow up).
// extra_deflection_deg: empty, or one change of deflection per item (waves; interceptors
// ignore it). Preconditions: a validated set.
std::vector<AppendageLoad> AppendageLoads(const AppendageSet& set, const AppendageFlow& flow,
                                          const mesh::Attitude& attitude,
                                          const std::vector<double>& extra_deflection_deg = {});

// With the transom model (a dry transom), the region behind the transom and above its edge, within
// its beam, is the dry hollow the flow leaves (lifting/transom_lifting_surface.h): a foil there
// would be solved as if wetted. InvalidArgument naming the foil and the point when a vertex of
// `foil` (placed at attitude zero) has x < transom.x_m, |y| < transom.beam_m / 2 and
// z > transom.z_m. Not checked: that the foil's wake, swept aft, clears the hull.
absl::Status CheckHydrofoilClearsTransomHollow(const Hydrofoil& foil, const TransomReference& transom);

// Sum of the loads: (surge N, heave N, pitch N m).
Eigen::Vector3d TotalAppendageLoad(const std::vector<AppendageLoad>& loads);

// The quasi-steady change of a flap's deflection (deg) for a vertical velocity w (m/s, up) of
// its centre of pressure relative to the water at speed U > 0: (180/pi) (-w / U).
double QuasiSteadyDeflectionChangeDeg(double relative_vertical_velocity_m_s, double speed_m_s);

}  // namespace seaway::appendages
