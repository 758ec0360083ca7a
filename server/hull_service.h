#pragma once
// gRPC adapter of the hull service: unpacks requests, calls HullRegistry, maps the status,
// logs one line per request. No logic lives here.

#include "seaway/v1/hull_service.grpc.pb.h"
#include "server/call_auth.h"
#include "server/hull_registry.h"

namespace seaway::server {

class HullServiceImpl final : public v1::HullService::Service {
 public:
  // With `auth`, every call is checked against it first (call_auth.h).
  explicit HullServiceImpl(HullRegistry* registry, const CallAuthorizer* auth = nullptr)
      : registry_(registry), auth_(auth) {}

  grpc::Status RegisterHull(grpc::ServerContext* context, const v1::RegisterHullRequest* request,
                            v1::RegisterHullResponse* response) override;
  grpc::Status GetHull(grpc::ServerContext* context, const v1::GetHullRequest* request,
                       v1::Hull* response) override;
  grpc::Status ListHulls(grpc::ServerContext* context, const v1::ListHullsRequest* request,
                         v1::ListHullsResponse* response) override;
  grpc::Status DeleteHull(grpc::ServerContext* context, const v1::DeleteHullRequest* request,
                          v1::DeleteHullResponse* response) override;
  grpc::Status ExportHull(grpc::ServerContext* context, const v1::ExportHullRequest* request,
                          v1::ExportHullResponse* response) override;

 private:
  HullRegistry* registry_;
  const CallAuthorizer* auth_;
};

}  // namespace seaway::server
