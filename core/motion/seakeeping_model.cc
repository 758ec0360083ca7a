#include "core/motion/seakeeping_model.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "absl/strings/str_format.h"
#include "core/bem/rigid_body.h"
#include "core/motion/transom_radiation.h"

namespace seaway::motion {
namespace {

// Raised cosine over the last `fraction` of samples 0..steps (1 before, 0 at the end), the
// window of bem::RadiationCoefficientsFromImpulse (response_transform.h).
double Taper(int n, int steps, double fraction) {
  if (fraction <= 0.0 || steps <= 0) return 1.0;
  const double start = (1.0 - fraction) * steps;
  if (n <= start) return 1.0;
  const double s = (n - start) / (steps - start);
  return 0.5 * (1.0 + std::cos(3.14159265358979323846 * s));
}

}  // namespace

absl::StatusOr<std::shared_ptr<const SeakeepingModel>> SeakeepingModel::Create(
    const bem::InfluenceTables& tables, const mesh::PanelMesh& hull_surface,
    const mesh::Hydrostatics& hydrostatics, const SeakeepingModelOptions& options) {
  if (!(options.taper_fraction >= 0.0 && options.taper_fraction <= 0.9)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "taper_fraction = %g is outside [0, 0.9]", options.taper_fraction));
  }
  if (!(options.transom_waterline_snap >= 1e-3 && options.transom_waterline_snap <= 0.4)) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "transom_waterline_snap = %g is outside [0.001, 0.4]", options.transom_waterline_snap));
  }
  if (options.cross_flow_strips < 1 || options.cross_flow_strips > 1000) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "cross_flow_strips = %d is outside [1, 1000]", options.cross_flow_strips));
  }
  if (hull_surface.empty()) return absl::InvalidArgumentError("hull_surface has no panels");
  if (hull_surface.symmetry().about_x0) {
    return absl::InvalidArgumentError("hull_surface: x-symmetric (about_x0) meshes are not supported");
  }
  if (tables.options().reference_point_m.norm() != 0.0) {
    return absl::InvalidArgumentError(
        "tables: reference_point_m must be the mesh origin for a seakeeping run");
  }
  absl::StatusOr<bem::RigidBodyMatrices> rb =
      bem::MakeRigidBodyMatrices(hydrostatics, tables.options().reference_point_m);
  if (!rb.ok()) return rb.status();
  bem::RadiationImpulseOptions ro;
  ro.steps = options.radiation_record_steps;
  absl::StatusOr<bem::RadiationImpulseResponse> r = bem::ComputeRadiationImpulseResponse(tables, ro);
  if (!r.ok()) return r.status();
  std::shared_ptr<const TransomHydrodynamics> transom;
  if (options.transom_model || !options.foils.empty()) {
    absl::StatusOr<std::optional<TransomModel>> t = TransomModelIfAny(
        tables, hull_surface, *r, options.transom_waterline_snap, options.radiation_record_steps,
        options.cancel, options.foils, options.transom_model);
    if (!t.ok()) return t.status();
    if (t->has_value()) {
      r = std::move((*t)->radiation);
      transom = (*t)->flow;
    }
  }

  std::shared_ptr<SeakeepingModel> m(new SeakeepingModel());
  m->tables_ = &tables;
  m->hull_surface_ = hull_surface.symmetry().about_y0 ? hull_surface.Mirrored() : hull_surface;
  m->pressure_surface_ = m->hull_surface_;
  if (transom != nullptr && transom->has_transom()) {
    std::vector<mesh::Panel> shell;
    for (const mesh::Panel& p : m->hull_surface_.panels()) {
      if (p.tag != mesh::PanelTag::kTransom) shell.push_back(p);
    }
    m->pressure_surface_ = mesh::PanelMesh(m->hull_surface_.vertices(), std::move(shell),
                                           m->hull_surface_.symmetry(), m->hull_surface_.transom_edge());
  }
  m->hydrostatics_ = hydrostatics;
  m->radiation_ = *std::move(r);
  m->transom_ = std::move(transom);
  m->mass_ = rb->mass;
  m->options_ = options;
  m->options_.cancel = nullptr;  // used by this Create only
  const int steps = m->radiation_.steps;
  m->tapered_f_ = m->radiation_.f;
  for (int n = 0; n <= steps; ++n) m->tapered_f_.row(n) *= Taper(n, steps, options.taper_fraction);
  m->tapered_line_ = m->radiation_.line_kernel;
  for (int n = 0; n < m->tapered_line_.rows(); ++n) {
    m->tapered_line_.row(n) *= Taper(n, steps, options.taper_fraction);
  }
  absl::StatusOr<CrossFlowStrips> strips =
      MakeCrossFlowStrips(tables.wetted(), options.cross_flow_strips);
  if (!strips.ok()) return strips.status();
  m->strips_ = *std::move(strips);
  return std::shared_ptr<const SeakeepingModel>(std::move(m));
}

}  // namespace seaway::motion
