#include "client/hull_commands.h"

#include <grpcpp/grpcpp.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "absl/strings/ascii.h"
#include "absl/strings/str_format.h"
#include "client/hull_printer.h"
#include "client/json_writer.h"
#include "client/register_hull_args.h"
#include "client/rpc_status.h"
#include "grpc/health/v1/health.grpc.pb.h"
#include "seaway/v1/hull_service.grpc.pb.h"

namespace seaway::client {
namespace {

void SetDeadline(grpc::ClientContext& rpc, const CommandContext& context) {
  rpc.set_deadline(std::chrono::system_clock::now() +
                   std::chrono::milliseconds(static_cast<long long>(context.timeout_s * 1000)));
}

// One unary call with the command's deadline; the status comes back as absl::Status.
template <typename Stub, typename Request, typename Response>
absl::Status Call(const CommandContext& context, Stub& stub,
                  grpc::Status (Stub::*method)(grpc::ClientContext*, const Request&, Response*),
                  const Request& request, Response* response) {
  grpc::ClientContext rpc;
  SetDeadline(rpc, context);
  return FromGrpc((stub.*method)(&rpc, request, response), context.server);
}

absl::Status Add(const CommandContext& context, const ParsedArgs& args,
                 v1::HullService::Stub& stub) {
  if (args.positional.size() != 2) {
    return absl::InvalidArgumentError("usage: seaway hull add NAME (--mesh FILE | --builtin SPEC)");
  }
  absl::StatusOr<v1::RegisterHullRequest> request = ParseRegisterHullRequest(args.positional[1], args);
  if (!request.ok()) return request.status();
  v1::RegisterHullResponse response;
  if (absl::Status s =
          Call(context, stub, &v1::HullService::Stub::RegisterHull, *request, &response);
      !s.ok()) {
    return s;
  }
  if (context.json) {
    JsonWriter json;
    json.BeginObject().Key("created").Bool(response.created()).Key("hull");
    WriteHullJson(response.hull(), json);
    json.EndObject();
    std::cout << json.text() << "\n";
  } else {
    std::cout << (response.created() ? "registered " : "already stored (unchanged) ")
              << response.hull().id() << "\n"
              << FormatHullDetails(response.hull());
  }
  return absl::OkStatus();
}

absl::Status Show(const CommandContext& context, const ParsedArgs& args,
                  v1::HullService::Stub& stub) {
  if (args.positional.size() != 2) return absl::InvalidArgumentError("usage: seaway hull show ID");
  v1::GetHullRequest request;
  request.set_id(args.positional[1]);
  v1::Hull hull;
  if (absl::Status s = Call(context, stub, &v1::HullService::Stub::GetHull, request, &hull);
      !s.ok()) {
    return s;
  }
  if (context.json) {
    JsonWriter json;
    WriteHullJson(hull, json);
    std::cout << json.text() << "\n";
  } else {
    std::cout << FormatHullDetails(hull);
  }
  return absl::OkStatus();
}

absl::Status List(const CommandContext& context, const ParsedArgs& args,
                  v1::HullService::Stub& stub) {
  if (args.positional.size() != 1) return absl::InvalidArgumentError("usage: seaway hull list");
  v1::ListHullsResponse response;
  if (absl::Status s =
          Call(context, stub, &v1::HullService::Stub::ListHulls, v1::ListHullsRequest{}, &response);
      !s.ok()) {
    return s;
  }
  std::vector<v1::Hull> hulls(response.hulls().begin(), response.hulls().end());
  if (context.json) {
    JsonWriter json;
    json.BeginArray();
    for (const v1::Hull& h : hulls) WriteHullJson(h, json);
    json.EndArray();
    std::cout << json.text() << "\n";
  } else {
    std::cout << FormatHullTable(hulls);
  }
  return absl::OkStatus();
}

absl::Status Export(const CommandContext& context, const ParsedArgs& args,
                    v1::HullService::Stub& stub) {
  if (args.positional.size() != 2 || !args.Has("--format") || !args.Has("--out")) {
    return absl::InvalidArgumentError(
        "usage: seaway hull export ID --format gdf|nemoh|vtk|vtp --out FILE");
  }
  const std::string format = absl::AsciiStrToLower(*args.Value("--format"));
  v1::ExportHullRequest request;
  request.set_id(args.positional[1]);
  if (format == "gdf") {
    request.set_format(v1::MESH_FORMAT_GDF);
  } else if (format == "nemoh") {
    request.set_format(v1::MESH_FORMAT_NEMOH);
  } else if (format == "vtk") {
    request.set_format(v1::MESH_FORMAT_VTK);
  } else if (format == "vtp") {
    request.set_format(v1::MESH_FORMAT_VTP);
  } else {
    return absl::InvalidArgumentError(
        absl::StrFormat("--format = '%s': allowed gdf, nemoh, vtk, vtp", format));
  }
  v1::ExportHullResponse response;
  if (absl::Status s = Call(context, stub, &v1::HullService::Stub::ExportHull, request, &response);
      !s.ok()) {
    return s;
  }
  const std::string out = *args.Value("--out");
  std::ofstream file(out, std::ios::binary | std::ios::trunc);
  file.write(response.data().data(), static_cast<std::streamsize>(response.data().size()));
  if (!file) return absl::UnavailableError(absl::StrFormat("cannot write '%s'", out));
  if (context.json) {
    JsonWriter json;
    json.BeginObject().Key("out").String(out).Key("bytes").Integer(
        static_cast<long long>(response.data().size()));
    json.EndObject();
    std::cout << json.text() << "\n";
  } else {
    std::cout << "wrote " << out << " (" << response.data().size() << " bytes)\n";
  }
  return absl::OkStatus();
}

absl::Status Delete(const CommandContext& context, const ParsedArgs& args,
                    v1::HullService::Stub& stub) {
  if (args.positional.size() != 2) {
    return absl::InvalidArgumentError("usage: seaway hull delete ID");
  }
  v1::DeleteHullRequest request;
  request.set_id(args.positional[1]);
  v1::DeleteHullResponse response;
  if (absl::Status s = Call(context, stub, &v1::HullService::Stub::DeleteHull, request, &response);
      !s.ok()) {
    return s;
  }
  std::cout << (context.json ? "{\"deleted\":true}" : "deleted") << "\n";
  return absl::OkStatus();
}

}  // namespace

absl::Status RunHullCommand(const CommandContext& context, const ParsedArgs& args) {
  if (args.positional.empty()) {
    return absl::InvalidArgumentError("usage: seaway hull add|list|show|export|delete ...");
  }
  auto stub = v1::HullService::NewStub(context.channel);
  const std::string& verb = args.positional[0];
  if (verb == "add") return Add(context, args, *stub);
  if (verb == "show") return Show(context, args, *stub);
  if (verb == "list") return List(context, args, *stub);
  if (verb == "export") return Export(context, args, *stub);
  if (verb == "delete") return Delete(context, args, *stub);
  return absl::InvalidArgumentError(absl::StrFormat(
      "unknown hull command '%s' (allowed: add, list, show, export, delete)", verb));
}

absl::Status RunHealthCommand(const CommandContext& context) {
  auto stub = grpc::health::v1::Health::NewStub(context.channel);
  grpc::health::v1::HealthCheckResponse response;
  if (absl::Status s = Call(context, *stub, &grpc::health::v1::Health::Stub::Check,
                            grpc::health::v1::HealthCheckRequest{}, &response);
      !s.ok()) {
    return s;
  }
  const bool serving = response.status() == grpc::health::v1::HealthCheckResponse::SERVING;
  std::cout << (serving ? "SERVING" : "NOT_SERVING") << "\n";
  if (!serving) return absl::UnavailableError("server is not serving");
  return absl::OkStatus();
}

}  // namespace seaway::client
