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
};

// This process's threads. threads = 0 means every core.
class LocalEvaluator : public Evaluator {
 public:
  explicit LocalEvaluator(unsigned threads);
  Result<std::vector<EvaluationResult>> EvaluateAll(const std::vector<EvaluationJob>& jobs,
                                                    const PhysicsConfig& physics,
                                                    const GrowthOptions& growth) const override;
  std::string Describe() const override;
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
