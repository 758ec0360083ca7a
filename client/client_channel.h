#pragma once
// The client's channel to seaway-server: plain text, or TLS verifying the server against a CA
// (and presenting a client certificate for mutual TLS); and a bearer token added to every call
// by a client interceptor (metadata "authorization: Bearer <token>", as server/call_auth.h
// checks). Settings from the flags, else the environment:
//   --tls-ca FILE      SEAWAY_TLS_CA     PEM CAs to verify the server (turns TLS on)
//   --tls-cert FILE    SEAWAY_TLS_CERT   PEM client certificate chain (with --tls-key)
//   --tls-key FILE     SEAWAY_TLS_KEY    PEM client private key
//   --token-file FILE  SEAWAY_TOKEN_FILE the bearer token (the file's content, trimmed)
//   --routing-key KEY  SEAWAY_ROUTE      the "seaway-route" metadata of every call, which a
//                                        proxy hashes on (deploy/nginx; `seaway sweep` sets
//                                        its own per run and refuses this one)

#include <grpcpp/grpcpp.h>

#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include "client/cli_args.h"

namespace seaway::client {

struct ChannelSecurity {
  std::string ca_pem, cert_pem, key_pem;  // empty = not given
  std::string token;                      // empty = no token
  std::string route;                      // empty = no routing metadata
  bool tls() const { return !ca_pem.empty(); }
};

// Reads the files the flags or environment name. INVALID_ARGUMENT naming the flag and file
// when one is unreadable or not PEM, when --tls-cert and --tls-key are not given together,
// when a client certificate is given without --tls-ca, or when the token file is empty.
absl::StatusOr<ChannelSecurity> ChannelSecurityFromArgs(const ParsedArgs& args);

std::shared_ptr<grpc::Channel> MakeChannel(const std::string& server, const ChannelSecurity& security,
                                           const grpc::ChannelArguments& channel_args);

}  // namespace seaway::client
