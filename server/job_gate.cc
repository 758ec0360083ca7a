#include "server/job_gate.h"

#include <algorithm>

#include "absl/strings/str_format.h"
#include "absl/time/time.h"

namespace seaway::server {

absl::Status JobGateOptions::Validate() const {
  if (workers < 1 || workers > 1024) {
    return absl::InvalidArgumentError(absl::StrFormat("workers = %d: must be in [1, 1024]", workers));
  }
  if (queue < 0 || queue > 100000) {
    return absl::InvalidArgumentError(absl::StrFormat("queue = %d: must be in [0, 100000]", queue));
  }
  if (retry_after_s < 1 || retry_after_s > 3600) {
    return absl::InvalidArgumentError(
        absl::StrFormat("retry_after_s = %d: must be in [1, 3600]", retry_after_s));
  }
  return absl::OkStatus();
}

JobGate::Ticket& JobGate::Ticket::operator=(Ticket&& other) noexcept {
  if (this != &other) {
    if (gate_ != nullptr) gate_->Release();
    gate_ = other.gate_;
    other.gate_ = nullptr;
  }
  return *this;
}

JobGate::Ticket::~Ticket() {
  if (gate_ != nullptr) gate_->Release();
}

absl::StatusOr<JobGate::Ticket> JobGate::Acquire(std::string_view what,
                                                 const std::function<bool()>& cancelled) {
  absl::MutexLock lock(&mutex_);
  if (waiting_.empty() && counts_.running < options_.workers) {
    ++counts_.running;
    ++counts_.admitted;
    return Ticket(this);
  }
  if (static_cast<int>(waiting_.size()) >= options_.queue) {
    ++counts_.rejected;
    return absl::ResourceExhaustedError(absl::StrFormat(
        "server busy: %s refused: %d jobs running (workers %d) and %d waiting (queue %d); retry "
        "after %d s",
        what, counts_.running, options_.workers, static_cast<int>(waiting_.size()), options_.queue,
        options_.retry_after_s));
  }
  const std::int64_t me = next_arrival_++;
  waiting_.push_back(me);
  counts_.waiting = static_cast<int>(waiting_.size());
  auto my_turn = [this, me]() ABSL_EXCLUSIVE_LOCKS_REQUIRED(mutex_) {
    return waiting_.front() == me && counts_.running < options_.workers;
  };
  while (!my_turn()) {
    mutex_.AwaitWithTimeout(absl::Condition(&my_turn), absl::Milliseconds(50));
    if (my_turn()) break;
    if (cancelled && cancelled()) {
      waiting_.erase(std::find(waiting_.begin(), waiting_.end(), me));
      counts_.waiting = static_cast<int>(waiting_.size());
      ++counts_.abandoned;
      return absl::CancelledError(absl::StrFormat(
          "%s: the client cancelled (or its deadline passed) while the job waited for a worker", what));
    }
  }
  waiting_.pop_front();
  counts_.waiting = static_cast<int>(waiting_.size());
  ++counts_.running;
  ++counts_.admitted;
  return Ticket(this);
}

void JobGate::Release() {
  absl::MutexLock lock(&mutex_);
  --counts_.running;
}

JobGateCounts JobGate::counts() const {
  absl::MutexLock lock(&mutex_);
  return counts_;
}

}  // namespace seaway::server
