#include "server/server_credentials.h"

#include <grpcpp/security/server_credentials.h>

#include <arpa/inet.h>
#include <netinet/in.h>

#include <fstream>
#include <sstream>

#include "absl/strings/str_format.h"

namespace seaway::server {
namespace {

absl::StatusOr<std::string> ReadPem(const char* flag, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::InvalidArgumentError(absl::StrFormat("%s %s: cannot be read", flag, path));
  std::ostringstream text;
  text << in.rdbuf();
  const std::string pem = text.str();
  if (pem.find("-----BEGIN ") == std::string::npos) {
    return absl::InvalidArgumentError(
        absl::StrFormat("%s %s: not a PEM file (no '-----BEGIN' line)", flag, path));
  }
  return pem;
}

}  // namespace

bool IsLoopbackListen(const std::string& listen) {
  const std::string host = listen.substr(0, listen.rfind(':'));
  if (host == "localhost" || host == "[::1]") return true;
  in_addr a{};
  return inet_pton(AF_INET, host.c_str(), &a) == 1 && (ntohl(a.s_addr) >> 24) == 127;
}

absl::StatusOr<std::shared_ptr<grpc::ServerCredentials>> MakeServerCredentials(
    const ServerOptions& options) {
  const bool tls = !options.tls_cert.empty();
  // Beyond loopback a caller must be identified: a token, or client certificates.
  const bool authenticated = !options.token_file.empty() || !options.tls_client_ca.empty();
  if (!authenticated && !options.allow_insecure_remote && !IsLoopbackListen(options.listen)) {
    return absl::FailedPreconditionError(absl::StrFormat(
        "--listen %s is beyond loopback, and the port identifies no caller: give a token "
        "(--token-file) or client certificates (--tls-cert, --tls-key, --tls-client-ca), or "
        "--allow-insecure-remote to serve it %s anyway",
        options.listen, tls ? "without authentication" : "open (neither TLS nor a token)"));
  }
  if (!tls) return grpc::InsecureServerCredentials();
  absl::StatusOr<std::string> cert = ReadPem("--tls-cert", options.tls_cert);
  if (!cert.ok()) return cert.status();
  absl::StatusOr<std::string> key = ReadPem("--tls-key", options.tls_key);
  if (!key.ok()) return key.status();
  grpc::SslServerCredentialsOptions ssl;
  ssl.pem_key_cert_pairs.push_back({*key, *cert});
  if (!options.tls_client_ca.empty()) {
    absl::StatusOr<std::string> ca = ReadPem("--tls-client-ca", options.tls_client_ca);
    if (!ca.ok()) return ca.status();
    ssl.pem_root_certs = *ca;
    ssl.client_certificate_request = GRPC_SSL_REQUEST_AND_REQUIRE_CLIENT_CERTIFICATE_AND_VERIFY;
  }
  return grpc::SslServerCredentials(ssl);
}

std::string SecuritySummary(const ServerOptions& options) {
  const bool tls = !options.tls_cert.empty();
  const bool token = !options.token_file.empty();
  std::string s = tls ? (options.tls_client_ca.empty() ? "TLS" : "TLS with client certificates")
                      : "plain text (no TLS)";
  s += token ? ", bearer token required" : ", no token";
  if (!IsLoopbackListen(options.listen)) {
    const bool client_certs = !options.tls_client_ca.empty();
    if (!tls && !token) s += "; warning: open to the network without TLS or authentication";
    else if (!tls) s += "; warning: the token travels in clear text without TLS";
    else if (!token && !client_certs) s += "; warning: TLS without authentication (any caller is served)";
  }
  return "security: " + s;
}

}  // namespace seaway::server
