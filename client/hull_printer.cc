#include "client/hull_printer.h"

#include <string_view>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace seaway::client {
namespace {

void Row(std::string& out, std::string_view label, const std::string& value) {
  absl::StrAppendFormat(&out, "  %-28s %s\n", label, value);
}

std::string Length(double m) { return absl::StrFormat("%.4f m", m); }

}  // namespace

std::string FormatHullDetails(const v1::Hull& hull) {
  const v1::Hydrostatics& h = hull.hydrostatics();
  const v1::Particulars& p = hull.particulars();
  std::string out;
  absl::StrAppendFormat(&out, "hull %s\n", hull.id());
  Row(out, "name", hull.name());
  Row(out, "source", hull.source());
  Row(out, "panels",
      absl::StrFormat("%d stored%s, %d on the full hull", hull.panels(),
                      hull.symmetric_y() ? " (half hull, symmetric in y)" : "",
                      hull.panels_full_hull()));
  const v1::Transom& t = hull.transom();
  const std::string as_stored = hull.symmetric_y() ? " (half hull as stored)" : "";
  if (t.panels() > 0 && t.edge_segments() > 0) {
    Row(out, "transom",
        absl::StrFormat("%s: %d panels%s, %.4g m^2, face at x = %.4f m", t.source(), t.panels(),
                        as_stored, t.area_m2(), t.face_x_m()));
    Row(out, "transom edge",
        absl::StrFormat("%d segments, %.4f m long%s, down to %.4f m below the waterline",
                        t.edge_segments(), t.edge_length_m(), as_stored, t.edge_depth_m()));
    Row(out, "transom model", t.model_on() ? "on" : "off");
  } else {
    Row(out, "transom", "none");
  }
  if (!t.report().empty()) Row(out, "transom found by", t.report());
  for (const v1::Appendage& a : hull.appendages()) {
    const v1::AppendageMount& m = hull.appendage_mount();
    if (a.has_trim_flap()) {
      const v1::TrimFlap& f = a.trim_flap();
      Row(out, absl::StrFormat("trim flap %s", a.name()),
          absl::StrFormat("chord %.4g m, span %.4g m (of %.4g m), %.4g deg down, hinged at x = %.4f m, "
                          "z = %.4f m (Savitsky-Brown)",
                          f.chord_m(), f.span_m(), m.beam_m(), f.deflection_deg(), m.x_m(), m.z_m()));
    } else if (a.has_hydrofoil()) {
      const v1::Hydrofoil& h = a.hydrofoil();
      const double t = h.thickness_ratio() == 0.0 ? 0.12 : h.thickness_ratio();
      Row(out, absl::StrFormat("hydrofoil %s", a.name()),
          absl::StrFormat("%s span %.4g m, chord %.4g m, NACA 00%02.0f, quarter chord at x = %.4f m, "
                          "z = %.4f m%s, set %.4g deg nose up (panelled, %d x %d panels per side and "
                          "half span, solved with the hull)",
                          h.y_m() > 0.0 ? "two fins of" : "one foil of", h.span_m(), h.chord_m(), 100.0 * t,
                          h.x_m(), h.z_m(),
                          h.y_m() > 0.0 ? absl::StrFormat(", y = +-%.4f m", h.y_m()) : std::string(),
                          h.setting_deg(), h.chordwise_panels() == 0 ? 8 : h.chordwise_panels(),
                          h.spanwise_panels() == 0 ? 6 : h.spanwise_panels()));
    } else {
      const v1::Interceptor& b = a.interceptor();
      Row(out, absl::StrFormat("interceptor %s", a.name()),
          absl::StrFormat("height %.4g m, span %.4g m (of %.4g m), as a flap of chord %.4g m (%s), "
                          "at x = %.4f m, z = %.4f m",
                          b.height_m(), b.span_m(), m.beam_m(), b.equivalent_chord_m(),
                          b.fit() == v1::INTERCEPTOR_FIT_VILLA_BRIZZOLARA_2009 ? "Villa-Brizzolara"
                                                                               : "Dawson-Blount",
                          m.x_m(), m.z_m()));
    }
  }
  Row(out, "water density, gravity",
      absl::StrFormat("%.1f kg/m^3, %.4f m/s^2", hull.environment().water_density_kg_m3(),
                      hull.environment().gravity_m_s2()));
  out += "main dimensions (mesh frame: x forward, y port, z up, z = 0 waterline)\n";
  Row(out, "waterline length L_wl", Length(p.length_wl_m()));
  Row(out, "waterline beam B_wl", Length(p.beam_wl_m()));
  Row(out, "draft T", Length(p.draft_m()));
  out += "hydrostatics\n";
  Row(out, "volume",
      absl::StrFormat("%.6g m^3 (estimates x, y, z: %.9g, %.9g, %.9g)", h.volume_m3(),
                      h.volume_estimates_m3().x(), h.volume_estimates_m3().y(),
                      h.volume_estimates_m3().z()));
  Row(out, "displacement", absl::StrFormat("%.6g t", h.displacement_kg() / 1000.0));
  Row(out, "wetted area",
      absl::StrFormat("%.6g m^2 (transom %.4g m^2)", h.wetted_area_m2(), h.transom_area_m2()));
  Row(out, "LCB, TCB, VCB", absl::StrFormat("%.4f, %.4f, %.4f m", h.lcb_m(), h.tcb_m(), h.vcb_m()));
  Row(out, "LCB from aft end of waterline", Length(p.lcb_from_aft_m()));
  Row(out, "waterplane area", absl::StrFormat("%.6g m^2", h.waterplane_area_m2()));
  Row(out, "LCF, TCF", absl::StrFormat("%.4f, %.4f m", h.lcf_m(), h.tcf_m()));
  Row(out, "waterplane I_T, I_L",
      absl::StrFormat("%.6g, %.6g m^4", h.waterplane_it_m4(), h.waterplane_il_m4()));
  Row(out, "KB, BM_T, BM_L",
      absl::StrFormat("%.4f, %.4f, %.4f m", h.kb_m(), h.bm_t_m(), h.bm_l_m()));
  Row(out, "mass",
      absl::StrFormat("%.6g t%s", h.mass_kg() / 1000.0,
                      h.mass_assumed() ? " (defaults assumed, see docs)" : ""));
  Row(out, "centre of gravity",
      absl::StrFormat("(%.4f, %.4f, %.4f) m, KG %.4f m", h.centre_of_gravity_m().x(),
                      h.centre_of_gravity_m().y(), h.centre_of_gravity_m().z(), h.kg_m()));
  Row(out, "GM_T, GM_L", absl::StrFormat("%.4f, %.4f m", h.gm_t_m(), h.gm_l_m()));
  out += "restoring matrix C about the origin (SI: N/m, N, N m/rad; rows/cols 1..6)\n";
  for (int i = 0; i < 6 && h.restoring_size() == 36; ++i) {
    out += " ";
    for (int j = 0; j < 6; ++j) absl::StrAppendFormat(&out, " %13.5e", h.restoring(6 * i + j));
    out += "\n";
  }
  for (const std::string& w : hull.warnings()) absl::StrAppend(&out, "warning: ", w, "\n");
  return out;
}

std::string FormatHullTable(const std::vector<v1::Hull>& hulls) {
  std::string out = absl::StrFormat("%-12s  %-20s  %7s  %12s  %12s  %s\n", "ID", "NAME", "PANELS",
                                    "VOLUME_M3", "GM_T_M", "SOURCE");
  for (const v1::Hull& h : hulls) {
    absl::StrAppendFormat(&out, "%-12s  %-20s  %7d  %12.5g  %12.4f  %s\n", h.id().substr(0, 12),
                          h.name(), h.panels(), h.hydrostatics().volume_m3(),
                          h.hydrostatics().gm_t_m(), h.source());
  }
  if (hulls.empty()) out += "(no hulls)\n";
  return out;
}

void WriteHullJson(const v1::Hull& hull, JsonWriter& json) {
  const v1::Hydrostatics& h = hull.hydrostatics();
  const v1::Particulars& p = hull.particulars();
  auto vec = [&json](const v1::Vector3& v) {
    json.BeginArray().Number(v.x()).Number(v.y()).Number(v.z()).EndArray();
  };
  json.BeginObject();
  json.Key("id").String(hull.id());
  json.Key("name").String(hull.name());
  json.Key("source").String(hull.source());
  json.Key("panels").Integer(hull.panels());
  json.Key("panels_full_hull").Integer(hull.panels_full_hull());
  json.Key("symmetric_y").Bool(hull.symmetric_y());
  json.Key("symmetric_x").Bool(hull.symmetric_x());
  json.Key("transom_edge_segments").Integer(hull.transom_edge_segments());
  const v1::Transom& t = hull.transom();
  json.Key("transom").BeginObject();
  json.Key("source").String(t.source());
  json.Key("panels").Integer(t.panels());
  json.Key("edge_segments").Integer(t.edge_segments());
  json.Key("edge_length_m").Number(t.edge_length_m());
  json.Key("face_x_m").Number(t.face_x_m());
  json.Key("edge_depth_m").Number(t.edge_depth_m());
  json.Key("area_m2").Number(t.area_m2());
  json.Key("model_on").Bool(t.model_on());
  json.Key("report").String(t.report());
  json.EndObject();
  json.Key("appendages").BeginArray();
  for (const v1::Appendage& a : hull.appendages()) {
    json.BeginObject().Key("name").String(a.name());
    if (a.has_trim_flap()) {
      json.Key("kind").String("trim_flap")
          .Key("chord_m").Number(a.trim_flap().chord_m())
          .Key("span_m").Number(a.trim_flap().span_m())
          .Key("deflection_deg").Number(a.trim_flap().deflection_deg());
    } else if (a.has_hydrofoil()) {
      const v1::Hydrofoil& h = a.hydrofoil();
      json.Key("kind").String("hydrofoil")
          .Key("span_m").Number(h.span_m())
          .Key("chord_m").Number(h.chord_m())
          .Key("thickness_ratio").Number(h.thickness_ratio() == 0.0 ? 0.12 : h.thickness_ratio())
          .Key("x_m").Number(h.x_m())
          .Key("y_m").Number(h.y_m())
          .Key("z_m").Number(h.z_m())
          .Key("setting_deg").Number(h.setting_deg())
          .Key("chordwise_panels").Integer(h.chordwise_panels() == 0 ? 8 : h.chordwise_panels())
          .Key("spanwise_panels").Integer(h.spanwise_panels() == 0 ? 6 : h.spanwise_panels());
    } else {
      json.Key("kind").String("interceptor")
          .Key("height_m").Number(a.interceptor().height_m())
          .Key("span_m").Number(a.interceptor().span_m())
          .Key("equivalent_chord_m").Number(a.interceptor().equivalent_chord_m())
          .Key("fit").String(a.interceptor().fit() == v1::INTERCEPTOR_FIT_VILLA_BRIZZOLARA_2009
                                 ? "villa-brizzolara" : "dawson-blount");
    }
    json.EndObject();
  }
  json.EndArray();
  json.Key("water_density_kg_m3").Number(hull.environment().water_density_kg_m3());
  json.Key("gravity_m_s2").Number(hull.environment().gravity_m_s2());
  json.Key("length_wl_m").Number(p.length_wl_m());
  json.Key("beam_wl_m").Number(p.beam_wl_m());
  json.Key("draft_m").Number(p.draft_m());
  json.Key("x_aft_wl_m").Number(p.x_aft_wl_m());
  json.Key("lcb_from_aft_m").Number(p.lcb_from_aft_m());
  json.Key("volume_m3").Number(h.volume_m3());
  json.Key("volume_estimates_m3");
  vec(h.volume_estimates_m3());
  json.Key("displacement_kg").Number(h.displacement_kg());
  json.Key("wetted_area_m2").Number(h.wetted_area_m2());
  json.Key("transom_area_m2").Number(h.transom_area_m2());
  json.Key("lcb_m").Number(h.lcb_m());
  json.Key("tcb_m").Number(h.tcb_m());
  json.Key("vcb_m").Number(h.vcb_m());
  json.Key("waterplane_area_m2").Number(h.waterplane_area_m2());
  json.Key("lcf_m").Number(h.lcf_m());
  json.Key("tcf_m").Number(h.tcf_m());
  json.Key("waterplane_it_m4").Number(h.waterplane_it_m4());
  json.Key("waterplane_il_m4").Number(h.waterplane_il_m4());
  json.Key("keel_z_m").Number(h.keel_z_m());
  json.Key("kb_m").Number(h.kb_m());
  json.Key("bm_t_m").Number(h.bm_t_m());
  json.Key("bm_l_m").Number(h.bm_l_m());
  json.Key("mass_kg").Number(h.mass_kg());
  json.Key("centre_of_gravity_m");
  vec(h.centre_of_gravity_m());
  json.Key("radii_of_gyration_m");
  vec(h.radii_of_gyration_m());
  json.Key("mass_assumed").Bool(h.mass_assumed());
  json.Key("kg_m").Number(h.kg_m());
  json.Key("gm_t_m").Number(h.gm_t_m());
  json.Key("gm_l_m").Number(h.gm_l_m());
  json.Key("restoring").BeginArray();
  for (int i = 0; i < 6 && h.restoring_size() == 36; ++i) {
    json.BeginArray();
    for (int j = 0; j < 6; ++j) json.Number(h.restoring(6 * i + j));
    json.EndArray();
  }
  json.EndArray();
  json.Key("created_unix_ms").Integer(hull.created_unix_ms());
  json.Key("warnings").BeginArray();
  for (const std::string& w : hull.warnings()) json.String(w);
  json.EndArray();
  json.EndObject();
}

}  // namespace seaway::client
