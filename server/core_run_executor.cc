#include "server/core_run_executor.h"

#include <utility>

#include "absl/strings/str_format.h"
#include "core/mesh/attitude.h"
#include "core/motion/seakeeping_run.h"
#include "server/cancel_watcher.h"
#include "server/stored_hull.h"
#include "server/hydrodynamics_conversions.h"

namespace seaway::server {
namespace {

// How often the client is asked whether it has gone while the model is built.
constexpr absl::Duration kModelWatchPeriod = absl::Milliseconds(250);

motion::RunSettings MakeRunSettings(const StoredHull& hull, const RunSpec& spec) {
  motion::RunSettings s;
  s.duration_s = spec.duration_s;
  s.free_modes = spec.free_modes;
  s.points = spec.points;
  s.froude_krylov = spec.froude_krylov;
  s.route = spec.route == RunRoute::kDirect ? motion::DisturbanceRoute::kDirect
                                            : motion::DisturbanceRoute::kResponse;
  s.ramp_s = spec.ramp_s;
  s.transient_s = spec.transient_s;
  s.cross_flow_cd = spec.cross_flow_cd;
  s.linear_damping = spec.linear_damping;
  s.quadratic_damping = spec.quadratic_damping;
  s.batch_steps = kRunBatchSteps;
  // The hull's trim flaps and interceptors, placed with it at the run's attitude.
  s.appendages = hull.appendages;
  s.attitude = spec.tables.attitude;
  s.propulsion = spec.propulsion;
  if (s.propulsion.enabled && !IsZeroAttitude(spec.tables.attitude)) {
    s.propulsion.point_m = mesh::BodyToEarth(spec.tables.attitude, s.propulsion.point_m);
    s.propulsion.shaft_angle_deg -= spec.tables.attitude.trim_rad * 180.0 / 3.14159265358979323846;
  }
  // Points are given in the hull's own frame and ride with it: placed at the run's attitude
  // (stored_hull.h SurfaceAtAttitude), so their channels are about the placed position.
  if (!IsZeroAttitude(spec.tables.attitude)) {
    for (motion::OutputPoint& p : s.points) {
      p.position_m = mesh::BodyToEarth(spec.tables.attitude, p.position_m);
    }
  }
  return s;
}

}  // namespace

std::size_t CoreRunExecutor::models() const {
  absl::MutexLock lock(&mutex_);
  return models_.size();
}

absl::StatusOr<std::shared_ptr<const motion::SeakeepingModel>> CoreRunExecutor::Model(
    const StoredHull& hull, const PreparedTables& prepared, const bem::CancelFlag* cancel) {
  const std::string key = prepared.key.Text();
  absl::MutexLock lock(&mutex_);
  auto it = models_.find(key);
  if (it != models_.end()) return it->second.model;
  // The hull at the tables' attitude (zero: exactly the registered surface and hydrostatics):
  // surface, wetted mesh, hydrostatics and mass properties in one frame (stored_hull.h).
  mesh::Attitude attitude;
  attitude.heave_m = prepared.key.heave_m;
  attitude.trim_rad = prepared.key.trim_rad;
  absl::StatusOr<mesh::Hydrostatics> hydrostatics =
      HydrostaticsAtAttitude(hull, prepared.tables->wetted(), attitude);
  if (!hydrostatics.ok()) return hydrostatics.status();
  // The hull's transom model switch (Hull.transom.model_on) reaches the radiation.
  motion::SeakeepingModelOptions model_options;
  model_options.transom_model = hull.hull.transom().model_on();
  model_options.cancel = cancel;
  // The hull's hydrofoils ride with it, in the source-doublet problem of the radiation.
  absl::StatusOr<appendages::PlacedHydrofoils> foils = FoilsAtAttitude(hull, attitude);
  if (!foils.ok()) return foils.status();
  model_options.foils = std::move(foils->wings);
  absl::StatusOr<std::shared_ptr<const motion::SeakeepingModel>> model =
      motion::SeakeepingModel::Create(*prepared.tables, SurfaceAtAttitude(hull, attitude),
                                      *hydrostatics, model_options);
  if (!model.ok()) return model.status();
  models_[key] = CachedModel{prepared.tables, *model};
  return *model;
}

absl::StatusOr<motion::RunResult> CoreRunExecutor::Execute(
    const StoredHull& hull, const RunSpec& spec,
    const std::vector<waves::WaveComponent>& components, RunObserver& observer) {
  bool stopped = false;
  absl::StatusOr<PreparedTables> prepared =
      tables_->Prepare(hull, spec.tables, [&](const ProgressSnapshot& snapshot) {
        stopped = stopped || !observer.OnTablesProgress(snapshot);
        return !stopped;
      });
  if (stopped) return absl::CancelledError("the client stopped waiting for the tables");
  if (!prepared.ok()) return prepared.status();
  absl::StatusOr<std::shared_ptr<const motion::SeakeepingModel>> model;
  {
    // The model of a transom hull takes tens of seconds (its source-doublet tables and wake
    // memory); a client that leaves meanwhile stops it.
    CancelWatcher watcher([&observer] { return observer.ClientGone(); }, kModelWatchPeriod);
    model = Model(hull, *prepared, watcher.flag());
    if (watcher.fired()) {
      return absl::CancelledError("the client left while the seakeeping model was built");
    }
  }
  if (!model.ok()) return model.status();

  const motion::RunSettings settings = MakeRunSettings(hull, spec);
  absl::StatusOr<std::vector<motion::ChannelInfo>> channels =
      motion::RunChannels(**model, settings);
  if (!channels.ok()) return channels.status();
  RunStart start;
  start.channels = *channels;
  start.time_step_s = (*model)->time_step_s();
  start.steps = spec.steps;
  ToProto(*prepared, hull, &start.tables);
  if (!observer.OnStart(start)) return absl::CancelledError("the run was stopped before it began");
  return motion::RunSeakeeping(**model, components, settings,
                               [&](const motion::RunBatch& batch) { return observer.OnBatch(batch); });
}

}  // namespace seaway::server
