#include "core/mesh/parametric/fast_monohull_form.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <utility>

#include "absl/strings/str_format.h"
#include "core/mesh/mesh_builder.h"

namespace seaway::mesh {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegree = kPi / 180.0;

// Panel-count calibration, shared by both hulls (see GridFor): a nominal full wetted area, mean
// half-girth (keel to waterline) and transom area, metres, between the PHF's and the AXE's, and
// the transom face's panels per h^2 of its area (its fan of spokes is finer than h near the
// keel).
constexpr double kNominalWettedAreaM2 = 495.0;
constexpr double kNominalHalfGirthM = 4.7;
constexpr double kNominalTransomAreaM2 = 13.4;
constexpr double kTransomPanelsPerArea = 1.8;
// Station clustering: spacing at the transom and at the stem is (1 - kStationClustering) of
// the mean, at the aft/fore join 1 - k + k pi / 2 of it.
constexpr double kStationClustering = 0.4;
// Dense samples of the superellipse before the arc-length resampling of a section.
constexpr int kSectionSamples = 2048;
// Lower bound on the chine-breadth ratio k: where the flare asks for less, it is reduced.
constexpr double kMinChineBreadthRatio = 0.25;
// Cap on the above-water stem rake dx/dz of a raked stem (about 34 deg from the horizontal).
constexpr double kMaxStemRake = 1.5;

double Square(double v) { return v * v; }

// Maps u in [0, 1] to [0, 1], fine at u = 0 (aft segment: at the transom).
double ClusterStart(double u) {
  if (u <= 0.0) return 0.0;
  if (u >= 1.0) return 1.0;
  return (1.0 - kStationClustering) * u + kStationClustering * (1.0 - std::cos(0.5 * kPi * u));
}
// Maps u in [0, 1] to [0, 1], fine at u = 1 (fore segment: at the stem).
double ClusterEnd(double u) {
  if (u <= 0.0) return 0.0;
  if (u >= 1.0) return 1.0;
  return (1.0 - kStationClustering) * u + kStationClustering * std::sin(0.5 * kPi * u);
}

// Points from a to b, n + 1 of them (n >= 0), the ends exactly a and b.
std::vector<Eigen::Vector3d> Segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, int n) {
  std::vector<Eigen::Vector3d> out;
  if (n == 0) return {a};
  for (int k = 0; k <= n; ++k) out.push_back(a + (b - a) * (static_cast<double>(k) / n));
  out.front() = a;
  out.back() = b;
  return out;
}

// Adds a flat panel of the transom face with its normal turned aft (-x, into the fluid).
void AddTransomPanel(MeshBuilder& builder, std::vector<Eigen::Vector3d> c) {
  Eigen::Vector3d normal = c.size() == 3 ? Eigen::Vector3d((c[1] - c[0]).cross(c[2] - c[0]))
                                         : Eigen::Vector3d((c[2] - c[0]).cross(c[3] - c[1]));
  if (normal.x() > 0.0) std::reverse(c.begin(), c.end());
  if (c.size() == 3) {
    builder.AddTriangle(c[0], c[1], c[2], PanelTag::kTransom);
  } else {
    builder.AddQuad(c[0], c[1], c[2], c[3], PanelTag::kTransom);
  }
}

// Fills the strip between two polylines a and b that start on the centreline and end on the
// shell: quadrilaterals where their point counts agree, triangles to take up the difference.
void ZipStrip(MeshBuilder& builder, const std::vector<Eigen::Vector3d>& a,
              const std::vector<Eigen::Vector3d>& b) {
  const int na = static_cast<int>(a.size()) - 1, nb = static_cast<int>(b.size()) - 1;
  auto frac = [](int i, int n) { return n == 0 ? 1.0 : static_cast<double>(i) / n; };
  int i = 0, k = 0;
  while (i < na || k < nb) {
    const double quad = (i < na && k < nb) ? std::abs(frac(i + 1, na) - frac(k + 1, nb)) : 1e9;
    const double tri_a = i < na ? std::abs(frac(i + 1, na) - frac(k, nb)) : 1e9;
    const double tri_b = k < nb ? std::abs(frac(i, na) - frac(k + 1, nb)) : 1e9;
    if (quad <= tri_a + 1e-12 && quad <= tri_b + 1e-12) {
      AddTransomPanel(builder, {a[i], a[i + 1], b[k + 1], b[k]});
      ++i;
      ++k;
    } else if (tri_a <= tri_b) {
      AddTransomPanel(builder, {a[i], a[i + 1], b[k]});
      ++i;
    } else {
      AddTransomPanel(builder, {a[i], b[k + 1], b[k]});
      ++k;
    }
  }
}

}  // namespace

double HullSection::chine_breadth_ratio() const {
  if (!(half_beam_m > 0.0)) return 1.0;
  const double k = 1.0 - (1.0 - chine_height_ratio) * keel_depth_m * tan_flare / half_beam_m;
  return std::max(kMinChineBreadthRatio, k);
}

double HullSection::tan_deadrise() const {
  return half_beam_m > 0.0
             ? chine_height_ratio * keel_depth_m / (chine_breadth_ratio() * half_beam_m)
             : 0.0;
}

HullSection SectionAt(const FastMonohullForm& form, double xi) {
  const AftBodyForm& a = form.aft;
  const ForeBodyForm& f = form.fore;
  const double L = a.length_wl_m;
  const double xa = a.aft_body_end_xi;
  HullSection s;
  s.x_m = -0.5 * L + xi * L;
  if (xi <= xa) {
    const double u = xi / xa;
    const double w = Square(1.0 - u);  // 1 at the transom, 0 with zero slope at xi_a
    s.half_beam_m = a.half_beam_max_m - (a.half_beam_max_m - a.transom_half_beam_m) * w;
    s.keel_depth_m = a.join_keel_depth_m - a.transom_keel_rise_m * (1.0 - u);
    s.chine_height_ratio =
        a.chine_height_ratio - (a.chine_height_ratio - a.transom_chine_height_ratio) * w;
    s.tan_flare = std::tan(a.flare_deg * kDegree);
    s.section_exponent = a.section_exponent - (a.section_exponent - a.transom_section_exponent) * w;
    return s;
  }
  const double eta = std::min(1.0, (xi - xa) / (1.0 - xa));
  const double eta2 = eta * eta;
  const double entrance =
      std::max(0.0, (eta - f.waterline_parallel_eta) / (1.0 - f.waterline_parallel_eta));
  s.half_beam_m = a.half_beam_max_m *
                  std::pow(1.0 - std::pow(entrance, f.waterline_exponent), f.waterline_hollowness);
  s.chine_height_ratio =
      a.chine_height_ratio + (f.bow_chine_height_ratio - a.chine_height_ratio) * eta2;
  s.section_exponent = a.section_exponent + (f.bow_section_exponent - a.section_exponent) * eta2;
  // The aft keel's slope dT/deta at the join.
  const double Tj = a.join_keel_depth_m, Tm = f.keel_depth_max_m;
  const double slope = a.transom_keel_rise_m / xa * (1.0 - xa);
  const double tan_flare_a = std::tan(a.flare_deg * kDegree);
  if (f.stem == StemKind::kRaked) {
    const double em = f.max_draft_eta;
    if (eta <= em) {  // cubic Hermite from (0, T_j, slope) to (eta_m, T_max, 0)
      const double t = eta / em;
      s.keel_depth_m = (2 * t * t * t - 3 * t * t + 1) * Tj +
                       (t * t * t - 2 * t * t + t) * em * slope + (-2 * t * t * t + 3 * t * t) * Tm;
    } else {
      s.keel_depth_m = Tm * (1.0 - std::pow((eta - em) / (1.0 - em), f.keel_exponent));
    }
    const double tan_flare_bow = std::tan(f.bow_flare_deg * kDegree);
    s.tan_flare = (1.0 - std::pow(eta, 8.0)) * (tan_flare_a + (tan_flare_bow - tan_flare_a) * eta2);
    // Above water the stem continues the underwater stem line, whose slope at the waterline
    // is dx/dz = (1 - eta_m)(1 - xi_a) L / (q T_max), capped at kMaxStemRake.
    s.rake_dx_dz =
        eta2 * std::min(kMaxStemRake, (1.0 - em) * (1.0 - xa) * L / (f.keel_exponent * Tm));
  } else {
    s.keel_depth_m = Tj + slope * eta + (Tm - Tj - slope) * std::pow(eta, f.keel_exponent);
    s.tan_flare = tan_flare_a * (1.0 - eta2);
  }
  return s;
}

absl::StatusOr<std::vector<Eigen::Vector2d>> SectionPoints(const HullSection& section, int n) {
  const double T = section.keel_depth_m, b = section.half_beam_m;
  const double r = section.chine_height_ratio, p = section.section_exponent;
  if (!(T >= 0.0) || !(b >= 0.0) || !(r >= 0.0 && r < 1.0) || !(section.tan_flare >= 0.0) ||
      !(p > 0.0) || (b > 0.0 && T == 0.0)) {
    return absl::InternalError(absl::StrFormat(
        "fast monohull form: no section at x = %.4f m (T = %.4g m, b = %.4g m, r = %.4g, "
        "tan(flare) = %.4g, p = %.4g)",
        section.x_m, T, b, r, section.tan_flare, p));
  }
  const double k = section.chine_breadth_ratio();
  if (T == 0.0) return std::vector<Eigen::Vector2d>(n + 1, Eigen::Vector2d::Zero());
  const Eigen::Vector2d K(0.0, -T), W(b, 0.0), C(k * b, -(1.0 - r) * T);
  const Eigen::Vector2d Q = K + W - C;
  const double e = 2.0 / p;
  std::vector<Eigen::Vector2d> dense(kSectionSamples + 1);
  std::vector<double> length(kSectionSamples + 1, 0.0);
  for (int j = 0; j <= kSectionSamples; ++j) {
    const double theta = 0.5 * kPi * j / kSectionSamples;
    const double ca = std::pow(std::max(0.0, std::cos(theta)), e);
    const double cc = std::pow(std::max(0.0, std::sin(theta)), e);
    dense[j] = Q + ca * (K - Q) + cc * (W - Q);
    if (j > 0) length[j] = length[j - 1] + (dense[j] - dense[j - 1]).norm();
  }
  dense.front() = K;
  dense.back() = W;
  std::vector<Eigen::Vector2d> out(n + 1);
  out.front() = K;
  out.back() = W;
  int j = 0;
  for (int i = 1; i < n; ++i) {
    const double s = length.back() * i / n;
    while (j + 1 < kSectionSamples && length[j + 1] < s) ++j;
    const double span = length[j + 1] - length[j];
    const double t = span > 0.0 ? (s - length[j]) / span : 0.0;
    out[i] = dense[j] + t * (dense[j + 1] - dense[j]);
  }
  return out;
}

FastMonohullGrid GridFor(int panels, const AftBodyForm& aft) {
  FastMonohullGrid grid;
  const double n = std::max(8, panels);
  const double h = std::sqrt(kNominalWettedAreaM2 / n);
  grid.girth = std::max(2, static_cast<int>(std::lround(kNominalHalfGirthM / h)));
  // The shell takes what the transom face leaves: panels = 2 (stations x girth + transom).
  const double transom = kTransomPanelsPerArea * kNominalTransomAreaM2 / (h * h);
  const int stations =
      std::max(4, static_cast<int>(std::lround(std::max(0.0, n - transom) / (2.0 * grid.girth))));
  grid.aft_stations = std::max(2, static_cast<int>(std::lround(aft.aft_body_end_xi * stations)));
  grid.fore_stations = std::max(2, stations - grid.aft_stations);
  grid.panel_size_m = h;
  return grid;
}

absl::StatusOr<PanelMesh> MeshFastMonohullForm(const FastMonohullForm& form,
                                               const FastMonohullGrid& grid, double freeboard_m) {
  const double xa = form.aft.aft_body_end_xi;
  const int ng = grid.girth;
  const int nf = std::max(1, static_cast<int>(std::lround(freeboard_m / grid.panel_size_m)));
  std::vector<double> stations;
  for (int i = 0; i <= grid.aft_stations; ++i) {
    stations.push_back(xa * ClusterStart(static_cast<double>(i) / grid.aft_stations));
  }
  for (int i = 1; i <= grid.fore_stations; ++i) {
    stations.push_back(xa + (1.0 - xa) * ClusterEnd(static_cast<double>(i) / grid.fore_stations));
  }
  // Shell: rows = stations aft to fore, columns = keel -> waterline -> deck.
  std::vector<std::vector<Eigen::Vector3d>> shell;
  for (double xi : stations) {
    const HullSection s = SectionAt(form, xi);
    absl::StatusOr<std::vector<Eigen::Vector2d>> points = SectionPoints(s, ng);
    if (!points.ok()) return points.status();
    std::vector<Eigen::Vector3d> row;
    for (const Eigen::Vector2d& p : *points) row.emplace_back(s.x_m, p.x(), p.y());
    // The side line's slope (the flare, reduced where k was clamped).
    const double tan_flare = s.keel_depth_m > 0.0
                                 ? (1.0 - s.chine_breadth_ratio()) * s.half_beam_m /
                                       ((1.0 - s.chine_height_ratio) * s.keel_depth_m)
                                 : 0.0;
    for (int k = 1; k <= nf; ++k) {
      const double z = k == nf ? freeboard_m : freeboard_m * k / nf;
      row.emplace_back(s.x_m + s.rake_dx_dz * z, s.half_beam_m + tan_flare * z, z);
    }
    shell.push_back(std::move(row));
  }
  MeshBuilder builder(1e-7 * form.aft.length_wl_m);
  // Rows run forward (+x) and columns upward along the girth: reversed corners put the normal
  // outboard.
  builder.AddGrid(shell, /*flip=*/true);

  // Transom face x = -L/2: spokes from the centreline to the transom section. Below water their
  // inner ends are evenly spaced from the keel to the waterline, above water they are
  // horizontal; spoke ng is the waterline, so z = 0 stays a row boundary.
  const std::vector<Eigen::Vector3d>& edge = shell.front();
  const double x0 = edge.front().x();
  const double transom_keel = -edge.front().z();
  std::vector<std::vector<Eigen::Vector3d>> spokes;
  for (int j = 0; j < static_cast<int>(edge.size()); ++j) {
    const double zc = j <= ng
                          ? (j == ng ? 0.0 : -transom_keel * (1.0 - static_cast<double>(j) / ng))
                          : edge[j].z();
    const Eigen::Vector3d inner(x0, 0.0, zc);
    const int n = j == 0 ? 0
                         : std::max(1, static_cast<int>(std::lround((edge[j] - inner).norm() /
                                                                    grid.panel_size_m)));
    spokes.push_back(Segment(inner, edge[j], n));
  }
  for (std::size_t j = 0; j + 1 < spokes.size(); ++j) ZipStrip(builder, spokes[j], spokes[j + 1]);
  for (std::size_t j = 0; j + 1 < edge.size(); ++j) builder.AddTransomEdge(edge[j], edge[j + 1]);
  return builder.Build(MeshSymmetry{false, true});
}

}  // namespace seaway::mesh
