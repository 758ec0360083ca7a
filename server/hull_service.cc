#include "server/hull_service.h"

#include <utility>

#include "absl/strings/str_format.h"
#include "server/call_auth.h"
#include "server/request_log.h"
#include "server/status_mapping.h"

namespace seaway::server {

grpc::Status HullServiceImpl::RegisterHull(grpc::ServerContext* context,
                                           const v1::RegisterHullRequest* request,
                                           v1::RegisterHullResponse* response) {
  RequestLog log("RegisterHull", context);
  if (grpc::Status a = Authorize(auth_, *context); !a.ok()) return log.Done(a);
  absl::StatusOr<v1::RegisterHullResponse> result = registry_->Register(*request);
  if (!result.ok()) return log.Done(ToGrpcStatus(result.status()));
  *response = std::move(*result);
  return log.Done(
      grpc::Status::OK,
      absl::StrFormat("id=%s %s panels=%d", response->hull().id().substr(0, 12),
                      response->created() ? "created" : "existing", response->hull().panels()));
}

grpc::Status HullServiceImpl::GetHull(grpc::ServerContext* context,
                                      const v1::GetHullRequest* request, v1::Hull* response) {
  RequestLog log("GetHull", context);
  if (grpc::Status a = Authorize(auth_, *context); !a.ok()) return log.Done(a);
  absl::StatusOr<v1::Hull> hull = registry_->Get(request->id());
  if (!hull.ok()) return log.Done(ToGrpcStatus(hull.status()));
  *response = std::move(*hull);
  return log.Done(grpc::Status::OK, "id=" + response->id().substr(0, 12));
}

grpc::Status HullServiceImpl::ListHulls(grpc::ServerContext* context,
                                        const v1::ListHullsRequest* /*request*/,
                                        v1::ListHullsResponse* response) {
  RequestLog log("ListHulls", context);
  if (grpc::Status a = Authorize(auth_, *context); !a.ok()) return log.Done(a);
  absl::StatusOr<std::vector<v1::Hull>> hulls = registry_->List();
  if (!hulls.ok()) return log.Done(ToGrpcStatus(hulls.status()));
  for (v1::Hull& h : *hulls) *response->add_hulls() = std::move(h);
  return log.Done(grpc::Status::OK, absl::StrFormat("count=%d", response->hulls_size()));
}

grpc::Status HullServiceImpl::DeleteHull(grpc::ServerContext* context,
                                         const v1::DeleteHullRequest* request,
                                         v1::DeleteHullResponse* /*response*/) {
  RequestLog log("DeleteHull", context);
  if (grpc::Status a = Authorize(auth_, *context); !a.ok()) return log.Done(a);
  absl::StatusOr<std::string> id = registry_->Delete(request->id());
  if (!id.ok()) return log.Done(ToGrpcStatus(id.status()));
  return log.Done(grpc::Status::OK, "id=" + id->substr(0, 12));
}

grpc::Status HullServiceImpl::ExportHull(grpc::ServerContext* context,
                                         const v1::ExportHullRequest* request,
                                         v1::ExportHullResponse* response) {
  RequestLog log("ExportHull", context);
  if (grpc::Status a = Authorize(auth_, *context); !a.ok()) return log.Done(a);
  absl::StatusOr<v1::ExportHullResponse> result = registry_->Export(*request);
  if (!result.ok()) return log.Done(ToGrpcStatus(result.status()));
  *response = std::move(*result);
  return log.Done(grpc::Status::OK, absl::StrFormat("bytes=%d", response->data().size()));
}

}  // namespace seaway::server
