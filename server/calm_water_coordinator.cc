#include "server/calm_water_coordinator.h"

#include <cmath>
#include <string>

#include "absl/strings/str_format.h"
#include "absl/time/clock.h"
#include "server/calm_water_code_version.h"
#include "server/appendage_conversions.h"
#include "server/calm_water_request.h"
#include "server/cancel_watcher.h"
#include "server/request_log.h"
#include "server/stored_hull.h"
#include "storage/content_hash.h"

namespace seaway::server {
namespace {

constexpr double kPi = 3.14159265358979323846;

void ToProto(const mesh::Attitude& a, v1::Attitude* out) {
  out->set_heave_m(a.heave_m);
  out->set_trim_deg(a.trim_rad * 180.0 / kPi);
}

absl::Status ClientGone() {
  return absl::CancelledError("the client cancelled the calm-water request");
}

}  // namespace

absl::StatusOr<v1::CalmWaterResult> CalmWaterCoordinator::Resolve(
    const StoredHull& hull, const mesh::Hydrostatics& hydrostatics, double u, double time_step_s,
    int memory_steps, int max_iterations, const CalmWaterIterationSink& progress,
    const bem::CancelFlag* cancel) {
  const double g = hull.environment.gravity_m_s2;
  const double rho = hull.environment.water_density_kg_m3;
  const double length = hull.hull.particulars().length_wl_m();
  const std::string key =
      CalmWaterKeyText(hull.id, u, time_step_s, memory_steps, g, rho, kCalmWaterCodeVersion);
  const std::string id = storage::Sha256Hex(key);
  absl::StatusOr<std::optional<storage::CalmWaterRow>> stored = results_->Find(id);
  if (!stored.ok()) return stored.status();
  v1::CalmWaterResult r;
  if (stored->has_value()) {
    if (!r.ParseFromString((*stored)->result)) {
      return absl::DataLossError(
          absl::StrFormat("calm-water result %s: the stored record is damaged", id));
    }
    r.set_speed_index(0);
    r.set_cached(true);
    r.set_stored(true);
    r.set_hull_name(hull.hull.name());
    return r;
  }

  motion::CalmWaterOptions options;
  options.time_step_s = time_step_s;
  options.memory_steps = memory_steps;
  options.gravity_m_s2 = g;
  options.density_kg_m3 = rho;
  options.threads = threads_;
  options.max_iterations = max_iterations;
  // The hull's transom-model switch (Hull.transom.model_on: on by default for a hull with a
  // transom, off on request or without one); part of the key through the hull id.
  options.transom_model = hull.hull.transom().model_on();
  options.cancel = cancel;
  options.appendages = hull.appendages;
  bool gone = false;
  absl::StatusOr<motion::CalmWaterResult> result = solver_->Solve(
      hull, hydrostatics.mass, u, options,
      [&](int iteration, const motion::CalmWaterIteration& step) {
        if (!gone && progress) gone = !progress(iteration, step);
      });
  // A solve that finished is stored even when its client left meanwhile (minutes of work);
  // the caller sees the client gone and answers CANCELLED.
  if (!result.ok() && (gone || bem::IsCancelled(cancel))) return ClientGone();
  if (!result.ok()) return result.status();
  if (!result->converged) {  // the core reports this as FAILED_PRECONDITION; defensive
    return absl::FailedPreconditionError(absl::StrFormat(
        "calm water at U = %g m/s: the iteration did not converge", u));
  }
  r.set_speed_m_s(u);
  r.set_length_m(length);
  r.set_froude_number(length > 0.0 ? u / std::sqrt(g * length) : 0.0);
  r.set_trim_deg(result->trim_deg);
  r.set_rise_of_cog_m(result->rise_of_cog_m);
  ToProto(result->rest, r.mutable_rest());
  ToProto(result->running, r.mutable_running());
  r.set_iterations(static_cast<int>(result->iterations.size()));
  r.set_converged(true);
  r.set_residual_heave_m(result->residual_step(0));
  r.set_residual_trim_deg(result->residual_step(1) * 180.0 / kPi);
  r.set_settled_within_noise(result->settled_within_noise);
  r.set_seconds(result->seconds);
  r.set_result_id(id);
  r.set_time_step_s(time_step_s);
  r.set_memory_steps(memory_steps);
  r.set_hull_id(hull.id);
  for (const appendages::AppendageLoad& load : result->appendage_loads) {
    ToProto(load, r.add_appendage_loads());
  }
  for (std::size_t i = 0; i < result->foil_loads.size() && i < hull.appendages.foils.size(); ++i) {
    HydrofoilLoadToProto(hull.appendages.foils[i], result->foil_loads[i], r.add_appendage_loads());
  }

  storage::CalmWaterRow row;
  row.id = id;
  row.key_text = key;
  row.hull_id = hull.id;
  row.speed_m_s = u;
  row.time_step_s = time_step_s;
  row.memory_steps = memory_steps;
  row.code_version = kCalmWaterCodeVersion;
  row.trim_deg = result->trim_deg;
  row.rise_of_cog_m = result->rise_of_cog_m;
  row.seconds = result->seconds;
  row.created_unix_ms = absl::ToUnixMillis(absl::Now());
  row.result = r.SerializeAsString();  // speed_index, cached, stored, name set per answer
  absl::StatusOr<bool> inserted = results_->Insert(row);
  if (!inserted.ok()) {
    LogLine(absl::StrFormat("calm water %s: not stored: %s", id.substr(0, 12),
                            inserted.status().ToString()));
  }
  r.set_speed_index(0);
  r.set_stored(inserted.ok());
  r.set_hull_name(hull.hull.name());
  return r;
}

absl::Status CalmWaterCoordinator::Run(const v1::CalmWaterRequest& request,
                                       CalmWaterStream& stream) {
  absl::StatusOr<CalmWaterSpec> spec = ValidateCalmWaterRequest(request);
  if (!spec.ok()) return spec.status();
  absl::StatusOr<StoredHull> hull = LoadStoredHull(*hulls_, spec->hull_id);
  if (!hull.ok()) return hull.status();
  absl::StatusOr<mesh::Hydrostatics> hydrostatics = StoredHydrostatics(*hull);
  if (!hydrostatics.ok()) return hydrostatics.status();

  // The iterations build tables for tens of seconds each; a client that leaves stops them.
  CancelWatcher watcher([&stream] { return stream.Cancelled(); }, absl::Milliseconds(250));
  for (std::size_t i = 0; i < spec->speeds_m_s.size(); ++i) {
    if (stream.Cancelled()) return ClientGone();
    const double u = spec->speeds_m_s[i];
    const int index = static_cast<int>(i);
    absl::StatusOr<v1::CalmWaterResult> result = Resolve(
        *hull, *hydrostatics, u, spec->time_step_s, spec->memory_steps, spec->max_iterations,
        [&](int iteration, const motion::CalmWaterIteration& step) {
          if (stream.Cancelled()) return false;
          v1::CalmWaterResponse p;
          v1::CalmWaterProgress* m = p.mutable_progress();
          m->set_speed_index(index);
          m->set_speed_m_s(u);
          m->set_iteration(iteration);
          ToProto(step.attitude, m->mutable_attitude());
          m->set_imbalance_heave_n(step.imbalance(0));
          m->set_imbalance_pitch_n_m(step.imbalance(1));
          return stream.Write(p);
        },
        watcher.flag());
    if (stream.Cancelled()) return ClientGone();
    if (!result.ok()) {
      if (result.status().code() == absl::StatusCode::kCancelled) return result.status();
      return absl::Status(result.status().code(),
                          absl::StrFormat("speeds_m_s[%d] = %g m/s: %s", index, u,
                                          result.status().message()));
    }
    v1::CalmWaterResponse response;
    *response.mutable_result() = *std::move(result);
    response.mutable_result()->set_speed_index(index);
    if (!stream.Write(response)) return ClientGone();
  }
  return absl::OkStatus();
}

}  // namespace seaway::server
