#include "server/metrics.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace seaway::server {
namespace {

// A sample value: integers in full, others in their shortest round-trip form, "+Inf".
std::string Sample(double v) {
  if (v == std::numeric_limits<double>::infinity()) return "+Inf";
  if (v == std::floor(v) && std::abs(v) < 1e15) return absl::StrFormat("%.0f", v);  // counts, bytes
  for (int digits = 1; digits < 17; ++digits) {
    std::string s = absl::StrFormat("%.*g", digits, v);
    if (std::strtod(s.c_str(), nullptr) == v) return s;
  }
  return absl::StrFormat("%.17g", v);
}

}  // namespace

const std::vector<double>& Metrics::DurationBuckets() {
  static const std::vector<double> b = {0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5,
                                        1.0,   2.5,    5.0,   10.0, 30.0,  60.0, 300.0, 1800.0};
  return b;
}

void Metrics::ObserveRequest(std::string_view method, std::string_view code, double seconds) {
  const std::vector<double>& bounds = DurationBuckets();
  std::size_t bucket = bounds.size();
  for (std::size_t i = 0; i < bounds.size(); ++i) {
    if (seconds <= bounds[i]) {
      bucket = i;
      break;
    }
  }
  absl::MutexLock lock(&mutex_);
  ++requests_[{std::string(method), std::string(code)}];
  Histogram& h = durations_[std::string(method)];
  if (h.bucket_counts.empty()) h.bucket_counts.assign(bounds.size() + 1, 0);
  ++h.bucket_counts[bucket];
  h.sum += seconds;
  ++h.count;
}

void Metrics::AddGauge(std::string name, std::string help, std::function<double()> read) {
  absl::MutexLock lock(&mutex_);
  readers_.push_back({std::move(name), std::move(help), "gauge", std::move(read)});
}

void Metrics::AddCounter(std::string name, std::string help, std::function<double()> read) {
  absl::MutexLock lock(&mutex_);
  readers_.push_back({std::move(name), std::move(help), "counter", std::move(read)});
}

std::string Metrics::Render() const {
  absl::MutexLock lock(&mutex_);
  std::string out;
  for (const Reader& r : readers_) {
    absl::StrAppend(&out, "# HELP ", r.name, " ", r.help, "\n# TYPE ", r.name, " ", r.type, "\n",
                    r.name, " ", Sample(r.read()), "\n");
  }
  absl::StrAppend(&out,
                  "# HELP seaway_requests_total Finished RPCs by method and status code.\n"
                  "# TYPE seaway_requests_total counter\n");
  for (const auto& [key, n] : requests_) {
    absl::StrAppend(&out, "seaway_requests_total{method=\"", EscapeLabelValue(key.first),
                    "\",code=\"", EscapeLabelValue(key.second), "\"} ", n, "\n");
  }
  absl::StrAppend(&out,
                  "# HELP seaway_request_duration_seconds Wall time of finished RPCs by method.\n"
                  "# TYPE seaway_request_duration_seconds histogram\n");
  const std::vector<double>& bounds = DurationBuckets();
  for (const auto& [method, h] : durations_) {
    const std::string m = EscapeLabelValue(method);
    std::int64_t cumulative = 0;
    for (std::size_t i = 0; i <= bounds.size(); ++i) {
      cumulative += h.bucket_counts[i];
      const std::string le =
          i < bounds.size() ? Sample(bounds[i]) : Sample(std::numeric_limits<double>::infinity());
      absl::StrAppend(&out, "seaway_request_duration_seconds_bucket{method=\"", m, "\",le=\"", le,
                      "\"} ", cumulative, "\n");
    }
    absl::StrAppend(&out, "seaway_request_duration_seconds_sum{method=\"", m, "\"} ", Sample(h.sum),
                    "\nseaway_request_duration_seconds_count{method=\"", m, "\"} ", h.count, "\n");
  }
  return out;
}

std::string EscapeLabelValue(std::string_view value) {
  std::string out;
  out.reserve(value.size());
  for (const char c : value) {
    if (c == '\\') {
      out += "\\\\";
    } else if (c == '"') {
      out += "\\\"";
    } else if (c == '\n') {
      out += "\\n";
    } else {
      out += c;
    }
  }
  return out;
}

double ResidentMemoryBytes() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (f == nullptr) return 0.0;
  long pages_total = 0, pages_resident = 0;
  const int got = std::fscanf(f, "%ld %ld", &pages_total, &pages_resident);
  std::fclose(f);
  if (got != 2) return 0.0;
  return static_cast<double>(pages_resident) * static_cast<double>(sysconf(_SC_PAGESIZE));
}

}  // namespace seaway::server
