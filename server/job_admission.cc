#include "server/job_admission.h"

namespace seaway::server {

absl::StatusOr<JobGate::Ticket> AdmitJob(JobGate* gate, std::string_view what,
                                         grpc::ServerContext* context) {
  if (gate == nullptr) return JobGate::Ticket();
  return gate->Acquire(what, [context] { return context->IsCancelled(); });
}

}  // namespace seaway::server
