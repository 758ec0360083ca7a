#include "server/run_filter.h"

#include <cmath>
#include <optional>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace seaway::server {
namespace {

// A finite optional bound (absent is fine).
absl::Status CheckFinite(const char* field, bool has, double value) {
  if (has && !std::isfinite(value)) {
    return absl::InvalidArgumentError(
        absl::StrFormat("%s = %g: allowed a finite number", field, value));
  }
  return absl::OkStatus();
}

template <typename T>
absl::Status CheckOrder(const char* min_field, const std::optional<T>& lo, const char* max_field,
                        const std::optional<T>& hi) {
  if (lo && hi && *lo > *hi) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "%s = %s is above %s = %s: allowed min <= max", min_field, absl::StrCat(*lo), max_field,
        absl::StrCat(*hi)));
  }
  return absl::OkStatus();
}

template <typename T>
std::optional<T> Opt(bool has, T value) {
  return has ? std::optional<T>(value) : std::nullopt;
}

}  // namespace

absl::StatusOr<storage::RunFilter> ValidateListRunsRequest(const v1::ListRunsRequest& r) {
  struct Real {
    const char* field;
    bool has;
    double value;
  };
  const Real reals[] = {
      {"speed_min_m_s", r.has_speed_min_m_s(), r.speed_min_m_s()},
      {"speed_max_m_s", r.has_speed_max_m_s(), r.speed_max_m_s()},
      {"heading_min_deg", r.has_heading_min_deg(), r.heading_min_deg()},
      {"heading_max_deg", r.has_heading_max_deg(), r.heading_max_deg()},
      {"hs_min_m", r.has_hs_min_m(), r.hs_min_m()},
      {"hs_max_m", r.has_hs_max_m(), r.hs_max_m()},
      {"tp_min_s", r.has_tp_min_s(), r.tp_min_s()},
      {"tp_max_s", r.has_tp_max_s(), r.tp_max_s()},
  };
  for (const Real& b : reals) {
    if (absl::Status s = CheckFinite(b.field, b.has, b.value); !s.ok()) return s;
  }
  storage::RunFilter f;
  if (!r.hull_id().empty()) f.hull_id = r.hull_id();
  f.speed_min_m_s = Opt(r.has_speed_min_m_s(), r.speed_min_m_s());
  f.speed_max_m_s = Opt(r.has_speed_max_m_s(), r.speed_max_m_s());
  f.heading_min_deg = Opt(r.has_heading_min_deg(), r.heading_min_deg());
  f.heading_max_deg = Opt(r.has_heading_max_deg(), r.heading_max_deg());
  f.hs_min_m = Opt(r.has_hs_min_m(), r.hs_min_m());
  f.hs_max_m = Opt(r.has_hs_max_m(), r.hs_max_m());
  f.tp_min_s = Opt(r.has_tp_min_s(), r.tp_min_s());
  f.tp_max_s = Opt(r.has_tp_max_s(), r.tp_max_s());
  f.created_min_unix_ms = Opt<std::int64_t>(r.has_created_after_unix_ms(), r.created_after_unix_ms());
  f.created_max_unix_ms =
      Opt<std::int64_t>(r.has_created_before_unix_ms(), r.created_before_unix_ms());
  for (absl::Status s :
       {CheckOrder("speed_min_m_s", f.speed_min_m_s, "speed_max_m_s", f.speed_max_m_s),
        CheckOrder("heading_min_deg", f.heading_min_deg, "heading_max_deg", f.heading_max_deg),
        CheckOrder("hs_min_m", f.hs_min_m, "hs_max_m", f.hs_max_m),
        CheckOrder("tp_min_s", f.tp_min_s, "tp_max_s", f.tp_max_s),
        CheckOrder("created_after_unix_ms", f.created_min_unix_ms, "created_before_unix_ms",
                   f.created_max_unix_ms)}) {
    if (!s.ok()) return s;
  }
  if (r.limit() < 0 || r.limit() > kMaxListLimit) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "limit = %d: allowed 0..%d (0 = %d)", r.limit(), kMaxListLimit, kDefaultListLimit));
  }
  f.limit = r.limit() == 0 ? kDefaultListLimit : r.limit();
  return f;
}

}  // namespace seaway::server
