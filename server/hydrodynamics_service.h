#pragma once
// gRPC adapter of the hydrodynamics service (hydrodynamics_service.proto): unpacks requests,
// calls TableRegistry / CoefficientCalculator, streams their progress, maps the status, logs
// one line per request. No logic lives here.

#include "seaway/v1/hydrodynamics_service.grpc.pb.h"
#include "server/call_auth.h"
#include "server/coefficient_calculator.h"
#include "server/job_gate.h"
#include "server/table_registry.h"
#include "storage/hull_store.h"

namespace seaway::server {

class HydrodynamicsServiceImpl final : public v1::HydrodynamicsService::Service {
 public:
  // With `gate`, PrepareTables and ComputeCoefficients each take a worker from it first
  // (job_gate.h), also when the tables are already in memory.
  HydrodynamicsServiceImpl(storage::HullStore* hulls, TableRegistry* tables,
                           CoefficientCalculator* coefficients, JobGate* gate = nullptr,
                           const CallAuthorizer* auth = nullptr)
      : hulls_(hulls), tables_(tables), coefficients_(coefficients), gate_(gate), auth_(auth) {}

  grpc::Status PrepareTables(grpc::ServerContext* context, const v1::PrepareTablesRequest* request,
                             grpc::ServerWriter<v1::PrepareTablesResponse>* writer) override;
  grpc::Status ComputeCoefficients(
      grpc::ServerContext* context, const v1::ComputeCoefficientsRequest* request,
      grpc::ServerWriter<v1::ComputeCoefficientsResponse>* writer) override;

 private:
  storage::HullStore* hulls_;
  TableRegistry* tables_;
  CoefficientCalculator* coefficients_;
  JobGate* gate_;
  const CallAuthorizer* auth_;
};

}  // namespace seaway::server
