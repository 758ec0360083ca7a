#include "client/client_channel.h"

#include <grpcpp/support/client_interceptor.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "absl/strings/ascii.h"
#include "absl/strings/str_format.h"

namespace seaway::client {
namespace {

// The flag's value, else the environment variable's (empty when neither is set).
std::string Setting(const ParsedArgs& args, const std::string& flag, const char* env) {
  if (auto v = args.Value(flag)) return *v;
  const char* e = std::getenv(env);
  return e != nullptr ? e : "";
}

absl::StatusOr<std::string> ReadFile(const std::string& flag, const std::string& path, bool pem) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::InvalidArgumentError(absl::StrFormat("%s %s: cannot be read", flag, path));
  std::ostringstream text;
  text << in.rdbuf();
  if (pem && text.str().find("-----BEGIN ") == std::string::npos) {
    return absl::InvalidArgumentError(absl::StrFormat("%s %s: not a PEM file", flag, path));
  }
  return text.str();
}

// Adds fixed metadata (the token's "authorization", the "seaway-route") to every call.
class MetadataInterceptor final : public grpc::experimental::Interceptor {
 public:
  explicit MetadataInterceptor(const std::vector<std::pair<std::string, std::string>>* entries)
      : entries_(entries) {}
  void Intercept(grpc::experimental::InterceptorBatchMethods* methods) override {
    if (methods->QueryInterceptionHookPoint(
            grpc::experimental::InterceptionHookPoints::PRE_SEND_INITIAL_METADATA)) {
      for (const auto& e : *entries_) methods->GetSendInitialMetadata()->insert(e);
    }
    methods->Proceed();
  }

 private:
  const std::vector<std::pair<std::string, std::string>>* entries_;
};

class MetadataInterceptorFactory final : public grpc::experimental::ClientInterceptorFactoryInterface {
 public:
  explicit MetadataInterceptorFactory(std::vector<std::pair<std::string, std::string>> entries)
      : entries_(std::move(entries)) {}
  grpc::experimental::Interceptor* CreateClientInterceptor(grpc::experimental::ClientRpcInfo*) override {
    return new MetadataInterceptor(&entries_);
  }

 private:
  // Lives as long as the channel (the channel owns the factory).
  const std::vector<std::pair<std::string, std::string>> entries_;
};

}  // namespace

absl::StatusOr<ChannelSecurity> ChannelSecurityFromArgs(const ParsedArgs& args) {
  ChannelSecurity s;
  const std::string ca = Setting(args, "--tls-ca", "SEAWAY_TLS_CA");
  const std::string cert = Setting(args, "--tls-cert", "SEAWAY_TLS_CERT");
  const std::string key = Setting(args, "--tls-key", "SEAWAY_TLS_KEY");
  const std::string token_file = Setting(args, "--token-file", "SEAWAY_TOKEN_FILE");
  if (cert.empty() != key.empty()) {
    return absl::InvalidArgumentError("--tls-cert and --tls-key go together: give both or neither");
  }
  if (!cert.empty() && ca.empty()) {
    return absl::InvalidArgumentError("a client certificate (--tls-cert) needs --tls-ca (TLS)");
  }
  if (!ca.empty()) {
    absl::StatusOr<std::string> v = ReadFile("--tls-ca", ca, true);
    if (!v.ok()) return v.status();
    s.ca_pem = *v;
  }
  if (!cert.empty()) {
    absl::StatusOr<std::string> c = ReadFile("--tls-cert", cert, true);
    if (!c.ok()) return c.status();
    absl::StatusOr<std::string> k = ReadFile("--tls-key", key, true);
    if (!k.ok()) return k.status();
    s.cert_pem = *c;
    s.key_pem = *k;
  }
  if (!token_file.empty()) {
    absl::StatusOr<std::string> t = ReadFile("--token-file", token_file, false);
    if (!t.ok()) return t.status();
    s.token = std::string(absl::StripAsciiWhitespace(*t));
    if (s.token.empty()) {
      return absl::InvalidArgumentError(absl::StrFormat("--token-file %s: empty", token_file));
    }
  }
  s.route = Setting(args, "--routing-key", "SEAWAY_ROUTE");
  for (const char ch : s.route) {
    if (ch < '!' || ch > '~') {
      return absl::InvalidArgumentError(
          absl::StrFormat("--routing-key = '%s': printable ASCII without spaces only", s.route));
    }
  }
  return s;
}

std::shared_ptr<grpc::Channel> MakeChannel(const std::string& server, const ChannelSecurity& security,
                                           const grpc::ChannelArguments& channel_args) {
  std::shared_ptr<grpc::ChannelCredentials> credentials = grpc::InsecureChannelCredentials();
  if (security.tls()) {
    grpc::SslCredentialsOptions ssl;
    ssl.pem_root_certs = security.ca_pem;
    ssl.pem_cert_chain = security.cert_pem;
    ssl.pem_private_key = security.key_pem;
    credentials = grpc::SslCredentials(ssl);
  }
  std::vector<std::pair<std::string, std::string>> entries;
  if (!security.token.empty()) entries.emplace_back("authorization", "Bearer " + security.token);
  if (!security.route.empty()) entries.emplace_back("seaway-route", security.route);
  if (entries.empty()) return grpc::CreateCustomChannel(server, credentials, channel_args);
  std::vector<std::unique_ptr<grpc::experimental::ClientInterceptorFactoryInterface>> interceptors;
  interceptors.push_back(std::make_unique<MetadataInterceptorFactory>(std::move(entries)));
  return grpc::experimental::CreateCustomChannelWithInterceptors(server, credentials, channel_args,
                                                                 std::move(interceptors));
}

}  // namespace seaway::client
