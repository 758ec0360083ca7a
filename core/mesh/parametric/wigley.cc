#include "core/mesh/parametric/wigley.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "absl/strings/match.h"
#include "absl/strings/str_format.h"
#include "core/mesh/mesh_builder.h"
#include "core/mesh/parametric/primitives.h"

namespace seaway::mesh {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Weight of the cosine part of the node distributions (0 = uniform, 1 = full cosine). At 0.5
// the end panels are about half, the middle ones about 1.3 times, the uniform size.
constexpr double kEndClustering = 0.5;

// Mean panel length (along x) over mean panel height (along the girth) on the wetted hull. On
// a slender hull the girthwise chords dominate the hydrostatic error: square panels (1) leave
// 5 rows at 800 panels and a volume error 3x larger; 3 gives 9 to 11 rows x 36 to 44 columns
// at 800 panels, still about 15 columns per wave length at lambda / L = 0.5.
constexpr double kPanelAspect = 3.0;

// A polynomial in one variable, c[k] the coefficient of t^k. Products and integrals are exact
// up to round-off, which is all the particulars of the formula need.
using Poly = std::vector<double>;

Poly Multiply(const Poly& a, const Poly& b) {
  Poly r(a.size() + b.size() - 1, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < b.size(); ++j) r[i + j] += a[i] * b[j];
  }
  return r;
}

Poly Power(const Poly& a, int n) {
  Poly r{1.0};
  for (int k = 0; k < n; ++k) r = Multiply(r, a);
  return r;
}

Poly Combine(double sa, const Poly& a, double sb, const Poly& b) {
  Poly r(std::max(a.size(), b.size()), 0.0);
  for (std::size_t i = 0; i < a.size(); ++i) r[i] += sa * a[i];
  for (std::size_t i = 0; i < b.size(); ++i) r[i] += sb * b[i];
  return r;
}

double Evaluate(const Poly& p, double t) {
  double r = 0.0;
  for (auto it = p.rbegin(); it != p.rend(); ++it) r = r * t + *it;
  return r;
}

// int_lo^hi p(t) dt.
double Integral(const Poly& p, double lo, double hi) {
  double r = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const int e = static_cast<int>(k) + 1;
    r += p[k] * (std::pow(hi, e) - std::pow(lo, e)) / e;
  }
  return r;
}

// The formula as eta = f1(xi) g1(zeta) + alpha f2(xi) g2(zeta).
struct Factors {
  Poly f1, g1, f2, g2;
  double alpha;
};

Factors FactorsOf(const WigleyCoefficients& c) {
  const Poly one_minus_t2{1.0, 0.0, -1.0};
  Factors f;
  f.f1 = Multiply(one_minus_t2, Poly{1.0, 0.0, c.a2, 0.0, c.a4});
  f.g1 = one_minus_t2;
  f.f2 = Power(one_minus_t2, 4);
  f.g2 = Multiply(Poly{0.0, 0.0, 1.0}, Poly{1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.0});
  f.alpha = c.alpha;
  return f;
}

double Eta(const WigleyCoefficients& c, double xi, double zeta) {
  const double xi2 = xi * xi, zeta2 = zeta * zeta;
  const double one_minus_xi2 = 1.0 - xi2;
  const double zeta8 = (zeta2 * zeta2) * (zeta2 * zeta2);
  const double sq = one_minus_xi2 * one_minus_xi2;
  return (1.0 - zeta2) * one_minus_xi2 * (1.0 + c.a2 * xi2 + c.a4 * xi2 * xi2) +
         c.alpha * zeta2 * (1.0 - zeta8) * sq * sq;
}

// Mean girth of the wetted half section (waterline to keel), metres: sets the panel counts.
double MeanGirth(const WigleyHullForm& form) {
  constexpr int kStations = 32, kSegments = 64;
  double sum = 0.0;
  for (int s = 0; s < kStations; ++s) {
    const double x = 0.5 * form.length_m * (-1.0 + (2.0 * s + 1.0) / kStations);
    double y_prev = WigleyHalfBreadth(form, x, 0.0), z_prev = 0.0;
    for (int k = 1; k <= kSegments; ++k) {
      const double z = -form.draft_m * k / kSegments;
      const double y = WigleyHalfBreadth(form, x, z);
      sum += std::hypot(y - y_prev, z - z_prev);
      y_prev = y;
      z_prev = z;
    }
  }
  return sum / kStations;
}

int AtLeast(int minimum, double value) {
  return std::max(minimum, static_cast<int>(std::lround(value)));
}

// xi at nodes 0..n from -1 (stern) to +1 (stem), exactly antisymmetric (xi[n - i] = -xi[i]) so
// that the mesh is fore-aft symmetric to the last bit.
std::vector<double> LongitudinalNodes(int n) {
  std::vector<double> xi(static_cast<std::size_t>(n + 1));
  for (int i = 0; 2 * i <= n; ++i) {
    const double u = static_cast<double>(i) / n;
    const double value =
        (1.0 - kEndClustering) * (2.0 * u - 1.0) - kEndClustering * std::cos(kPi * u);
    xi[static_cast<std::size_t>(i)] = i == 0 ? -1.0 : value;
    xi[static_cast<std::size_t>(n - i)] = i == 0 ? 1.0 : -value;
  }
  if (n % 2 == 0) xi[static_cast<std::size_t>(n / 2)] = 0.0;
  return xi;
}

// zeta at nodes 0..n from 0 (waterline) to -1 (keel), clustered towards both.
std::vector<double> VerticalNodes(int n) {
  std::vector<double> zeta(static_cast<std::size_t>(n + 1));
  for (int j = 0; j <= n; ++j) {
    const double v = static_cast<double>(j) / n;
    zeta[static_cast<std::size_t>(j)] =
        -((1.0 - kEndClustering) * v + kEndClustering * 0.5 * (1.0 - std::cos(kPi * v)));
  }
  zeta.front() = 0.0;
  zeta.back() = -1.0;
  return zeta;
}

}  // namespace

std::string_view WigleyModelName(WigleyModel model) {
  switch (model) {
    case WigleyModel::kI:
      return "I";
    case WigleyModel::kII:
      return "II";
    case WigleyModel::kIII:
      return "III";
    case WigleyModel::kIV:
      return "IV";
    case WigleyModel::kClassic:
      return "classic";
  }
  return "?";
}

absl::StatusOr<WigleyModel> ParseWigleyModel(std::string_view name) {
  for (WigleyModel m : {WigleyModel::kI, WigleyModel::kII, WigleyModel::kIII, WigleyModel::kIV,
                        WigleyModel::kClassic}) {
    const std::string_view candidate = WigleyModelName(m);
    // Debian's Abseil has its own string_view type: convert explicitly.
    if (absl::EqualsIgnoreCase(absl::string_view(name.data(), name.size()),
                               absl::string_view(candidate.data(), candidate.size()))) {
      return m;
    }
  }
  return absl::InvalidArgumentError(absl::StrFormat(
      "unknown Wigley model '%s' (allowed: I, II, III, IV, classic)", std::string(name)));
}

WigleyHullForm WigleyModelForm(WigleyModel model) {
  // Journee (1992), Table 1; classic: the ITTC parabolic hull with L/B = 10, B/T = 1.6.
  switch (model) {
    case WigleyModel::kI:
      return {3.0, 0.3, 0.1875, {0.2, 0.0, 1.0}};
    case WigleyModel::kII:
      return {3.0, 0.6, 0.1875, {0.2, 0.0, 1.0}};
    case WigleyModel::kIII:
      return {3.0, 0.3, 0.1875, {0.2, 0.0, 0.0}};
    case WigleyModel::kIV:
      return {3.0, 0.6, 0.1875, {0.2, 0.0, 0.0}};
    case WigleyModel::kClassic:
      return {3.0, 0.3, 0.1875, {0.0, 0.0, 0.0}};
  }
  return {};
}

absl::StatusOr<WigleySpec> ResolveWigleySpec(const WigleySpec& spec) {
  const int m = static_cast<int>(spec.model);
  if (m < static_cast<int>(WigleyModel::kI) || m > static_cast<int>(WigleyModel::kClassic)) {
    return absl::InvalidArgumentError(absl::StrFormat("model = %d: not a Wigley model", m));
  }
  WigleySpec r = spec;
  if (spec.length_m != 0.0) {
    if (auto s = ValidateLength("length", spec.length_m); !s.ok()) return s;
  } else {
    r.length_m = WigleyModelForm(spec.model).length_m;
  }
  if (auto s = ValidatePanelCount(spec.panels); !s.ok()) return s;
  const WigleyHullForm published = WigleyModelForm(spec.model);
  const double draft_m = published.draft_m * (r.length_m / published.length_m);
  if (!std::isfinite(spec.freeboard_m)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "freeboard = %g m: must be finite (negative = default 0.5 T)", spec.freeboard_m));
  }
  if (spec.freeboard_m < 0.0) r.freeboard_m = 0.5 * draft_m;
  if (r.freeboard_m > r.length_m) {
    return absl::InvalidArgumentError(
        absl::StrFormat("freeboard = %g m: must be in [0, L = %g] (negative = default 0.5 T)",
                        r.freeboard_m, r.length_m));
  }
  return r;
}

absl::StatusOr<WigleyHullForm> WigleyFormOf(const WigleySpec& spec) {
  absl::StatusOr<WigleySpec> r = ResolveWigleySpec(spec);
  if (!r.ok()) return r.status();
  WigleyHullForm form = WigleyModelForm(spec.model);
  if (r->length_m != form.length_m) {
    const double scale = r->length_m / form.length_m;
    form.beam_m *= scale;
    form.draft_m *= scale;
    form.length_m = r->length_m;
  }
  return form;
}

double WigleyHalfBreadth(const WigleyHullForm& form, double x_m, double z_m) {
  const double xi = 2.0 * x_m / form.length_m;
  const double zeta = std::min(0.0, z_m / form.draft_m);
  if (std::abs(xi) > 1.0 || zeta < -1.0) return 0.0;
  return std::max(0.0, 0.5 * form.beam_m * Eta(form.coefficients, xi, zeta));
}

WigleyParticulars ComputeWigleyParticulars(const WigleyHullForm& form) {
  const double L = form.length_m, B = form.beam_m, T = form.draft_m;
  const Factors f = FactorsOf(form.coefficients);
  const Poly xi{0.0, 1.0};
  // xi in [-1, 1], zeta in [-1, 0]; x = (L/2) xi, z = T zeta, 2y = B eta.
  auto over_xi = [](const Poly& p) { return Integral(p, -1.0, 1.0); };
  auto over_zeta = [](const Poly& p) { return Integral(p, -1.0, 0.0); };
  const double G1 = over_zeta(f.g1), G2 = over_zeta(f.g2);
  const double G1z = over_zeta(Multiply(xi, f.g1)), G2z = over_zeta(Multiply(xi, f.g2));
  const double F1 = over_xi(f.f1), F2 = over_xi(f.f2);
  const double F1x = over_xi(Multiply(xi, f.f1)), F2x = over_xi(Multiply(xi, f.f2));

  WigleyParticulars p;
  const double scale = 0.5 * L * B * T;  // dV = (L/2) dxi (B eta) T dzeta
  p.volume_m3 = scale * (F1 * G1 + f.alpha * F2 * G2);
  p.lcb_m = scale * 0.5 * L * (F1x * G1 + f.alpha * F2x * G2) / p.volume_m3;
  p.vcb_m = scale * T * (F1 * G1z + f.alpha * F2 * G2z) / p.volume_m3;
  p.kb_m = p.vcb_m + T;
  p.block_coefficient = p.volume_m3 / (L * B * T);
  p.midship_area_m2 = B * T * (Evaluate(f.f1, 0.0) * G1 + f.alpha * Evaluate(f.f2, 0.0) * G2);
  p.midship_coefficient = p.midship_area_m2 / (B * T);
  p.prismatic_coefficient = p.block_coefficient / p.midship_coefficient;

  // Waterline: eta(xi, 0) = h(xi).
  const Poly h = Combine(Evaluate(f.g1, 0.0), f.f1, f.alpha * Evaluate(f.g2, 0.0), f.f2);
  p.waterplane_area_m2 = B * 0.5 * L * over_xi(h);
  p.waterplane_coefficient = p.waterplane_area_m2 / (L * B);
  p.lcf_m = 0.5 * L * over_xi(Multiply(xi, h)) / over_xi(h);
  // int y^2 dA = int (2/3) y(x)^3 dx over the full breadth; y = (B/2) h.
  p.waterplane_y2_m4 = 2.0 / 3.0 * std::pow(0.5 * B, 3) * 0.5 * L * over_xi(Power(h, 3));
  p.waterplane_x2_m4 = B * std::pow(0.5 * L, 3) * over_xi(Multiply(Power(xi, 2), h));
  p.waterplane_il_m4 = p.waterplane_x2_m4 - p.waterplane_area_m2 * p.lcf_m * p.lcf_m;
  p.bm_t_m = p.waterplane_y2_m4 / p.volume_m3;
  p.bm_l_m = p.waterplane_il_m4 / p.volume_m3;
  return p;
}

absl::StatusOr<PanelMesh> MakeWigley(const WigleySpec& spec) {
  absl::StatusOr<WigleySpec> resolved = ResolveWigleySpec(spec);
  if (!resolved.ok()) return resolved.status();
  absl::StatusOr<WigleyHullForm> form = WigleyFormOf(spec);
  if (!form.ok()) return form.status();
  const double L = form->length_m, T = form->draft_m;
  const double freeboard = resolved->freeboard_m;

  // Panels of aspect kPanelAspect on average: nx / nz = L / (kPanelAspect * mean girth),
  // nx * nz = half the target.
  const double girth = MeanGirth(*form);
  const double n_half = 0.5 * resolved->panels;
  const int nz = AtLeast(2, std::sqrt(n_half * kPanelAspect * girth / L));
  const int nx = 2 * AtLeast(2, 0.5 * n_half / nz);  // even: no panel straddles midship
  const int n_above = freeboard > 0.0 ? AtLeast(1, freeboard * nz / girth) : 0;

  const std::vector<double> xi = LongitudinalNodes(nx);
  const std::vector<double> zeta = VerticalNodes(nz);
  std::vector<double> z_rows;  // from the deck down to the keel, z = 0 included once
  for (int k = 0; k < n_above; ++k) {
    z_rows.push_back(freeboard * (1.0 - static_cast<double>(k) / n_above));
  }
  for (double s : zeta) z_rows.push_back(T * s);

  std::vector<std::vector<Eigen::Vector3d>> grid(xi.size());
  for (std::size_t i = 0; i < xi.size(); ++i) {
    const double x = 0.5 * L * xi[i];
    for (double z : z_rows) {
      grid[i].push_back({x, WigleyHalfBreadth(*form, x, z), z});
    }
  }
  // Corners (i, j), (i+1, j), (i+1, j+1), (i, j+1) with x growing in i and z falling in j are
  // counter-clockwise seen from +y (the fluid side). Hydrostatics and panel centroids split a
  // quad along its 0-2 diagonal, so the forward half starts at (i+1, j): its diagonals are the
  // mirror images of the aft ones and the triangulated surface is fore-aft symmetric too.
  MeshBuilder builder(1e-9 * L);
  for (int i = 0; i < nx; ++i) {
    const auto a = static_cast<std::size_t>(i), b = a + 1;
    for (std::size_t j = 0; j + 1 < z_rows.size(); ++j) {
      if (2 * i < nx) {
        builder.AddQuad(grid[a][j], grid[b][j], grid[b][j + 1], grid[a][j + 1]);
      } else {
        builder.AddQuad(grid[b][j], grid[b][j + 1], grid[a][j + 1], grid[a][j]);
      }
    }
  }
  return builder.Build(MeshSymmetry{false, true});
}

}  // namespace seaway::mesh
