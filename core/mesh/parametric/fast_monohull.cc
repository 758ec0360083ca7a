#include "core/mesh/parametric/fast_monohull.h"

#include <cmath>

#include "absl/strings/str_format.h"
#include "core/mesh/parametric/fast_monohull_form.h"
#include "core/mesh/parametric/primitives.h"

namespace seaway::mesh {
namespace {

constexpr double kMaxFreeboardM = 20.0;

// The form parameters. L_wl, B_wl/2 and the maximum drafts are Table 1's; xi_a is a design
// choice (docs/hulls.md: why the shared aft body is the aft 25%); the others were fitted to
// Table 1's volume, wetted area and LCB of both hulls at once, within design bounds, by
// FastMonohullFitTest.RefitFormParameters (tests/verification/fast_monohull_particulars_test.cc).
// "At bound" marks a value the fit pressed against its design bound.

// The shared aft body, xi in [0, 0.25].
constexpr AftBodyForm kAftBody{
    /*length_wl_m=*/55.0,
    /*half_beam_max_m=*/4.23,
    /*aft_body_end_xi=*/0.25,
    /*transom_half_beam_m=*/4.23,         // at bound: full-beam transom
    /*join_keel_depth_m=*/2.1508,         // level keel aft, 2.15 m
    /*transom_keel_rise_m=*/0.0,          // at bound
    /*transom_chine_height_ratio=*/0.30,  // at bound: deadrise 8.7 deg at the transom
    /*chine_height_ratio=*/0.5462,        // deadrise 15.5 deg at xi_a
    /*flare_deg=*/0.0,                    // at bound: vertical topsides aft
    /*transom_section_exponent=*/2.5,     // at bound: firm bilges at the transom
    /*section_exponent=*/1.3130,
};

// The PHF's conventional bow: parallel body to eta 0.40, keel down to 2.66 m at eta 0.2, then
// a cut-up forefoot to a raked stem; lightly flared, slightly hollow forward sections.
constexpr ForeBodyForm kPhfForeBody{
    /*stem=*/StemKind::kRaked,
    /*waterline_parallel_eta=*/0.4002,
    /*waterline_exponent=*/1.9598,
    /*waterline_hollowness=*/1.3362,
    /*keel_depth_max_m=*/2.66,
    /*max_draft_eta=*/0.20,  // at bound
    /*keel_exponent=*/6.0764,
    /*bow_chine_height_ratio=*/0.20,  // at bound
    /*bow_flare_deg=*/11.723,
    /*bow_section_exponent=*/0.70,  // at bound
};

// The AXE's axe bow: parallel body to eta 0.33, keel deepening to the 4.38 m forefoot of a
// vertical stem, wall-sided (flare dying out) fine sections.
constexpr ForeBodyForm kAxeForeBody{
    /*stem=*/StemKind::kVertical,
    /*waterline_parallel_eta=*/0.3310,
    /*waterline_exponent=*/1.9206,
    /*waterline_hollowness=*/1.0,  // at bound
    /*keel_depth_max_m=*/4.38,
    /*max_draft_eta=*/1.0,  // unused (the forefoot is the deepest point)
    /*keel_exponent=*/3.6226,
    /*bow_chine_height_ratio=*/0.5422,
    /*bow_flare_deg=*/0.0,         // unused (wall-sided forward)
    /*bow_section_exponent=*/1.5,  // at bound
};

}  // namespace

FastMonohullParticulars PublishedParticulars(FastMonohullKind kind) {
  if (kind == FastMonohullKind::kAxe) {
    return {55.00, 8.46, 4.38, 517.4, 512.84, 24.36, 1.52};
  }
  return {55.00, 8.46, 2.66, 516.0, 480.58, 22.41, 1.52};
}

FastMonohullForm FittedFastMonohullForm(FastMonohullKind kind) {
  return {kAftBody, kind == FastMonohullKind::kAxe ? kAxeForeBody : kPhfForeBody};
}

absl::StatusOr<PanelMesh> MakeFastMonohull(const FastMonohullSpec& spec) {
  if (absl::Status s = ValidatePanelCount(spec.panels); !s.ok()) return s;
  if (!std::isfinite(spec.freeboard_m) || !(spec.freeboard_m > 0.0) ||
      spec.freeboard_m > kMaxFreeboardM) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "freeboard_m = %g m: must be finite and in (0, %g]", spec.freeboard_m, kMaxFreeboardM));
  }
  const FastMonohullForm form = FittedFastMonohullForm(spec.kind);
  return MeshFastMonohullForm(form, GridFor(spec.panels, form.aft), spec.freeboard_m);
}

}  // namespace seaway::mesh
