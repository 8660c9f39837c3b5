// Where evaluations run: the seam between what evaluates genomes (the genetic algorithm,
// replay, maps, key ranking) and how (a local thread pool today; MPI ranks in the scale-out
// work). Whatever the evaluator, results land in job order and each is the same bits as a
// serial evaluation (docs/determinism.md), so nothing above this seam depends on which one ran.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "engine/plugin/registry.h"
#include "engine/sim/evaluation.h"

namespace forage {

struct EvaluationJob {
  const Genome* genome = nullptr;
  EvaluationSpec spec;
  const Knockout* knockout = nullptr;
};

// Several batches in flight at once (the generations of several runs): batches are submitted
// and collected in any order, and a worker that finishes one batch's last job takes the next
// batch's first, so no core waits at one generation's end while another generation has work.
// Each batch's results are the same bits whatever else is in flight.
class EvaluationQueue {
 public:
  virtual ~EvaluationQueue() = default;
  // The jobs' genomes must stay alive until the batch is collected. Fails (before anything is
  // queued) on an invalid spec.
  virtual Status Submit(uint64_t tag, std::vector<EvaluationJob> jobs, const PhysicsConfig& physics,
                        const GrowthOptions& growth) = 0;
  struct Done {
    uint64_t tag = 0;
    std::vector<EvaluationResult> results;  // in job order
  };
  // Blocks until some submitted batch is complete (kInterrupted when a stop was requested).
  virtual Result<Done> Next() = 0;
  virtual size_t in_flight() const = 0;
};

// How an evaluator runs, for the store's executions table (never for a result).
struct EvaluatorFacts {
  std::string name;  // "local", "mpi"
  int ranks = 1;
  unsigned threads = 1;            // per rank
  std::vector<std::string> hosts;  // rank 0 first
};

class Evaluator {
 public:
  virtual ~Evaluator() = default;
  // Fails before evaluating anything if evaluation would not be deterministic (OdeSelfCheck)
  // or a spec is invalid; stops early, with kInterrupted, when a stop was requested.
  virtual Result<std::vector<EvaluationResult>> EvaluateAll(const std::vector<EvaluationJob>& jobs,
                                                            const PhysicsConfig& physics,
                                                            const GrowthOptions& growth) const = 0;
  // "2 threads" and the like, for progress lines.
  virtual std::string Describe() const = 0;
  // How many evaluations run at once (threads, or ranks x threads).
  virtual unsigned Capacity() const = 0;
  virtual EvaluatorFacts Facts() const = 0;
  // A queue on this evaluator. The default evaluates each batch whole, in submission order,
  // when it is collected.
  virtual std::unique_ptr<EvaluationQueue> OpenQueue() const;
};

// This process's threads. threads = 0 means every core.
class LocalEvaluator : public Evaluator {
 public:
  explicit LocalEvaluator(unsigned threads);
  Result<std::vector<EvaluationResult>> EvaluateAll(const std::vector<EvaluationJob>& jobs,
                                                    const PhysicsConfig& physics,
                                                    const GrowthOptions& growth) const override;
  std::string Describe() const override;
  unsigned Capacity() const override { return threads_; }
  EvaluatorFacts Facts() const override;
  std::unique_ptr<EvaluationQueue> OpenQueue() const override;
  unsigned threads() const { return threads_; }

 private:
  unsigned threads_;
};

// How a command asks for an evaluator; each evaluator reads what it needs.
struct EvaluatorOptions {
  unsigned threads = 0;  // per process; 0: every core
};

class EvaluatorFactory {
 public:
  virtual ~EvaluatorFactory() = default;
  virtual Result<std::unique_ptr<Evaluator>> Make(const EvaluatorOptions& options) const = 0;
};

// The process's evaluators by name, "local" (this process's threads) built in.
Registry<EvaluatorFactory>& Evaluators();
Result<std::unique_ptr<Evaluator>> MakeEvaluator(std::string_view name,
                                                 const EvaluatorOptions& options);

}  // namespace forage
