#include "server/metrics_http.h"

#include <arpa/inet.h>
#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace seaway::server {
namespace {

constexpr std::size_t kMaxRequestBytes = 8192;

std::string Reply(const char* status, const char* content_type, const std::string& body) {
  return absl::StrCat("HTTP/1.0 ", status, "\r\nContent-Type: ", content_type,
                      "\r\nContent-Length: ", body.size(), "\r\nConnection: close\r\n\r\n", body);
}

}  // namespace

std::string MetricsHttpReply(const std::string& request, const std::function<std::string()>& render) {
  const std::size_t line_end = request.find("\r\n");
  if (line_end == std::string::npos) return Reply("400 Bad Request", "text/plain", "bad request\n");
  const std::string line = request.substr(0, line_end);
  const std::size_t sp1 = line.find(' ');
  const std::size_t sp2 = sp1 == std::string::npos ? sp1 : line.find(' ', sp1 + 1);
  if (sp1 == std::string::npos || sp2 == std::string::npos || line.compare(sp2 + 1, 5, "HTTP/") != 0) {
    return Reply("400 Bad Request", "text/plain", "bad request\n");
  }
  const std::string method = line.substr(0, sp1);
  std::string path = line.substr(sp1 + 1, sp2 - sp1 - 1);
  if (const std::size_t q = path.find('?'); q != std::string::npos) path.resize(q);
  if (method != "GET") return Reply("405 Method Not Allowed", "text/plain", "only GET\n");
  if (path == "/metrics") return Reply("200 OK", "text/plain; version=0.0.4; charset=utf-8", render());
  if (path == "/healthz") return Reply("200 OK", "text/plain", "ok\n");
  return Reply("404 Not Found", "text/plain", "not found (try /metrics)\n");
}

absl::StatusOr<std::unique_ptr<MetricsHttpServer>> MetricsHttpServer::Start(
    const std::string& listen, std::function<std::string()> render) {
  const std::size_t colon = listen.rfind(':');
  int port = -1;
  if (colon == std::string::npos || colon == 0 || !absl::SimpleAtoi(listen.substr(colon + 1), &port) ||
      port < 0 || port > 65535) {
    return absl::InvalidArgumentError(
        absl::StrFormat("--metrics-listen = '%s': expected HOST:PORT with a port in [0, 65535]", listen));
  }
  std::string host = listen.substr(0, colon);
  if (host.size() >= 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE;
  addrinfo* found = nullptr;
  if (int e = getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found); e != 0) {
    return absl::InvalidArgumentError(
        absl::StrFormat("--metrics-listen = '%s': unknown host: %s", listen, gai_strerror(e)));
  }
  std::unique_ptr<MetricsHttpServer> server(new MetricsHttpServer());
  std::string error = "no address";
  for (addrinfo* a = found; a != nullptr && server->socket_ < 0; a = a->ai_next) {
    const int s = socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
    if (s < 0) continue;
    const int one = 1;
    setsockopt(s, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
    if (bind(s, a->ai_addr, a->ai_addrlen) == 0 && ::listen(s, 16) == 0) {
      server->socket_ = s;
    } else {
      error = std::strerror(errno);
      close(s);
    }
  }
  freeaddrinfo(found);
  if (server->socket_ < 0) {
    return absl::UnavailableError(absl::StrFormat("--metrics-listen = '%s': cannot listen: %s", listen, error));
  }
  sockaddr_storage bound{};
  socklen_t len = sizeof(bound);
  getsockname(server->socket_, reinterpret_cast<sockaddr*>(&bound), &len);
  server->port_ = ntohs(bound.ss_family == AF_INET6 ? reinterpret_cast<sockaddr_in6*>(&bound)->sin6_port
                                                    : reinterpret_cast<sockaddr_in*>(&bound)->sin_port);
  server->render_ = std::move(render);
  server->thread_ = std::thread([s = server.get()] { s->Serve(); });
  return server;
}

MetricsHttpServer::~MetricsHttpServer() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  if (socket_ >= 0) close(socket_);
}

void MetricsHttpServer::Serve() {
  while (!stop_) {
    pollfd p{socket_, POLLIN, 0};
    if (poll(&p, 1, 200) <= 0) continue;  // 200 ms: the stop flag's latency
    const int c = accept4(socket_, nullptr, nullptr, SOCK_CLOEXEC);
    if (c < 0) continue;
    Answer(c);
    close(c);
  }
}

void MetricsHttpServer::Answer(int connection) {
  // One deadline for the whole connection (reading and writing), however slowly it trickles.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  auto wait_for = [&](short events) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0) return false;
    pollfd p{connection, events, 0};
    return poll(&p, 1, static_cast<int>(left)) == 1 && (p.revents & events) != 0;
  };
  std::string request;
  char buffer[1024];
  while (request.find("\r\n\r\n") == std::string::npos && request.size() < kMaxRequestBytes) {
    if (!wait_for(POLLIN)) break;  // past the deadline: answer what arrived
    const ssize_t n = recv(connection, buffer, sizeof(buffer), MSG_DONTWAIT);
    if (n <= 0) break;             // closed or failed
    request.append(buffer, static_cast<std::size_t>(n));
  }
  const std::string reply = request.size() >= kMaxRequestBytes
                                ? MetricsHttpReply("", render_)  // oversized: 400
                                : MetricsHttpReply(request, render_);
  std::size_t sent = 0;
  while (sent < reply.size() && wait_for(POLLOUT)) {
    const ssize_t n = send(connection, reply.data() + sent, reply.size() - sent, MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n <= 0) break;
    sent += static_cast<std::size_t>(n);
  }
}

}  // namespace seaway::server
