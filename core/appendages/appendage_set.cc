#include "core/appendages/appendage_set.h"

#include <cmath>
#include <set>

#include "absl/strings/str_format.h"
#include "core/analysis/channel_name.h"

namespace seaway::appendages {
namespace {

constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;

}  // namespace

absl::Status AppendageSet::Validate() const {
  if (static_cast<int>(items.size() + foils.size()) > kMaxAppendages) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "appendages: %d given, at most %d allowed", items.size() + foils.size(), kMaxAppendages));
  }
  // Names: channel names (runs), unique over the items and the foils.
  std::set<std::string> names;
  auto check_name = [&names](const char* kind, std::size_t i, const std::string& name) {
    if (!analysis::IsValidChannelName(name)) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "%s %d: name \"%s\" must be 1-32 characters of [A-Za-z0-9_]", kind, i + 1, name));
    }
    if (!names.insert(name).second) {
      return absl::InvalidArgumentError(absl::StrFormat("%s %d: name \"%s\" is used twice", kind, i + 1, name));
    }
    return absl::OkStatus();
  };
  for (std::size_t i = 0; i < foils.size(); ++i) {
    const Hydrofoil& f = foils[i];
    if (absl::Status s = check_name("hydrofoil", i, f.name); !s.ok()) return s;
    const std::string owner = absl::StrFormat("hydrofoil %s", f.name);
    if (absl::Status s = ValidateHydrofoil(owner.c_str(), f.geometry); !s.ok()) return s;
  }
  int foil_panels = 0;
  for (const Hydrofoil& f : foils) foil_panels += HydrofoilPanelCount(f.geometry);
  if (foil_panels > kMaxHydrofoilPanels) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "hydrofoils: %d panels in all (full hull), at most %d allowed (fewer chordwise_panels or "
        "spanwise_panels)", foil_panels, kMaxHydrofoilPanels));
  }
  if (items.empty()) return absl::OkStatus();
  if (!(transom.beam_m > 0.0) || !std::isfinite(transom.beam_m) || !std::isfinite(transom.x_m) ||
      !std::isfinite(transom.z_m)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "appendages: the hull has no transom to mount them on (beam at the transom %g m)",
        transom.beam_m));
  }
  for (std::size_t i = 0; i < items.size(); ++i) {
    const Appendage& a = items[i];
    if (absl::Status s = check_name("appendage", i, a.name); !s.ok()) return s;
    const std::string owner = absl::StrFormat("appendage %s", a.name);
    absl::Status s = a.kind == AppendageKind::kTrimFlap
                         ? ValidateTrimFlap(owner.c_str(), a.flap, transom.beam_m)
                         : ValidateInterceptor(owner.c_str(), a.interceptor, transom.beam_m);
    if (!s.ok()) return s;
  }
  return absl::OkStatus();
}

absl::Status CheckHydrofoilClearsTransomHollow(const Hydrofoil& foil, const TransomReference& transom) {
  absl::StatusOr<std::vector<lifting::RectangularFoil>> placed =
      PlaceHydrofoil(foil, mesh::Attitude{}, /*symmetric_half=*/false);
  if (!placed.ok()) return placed.status();
  for (const lifting::RectangularFoil& wing : *placed) {
    for (const Eigen::Vector3d& p : wing.surface.body.vertices()) {
      if (p.x() < transom.x_m && std::abs(p.y()) < 0.5 * transom.beam_m && p.z() > transom.z_m) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "hydrofoil %s: the point (%.4g, %.4g, %.4g) m lies behind the transom and above its "
            "edge (x < %.4g m, z > %.4g m), in the dry hollow of the transom model; place the foil "
            "below the edge or ahead of the transom, or register the hull with --transom-model off",
            foil.name, p.x(), p.y(), p.z(), transom.x_m, transom.z_m));
      }
    }
  }
  return absl::OkStatus();
}

double QuasiSteadyDeflectionChangeDeg(double relative_vertical_velocity_m_s, double speed_m_s) {
  return -kDegPerRad * relative_vertical_velocity_m_s / speed_m_s;
}

std::vector<AppendageLoad> AppendageLoads(const AppendageSet& set, const AppendageFlow& flow,
                                          const mesh::Attitude& attitude,
                                          const std::vector<double>& extra_deflection_deg) {
  FlapFlow f;
  f.speed_m_s = flow.speed_m_s;
  f.density_kg_m3 = flow.density_kg_m3;
  f.gravity_m_s2 = flow.gravity_m_s2;
  f.trim_bow_up_deg = -attitude.trim_rad * kDegPerRad;
  f.beam_m = set.transom.beam_m;
  f.wetted_length_m = set.transom.waterline_length_m;
  const Eigen::Matrix3d rotation = mesh::BodyToEarthRotation(attitude);
  std::vector<AppendageLoad> loads;
  loads.reserve(set.items.size());
  for (std::size_t i = 0; i < set.items.size(); ++i) {
    const Appendage& a = set.items[i];
    TrimFlapGeometry flap = a.kind == AppendageKind::kTrimFlap ? a.flap : EquivalentFlap(a.interceptor);
    if (a.kind == AppendageKind::kTrimFlap && !extra_deflection_deg.empty()) {
      flap.deflection_deg += extra_deflection_deg[i];
    }
    const FlapLoad l = SavitskyBrownFlapLoad(flap, f);
    AppendageLoad out;
    out.name = a.name;
    out.deflection_deg = flap.deflection_deg;
    out.lift_n = l.lift_n;
    out.drag_n = l.drag_n;
    out.point_m = Eigen::Vector3d(set.transom.x_m + l.lever_m, 0.0, set.transom.z_m);
    out.surge_force_n = -l.drag_n;
    out.heave_force_n = l.lift_n;
    // Arm from the body origin in earth axes; M_y = z F_x - x F_z (positive bow down).
    const Eigen::Vector3d arm = rotation * out.point_m;
    out.pitch_moment_nm = arm.z() * out.surge_force_n - arm.x() * out.heave_force_n;
    out.warnings = l.warnings;
    if (a.kind == AppendageKind::kInterceptor) {
      out.warnings.push_back(
          "interceptor: force of the equivalent flap (equivalence fitted at one speed, "
          "F_nabla 2.49; no published interceptor drag model)");
    }
    loads.push_back(std::move(out));
  }
  return loads;
}

Eigen::Vector3d TotalAppendageLoad(const std::vector<AppendageLoad>& loads) {
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  for (const AppendageLoad& l : loads) t += Eigen::Vector3d(l.surge_force_n, l.heave_force_n, l.pitch_moment_nm);
  return t;
}

}  // namespace seaway::appendages
