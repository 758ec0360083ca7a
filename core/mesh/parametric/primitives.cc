#include "core/mesh/parametric/primitives.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "absl/strings/str_format.h"
#include "core/mesh/mesh_builder.h"

namespace seaway::mesh {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kMinPanels = 8;
constexpr int kMaxPanels = 200000;

using Grid = std::vector<std::vector<Eigen::Vector3d>>;

int AtLeast(int minimum, double value) {
  return std::max(minimum, static_cast<int>(std::lround(value)));
}

// (cos, sin) of the azimuth pi j / n, exact at 0 and pi (on the symmetry plane y = 0), so that
// the half mesh's centreline vertices lie exactly on the plane.
Eigen::Vector2d HalfCircle(int j, int n) {
  if (j == 0) return {1.0, 0.0};
  if (j == n) return {-1.0, 0.0};
  const double phi = kPi * j / n;
  return {std::cos(phi), std::sin(phi)};
}

}  // namespace

absl::Status ValidateLength(const char* field, double value_m) {
  if (!std::isfinite(value_m) || !(value_m > 0.0) || value_m > 1e5) {
    return absl::InvalidArgumentError(
        absl::StrFormat("%s = %g m: must be finite and in (0, 1e5]", field, value_m));
  }
  return absl::OkStatus();
}

absl::Status ValidatePanelCount(int panels) {
  if (panels < kMinPanels || panels > kMaxPanels) {
    return absl::InvalidArgumentError(
        absl::StrFormat("panels = %d: must be in [%d, %d] (full-hull target count)", panels,
                        kMinPanels, kMaxPanels));
  }
  return absl::OkStatus();
}

absl::StatusOr<PanelMesh> MakeHemisphere(const HemisphereSpec& spec) {
  if (auto s = ValidateLength("radius", spec.radius_m); !s.ok()) return s;
  if (auto s = ValidatePanelCount(spec.panels); !s.ok()) return s;
  // Full surface ~ n_polar x (4 n_polar) panels; the half mesh spans azimuth [0, pi].
  const int n_polar = AtLeast(2, std::sqrt(spec.panels / 4.0));
  const int n_azimuth = 2 * n_polar;
  const double R = spec.radius_m;
  Grid grid(static_cast<std::size_t>(n_polar + 1));
  for (int i = 0; i <= n_polar; ++i) {
    const double theta = 0.5 * kPi * i / n_polar;  // 0 at the waterline, pi/2 at the bottom
    for (int j = 0; j <= n_azimuth; ++j) {
      const Eigen::Vector2d c = HalfCircle(j, n_azimuth);  // from +x through +y to -x
      grid[static_cast<std::size_t>(i)].push_back(
          R * Eigen::Vector3d(std::cos(theta) * c.x(), std::cos(theta) * c.y(), -std::sin(theta)));
    }
  }
  MeshBuilder builder(1e-9 * R);
  builder.AddGrid(grid, /*flip=*/false);
  return builder.Build(MeshSymmetry{false, true});
}

absl::StatusOr<PanelMesh> MakeVerticalCylinder(const VerticalCylinderSpec& spec) {
  if (auto s = ValidateLength("radius", spec.radius_m); !s.ok()) return s;
  if (auto s = ValidateLength("draft", spec.draft_m); !s.ok()) return s;
  if (auto s = ValidatePanelCount(spec.panels); !s.ok()) return s;
  const double R = spec.radius_m;
  const double T = spec.draft_m;
  // Panel sides near-square: azimuth step R dphi ~ dz ~ dr. Full surface: 2 pi R T + pi R^2.
  const double area = 2.0 * kPi * R * T + kPi * R * R;
  const double h = std::sqrt(area / spec.panels);
  const int n_azimuth = AtLeast(2, kPi * R / h);  // half circle
  const int n_depth = AtLeast(1, T / h);
  const int n_radial = AtLeast(1, R / h);
  MeshBuilder builder(1e-9 * std::max(R, T));
  Grid side(static_cast<std::size_t>(n_depth + 1));
  for (int i = 0; i <= n_depth; ++i) {
    const double z = -T * i / n_depth;
    for (int j = 0; j <= n_azimuth; ++j) {
      const Eigen::Vector2d c = HalfCircle(j, n_azimuth);
      side[static_cast<std::size_t>(i)].push_back({R * c.x(), R * c.y(), z});
    }
  }
  builder.AddGrid(side, /*flip=*/false);
  Grid bottom(static_cast<std::size_t>(n_radial + 1));
  for (int i = 0; i <= n_radial; ++i) {
    const double r = R * (1.0 - static_cast<double>(i) / n_radial);
    for (int j = 0; j <= n_azimuth; ++j) {
      const Eigen::Vector2d c = HalfCircle(j, n_azimuth);
      bottom[static_cast<std::size_t>(i)].push_back({r * c.x(), r * c.y(), -T});
    }
  }
  builder.AddGrid(bottom, /*flip=*/false);
  return builder.Build(MeshSymmetry{false, true});
}

absl::StatusOr<PanelMesh> MakeBoxBarge(const BoxBargeSpec& spec) {
  if (auto s = ValidateLength("length", spec.length_m); !s.ok()) return s;
  if (auto s = ValidateLength("beam", spec.beam_m); !s.ok()) return s;
  if (auto s = ValidateLength("draft", spec.draft_m); !s.ok()) return s;
  if (auto s = ValidatePanelCount(spec.panels); !s.ok()) return s;
  const double L = spec.length_m, B = spec.beam_m, T = spec.draft_m;
  const double area = L * B + 2.0 * L * T + 2.0 * B * T;
  const double h = std::sqrt(area / spec.panels);
  const int nx = AtLeast(1, L / h), ny = AtLeast(1, 0.5 * B / h), nz = AtLeast(1, T / h);
  const double b = 0.5 * B;
  MeshBuilder builder(1e-9 * std::max({L, B, T}));
  auto grid = [](int ni, int nj, auto&& point) {
    Grid g(static_cast<std::size_t>(ni + 1));
    for (int i = 0; i <= ni; ++i) {
      for (int j = 0; j <= nj; ++j) {
        g[static_cast<std::size_t>(i)].push_back(
            point(static_cast<double>(i) / ni, static_cast<double>(j) / nj));
      }
    }
    return g;
  };
  // Side y = b, normal +y: rows along x, columns downward in z.
  builder.AddGrid(
      grid(nx, nz,
           [&](double s, double t) { return Eigen::Vector3d(-0.5 * L + L * s, b, -T * t); }),
      /*flip=*/false);
  // Bottom z = -T, normal -z: rows along x, columns in y from 0 to b.
  builder.AddGrid(
      grid(nx, ny,
           [&](double s, double t) { return Eigen::Vector3d(-0.5 * L + L * s, b * t, -T); }),
      /*flip=*/true);
  // Bow x = L/2, normal +x; stern x = -L/2, normal -x: rows in y, columns downward.
  builder.AddGrid(
      grid(ny, nz, [&](double s, double t) { return Eigen::Vector3d(0.5 * L, b * s, -T * t); }),
      /*flip=*/true);
  builder.AddGrid(
      grid(ny, nz, [&](double s, double t) { return Eigen::Vector3d(-0.5 * L, b * s, -T * t); }),
      /*flip=*/false);
  return builder.Build(MeshSymmetry{false, true});
}

}  // namespace seaway::mesh
