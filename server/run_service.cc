#include "server/run_service.h"

#include <string>
#include <utility>

#include "absl/strings/str_format.h"
#include "server/job_admission.h"
#include "server/call_auth.h"
#include "server/calm_water_request.h"
#include "server/request_log.h"
#include "server/status_mapping.h"

namespace seaway::server {
namespace {

// A Run stream over gRPC. ServerWriter::Write blocks until the transport takes the message
// (flow control), which is what makes a slow reader slow the run down.
class GrpcRunStream final : public RunStream {
 public:
  GrpcRunStream(grpc::ServerContext* context, grpc::ServerWriter<v1::RunResponse>* writer)
      : context_(context), writer_(writer) {}
  bool Write(const v1::RunResponse& response) override {
    if (response.has_header()) {
      header_ = absl::StrFormat("run=%s cached=%d steps=%d channels=%d",
                                response.header().run_id().substr(0, 12),
                                response.header().cached(), response.header().steps(),
                                response.header().channels_size());
    }
    ++messages_;
    return writer_->Write(response);
  }
  bool Cancelled() const override { return context_->IsCancelled(); }
  bool started() const { return messages_ > 0; }
  std::string Detail() const { return absl::StrFormat("%s messages=%d", header_, messages_); }

 private:
  grpc::ServerContext* context_;
  grpc::ServerWriter<v1::RunResponse>* writer_;
  std::string header_ = "run=?";
  long long messages_ = 0;
};

class GrpcCalmWaterStream final : public CalmWaterStream {
 public:
  GrpcCalmWaterStream(grpc::ServerContext* context,
                      grpc::ServerWriter<v1::CalmWaterResponse>* writer)
      : context_(context), writer_(writer) {}
  bool Write(const v1::CalmWaterResponse& response) override {
    if (response.has_result()) {
      ++results_;
      cached_ += response.result().cached() ? 1 : 0;
    }
    return writer_->Write(response);
  }
  bool Cancelled() const override { return context_->IsCancelled(); }
  std::string Detail() const { return absl::StrFormat("results=%d cached=%d", results_, cached_); }

 private:
  grpc::ServerContext* context_;
  grpc::ServerWriter<v1::CalmWaterResponse>* writer_;
  int results_ = 0;
  int cached_ = 0;
};

}  // namespace

grpc::Status RunServiceImpl::CalmWater(grpc::ServerContext* context,
                                       const v1::CalmWaterRequest* request,
                                       grpc::ServerWriter<v1::CalmWaterResponse>* writer) {
  RequestLog log("CalmWater", context);
  if (grpc::Status a = Authorize(auth_, *context); !a.ok()) return log.Done(a);
  // Malformed requests are refused before they queue (the coordinator validates again).
  if (absl::StatusOr<CalmWaterSpec> spec = ValidateCalmWaterRequest(*request); !spec.ok()) {
    return log.Done(ToGrpcStatus(spec.status()));
  }
  absl::StatusOr<JobGate::Ticket> worker = AdmitJob(gate_, "calm water", context);
  if (!worker.ok()) return log.Done(ToGrpcStatus(worker.status()));
  GrpcCalmWaterStream stream(context, writer);
  const absl::Status status = calm_water_->Run(*request, stream);
  return log.Done(ToGrpcStatus(status), stream.Detail());
}

grpc::Status RunServiceImpl::Run(grpc::ServerContext* context, const v1::RunRequest* request,
                                 grpc::ServerWriter<v1::RunResponse>* writer) {
  RequestLog log("Run", context);
  if (grpc::Status a = Authorize(auth_, *context); !a.ok()) return log.Done(a);
  GrpcRunStream stream(context, writer);
  const absl::Status status = runs_->Run(*request, stream);
  return log.Done(ToGrpcStatus(status), status.ok() || stream.started() ? stream.Detail() : "");
}

grpc::Status RunServiceImpl::GetRun(grpc::ServerContext* context,
                                    const v1::GetRunRequest* request, v1::RunRecord* response) {
  RequestLog log("GetRun", context);
  if (grpc::Status a = Authorize(auth_, *context); !a.ok()) return log.Done(a);
  absl::StatusOr<v1::RunRecord> record = runs_->Get(*request);
  if (!record.ok()) return log.Done(ToGrpcStatus(record.status()));
  *response = std::move(*record);
  return log.Done(grpc::Status::OK,
                  absl::StrFormat("run=%s values=%d", response->summary().run_id().substr(0, 12),
                                  response->values_size()));
}

grpc::Status RunServiceImpl::AnalyseRun(grpc::ServerContext* context,
                                        const v1::AnalyseRunRequest* request,
                                        v1::AnalyseRunResponse* response) {
  RequestLog log("AnalyseRun", context);
  if (grpc::Status a = Authorize(auth_, *context); !a.ok()) return log.Done(a);
  absl::StatusOr<v1::AnalyseRunResponse> analysis = runs_->Analyse(*request);
  if (!analysis.ok()) return log.Done(ToGrpcStatus(analysis.status()));
  *response = std::move(*analysis);
  return log.Done(grpc::Status::OK,
                  absl::StrFormat("run=%s channels=%d samples=%d",
                                  response->run_id().substr(0, 12), response->channels_size(),
                                  response->window_samples()));
}

grpc::Status RunServiceImpl::ListRuns(grpc::ServerContext* context,
                                      const v1::ListRunsRequest* request,
                                      v1::ListRunsResponse* response) {
  RequestLog log("ListRuns", context);
  if (grpc::Status a = Authorize(auth_, *context); !a.ok()) return log.Done(a);
  absl::StatusOr<v1::ListRunsResponse> list = runs_->List(*request);
  if (!list.ok()) return log.Done(ToGrpcStatus(list.status()));
  *response = std::move(*list);
  return log.Done(grpc::Status::OK, absl::StrFormat("runs=%d", response->runs_size()));
}

}  // namespace seaway::server
