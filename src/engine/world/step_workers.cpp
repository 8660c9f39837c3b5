#include "engine/world/step_workers.h"

#include "engine/sim/ode_runtime.h"

namespace forage {

StepWorkers::StepWorkers(unsigned threads) {
  for (unsigned t = 1; t < threads; ++t) pool_.emplace_back([this, t] { Work(t); });
}

StepWorkers::~StepWorkers() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  start_.notify_all();
  for (std::thread& t : pool_) t.join();
}

void StepWorkers::Chunk(unsigned index, size_t n, const std::function<void(size_t)>& task) const {
  const size_t parts = pool_.size() + 1;
  const size_t begin = n * index / parts, end = n * (index + 1) / parts;
  for (size_t i = begin; i < end; ++i) task(i);
}

void StepWorkers::Run(size_t n, const std::function<void(size_t)>& task) {
  if (pool_.empty()) {
    for (size_t i = 0; i < n; ++i) task(i);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    task_ = &task;
    n_ = n;
    running_ = static_cast<unsigned>(pool_.size());
    ++round_;
  }
  start_.notify_all();
  Chunk(0, n, task);
  std::unique_lock<std::mutex> lock(mutex_);
  finished_.wait(lock, [this] { return running_ == 0; });
  task_ = nullptr;
}

void StepWorkers::Work(unsigned index) {
  OdeThread ode;  // ODE's per-thread data, for the islands this thread steps
  uint64_t seen = 0;
  for (;;) {
    const std::function<void(size_t)>* task = nullptr;
    size_t n = 0;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, [&] { return closing_ || round_ != seen; });
      if (closing_) return;
      seen = round_;
      task = task_;
      n = n_;
    }
    Chunk(index, n, *task);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (--running_ == 0) finished_.notify_one();
    }
  }
}

}  // namespace forage
