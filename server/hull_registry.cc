#include "server/hull_registry.h"

#include <cmath>
#include <optional>
#include <utility>

#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/time/clock.h"
#include "core/appendages/appendage_panels.h"
#include "core/appendages/transom_mount.h"
#include "core/mesh/clip.h"
#include "core/mesh/hydrostatics.h"
#include "core/mesh/io/mesh_format.h"
#include "core/mesh/mesh_codec.h"
#include "core/mesh/mesh_quality.h"
#include "core/mesh/parametric/builtin_hull.h"
#include "core/mesh/particulars.h"
#include "core/mesh/transom_detection.h"
#include "server/appendage_conversions.h"
#include "server/hull_conversions.h"
#include "server/hull_transom.h"
#include "storage/content_hash.h"

namespace seaway::server {
namespace {

constexpr std::size_t kMaxNameLength = 128;

// A hull surface as built from the request, before checks.
struct HullSource {
  mesh::PanelMesh surface;
  std::string source;                   // "builtin:<canonical spec>" or "mesh:<fmt>:<file>"
  std::optional<double> target_gm_t_m;  // a built-in hull's GM that fixes its KG
};

absl::Status ValidateName(const std::string& name) {
  if (name.empty() || name.size() > kMaxNameLength) {
    return absl::InvalidArgumentError(
        absl::StrFormat("name: length %d, allowed 1..%d characters", name.size(), kMaxNameLength));
  }
  for (unsigned char c : name) {
    if (c < 0x20 || c == 0x7F) {
      return absl::InvalidArgumentError("name: control characters are not allowed");
    }
  }
  return absl::OkStatus();
}

// The last path component of a client-side file name, for messages only: no path is opened.
std::string DisplayFileName(const std::string& file_name) {
  std::string base = file_name.substr(file_name.find_last_of("/\\") + 1);
  if (base.empty()) base = "mesh";
  if (base.size() > 200) base.resize(200);
  for (char& c : base) {
    if (static_cast<unsigned char>(c) < 0x20) c = '?';
  }
  return base;
}

absl::StatusOr<HullSource> BuildSource(const v1::RegisterHullRequest& request,
                                       const HullLimits& limits) {
  switch (request.source_case()) {
    case v1::RegisterHullRequest::kBuiltinSpec: {
      absl::StatusOr<mesh::BuiltinHull> hull = mesh::MakeBuiltinHull(request.builtin_spec());
      if (!hull.ok()) {
        return absl::InvalidArgumentError(absl::StrCat("builtin_spec: ", hull.status().message()));
      }
      return HullSource{std::move(hull->surface), "builtin:" + hull->canonical_spec,
                        hull->target_gm_t_m};
    }
    case v1::RegisterHullRequest::kMesh: {
      const v1::MeshUpload& upload = request.mesh();
      if (static_cast<std::int64_t>(upload.data().size()) > limits.max_mesh_bytes) {
        return absl::ResourceExhaustedError(
            absl::StrFormat("mesh.data: %d bytes, the server's limit is %d", upload.data().size(),
                            limits.max_mesh_bytes));
      }
      if (upload.data().empty()) return absl::InvalidArgumentError("mesh.data: empty file");
      absl::StatusOr<mesh::MeshFileFormat> format = FromProto(upload.format(), false);
      if (!format.ok()) {
        return absl::InvalidArgumentError(absl::StrCat("mesh.", format.status().message()));
      }
      double scale = upload.length_scale() == 0.0 ? 1.0 : upload.length_scale();
      if (!std::isfinite(scale) || !(scale > 0.0) || scale > 1e3) {
        return absl::InvalidArgumentError(absl::StrFormat(
            "mesh.length_scale = %g: allowed (0, 1000] (0 = 1)", upload.length_scale()));
      }
      const std::string file = DisplayFileName(upload.file_name());
      absl::StatusOr<mesh::PanelMesh> surface = mesh::ReadMesh(*format, upload.data(), file, scale);
      if (!surface.ok()) return surface.status();
      return HullSource{
          std::move(*surface),
          absl::StrCat("mesh:", std::string(mesh::MeshFileFormatName(*format)), ":", file),
          std::nullopt};
    }
    default:
      return absl::InvalidArgumentError("source: give either builtin_spec or mesh");
  }
}

absl::Status CheckFinite(const char* field, double value, double limit) {
  if (!std::isfinite(value) || std::abs(value) > limit) {
    return absl::InvalidArgumentError(
        absl::StrFormat("mass.%s = %g: must be finite with magnitude <= %g", field, value, limit));
  }
  return absl::OkStatus();
}

absl::Status ValidateMass(const v1::MassProperties& m) {
  if (m.has_mass_kg() &&
      (!std::isfinite(m.mass_kg()) || !(m.mass_kg() > 0.0) || m.mass_kg() > 1e10)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("mass.mass_kg = %g: allowed (0, 1e10] kg", m.mass_kg()));
  }
  constexpr double kMaxCoordinate = 1e4;  // metres
  const std::pair<bool, std::pair<const char*, double>> fields[] = {
      {m.has_lcg_m(), {"lcg_m", m.lcg_m()}},
      {m.has_tcg_m(), {"tcg_m", m.tcg_m()}},
      {m.has_vcg_m(), {"vcg_m", m.vcg_m()}},
      {m.has_kg_m(), {"kg_m", m.kg_m()}},
      {true, {"radii_of_gyration_m.x", m.radii_of_gyration_m().x()}},
      {true, {"radii_of_gyration_m.y", m.radii_of_gyration_m().y()}},
      {true, {"radii_of_gyration_m.z", m.radii_of_gyration_m().z()}}};
  for (const auto& [present, field] : fields) {
    if (!present) continue;
    if (absl::Status s = CheckFinite(field.first, field.second, kMaxCoordinate); !s.ok()) {
      return s;
    }
  }
  const v1::Vector3& k = m.radii_of_gyration_m();
  if (k.x() < 0.0 || k.y() < 0.0 || k.z() < 0.0) {
    return absl::InvalidArgumentError("mass.radii_of_gyration_m: components must be >= 0");
  }
  if (m.has_kg_m() && m.kg_m() < 0.0) {
    return absl::InvalidArgumentError(
        absl::StrFormat("mass.kg_m = %g: must be >= 0 (height above the keel)", m.kg_m()));
  }
  if (m.has_vcg_m() && m.has_kg_m()) {
    return absl::InvalidArgumentError("mass: give vcg_m or kg_m, not both");
  }
  return absl::OkStatus();
}

// Fills the requested mass properties with defaults from the free-floating hydrostatics.
// Returns whether any default stood in for a value the user did not give.
bool ResolveMass(const v1::MassProperties& m, const mesh::Hydrostatics& floating,
                 std::optional<double> target_gm_t_m, mesh::MassProperties* out) {
  const Eigen::Vector3d& B = floating.centre_of_buoyancy_m;
  out->mass_kg = m.has_mass_kg() ? m.mass_kg() : floating.displacement_kg;
  out->centre_of_gravity_m.x() = m.has_lcg_m() ? m.lcg_m() : B.x();
  out->centre_of_gravity_m.y() = m.has_tcg_m() ? m.tcg_m() : B.y();
  bool assumed = !m.has_mass_kg();
  if (m.has_vcg_m()) {
    out->centre_of_gravity_m.z() = m.vcg_m();
  } else if (m.has_kg_m()) {
    out->centre_of_gravity_m.z() = floating.keel_z_m + m.kg_m();
  } else if (target_gm_t_m.has_value()) {
    out->centre_of_gravity_m.z() = B.z() + floating.bm_t_m - *target_gm_t_m;
  } else {
    out->centre_of_gravity_m.z() = 0.0;
    assumed = true;
  }
  out->radii_of_gyration_m = {m.radii_of_gyration_m().x(), m.radii_of_gyration_m().y(),
                              m.radii_of_gyration_m().z()};
  return assumed;
}

// The content id: SHA-256 over the encoded surface and every setting that changes results.
// The name is not part of it: the same hull under another name is the same hull.
// The transom's tags and edge are in the encoded surface. The transom model switch adds a part
// only when it is off on a hull with a transom: a hull without a transom is the same hull
// whatever the switch says, and hulls stored before the switch existed keep their ids. The
// appendages add a part only when there are some, for the same reason.
std::string ContentId(const std::string& encoded_surface, const mesh::HydrostaticsOptions& env,
                      const v1::MassProperties& m, std::optional<double> target_gm_t_m,
                      bool transom_model_off, const std::string& appendage_text) {
  storage::ContentHasher hasher;
  hasher.AddPart("seaway.hull.v1");
  hasher.AddPart(encoded_surface);
  hasher.AddPart(target_gm_t_m ? absl::StrFormat("target_gm_t=%.17g", *target_gm_t_m) : "-");
  hasher.AddPart(absl::StrFormat("rho=%.17g g=%.17g", env.water_density_kg_m3, env.gravity_m_s2));
  auto optional_field = [](bool present, double value) {
    return present ? absl::StrFormat("%.17g", value) : std::string("-");
  };
  hasher.AddPart(absl::StrCat(
      "mass=", optional_field(m.has_mass_kg(), m.mass_kg()), " lcg=",
      optional_field(m.has_lcg_m(), m.lcg_m()), " tcg=", optional_field(m.has_tcg_m(), m.tcg_m()),
      " vcg=", optional_field(m.has_vcg_m(), m.vcg_m()),
      " kg=", optional_field(m.has_kg_m(), m.kg_m()),
      absl::StrFormat(" k=%.17g,%.17g,%.17g", m.radii_of_gyration_m().x(),
                      m.radii_of_gyration_m().y(), m.radii_of_gyration_m().z())));
  if (transom_model_off) hasher.AddPart("transom_model=off");
  if (!appendage_text.empty()) hasher.AddPart(appendage_text);
  return hasher.HexDigest();
}

absl::StatusOr<v1::Hull> DecodeRecord(const storage::HullRecord& record) {
  v1::Hull hull;
  if (!hull.ParseFromString(record.record)) {
    return absl::DataLossError(absl::StrFormat("hull %s: stored record is damaged", record.id));
  }
  if (absl::Status s = FillLegacyTransom(record.surface, &hull); !s.ok()) {
    return absl::DataLossError(
        absl::StrFormat("hull %s: stored surface is damaged: %s", record.id, s.message()));
  }
  return hull;
}

}  // namespace

absl::StatusOr<v1::RegisterHullResponse> HullRegistry::Register(
    const v1::RegisterHullRequest& request) {
  if (absl::Status s = ValidateName(request.name()); !s.ok()) return s;
  absl::StatusOr<mesh::HydrostaticsOptions> env = ResolveEnvironment(request.environment());
  if (!env.ok()) return env.status();
  if (absl::Status s = ValidateMass(request.mass()); !s.ok()) return s;
  if (absl::Status s = ValidateTransomModel(request.transom_model()); !s.ok()) return s;
  absl::StatusOr<HullSource> source = BuildSource(request, limits_);
  if (!source.ok()) return source.status();

  absl::StatusOr<mesh::PanelMesh> wetted = mesh::ClipAtWaterplane(source->surface, {});
  if (!wetted.ok()) return wetted.status();
  mesh::MeshQualityOptions quality;
  quality.max_panels = limits_.max_panels;
  // An uploaded mesh is the wetted hull itself: check it as given (panels above the waterline
  // are an error, not something to clip away silently).
  const mesh::PanelMesh& checked =
      request.source_case() == v1::RegisterHullRequest::kMesh ? source->surface : *wetted;
  if (absl::Status s = mesh::CheckMeshQuality(checked, quality); !s.ok()) return s;

  // The transom, on a mesh that passed the quality check; the tags change no geometry, so the
  // clip is the same but for its tags and edge.
  absl::StatusOr<ResolvedTransom> transom = ResolveTransom(request, std::move(source->surface));
  if (!transom.ok()) return transom.status();
  source->surface = transom->surface;
  wetted = mesh::ClipAtWaterplane(source->surface, {});
  if (!wetted.ok()) return wetted.status();

  absl::StatusOr<mesh::Hydrostatics> hydrostatics =
      mesh::ComputeHydrostatics(*wetted, *env, std::nullopt);
  if (!hydrostatics.ok()) return hydrostatics.status();
  mesh::MassProperties mass;
  const bool mass_assumed =
      ResolveMass(request.mass(), *hydrostatics, source->target_gm_t_m, &mass);
  if (absl::Status s = mass.Validate(); !s.ok()) return s;
  mesh::ApplyMassProperties(mass, *env, *hydrostatics);
  hydrostatics->mass_assumed = mass_assumed;

  // Trim flaps and interceptors sit on the transom edge of the wetted hull; hydrofoils where
  // they are given.
  appendages::AppendageSet appendage_set;
  if (!request.appendages().empty()) {
    bool transom_items = false;
    for (const v1::Appendage& a : request.appendages()) {
      transom_items = transom_items || a.has_trim_flap() || a.has_interceptor();
    }
    appendages::TransomReference reference;
    if (transom_items) {
      absl::StatusOr<appendages::TransomReference> mount = appendages::TransomMountOf(*wetted);
      if (!mount.ok()) return absl::InvalidArgumentError(mount.status().message());
      reference = *mount;
    }
    absl::StatusOr<appendages::AppendageSet> set = AppendagesFromProto(request.appendages(), reference);
    if (!set.ok()) return set.status();
    // Foils must clear the hull and, with the transom model, the dry hollow behind the transom.
    std::optional<appendages::TransomReference> hollow;
    if (!set->foils.empty() && mesh::DescribeTransom(*wetted).has_transom() &&
        !TransomModelOff(*wetted, request.transom_model())) {
      absl::StatusOr<appendages::TransomReference> mount = appendages::TransomMountOf(*wetted);
      if (mount.ok()) hollow = *mount;
    }
    for (const appendages::Hydrofoil& f : set->foils) {
      if (absl::Status s = appendages::CheckHydrofoilClearsHull(f, source->surface); !s.ok()) return s;
      if (hollow) {
        if (absl::Status s = appendages::CheckHydrofoilClearsTransomHollow(f, *hollow); !s.ok()) return s;
      }
    }
    appendage_set = std::move(*set);
  }

  storage::HullRecord record;
  record.surface = mesh::EncodeMesh(source->surface);
  record.id = ContentId(record.surface, *env, request.mass(), source->target_gm_t_m,
                        TransomModelOff(*wetted, request.transom_model()),
                        AppendageKeyText(appendage_set));
  record.name = request.name();
  record.source = source->source;
  record.created_unix_ms = absl::ToUnixMillis(absl::Now());

  v1::Hull hull;
  hull.set_id(record.id);
  hull.set_name(record.name);
  hull.set_source(record.source);
  hull.set_panels(wetted->panel_count());
  hull.set_panels_full_hull(wetted->panel_count() * wetted->symmetry().image_count());
  hull.set_symmetric_y(wetted->symmetry().about_y0);
  hull.set_symmetric_x(wetted->symmetry().about_x0);
  hull.set_transom_edge_segments(static_cast<int>(wetted->transom_edge().size()));
  hull.mutable_environment()->set_water_density_kg_m3(env->water_density_kg_m3);
  hull.mutable_environment()->set_gravity_m_s2(env->gravity_m_s2);
  *hull.mutable_mass() = request.mass();
  ToProto(mesh::ComputeMainDimensions(*wetted), hydrostatics->centre_of_buoyancy_m.x(),
          hull.mutable_particulars());
  ToProto(*hydrostatics, hull.mutable_hydrostatics());
  hull.set_created_unix_ms(record.created_unix_ms);
  *hull.mutable_transom() = TransomToProto(*wetted, *transom, request.transom_model());
  for (std::string& w : mesh::MeshQualityWarnings(*wetted)) hull.add_warnings(std::move(w));
  for (std::string& w : transom->warnings) hull.add_warnings(std::move(w));
  if (!appendage_set.empty()) *hull.mutable_appendages() = request.appendages();
  if (!appendage_set.items.empty()) ToProto(appendage_set.transom, hull.mutable_appendage_mount());
  record.record = hull.SerializeAsString();

  absl::StatusOr<bool> inserted = store_->Insert(record);
  if (!inserted.ok()) return inserted.status();
  v1::RegisterHullResponse response;
  response.set_created(*inserted);
  if (*inserted) {
    *response.mutable_hull() = std::move(hull);
  } else {
    absl::StatusOr<v1::Hull> existing = Get(record.id);
    if (!existing.ok()) return existing.status();
    *response.mutable_hull() = std::move(*existing);
  }
  return response;
}

absl::StatusOr<v1::Hull> HullRegistry::Get(const std::string& id) {
  absl::StatusOr<storage::HullRecord> record = store_->Get(id);
  if (!record.ok()) return record.status();
  return DecodeRecord(*record);
}

absl::StatusOr<std::vector<v1::Hull>> HullRegistry::List() {
  absl::StatusOr<std::vector<storage::HullRecord>> records = store_->List();
  if (!records.ok()) return records.status();
  std::vector<v1::Hull> hulls;
  hulls.reserve(records->size());
  for (const storage::HullRecord& r : *records) {
    absl::StatusOr<v1::Hull> hull = DecodeRecord(r);
    if (!hull.ok()) return hull.status();
    hulls.push_back(std::move(*hull));
  }
  return hulls;
}

absl::StatusOr<std::string> HullRegistry::Delete(const std::string& id) {
  return store_->Delete(id);
}

absl::StatusOr<v1::ExportHullResponse> HullRegistry::Export(const v1::ExportHullRequest& request) {
  absl::StatusOr<mesh::MeshFileFormat> format = FromProto(request.format(), true);
  if (!format.ok()) return format.status();
  absl::StatusOr<storage::HullRecord> record = store_->Get(request.id());
  if (!record.ok()) return record.status();
  absl::StatusOr<mesh::PanelMesh> surface = mesh::DecodeMesh(record->surface);
  if (!surface.ok()) return surface.status();
  absl::StatusOr<mesh::PanelMesh> wetted = mesh::ClipAtWaterplane(*surface, {});
  if (!wetted.ok()) return wetted.status();
  // The VTK pictures draw the appendages too (tag 2); the solver formats keep the hull alone.
  if (*format == mesh::MeshFileFormat::kVtkLegacy || *format == mesh::MeshFileFormat::kVtp) {
    absl::StatusOr<v1::Hull> hull = DecodeRecord(*record);
    if (!hull.ok()) return hull.status();
    absl::StatusOr<appendages::AppendageSet> set = StoredAppendages(*hull);
    if (!set.ok()) return absl::DataLossError(set.status().message());
    if (!set->empty()) *wetted = appendages::WithAppendagePanels(*wetted, *set);
  }
  absl::StatusOr<std::string> bytes = mesh::WriteMesh(
      *wetted, *format, absl::StrCat("Seaway hull ", record->name, " ", record->id.substr(0, 12)));
  if (!bytes.ok()) return bytes.status();
  v1::ExportHullResponse response;
  response.set_data(std::move(*bytes));
  std::string stem;
  for (char c : record->name) {
    stem.push_back(absl::ascii_isalnum(static_cast<unsigned char>(c)) ? c : '_');
  }
  response.set_suggested_name(
      absl::StrCat(stem, ".", std::string(mesh::MeshFileFormatName(*format))));
  return response;
}

}  // namespace seaway::server
