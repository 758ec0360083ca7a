#include "server/coefficient_calculator.h"

#include <optional>
#include <utility>
#include <vector>

#include "absl/strings/str_cat.h"
#include "core/bem/cancel_flag.h"
#include "core/bem/hydrodynamic_coefficients.h"
#include "core/bem/radiation_impulse.h"
#include "core/mesh/attitude.h"
#include "core/motion/seakeeping_model.h"
#include "core/motion/transom_radiation.h"
#include "server/coefficient_request.h"
#include "server/hydrodynamics_conversions.h"
#include "server/stored_hull.h"
#include "server/table_settings.h"

namespace seaway::server {

absl::StatusOr<v1::Coefficients> CoefficientCalculator::Compute(
    const v1::ComputeCoefficientsRequest& request, const TableProgressSink& progress,
    const bem::CancelFlag* cancel) {
  absl::StatusOr<TableRequest> settings = ValidateTableSettings(request.tables());
  if (!settings.ok()) return settings.status();
  absl::StatusOr<CoefficientGrid> grid = ValidateCoefficientGrid(request);
  if (!grid.ok()) return grid.status();
  absl::StatusOr<StoredHull> hull = LoadStoredHull(*hulls_, settings->hull_id);
  if (!hull.ok()) return hull.status();
  absl::StatusOr<PreparedTables> prepared = tables_->Prepare(*hull, *settings, progress);
  if (!prepared.ok()) return prepared.status();

  bem::CoefficientOptions options;
  options.omega_rad_s = grid->omega_rad_s;
  options.headings_deg = grid->headings_deg;
  v1::Coefficients out;
  if (HasRadiiOfGyration(*hull)) {
    absl::StatusOr<mesh::Hydrostatics> hydrostatics = StoredHydrostatics(*hull);
    if (!hydrostatics.ok()) return hydrostatics.status();
    if (hydrostatics->mass_assumed) {
      out.add_warnings(
          "RAOs use mass properties partly assumed at registration (mass = rho V and/or the "
          "centre of gravity defaulted); see `seaway hull show`");
    }
    options.hydrostatics = std::move(*hydrostatics);
  } else {
    out.set_raos_omitted_reason(
        "no RAOs: the hull was registered without radii of gyration (register it with "
        "--gyradius KXX,KYY,KZZ)");
  }
  if (progress) {
    ProgressSnapshot snapshot;
    snapshot.phase = "coefficients";
    snapshot.fraction = 1.0;
    progress(snapshot);
  }
  // The hull's transom model (Hull.transom.model_on): the radiation with the transom flow
  // (core/motion/transom_radiation.h), as the runs use it.
  std::optional<motion::TransomModel> transom;
  std::optional<bem::RadiationImpulseResponse> source_route;
  mesh::Attitude attitude;  // the tables'
  attitude.heave_m = prepared->key.heave_m;
  attitude.trim_rad = prepared->key.trim_rad;
  appendages::PlacedHydrofoils foils;
  if (hull->hull.transom().model_on() || !hull->appendages.foils.empty()) {
    absl::StatusOr<bem::RadiationImpulseResponse> source =
        bem::ComputeRadiationImpulseResponse(*prepared->tables);
    if (!source.ok()) return source.status();
    source_route = *std::move(source);
    absl::StatusOr<appendages::PlacedHydrofoils> placed = FoilsAtAttitude(*hull, attitude);
    if (!placed.ok()) return placed.status();
    foils = *std::move(placed);
    absl::StatusOr<std::optional<motion::TransomModel>> t = motion::TransomModelIfAny(
        *prepared->tables, SurfaceAtAttitude(*hull, attitude), *source_route,
        motion::SeakeepingModelOptions{}.transom_waterline_snap, /*steps=*/0, cancel, foils.wings,
        hull->hull.transom().model_on());
    if (!t.ok()) return t.status();
    if (t->has_value()) {
      transom = std::move(**t);
      options.radiation = &transom->radiation;
      const motion::TransomHydrodynamics* flow = transom->flow.get();
      options.diffraction = [flow](double omega, double heading) { return flow->Diffraction(omega, heading); };
      options.diffraction_modes = flow->modes();
      out.add_warnings(flow->has_foils()
          ? "hydrofoils: the radiation and the diffraction of surge, heave and pitch carry the "
            "hull's source-doublet problem with the foils and their wakes (and the transom flow "
            "when the transom model is on); the other modes do not"
          : "transom model on: the radiation and the diffraction of surge, heave and pitch carry "
            "the transom flow (source-doublet problem with the wake); the other modes do not");
    } else {
      options.radiation = &*source_route;  // no transom: the source route, computed once
    }
  }
  absl::StatusOr<bem::HydrodynamicCoefficients> coefficients =
      bem::ComputeHydrodynamicCoefficients(*prepared->tables, options);
  if (!coefficients.ok()) return coefficients.status();
  ToProto(*prepared, *hull, out.mutable_tables());
  ToProto(*coefficients, &out);
  // The hydrofoils' deflection forces (control derivatives) on the radiation grid.
  if (transom && transom->flow->has_foils()) {
    for (std::size_t i = 0; i < hull->appendages.foils.size(); ++i) {
      const appendages::Hydrofoil& f = hull->appendages.foils[i];
      v1::DeflectionForce* d = out.add_deflection();
      d->set_foil(f.name);
      const Eigen::Vector3d pivot = mesh::BodyToEarth(attitude, Eigen::Vector3d(f.geometry.x_m, 0.0, f.geometry.z_m));
      for (const double w : coefficients->radiation.omega_e_rad_s) {
        if (bem::IsCancelled(cancel)) return absl::CancelledError("coefficients: cancelled in the hydrofoil deflection forces");
        bem::Vector6cd total = bem::Vector6cd::Zero();
        for (std::size_t k = 0; k < foils.wings.size(); ++k) {  // its wings (a fin pair's fins)
          if (foils.owner[k] != static_cast<int>(i)) continue;
          absl::StatusOr<bem::Vector6cd> one = transom->flow->DeflectionForce(static_cast<int>(k), pivot, w);
          if (!one.ok()) return one.status();
          total += *one;
        }
        d->add_omega_e_rad_s(w);
        v1::Complex6* c = d->add_force();
        for (int q = 0; q < 6; ++q) {
          c->add_re(total(q).real());
          c->add_im(total(q).imag());
        }
      }
    }
  }
  return out;
}

}  // namespace seaway::server
