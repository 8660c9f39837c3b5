// Threads that step a world's islands (docs/world.md, "Islands"): each call hands out the
// indices [0, n) in contiguous chunks, one per thread, the caller's thread taking the first,
// and returns when every index is done. What each index computes must depend on nothing that
// another index writes, so that the result is the same for any number of threads; the split
// decides only who computes what.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace forage {

class StepWorkers {
 public:
  // `threads` in all, the caller's included (1: no thread is started).
  explicit StepWorkers(unsigned threads);
  ~StepWorkers();
  StepWorkers(const StepWorkers&) = delete;
  StepWorkers& operator=(const StepWorkers&) = delete;

  void Run(size_t n, const std::function<void(size_t)>& task);
  unsigned threads() const { return static_cast<unsigned>(pool_.size()) + 1; }

 private:
  void Work(unsigned index);
  void Chunk(unsigned index, size_t n, const std::function<void(size_t)>& task) const;

  std::mutex mutex_;
  std::condition_variable start_, finished_;
  const std::function<void(size_t)>* task_ = nullptr;
  size_t n_ = 0;
  uint64_t round_ = 0;
  unsigned running_ = 0;
  bool closing_ = false;
  std::vector<std::thread> pool_;
};

}  // namespace forage
