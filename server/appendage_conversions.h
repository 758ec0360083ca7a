#pragma once
// The hull's appendages (transom appendages and hydrofoils) between the wire (hull.proto Appendage, AppendageMount,
// AppendageLoad) and the core (core/appendages/appendage_set.h), and their part of the hull's
// content id.

#include <string>

#include <Eigen/Core>

#include "absl/status/statusor.h"
#include "core/appendages/appendage_set.h"
#include "google/protobuf/repeated_field.h"
#include "seaway/v1/hull.pb.h"

namespace seaway::server {

// The set on `mount` (used by trim flaps and interceptors only): INVALID_ARGUMENT naming
// "appendages[i]" for an unset kind, and the core's errors (appendage <name>.field, its value
// and range) otherwise. A hydrofoil's unset thickness and panel counts take their defaults
// (0.12, 8, 6).
absl::StatusOr<appendages::AppendageSet> AppendagesFromProto(
    const google::protobuf::RepeatedPtrField<v1::Appendage>& appendages,
    const appendages::TransomReference& mount);

// The stored hull's set (hull.appendages on hull.appendage_mount; empty without appendages).
absl::StatusOr<appendages::AppendageSet> StoredAppendages(const v1::Hull& hull);

void ToProto(const appendages::TransomReference& mount, v1::AppendageMount* out);
void ToProto(const appendages::AppendageLoad& load, v1::AppendageLoad* out);
// A hydrofoil's calm-water load (lift N, pitch moment N m; motion::CalmWaterResult::foil_loads).
void HydrofoilLoadToProto(const appendages::Hydrofoil& foil, const Eigen::Vector2d& load,
                          v1::AppendageLoad* out);

// Canonical text of a set for the content id ("" for none): every field at full precision.
std::string AppendageKeyText(const appendages::AppendageSet& set);

}  // namespace seaway::server
