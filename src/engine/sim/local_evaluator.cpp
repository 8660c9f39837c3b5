#include "engine/sim/evaluator.h"

#include <algorithm>
#include <thread>

#include <unistd.h>

#include "engine/sim/thread_queue.h"

namespace forage {

LocalEvaluator::LocalEvaluator(unsigned threads)
    : threads_(threads == 0 ? std::max(1u, std::thread::hardware_concurrency()) : threads) {}

EvaluatorFacts LocalEvaluator::Facts() const {
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  return {"local", 1, threads_, {host}};
}

std::string LocalEvaluator::Describe() const {
  return std::to_string(threads_) + (threads_ == 1 ? " thread" : " threads");
}

// One batch on the queue's threads: the same pool, work handed out one job at a time.
Result<std::vector<EvaluationResult>> LocalEvaluator::EvaluateAll(
    const std::vector<EvaluationJob>& jobs, const PhysicsConfig& physics,
    const GrowthOptions& growth) const {
  ThreadQueue queue(
      static_cast<unsigned>(std::min<size_t>(threads_, std::max<size_t>(1, jobs.size()))));
  if (Status s = queue.Submit(0, jobs, physics, growth); !s.ok()) return s;
  Result<EvaluationQueue::Done> done = queue.Next();
  if (!done.ok()) return done.status();
  return std::move(done->results);
}

namespace {

class LocalEvaluatorFactory : public EvaluatorFactory {
 public:
  Result<std::unique_ptr<Evaluator>> Make(const EvaluatorOptions& options) const override {
    return std::unique_ptr<Evaluator>(std::make_unique<LocalEvaluator>(options.threads));
  }
};

}  // namespace

Registry<EvaluatorFactory>& Evaluators() {
  static Registry<EvaluatorFactory>* registry = [] {
    auto* r = new Registry<EvaluatorFactory>();  // never destroyed: plugins may outlive main
    r->RegisterBuiltin("local", "this process's threads, work handed out one job at a time",
                       std::make_shared<LocalEvaluatorFactory>());
    return r;
  }();
  return *registry;
}

Result<std::unique_ptr<Evaluator>> MakeEvaluator(std::string_view name,
                                                 const EvaluatorOptions& options) {
  const EvaluatorFactory* factory = Evaluators().FindComponent(name);
  if (factory == nullptr) {
    return Status::InvalidInput("unknown evaluator '" + std::string(name) + "' (expected " +
                                Evaluators().Names() + ")");
  }
  return factory->Make(options);
}

}  // namespace forage
