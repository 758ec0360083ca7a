#pragma once
// The server's metrics in the Prometheus text exposition format (version 0.0.4), served on a
// separate port by metrics_http.h:
//   seaway_requests_total{method, code}        counter, every finished RPC (metrics_interceptor.h)
//   seaway_request_duration_seconds{method}    histogram of the same RPCs' wall time
//   and the values registered with AddGauge / AddCounter, read at each scrape (queue depth,
//   tables in memory, cache hits, resident memory, ...).
// Thread-safe. Names and labels are the caller's; label values are escaped as the format needs.

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "absl/base/thread_annotations.h"
#include "absl/synchronization/mutex.h"

namespace seaway::server {

class Metrics {
 public:
  // Upper bounds of the duration histogram's buckets, s (the +Inf bucket is implied).
  static const std::vector<double>& DurationBuckets();

  // One finished RPC: method as gRPC names it ("/seaway.v1.RunService/Run"), code as absl
  // names it ("OK", "NOT_FOUND"), wall seconds >= 0.
  void ObserveRequest(std::string_view method, std::string_view code, double seconds);

  // A value read at every scrape. name: [a-zA-Z_:][a-zA-Z0-9_:]*; help: one line. `read` must
  // be thread-safe and must not call back into this object.
  void AddGauge(std::string name, std::string help, std::function<double()> read);
  void AddCounter(std::string name, std::string help, std::function<double()> read);

  // The whole page, families in a fixed order (registration order, then the request families).
  std::string Render() const;

 private:
  struct Histogram {
    std::vector<std::int64_t> bucket_counts;  // per bucket, not cumulative; last = +Inf
    double sum = 0.0;
    std::int64_t count = 0;
  };
  struct Reader {
    std::string name, help, type;
    std::function<double()> read;
  };
  mutable absl::Mutex mutex_;
  std::map<std::pair<std::string, std::string>, std::int64_t> requests_ ABSL_GUARDED_BY(mutex_);
  std::map<std::string, Histogram> durations_ ABSL_GUARDED_BY(mutex_);
  std::vector<Reader> readers_ ABSL_GUARDED_BY(mutex_);
};

// A label value escaped for the text format (backslash, double quote, newline).
std::string EscapeLabelValue(std::string_view value);

// Resident set size of this process from /proc/self/statm, bytes (0 if unreadable).
double ResidentMemoryBytes();

}  // namespace seaway::server
