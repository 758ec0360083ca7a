#pragma once
// A minimal HTTP/1.0 endpoint for the metrics page, on its own port (not the gRPC one):
//   GET /metrics  -> 200, Content-Type text/plain; version=0.0.4, body = render()
//   GET /healthz  -> 200 "ok"
//   other paths   -> 404; other methods -> 405; a malformed or oversized request -> 400.
// One thread serves one connection at a time; each connection gets 2 s in all to send its
// request (at most 8 KiB) and take the reply, so a stuck or hostile scraper holds the thread for
// at most 2 s and never grows memory. Plain HTTP: keep it on loopback or a private network.

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <thread>

#include "absl/status/statusor.h"

namespace seaway::server {

class MetricsHttpServer {
 public:
  // listen: HOST:PORT (IPv4, IPv6 in brackets, or a name; port 0 = any free port). render is
  // called on the server's thread for every /metrics request. INVALID_ARGUMENT for a malformed
  // address, UNAVAILABLE when it cannot be bound.
  static absl::StatusOr<std::unique_ptr<MetricsHttpServer>> Start(const std::string& listen,
                                                                  std::function<std::string()> render);
  ~MetricsHttpServer();  // stops accepting and joins the thread (within about 0.2 s)
  MetricsHttpServer(const MetricsHttpServer&) = delete;
  MetricsHttpServer& operator=(const MetricsHttpServer&) = delete;

  int port() const { return port_; }

 private:
  MetricsHttpServer() = default;
  void Serve();
  void Answer(int connection);

  int socket_ = -1;
  int port_ = 0;
  std::function<std::string()> render_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// The reply to one raw request (exposed for tests): status line, headers and body.
std::string MetricsHttpReply(const std::string& request, const std::function<std::string()>& render);

}  // namespace seaway::server
