#include "server/appendage_conversions.h"

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace seaway::server {
namespace {

appendages::InterceptorFit FitFromProto(v1::InterceptorFit fit) {
  return fit == v1::INTERCEPTOR_FIT_VILLA_BRIZZOLARA_2009
             ? appendages::InterceptorFit::kVillaBrizzolara2009
             : appendages::InterceptorFit::kDawsonBlount2002;
}

}  // namespace

absl::StatusOr<appendages::AppendageSet> AppendagesFromProto(
    const google::protobuf::RepeatedPtrField<v1::Appendage>& list,
    const appendages::TransomReference& mount) {
  appendages::AppendageSet set;
  set.transom = mount;
  for (int i = 0; i < list.size(); ++i) {
    const v1::Appendage& a = list[i];
    appendages::Appendage out;
    out.name = a.name();
    switch (a.kind_case()) {
      case v1::Appendage::kTrimFlap:
        out.kind = appendages::AppendageKind::kTrimFlap;
        out.flap.chord_m = a.trim_flap().chord_m() + 0.0;  // -0 -> +0 (the id)
        out.flap.span_m = a.trim_flap().span_m() + 0.0;  // -0 -> +0 (the id)
        out.flap.deflection_deg = a.trim_flap().deflection_deg() + 0.0;  // -0 -> +0 (the id)
        break;
      case v1::Appendage::kInterceptor:
        if (!v1::InterceptorFit_IsValid(a.interceptor().fit())) {
          return absl::InvalidArgumentError(absl::StrFormat(
              "appendages[%d].interceptor.fit = %d: allowed INTERCEPTOR_FIT_DAWSON_BLOUNT_2002 (1), "
              "INTERCEPTOR_FIT_VILLA_BRIZZOLARA_2009 (2) or unset",
              i, static_cast<int>(a.interceptor().fit())));
        }
        out.kind = appendages::AppendageKind::kInterceptor;
        out.interceptor.height_m = a.interceptor().height_m() + 0.0;  // -0 -> +0 (the id)
        out.interceptor.span_m = a.interceptor().span_m() + 0.0;  // -0 -> +0 (the id)
        out.interceptor.equivalent_chord_m = a.interceptor().equivalent_chord_m() + 0.0;  // -0 -> +0 (the id)
        out.interceptor.fit = FitFromProto(a.interceptor().fit());
        break;
      case v1::Appendage::kHydrofoil: {
        const v1::Hydrofoil& h = a.hydrofoil();
        appendages::Hydrofoil foil;
        foil.name = a.name();
        foil.geometry.span_m = h.span_m() + 0.0;  // -0 -> +0 (the id), here and below
        foil.geometry.chord_m = h.chord_m() + 0.0;
        foil.geometry.thickness_ratio = h.thickness_ratio() == 0.0 ? 0.12 : h.thickness_ratio();
        foil.geometry.x_m = h.x_m() + 0.0;
        foil.geometry.y_m = h.y_m() + 0.0;
        foil.geometry.z_m = h.z_m() + 0.0;
        foil.geometry.setting_deg = h.setting_deg() + 0.0;
        foil.geometry.chordwise_panels = h.chordwise_panels() == 0 ? 8 : h.chordwise_panels();
        foil.geometry.spanwise_panels = h.spanwise_panels() == 0 ? 6 : h.spanwise_panels();
        set.foils.push_back(std::move(foil));
        continue;
      }
      default:
        return absl::InvalidArgumentError(absl::StrFormat(
            "appendages[%d] (\"%s\"): none of trim_flap, interceptor, hydrofoil is set", i, a.name()));
    }
    set.items.push_back(std::move(out));
  }
  if (absl::Status s = set.Validate(); !s.ok()) return s;
  return set;
}

absl::StatusOr<appendages::AppendageSet> StoredAppendages(const v1::Hull& hull) {
  if (hull.appendages().empty()) return appendages::AppendageSet{};
  const v1::AppendageMount& m = hull.appendage_mount();
  return AppendagesFromProto(hull.appendages(),
                             appendages::TransomReference{m.x_m(), m.z_m(), m.beam_m(),
                                                          m.waterline_length_m()});
}

void ToProto(const appendages::TransomReference& mount, v1::AppendageMount* out) {
  out->set_x_m(mount.x_m);
  out->set_z_m(mount.z_m);
  out->set_beam_m(mount.beam_m);
  out->set_waterline_length_m(mount.waterline_length_m);
}

void HydrofoilLoadToProto(const appendages::Hydrofoil& foil, const Eigen::Vector2d& load,
                          v1::AppendageLoad* out) {
  out->set_name(foil.name);
  out->set_deflection_deg(foil.geometry.setting_deg);
  out->set_lift_n(load(0));
  out->set_drag_n(0.0);
  out->set_x_m(foil.geometry.x_m);
  out->set_z_m(foil.geometry.z_m);
  out->set_pitch_moment_n_m(load(1));
  out->add_warnings("hydrofoil drag is not modelled (lift and moment from the flow solution)");
}

void ToProto(const appendages::AppendageLoad& load, v1::AppendageLoad* out) {
  out->set_name(load.name);
  out->set_deflection_deg(load.deflection_deg);
  out->set_lift_n(load.lift_n);
  out->set_drag_n(load.drag_n);
  out->set_x_m(load.point_m.x());
  out->set_z_m(load.point_m.z());
  out->set_pitch_moment_n_m(load.pitch_moment_nm);
  for (const std::string& w : load.warnings) out->add_warnings(w);
}

std::string AppendageKeyText(const appendages::AppendageSet& set) {
  if (set.empty()) return "";
  std::string text = absl::StrFormat("appendages mount=%.17g,%.17g,%.17g,%.17g", set.transom.x_m,
                                     set.transom.z_m, set.transom.beam_m,
                                     set.transom.waterline_length_m);
  for (const appendages::Appendage& a : set.items) {
    if (a.kind == appendages::AppendageKind::kTrimFlap) {
      absl::StrAppend(&text, absl::StrFormat(" flap:%s:%.17g,%.17g,%.17g", a.name, a.flap.chord_m,
                                             a.flap.span_m, a.flap.deflection_deg));
    } else {
      absl::StrAppend(&text, absl::StrFormat(
                                 " interceptor:%s:%.17g,%.17g,%.17g,%d", a.name, a.interceptor.height_m,
                                 a.interceptor.span_m, a.interceptor.equivalent_chord_m,
                                 static_cast<int>(a.interceptor.fit)));
    }
  }
  for (const appendages::Hydrofoil& f : set.foils) {
    const appendages::HydrofoilGeometry& g = f.geometry;
    absl::StrAppend(&text, absl::StrFormat(" hydrofoil:%s:%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%d", f.name,
                                           g.span_m, g.chord_m, g.thickness_ratio, g.x_m, g.y_m, g.z_m,
                                           g.setting_deg, g.chordwise_panels, g.spanwise_panels));
  }
  return text;
}

}  // namespace seaway::server
