// The local thread pool's queue (evaluator.h): its threads take jobs from every batch in
// flight, in submission order, one job at a time. TryNext lets a caller that also waits on
// other things (an MPI rank's messages) poll it.
#pragma once

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "engine/sim/evaluator.h"

namespace forage {

class ThreadQueue : public EvaluationQueue {
 public:
  explicit ThreadQueue(unsigned threads);
  ~ThreadQueue() override;

  Status Submit(uint64_t tag, std::vector<EvaluationJob> jobs, const PhysicsConfig& physics,
                const GrowthOptions& growth) override;
  Result<Done> Next() override;
  // A completed batch, if one is: never blocks.
  std::optional<Result<Done>> TryNext();
  size_t in_flight() const override;

 private:
  struct Entry;
  struct Item {
    std::shared_ptr<Entry> entry;
    size_t index = 0;
  };
  void Work();
  Result<Done> Collect(std::unique_lock<std::mutex>& lock);

  mutable std::mutex mutex_;
  std::condition_variable wake_, finished_;
  std::deque<Item> work_;
  std::deque<std::shared_ptr<Entry>> entries_, done_;
  bool closing_ = false;
  std::vector<std::thread> pool_;
};

}  // namespace forage
