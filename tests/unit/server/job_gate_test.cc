// JobGate: bounded admission, arrival order, refusal with a retry hint, cancellation while queued.
#include "server/job_gate.h"

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace seaway::server {
namespace {

JobGateOptions Options(int workers, int queue, int retry_after_s = 10) {
  JobGateOptions o;
  o.workers = workers;
  o.queue = queue;
  o.retry_after_s = retry_after_s;
  return o;
}

// Waits (at most 10 s) until the gate reports `waiting` queued jobs.
bool WaitForQueued(const JobGate& gate, int waiting) {
  for (int i = 0; i < 1000; ++i) {
    if (gate.counts().waiting == waiting) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

TEST(JobGateTest, RefusesBeyondWorkersPlusQueueWithRetryHint) {
  JobGate gate(Options(1, 1, 7));
  absl::StatusOr<JobGate::Ticket> first = gate.Acquire("run", {});
  ASSERT_TRUE(first.ok()) << first.status();
  std::atomic<bool> second_admitted{false};
  std::thread second([&] {
    absl::StatusOr<JobGate::Ticket> t = gate.Acquire("run", {});
    second_admitted = t.ok();
  });
  ASSERT_TRUE(WaitForQueued(gate, 1));
  absl::StatusOr<JobGate::Ticket> third = gate.Acquire("table build", {});
  ASSERT_EQ(third.status().code(), absl::StatusCode::kResourceExhausted);
  EXPECT_NE(third.status().message().find("table build refused"), std::string::npos) << third.status();
  EXPECT_NE(third.status().message().find("1 jobs running (workers 1) and 1 waiting (queue 1)"),
            std::string::npos) << third.status();
  EXPECT_NE(third.status().message().find("retry after 7 s"), std::string::npos) << third.status();
  EXPECT_FALSE(second_admitted);
  *first = JobGate::Ticket();  // release the worker
  second.join();
  EXPECT_TRUE(second_admitted);
  const JobGateCounts c = gate.counts();
  EXPECT_EQ(c.running, 0);
  EXPECT_EQ(c.waiting, 0);
  EXPECT_EQ(c.admitted, 2);
  EXPECT_EQ(c.rejected, 1);
}

TEST(JobGateTest, QueuedJobsRunInArrivalOrder) {
  JobGate gate(Options(1, 3));
  absl::StatusOr<JobGate::Ticket> holder = gate.Acquire("run", {});
  ASSERT_TRUE(holder.ok());
  std::mutex order_mutex;
  std::vector<int> order;
  std::vector<std::thread> jobs;
  for (int k = 0; k < 3; ++k) {
    jobs.emplace_back([&, k] {
      absl::StatusOr<JobGate::Ticket> t = gate.Acquire("run", {});
      ASSERT_TRUE(t.ok()) << t.status();
      std::lock_guard<std::mutex> lock(order_mutex);
      order.push_back(k);
    });
    ASSERT_TRUE(WaitForQueued(gate, k + 1));  // k is queued before k + 1 arrives
  }
  *holder = JobGate::Ticket();
  for (std::thread& j : jobs) j.join();
  EXPECT_EQ(order, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(gate.counts().running, 0);
}

TEST(JobGateTest, TwoWorkersAdmitTwoAtOnce) {
  JobGate gate(Options(2, 0));
  absl::StatusOr<JobGate::Ticket> a = gate.Acquire("run", {});
  absl::StatusOr<JobGate::Ticket> b = gate.Acquire("run", {});
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(gate.counts().running, 2);
  EXPECT_EQ(gate.Acquire("run", {}).status().code(), absl::StatusCode::kResourceExhausted);
  JobGate::Ticket moved = std::move(*a);  // moving keeps one slot, not two
  EXPECT_EQ(gate.counts().running, 2);
}

TEST(JobGateTest, CancelledWhileQueuedLeavesTheQueue) {
  JobGate gate(Options(1, 2));
  absl::StatusOr<JobGate::Ticket> holder = gate.Acquire("run", {});
  ASSERT_TRUE(holder.ok());
  std::atomic<bool> cancel{false};
  absl::Status waited;
  std::thread waiter([&] { waited = gate.Acquire("calm water", [&] { return cancel.load(); }).status(); });
  ASSERT_TRUE(WaitForQueued(gate, 1));
  const auto t0 = std::chrono::steady_clock::now();
  cancel = true;
  waiter.join();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(waited.code(), absl::StatusCode::kCancelled) << waited;
  EXPECT_NE(waited.message().find("calm water"), std::string::npos);
  EXPECT_LT(s, 5.0);  // polled every 50 ms; 5 s is a hang, not a slow machine
  const JobGateCounts c = gate.counts();
  EXPECT_EQ(c.waiting, 0);
  EXPECT_EQ(c.abandoned, 1);
  EXPECT_EQ(c.running, 1);
}

TEST(JobGateTest, OptionsOutOfRangeAreNamed) {
  EXPECT_NE(Options(0, 16).Validate().message().find("workers = 0"), std::string::npos);
  EXPECT_NE(Options(2, -1).Validate().message().find("queue = -1"), std::string::npos);
  EXPECT_NE(Options(2, 16, 0).Validate().message().find("retry_after_s = 0"),
            std::string::npos);
  EXPECT_TRUE(JobGateOptions{}.Validate().ok());
}

}  // namespace
}  // namespace seaway::server
