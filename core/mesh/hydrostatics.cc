#include "core/mesh/hydrostatics.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "absl/strings/str_format.h"

namespace seaway::mesh {
namespace {

// Surface moments accumulated over the flat triangles of the full surface.
struct SurfaceMoments {
  double area = 0.0, transom_area = 0.0;
  Eigen::Vector3d volume = Eigen::Vector3d::Zero();  // int x_i n_i dS per axis
  Eigen::Vector3d first = Eigen::Vector3d::Zero();   // int x_i^2 n_i / 2 dS per axis
  // Waterplane integrals as -int f n_z dS (the lid z = 0 closes the surface).
  double wp_area = 0.0, wp_x = 0.0, wp_y = 0.0, wp_x2 = 0.0, wp_y2 = 0.0, wp_xy = 0.0;
};

// Edge-midpoint rule: exact for polynomials of degree <= 2 on a flat triangle.
void AddTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                 PanelTag tag, SurfaceMoments& m) {
  const Eigen::Vector3d area_vector = 0.5 * (b - a).cross(c - a);  // = n dS
  const double area = area_vector.norm();
  m.area += area;
  if (tag == PanelTag::kTransom) m.transom_area += area;
  const Eigen::Vector3d mid[3] = {0.5 * (a + b), 0.5 * (b + c), 0.5 * (c + a)};
  for (const Eigen::Vector3d& q : mid) {
    const Eigen::Vector3d w = area_vector / 3.0;  // n dS share of this quadrature point
    m.volume += q.cwiseProduct(w);
    m.first += 0.5 * q.cwiseProduct(q).cwiseProduct(w);
    m.wp_area -= w.z();
    m.wp_x -= q.x() * w.z();
    m.wp_y -= q.y() * w.z();
    m.wp_x2 -= q.x() * q.x() * w.z();
    m.wp_y2 -= q.y() * q.y() * w.z();
    m.wp_xy -= q.x() * q.y() * w.z();
  }
}

}  // namespace

absl::Status HydrostaticsOptions::Validate() const {
  if (!(water_density_kg_m3 > 0.0) || !std::isfinite(water_density_kg_m3)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("water_density_kg_m3 = %g: must be finite and > 0", water_density_kg_m3));
  }
  if (!(gravity_m_s2 > 0.0) || !std::isfinite(gravity_m_s2)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("gravity_m_s2 = %g: must be finite and > 0", gravity_m_s2));
  }
  return absl::OkStatus();
}

absl::Status MassProperties::Validate() const {
  if (!(mass_kg > 0.0) || !std::isfinite(mass_kg)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("mass_kg = %g: must be finite and > 0", mass_kg));
  }
  if (!centre_of_gravity_m.allFinite()) {
    return absl::InvalidArgumentError("centre_of_gravity_m: coordinates must be finite");
  }
  for (int i = 0; i < 3; ++i) {
    if (!(radii_of_gyration_m[i] >= 0.0) || !std::isfinite(radii_of_gyration_m[i])) {
      return absl::InvalidArgumentError(
          absl::StrFormat("radii_of_gyration_m[%d] = %g: must be finite and >= 0 (0 = not given)",
                          i, radii_of_gyration_m[i]));
    }
  }
  return absl::OkStatus();
}

absl::StatusOr<Hydrostatics> ComputeHydrostatics(const PanelMesh& wetted,
                                                 const HydrostaticsOptions& options,
                                                 const std::optional<MassProperties>& mass) {
  if (absl::Status s = options.Validate(); !s.ok()) return s;
  if (mass.has_value()) {
    if (absl::Status s = mass->Validate(); !s.ok()) return s;
  }
  if (wetted.empty()) return absl::InvalidArgumentError("hydrostatics: the mesh has no panels");

  SurfaceMoments m;
  ForEachImageTriangle(
      wetted, [&m](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                   PanelTag tag) { AddTriangle(a, b, c, tag, m); });

  // Integrands odd in y (x) cancel exactly over a mesh symmetric about y = 0 (x = 0): clear
  // their round-off so that symmetric hulls report exact zeros (C34, C45, TCB, TCF, ...).
  if (wetted.symmetry().about_y0) {
    m.first.y() = 0.0;
    m.wp_y = 0.0;
    m.wp_xy = 0.0;
  }
  if (wetted.symmetry().about_x0) {
    m.first.x() = 0.0;
    m.wp_x = 0.0;
    m.wp_xy = 0.0;
  }
  Hydrostatics h;
  h.volume_estimates_m3 = m.volume;
  h.volume_m3 = m.volume.mean();
  if (!(h.volume_m3 > 0.0)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "hydrostatics: displaced volume %g m^3 is not positive; normals must point out of the "
        "body into the fluid (vertices counter-clockwise seen from the fluid)",
        h.volume_m3));
  }
  const double spread = m.volume.maxCoeff() - m.volume.minCoeff();
  if (spread > options.volume_estimate_tolerance * h.volume_m3) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "hydrostatics: the volume estimates int x n_x = %.9g, int y n_y = %.9g, int z n_z = "
        "%.9g m^3 disagree by %.3g of the mean (tolerance %.3g): the wetted surface is not "
        "closed except along a waterline at z = 0",
        m.volume.x(), m.volume.y(), m.volume.z(), spread / h.volume_m3,
        options.volume_estimate_tolerance));
  }
  const double V = h.volume_m3;
  h.displacement_kg = options.water_density_kg_m3 * V;
  h.centre_of_buoyancy_m = m.first / V;
  h.wetted_area_m2 = m.area;
  h.transom_area_m2 = m.transom_area;
  h.waterplane_area_m2 = m.wp_area;
  h.waterplane_centroid_m = Eigen::Vector2d::Zero();
  if (m.wp_area > 0.0) h.waterplane_centroid_m << m.wp_x / m.wp_area, m.wp_y / m.wp_area;
  h.waterplane_x2_m4 = m.wp_x2;
  h.waterplane_y2_m4 = m.wp_y2;
  h.waterplane_xy_m4 = m.wp_xy;
  const Eigen::Vector2d f = h.waterplane_centroid_m;
  h.waterplane_it_m4 = m.wp_y2 - m.wp_area * f.y() * f.y();
  h.waterplane_il_m4 = m.wp_x2 - m.wp_area * f.x() * f.x();
  h.keel_z_m = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& v : wetted.vertices()) h.keel_z_m = std::min(h.keel_z_m, v.z());
  const double zB = h.centre_of_buoyancy_m.z();
  h.kb_m = zB - h.keel_z_m;
  h.bm_t_m = h.waterplane_it_m4 / V;
  h.bm_l_m = h.waterplane_il_m4 / V;

  if (mass.has_value()) {
    ApplyMassProperties(*mass, options, h);
  } else {
    MassProperties floating;
    floating.mass_kg = h.displacement_kg;
    floating.centre_of_gravity_m << h.centre_of_buoyancy_m.x(), h.centre_of_buoyancy_m.y(), 0.0;
    ApplyMassProperties(floating, options, h);
    h.mass_assumed = true;
  }
  return h;
}

void ApplyMassProperties(const MassProperties& mass, const HydrostaticsOptions& options,
                         Hydrostatics& h) {
  const double rho = options.water_density_kg_m3;
  const double g = options.gravity_m_s2;
  const double V = h.volume_m3;
  const Eigen::Vector3d& B = h.centre_of_buoyancy_m;
  h.mass = mass;
  h.mass_assumed = false;
  const Eigen::Vector3d& G = mass.centre_of_gravity_m;
  const double mg = mass.mass_kg * g;
  h.kg_m = G.z() - h.keel_z_m;
  h.gm_t_m = B.z() + h.bm_t_m - G.z();
  h.gm_l_m = B.z() + h.bm_l_m - G.z();
  // Waterplane first moments int x dA, int y dA (exact zeros by symmetry carry over).
  const double wp_x = h.waterplane_area_m2 * h.waterplane_centroid_m.x();
  const double wp_y = h.waterplane_area_m2 * h.waterplane_centroid_m.y();
  Eigen::Matrix<double, 6, 6>& C = h.restoring;
  C.setZero();
  C(2, 2) = rho * g * h.waterplane_area_m2;
  C(2, 3) = C(3, 2) = rho * g * wp_y;
  C(2, 4) = C(4, 2) = -rho * g * wp_x;
  C(3, 3) = rho * g * (h.waterplane_y2_m4 + V * B.z()) - mg * G.z();
  C(3, 4) = C(4, 3) = -rho * g * h.waterplane_xy_m4;
  C(3, 5) = -rho * g * V * B.x() + mg * G.x();
  C(4, 4) = rho * g * (h.waterplane_x2_m4 + V * B.z()) - mg * G.z();
  C(4, 5) = -rho * g * V * B.y() + mg * G.y();
}

}  // namespace seaway::mesh
