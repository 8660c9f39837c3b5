#include "engine/sim/evaluator.h"

#include <atomic>
#include <thread>

#include <unistd.h>

#include "engine/sim/ode_runtime.h"
#include "engine/util/stop_request.h"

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

Result<std::vector<EvaluationResult>> LocalEvaluator::EvaluateAll(
    const std::vector<EvaluationJob>& jobs, const PhysicsConfig& physics,
    const GrowthOptions& growth) const {
  if (const Status& s = OdeSelfCheck(); !s.ok()) return s;
  for (size_t i = 0; i < jobs.size(); ++i) {
    if (Status s = Validate(jobs[i].spec); !s.ok())
      return s.WithContext("job " + std::to_string(i));
  }
  const auto threads =
      static_cast<unsigned>(std::min<size_t>(threads_, std::max<size_t>(1, jobs.size())));

  std::vector<EvaluationResult> results(jobs.size());
  std::vector<Status> failures(jobs.size());
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t i = next.fetch_add(1); i < jobs.size(); i = next.fetch_add(1)) {
      if (StopRequested() != 0) {
        failures[i] = Status::Interrupted("stopped on request before evaluating everything");
        continue;
      }
      Result<EvaluationResult> r =
          Evaluate(*jobs[i].genome, jobs[i].spec, physics, growth, nullptr, jobs[i].knockout);
      if (r.ok()) {
        results[i] = std::move(r).value();
      } else {
        failures[i] = r.status();
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  for (size_t i = 0; i < jobs.size(); ++i) {
    if (failures[i].code() == Status::Code::kInterrupted) return failures[i];
  }
  for (size_t i = 0; i < jobs.size(); ++i) {
    if (!failures[i].ok()) return failures[i].WithContext("job " + std::to_string(i));
  }
  return results;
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
