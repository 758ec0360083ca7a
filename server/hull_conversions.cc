#include "server/hull_conversions.h"

#include "absl/strings/str_format.h"

namespace seaway::server {
namespace {

void ToProto(const Eigen::Vector3d& v, v1::Vector3* out) {
  out->set_x(v.x());
  out->set_y(v.y());
  out->set_z(v.z());
}

}  // namespace

void ToProto(const mesh::Hydrostatics& h, v1::Hydrostatics* out) {
  out->set_volume_m3(h.volume_m3);
  ToProto(h.volume_estimates_m3, out->mutable_volume_estimates_m3());
  out->set_displacement_kg(h.displacement_kg);
  out->set_lcb_m(h.centre_of_buoyancy_m.x());
  out->set_tcb_m(h.centre_of_buoyancy_m.y());
  out->set_vcb_m(h.centre_of_buoyancy_m.z());
  out->set_wetted_area_m2(h.wetted_area_m2);
  out->set_transom_area_m2(h.transom_area_m2);
  out->set_waterplane_area_m2(h.waterplane_area_m2);
  out->set_lcf_m(h.waterplane_centroid_m.x());
  out->set_tcf_m(h.waterplane_centroid_m.y());
  out->set_waterplane_it_m4(h.waterplane_it_m4);
  out->set_waterplane_il_m4(h.waterplane_il_m4);
  out->set_keel_z_m(h.keel_z_m);
  out->set_kb_m(h.kb_m);
  out->set_bm_t_m(h.bm_t_m);
  out->set_bm_l_m(h.bm_l_m);
  out->set_mass_kg(h.mass.mass_kg);
  ToProto(h.mass.centre_of_gravity_m, out->mutable_centre_of_gravity_m());
  ToProto(h.mass.radii_of_gyration_m, out->mutable_radii_of_gyration_m());
  out->set_mass_assumed(h.mass_assumed);
  out->set_kg_m(h.kg_m);
  out->set_gm_t_m(h.gm_t_m);
  out->set_gm_l_m(h.gm_l_m);
  out->clear_restoring();
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) out->add_restoring(h.restoring(i, j));
  }
}

void ToProto(const mesh::MainDimensions& d, double lcb_m, v1::Particulars* out) {
  out->set_length_wl_m(d.length_wl_m);
  out->set_beam_wl_m(d.beam_wl_m);
  out->set_draft_m(d.draft_m);
  out->set_x_aft_wl_m(d.x_aft_wl_m);
  out->set_lcb_from_aft_m(lcb_m - d.x_aft_wl_m);
}

absl::StatusOr<mesh::MeshFileFormat> FromProto(v1::MeshFormat format, bool for_export) {
  switch (format) {
    case v1::MESH_FORMAT_GDF:
      return mesh::MeshFileFormat::kGdf;
    case v1::MESH_FORMAT_NEMOH:
      return mesh::MeshFileFormat::kNemoh;
    case v1::MESH_FORMAT_STL:
      if (!for_export) return mesh::MeshFileFormat::kStl;
      break;
    case v1::MESH_FORMAT_VTK:
      if (for_export) return mesh::MeshFileFormat::kVtkLegacy;
      break;
    case v1::MESH_FORMAT_VTP:
      if (for_export) return mesh::MeshFileFormat::kVtp;
      break;
    default:
      break;
  }
  return absl::InvalidArgumentError(absl::StrFormat(
      "format = %s: allowed %s", v1::MeshFormat_Name(format),
      for_export ? "GDF, NEMOH, VTK, VTP for export" : "GDF, NEMOH, STL for upload"));
}

absl::StatusOr<mesh::HydrostaticsOptions> ResolveEnvironment(const v1::Environment& env) {
  mesh::HydrostaticsOptions options;
  if (env.water_density_kg_m3() != 0.0) options.water_density_kg_m3 = env.water_density_kg_m3();
  if (env.gravity_m_s2() != 0.0) options.gravity_m_s2 = env.gravity_m_s2();
  if (!(options.water_density_kg_m3 >= 500.0 && options.water_density_kg_m3 <= 2000.0)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("environment.water_density_kg_m3 = %g: allowed [500, 2000] (0 = 1025)",
                        env.water_density_kg_m3()));
  }
  if (!(options.gravity_m_s2 >= 1.0 && options.gravity_m_s2 <= 30.0)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "environment.gravity_m_s2 = %g: allowed [1, 30] (0 = 9.81)", env.gravity_m_s2()));
  }
  return options;
}

}  // namespace seaway::server
