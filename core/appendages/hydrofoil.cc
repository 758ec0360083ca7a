#include "core/appendages/hydrofoil.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_format.h"

namespace seaway::appendages {
namespace {

constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;

absl::Status Bad(const char* owner, const char* field, double value, const char* range) {
  return absl::InvalidArgumentError(
      absl::StrFormat("%s: %s = %g is outside %s", owner, field, value, range));
}

}  // namespace

absl::Status ValidateHydrofoil(const char* owner, const HydrofoilGeometry& f) {
  if (!(f.span_m > 0.0 && f.span_m <= 100.0)) return Bad(owner, "span_m", f.span_m, "(0, 100] m");
  if (!(f.chord_m > 0.0 && f.chord_m <= 20.0)) return Bad(owner, "chord_m", f.chord_m, "(0, 20] m");
  const double aspect = f.span_m / f.chord_m;
  if (!(aspect >= 0.5 && aspect <= 30.0)) {
    return Bad(owner, "span_m / chord_m", aspect, "[0.5, 30] (the aspect ratio of the panelled wing)");
  }
  if (!(f.thickness_ratio >= 0.02 && f.thickness_ratio <= 0.3)) {
    return Bad(owner, "thickness_ratio", f.thickness_ratio, "[0.02, 0.3]");
  }
  if (!std::isfinite(f.x_m)) return Bad(owner, "x_m", f.x_m, "the finite numbers");
  if (!(f.y_m == 0.0 || (f.y_m > 0.5 * f.span_m && f.y_m <= 100.0))) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "%s: y_m = %g must be 0 (a centreline foil) or in (span_m / 2, 100] = (%g, 100] m (a fin "
        "pair that does not reach the centreline)", owner, f.y_m, 0.5 * f.span_m));
  }
  if (!(f.z_m <= -0.5 * f.chord_m && f.z_m >= -1000.0)) {
    return Bad(owner, "z_m", f.z_m, "[-1000, -chord_m / 2] m (submerged by at least half a chord)");
  }
  if (!(std::abs(f.setting_deg) <= 15.0)) return Bad(owner, "setting_deg", f.setting_deg, "[-15, 15] deg");
  if (f.chordwise_panels < 4 || f.chordwise_panels > 40) {
    return Bad(owner, "chordwise_panels", f.chordwise_panels, "[4, 40]");
  }
  if (f.spanwise_panels < 2 || f.spanwise_panels > 40) {
    return Bad(owner, "spanwise_panels", f.spanwise_panels, "[2, 40]");
  }
  return absl::OkStatus();
}

int HydrofoilPanelCount(const HydrofoilGeometry& g) {
  // Upper and lower sides of n_c x 2 n_s panels plus two tip caps of n_c, per wing.
  const int wing = 2 * g.chordwise_panels * 2 * g.spanwise_panels + 2 * g.chordwise_panels;
  return g.y_m > 0.0 ? 2 * wing : wing;
}

absl::StatusOr<std::vector<lifting::RectangularFoil>> PlaceHydrofoil(const Hydrofoil& foil,
                                                                    const mesh::Attitude& attitude,
                                                                    bool symmetric_half) {
  const std::string owner = absl::StrFormat("hydrofoil %s", foil.name);
  const HydrofoilGeometry& g = foil.geometry;
  if (absl::Status s = ValidateHydrofoil(owner.c_str(), g); !s.ok()) return s;
  if (symmetric_half && attitude.heel_rad != 0.0) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "%s: heel %g rad on a y-symmetric half hull (a heeled foil has no mirror image)", owner,
        attitude.heel_rad));
  }
  lifting::RectangularFoilOptions o;
  o.chord_m = g.chord_m;
  o.aspect_ratio = g.span_m / g.chord_m;
  o.thickness_ratio = g.thickness_ratio;
  o.angle_of_attack_rad = g.setting_deg * kRadPerDeg;
  o.submergence_m = 0.0;  // quarter chord at the origin, moved below
  o.chordwise_panels = g.chordwise_panels;
  o.spanwise_panels = g.spanwise_panels;
  const bool centreline = g.y_m == 0.0;
  o.half_span = centreline && symmetric_half;
  absl::StatusOr<lifting::RectangularFoil> wing = lifting::MakeRectangularFoil(o);
  if (!wing.ok()) return wing.status();
  const Eigen::Matrix3d rotation = mesh::BodyToEarthRotation(attitude);
  std::vector<double> offsets;
  if (centreline) {
    offsets = {0.0};
  } else if (symmetric_half) {
    offsets = {g.y_m};
  } else {
    offsets = {g.y_m, -g.y_m};
  }
  std::vector<lifting::RectangularFoil> out;
  for (const double y : offsets) {
    lifting::RectangularFoil placed = *wing;
    const Eigen::Vector3d position(g.x_m, y, g.z_m);
    // p_earth = R (p_wing + position) + (0, 0, heave): a rigid motion of the wing's mesh.
    const Eigen::Vector3d translation = rotation * position + Eigen::Vector3d(0.0, 0.0, attitude.heave_m);
    placed.surface.body = wing->surface.body.Transformed(rotation, translation, wing->surface.body.symmetry());
    for (lifting::TrailingEdgeStrip& s : placed.surface.strips) {
      for (Eigen::Vector3d& e : s.edge) e = rotation * e + translation;
    }
    for (const Eigen::Vector3d& v : placed.surface.body.vertices()) {
      if (v.z() > 0.0) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "%s: at heave %.4g m, trim %.4g deg its surface reaches z = %.4g m above the calm "
            "waterplane (foils must stay submerged; place it deeper, z_m)", owner, attitude.heave_m,
            attitude.trim_rad * 180.0 / 3.14159265358979323846, v.z()));
      }
    }
    out.push_back(std::move(placed));
  }
  return out;
}

absl::StatusOr<PlacedHydrofoils> PlaceHydrofoils(const std::vector<Hydrofoil>& foils,
                                                const mesh::Attitude& attitude, bool symmetric_half) {
  PlacedHydrofoils out;
  for (std::size_t i = 0; i < foils.size(); ++i) {
    absl::StatusOr<std::vector<lifting::RectangularFoil>> placed = PlaceHydrofoil(foils[i], attitude, symmetric_half);
    if (!placed.ok()) return placed.status();
    for (lifting::RectangularFoil& w : *placed) {
      out.wings.push_back(std::move(w));
      out.owner.push_back(static_cast<int>(i));
    }
  }
  return out;
}

namespace {

// Whether the vertical ray from p downward crosses triangle (a, b, c) strictly below p. The ray
// is nudged off vertices and edges by a fixed tiny offset in x and y (relative to `scale`), so
// that a ray through an edge counts once.
bool RayDownCrosses(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                    const Eigen::Vector3d& c, double scale) {
  const double px = p.x() + 1.234567e-7 * scale, py = p.y() + 7.654321e-8 * scale;
  const double d = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
  if (d == 0.0) return false;  // a vertical triangle: the ray runs along it
  const double u = ((b.x() - px) * (c.y() - py) - (c.x() - px) * (b.y() - py)) / d;
  const double v = ((c.x() - px) * (a.y() - py) - (a.x() - px) * (c.y() - py)) / d;
  const double w = 1.0 - u - v;
  if (u < 0.0 || v < 0.0 || w < 0.0) return false;
  const double z = u * a.z() + v * b.z() + w * c.z();
  return z < p.z();
}

}  // namespace

absl::Status CheckHydrofoilClearsHull(const Hydrofoil& foil, const mesh::PanelMesh& hull_surface) {
  absl::StatusOr<std::vector<lifting::RectangularFoil>> placed =
      PlaceHydrofoil(foil, mesh::Attitude{}, /*symmetric_half=*/false);
  if (!placed.ok()) return placed.status();
  const mesh::PanelMesh hull = hull_surface.symmetry().about_y0 || hull_surface.symmetry().about_x0
                                   ? hull_surface.Mirrored()
                                   : hull_surface;
  const double scale = std::max(1.0, hull.LengthX());
  for (const lifting::RectangularFoil& wing : *placed) {
    for (const Eigen::Vector3d& p : wing.surface.body.vertices()) {
      int crossings = 0;
      for (int k = 0; k < hull.panel_count(); ++k) {
        const mesh::Panel& panel = hull.panels()[static_cast<std::size_t>(k)];
        const Eigen::Vector3d& a = hull.Corner(k, 0);
        crossings += RayDownCrosses(p, a, hull.Corner(k, 1), hull.Corner(k, 2), scale);
        if (!panel.is_triangle()) crossings += RayDownCrosses(p, a, hull.Corner(k, 2), hull.Corner(k, 3), scale);
      }
      if (crossings % 2 == 1) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "hydrofoil %s: the point (%.4g, %.4g, %.4g) m of its surface lies inside the hull; "
            "move the foil clear of the hull (x_m, y_m, z_m)", foil.name, p.x(), p.y(), p.z()));
      }
    }
  }
  return absl::OkStatus();
}

}  // namespace seaway::appendages
