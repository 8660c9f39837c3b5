#include "run/world_epoch_runner.h"

#include <algorithm>
#include <chrono>

#include "engine/sim/ode_runtime.h"
#include "engine/util/stop_request.h"

namespace forage::run {

LocalWorldRunner::LocalWorldRunner(unsigned worlds, unsigned island_threads)
    : island_threads_(std::max(1u, island_threads)) {
  for (unsigned t = 0; t < std::max(1u, worlds); ++t) pool_.emplace_back([this] { Work(); });
}

LocalWorldRunner::~LocalWorldRunner() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
    jobs_.clear();
  }
  work_.notify_all();
  for (std::thread& t : pool_) t.join();
}

void LocalWorldRunner::Work() {
  OdeThread ode;  // ODE's per-thread data, for every world this thread steps
  for (;;) {
    std::pair<uint64_t, WorldEpochJob> job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      work_.wait(lock, [this] { return closing_ || !jobs_.empty(); });
      if (closing_) return;
      job = std::move(jobs_.front());
      jobs_.pop_front();
    }
    WorldEpochDone d;
    d.tag = job.first;
    Result<WorldEpochOutcome> outcome = RunWorldEpochJob(job.second, island_threads_);
    if (outcome.ok()) {
      d.outcome = std::move(outcome).value();
    } else {
      d.status = outcome.status();
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_.push_back(std::move(d));
    }
    finished_.notify_all();
  }
}

Status LocalWorldRunner::Submit(uint64_t tag, WorldEpochJob job) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    jobs_.emplace_back(tag, std::move(job));
  }
  work_.notify_one();
  return Status::Ok();
}

std::optional<WorldEpochDone> LocalWorldRunner::TryNext() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (done_.empty()) return std::nullopt;
  WorldEpochDone d = std::move(done_.front());
  done_.pop_front();
  return d;
}

Result<WorldEpochDone> LocalWorldRunner::Next() {
  std::unique_lock<std::mutex> lock(mutex_);
  // Wakes now and then to see a stop request, which a signal handler only flags.
  while (done_.empty()) {
    if (StopRequested() != 0) return Status::Interrupted("stopped between epochs");
    finished_.wait_for(lock, std::chrono::milliseconds(50));
  }
  WorldEpochDone d = std::move(done_.front());
  done_.pop_front();
  return d;
}

std::string LocalWorldRunner::Describe() const {
  const size_t n = pool_.size();
  return std::to_string(n) + (n == 1 ? " world" : " worlds") + " at once x " +
         std::to_string(island_threads_) + (island_threads_ == 1 ? " thread" : " threads");
}

std::unique_ptr<LocalWorldRunner> LocalRunnerFor(unsigned threads, size_t worlds) {
  const unsigned t = std::max(1u, threads);
  const auto at_once =
      static_cast<unsigned>(std::max<size_t>(1, std::min<size_t>(t, std::max<size_t>(1, worlds))));
  return std::make_unique<LocalWorldRunner>(at_once, std::max(1u, t / at_once));
}

}  // namespace forage::run
