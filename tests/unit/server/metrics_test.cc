// Metrics: the Prometheus text format (cumulative buckets, sum and count, label escaping, the
// registered readers) and the HTTP replies of the metrics page.
#include "server/metrics.h"

#include <gtest/gtest.h>

#include <string>

#include "server/metrics_http.h"

namespace seaway::server {
namespace {

bool Contains(const std::string& text, const std::string& line) {
  return text.find(line) != std::string::npos;
}

TEST(MetricsTest, RequestsAndDurationsInTheTextFormat) {
  Metrics m;
  m.ObserveRequest("/a.B/Run", "OK", 0.002);   // bucket le=0.0025
  m.ObserveRequest("/a.B/Run", "OK", 0.5);     // le=0.5 (bounds are inclusive)
  m.ObserveRequest("/a.B/Run", "NOT_FOUND", 4000.0);  // only +Inf
  const std::string page = m.Render();
  EXPECT_TRUE(Contains(page, "# TYPE seaway_requests_total counter\n")) << page;
  EXPECT_TRUE(Contains(page, "seaway_requests_total{method=\"/a.B/Run\",code=\"OK\"} 2\n")) << page;
  EXPECT_TRUE(Contains(page, "seaway_requests_total{method=\"/a.B/Run\",code=\"NOT_FOUND\"} 1\n"));
  EXPECT_TRUE(Contains(page, "# TYPE seaway_request_duration_seconds histogram\n"));
  EXPECT_TRUE(Contains(page, "seaway_request_duration_seconds_bucket{method=\"/a.B/Run\",le=\"0.001\"} 0\n"));
  EXPECT_TRUE(Contains(page, "seaway_request_duration_seconds_bucket{method=\"/a.B/Run\",le=\"0.0025\"} 1\n"));
  EXPECT_TRUE(Contains(page, "seaway_request_duration_seconds_bucket{method=\"/a.B/Run\",le=\"0.5\"} 2\n"));
  EXPECT_TRUE(Contains(page, "seaway_request_duration_seconds_bucket{method=\"/a.B/Run\",le=\"1800\"} 2\n"));
  EXPECT_TRUE(Contains(page, "seaway_request_duration_seconds_bucket{method=\"/a.B/Run\",le=\"+Inf\"} 3\n"));
  EXPECT_TRUE(Contains(page, "seaway_request_duration_seconds_sum{method=\"/a.B/Run\"} 4000.502\n")) << page;
  EXPECT_TRUE(Contains(page, "seaway_request_duration_seconds_count{method=\"/a.B/Run\"} 3\n"));
}

TEST(MetricsTest, ReadersAreCalledAtEveryRender) {
  Metrics m;
  double queue = 3;
  m.AddGauge("seaway_jobs_waiting", "Queued.", [&queue] { return queue; });
  m.AddCounter("seaway_x_total", "X.", [] { return 7.0; });
  EXPECT_TRUE(Contains(m.Render(), "# HELP seaway_jobs_waiting Queued.\n# TYPE seaway_jobs_waiting gauge\nseaway_jobs_waiting 3\n"));
  queue = 0;
  EXPECT_TRUE(Contains(m.Render(), "seaway_jobs_waiting 0\n"));
  EXPECT_TRUE(Contains(m.Render(), "# TYPE seaway_x_total counter\nseaway_x_total 7\n"));
}

TEST(MetricsTest, LabelValuesAreEscaped) {
  EXPECT_EQ(EscapeLabelValue("a\"b\\c\nd"), "a\\\"b\\\\c\\nd");
  Metrics m;
  m.ObserveRequest("we\"ird", "OK", 0.0);
  EXPECT_TRUE(Contains(m.Render(), "method=\"we\\\"ird\""));
}

TEST(MetricsTest, ResidentMemoryIsPositiveAndPlausible) {
  const double rss = ResidentMemoryBytes();
  EXPECT_GT(rss, 1e5);   // a test process holds more than 100 kB
  EXPECT_LT(rss, 1e11);  // and less than 100 GB
}

TEST(MetricsHttpTest, RepliesByMethodAndPath) {
  auto render = [] { return std::string("x 1\n"); };
  const std::string ok = MetricsHttpReply("GET /metrics HTTP/1.1\r\nHost: a\r\n\r\n", render);
  EXPECT_EQ(ok.rfind("HTTP/1.0 200 OK\r\n", 0), 0u) << ok;
  EXPECT_TRUE(Contains(ok, "Content-Type: text/plain; version=0.0.4"));
  EXPECT_TRUE(Contains(ok, "Content-Length: 4\r\n"));
  EXPECT_EQ(ok.substr(ok.size() - 4), "x 1\n");
  EXPECT_EQ(MetricsHttpReply("GET /metrics?x=1 HTTP/1.0\r\n\r\n", render).rfind("HTTP/1.0 200", 0), 0u);
  EXPECT_EQ(MetricsHttpReply("GET /healthz HTTP/1.0\r\n\r\n", render).rfind("HTTP/1.0 200", 0), 0u);
  EXPECT_EQ(MetricsHttpReply("GET /../etc/passwd HTTP/1.0\r\n\r\n", render).rfind("HTTP/1.0 404", 0), 0u);
  EXPECT_EQ(MetricsHttpReply("POST /metrics HTTP/1.0\r\n\r\n", render).rfind("HTTP/1.0 405", 0), 0u);
  EXPECT_EQ(MetricsHttpReply("garbage", render).rfind("HTTP/1.0 400", 0), 0u);
  EXPECT_EQ(MetricsHttpReply("GET /metrics\r\n\r\n", render).rfind("HTTP/1.0 400", 0), 0u);
  EXPECT_EQ(MetricsHttpReply("", render).rfind("HTTP/1.0 400", 0), 0u);
}

TEST(MetricsHttpTest, BadAddressesAreNamed) {
  auto render = [] { return std::string(); };
  auto a = MetricsHttpServer::Start("nocolon", render);
  EXPECT_EQ(a.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_TRUE(Contains(std::string(a.status().message()), "nocolon"));
  auto b = MetricsHttpServer::Start("127.0.0.1:70000", render);
  EXPECT_EQ(b.status().code(), absl::StatusCode::kInvalidArgument);
  auto c = MetricsHttpServer::Start("127.0.0.1:0", render);
  ASSERT_TRUE(c.ok()) << c.status();
  EXPECT_GT((*c)->port(), 0);
}

}  // namespace
}  // namespace seaway::server
