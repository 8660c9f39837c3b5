// Where the epochs of many worlds run at once (docs/world.md, "Many worlds"): on this
// process's threads, or on every rank of an MPI job (mpi_evaluator.h). An epoch is a pure
// function of its job, so who runs it, and in which order epochs of different worlds finish,
// changes nothing that is stored.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "engine/world/world_epoch_codec.h"

namespace forage::run {

struct WorldEpochDone {
  uint64_t tag = 0;
  Status status;  // Ok: `outcome` holds the epoch
  WorldEpochOutcome outcome;
};

class WorldEpochRunner {
 public:
  virtual ~WorldEpochRunner() = default;
  // How many epochs it runs at once: the most worth keeping in flight.
  virtual unsigned Capacity() const = 0;
  virtual Status Submit(uint64_t tag, WorldEpochJob job) = 0;
  // The next epoch to finish; Status::Interrupted on a stop request (what is in flight is
  // dropped).
  virtual Result<WorldEpochDone> Next() = 0;
  // "2 worlds at once x 1 thread", for progress lines.
  virtual std::string Describe() const = 0;
};

// `worlds` threads, each running one epoch at a time, each stepping an island world's islands
// on `island_threads` threads of its own.
class LocalWorldRunner : public WorldEpochRunner {
 public:
  LocalWorldRunner(unsigned worlds, unsigned island_threads);
  ~LocalWorldRunner() override;  // finishes the epochs begun, drops those not begun
  LocalWorldRunner(const LocalWorldRunner&) = delete;
  LocalWorldRunner& operator=(const LocalWorldRunner&) = delete;

  unsigned Capacity() const override { return static_cast<unsigned>(pool_.size()); }
  Status Submit(uint64_t tag, WorldEpochJob job) override;
  Result<WorldEpochDone> Next() override;
  std::string Describe() const override;
  // A finished epoch, if one is waiting (an MPI rank polls between messages).
  std::optional<WorldEpochDone> TryNext();

 private:
  void Work();

  const unsigned island_threads_;
  std::mutex mutex_;
  std::condition_variable work_, finished_;
  std::deque<std::pair<uint64_t, WorldEpochJob>> jobs_;
  std::deque<WorldEpochDone> done_;
  bool closing_ = false;
  std::vector<std::thread> pool_;
};

// How a command's --threads T spreads over `worlds` worlds: min(T, worlds) at once, each
// island world's islands on the threads left over to each.
std::unique_ptr<LocalWorldRunner> LocalRunnerFor(unsigned threads, size_t worlds);

}  // namespace forage::run
