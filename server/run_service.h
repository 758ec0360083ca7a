#pragma once
// gRPC adapter of the run service (run_service.proto): wraps the ServerWriter and ServerContext
// as a RunStream (CalmWaterStream), calls RunCoordinator (CalmWaterCoordinator), maps the status, logs one line per request. No logic
// lives here.

#include "seaway/v1/run_service.grpc.pb.h"
#include "server/call_auth.h"
#include "server/calm_water_coordinator.h"
#include "server/job_gate.h"
#include "server/run_coordinator.h"

namespace seaway::server {

class RunServiceImpl final : public v1::RunService::Service {
 public:
  // With `gate`, CalmWater takes a worker from it first (job_gate.h), also when every speed is
  // stored; Run leaves that to the coordinator (stored runs need none).
  RunServiceImpl(RunCoordinator* runs, CalmWaterCoordinator* calm_water, JobGate* gate = nullptr,
                 const CallAuthorizer* auth = nullptr)
      : runs_(runs), calm_water_(calm_water), gate_(gate), auth_(auth) {}

  grpc::Status Run(grpc::ServerContext* context, const v1::RunRequest* request,
                   grpc::ServerWriter<v1::RunResponse>* writer) override;
  grpc::Status GetRun(grpc::ServerContext* context, const v1::GetRunRequest* request,
                      v1::RunRecord* response) override;
  grpc::Status ListRuns(grpc::ServerContext* context, const v1::ListRunsRequest* request,
                        v1::ListRunsResponse* response) override;
  grpc::Status AnalyseRun(grpc::ServerContext* context, const v1::AnalyseRunRequest* request,
                          v1::AnalyseRunResponse* response) override;
  grpc::Status CalmWater(grpc::ServerContext* context, const v1::CalmWaterRequest* request,
                         grpc::ServerWriter<v1::CalmWaterResponse>* writer) override;

 private:
  RunCoordinator* runs_;
  CalmWaterCoordinator* calm_water_;
  JobGate* gate_;
  const CallAuthorizer* auth_;
};

}  // namespace seaway::server
