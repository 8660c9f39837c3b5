// The queues of evaluator.h: the default one (each batch evaluated whole when collected) and
// the local thread pool's, whose threads take jobs from every batch in flight in submission
// order, one job at a time.
#include <algorithm>

#include "engine/sim/ode_runtime.h"
#include "engine/sim/thread_queue.h"
#include "engine/util/stop_request.h"

namespace forage {
namespace {

struct Batch {
  uint64_t tag = 0;
  std::vector<EvaluationJob> jobs;
  PhysicsConfig physics;
  GrowthOptions growth;
};

Status ValidateBatch(const std::vector<EvaluationJob>& jobs) {
  for (size_t i = 0; i < jobs.size(); ++i) {
    if (Status s = Validate(jobs[i].spec); !s.ok())
      return s.WithContext("job " + std::to_string(i));
  }
  return Status::Ok();
}

class SerialQueue : public EvaluationQueue {
 public:
  explicit SerialQueue(const Evaluator& evaluator) : evaluator_(evaluator) {}

  Status Submit(uint64_t tag, std::vector<EvaluationJob> jobs, const PhysicsConfig& physics,
                const GrowthOptions& growth) override {
    if (Status s = ValidateBatch(jobs); !s.ok()) return s;
    batches_.push_back({tag, std::move(jobs), physics, growth});
    return Status::Ok();
  }

  Result<Done> Next() override {
    if (batches_.empty()) return Status::Internal("no batch in flight");
    Batch b = std::move(batches_.front());
    batches_.pop_front();
    Result<std::vector<EvaluationResult>> r = evaluator_.EvaluateAll(b.jobs, b.physics, b.growth);
    if (!r.ok()) return r.status();
    return Done{b.tag, std::move(r).value()};
  }

  size_t in_flight() const override { return batches_.size(); }

 private:
  const Evaluator& evaluator_;
  std::deque<Batch> batches_;
};

}  // namespace

struct ThreadQueue::Entry {
  Batch batch;
  std::vector<EvaluationResult> results;
  std::vector<Status> failures;
  size_t left = 0;
};

ThreadQueue::ThreadQueue(unsigned threads) {
  for (unsigned t = 0; t < std::max(1u, threads); ++t) pool_.emplace_back([this] { Work(); });
}

ThreadQueue::~ThreadQueue() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : pool_) t.join();
}

Status ThreadQueue::Submit(uint64_t tag, std::vector<EvaluationJob> jobs,
                           const PhysicsConfig& physics, const GrowthOptions& growth) {
  if (const Status& s = OdeSelfCheck(); !s.ok()) return s;
  if (Status s = ValidateBatch(jobs); !s.ok()) return s;
  auto entry = std::make_shared<Entry>();
  entry->batch = {tag, std::move(jobs), physics, growth};
  entry->results.resize(entry->batch.jobs.size());
  entry->failures.resize(entry->batch.jobs.size());
  entry->left = entry->batch.jobs.size();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    entries_.push_back(entry);
    if (entry->left == 0) done_.push_back(entry);
    for (size_t i = 0; i < entry->batch.jobs.size(); ++i) work_.push_back({entry, i});
  }
  wake_.notify_all();
  finished_.notify_all();
  return Status::Ok();
}

Result<EvaluationQueue::Done> ThreadQueue::Collect(std::unique_lock<std::mutex>& lock) {
  std::shared_ptr<Entry> entry = done_.front();
  done_.pop_front();
  for (auto it = entries_.begin(); it != entries_.end(); ++it) {
    if (*it == entry) {
      entries_.erase(it);
      break;
    }
  }
  lock.unlock();
  for (const Status& f : entry->failures) {
    if (f.code() == Status::Code::kInterrupted) return f;
  }
  for (size_t i = 0; i < entry->failures.size(); ++i) {
    if (!entry->failures[i].ok()) return entry->failures[i].WithContext("job " + std::to_string(i));
  }
  return Done{entry->batch.tag, std::move(entry->results)};
}

Result<EvaluationQueue::Done> ThreadQueue::Next() {
  std::unique_lock<std::mutex> lock(mutex_);
  if (entries_.empty()) return Status::Internal("no batch in flight");
  finished_.wait(lock, [this] { return !done_.empty(); });
  return Collect(lock);
}

std::optional<Result<EvaluationQueue::Done>> ThreadQueue::TryNext() {
  std::unique_lock<std::mutex> lock(mutex_);
  if (done_.empty()) return std::nullopt;
  return Collect(lock);
}

size_t ThreadQueue::in_flight() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return entries_.size();
}

void ThreadQueue::Work() {
  OdeThread ode;
  for (;;) {
    Item item;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return closing_ || !work_.empty(); });
      if (closing_) return;
      item = std::move(work_.front());
      work_.pop_front();
    }
    Entry& e = *item.entry;
    const EvaluationJob& job = e.batch.jobs[item.index];
    Status failure;
    EvaluationResult result;
    if (StopRequested() != 0) {
      failure = Status::Interrupted("stopped on request before evaluating everything");
    } else {
      Result<EvaluationResult> r =
          Evaluate(*job.genome, job.spec, e.batch.physics, e.batch.growth, nullptr, job.knockout);
      if (r.ok()) {
        result = std::move(r).value();
      } else {
        failure = r.status();
      }
    }
    std::lock_guard<std::mutex> lock(mutex_);
    e.results[item.index] = std::move(result);
    e.failures[item.index] = std::move(failure);
    if (--e.left == 0) {
      done_.push_back(item.entry);
      finished_.notify_all();
    }
  }
}

std::unique_ptr<EvaluationQueue> Evaluator::OpenQueue() const {
  return std::make_unique<SerialQueue>(*this);
}

std::unique_ptr<EvaluationQueue> LocalEvaluator::OpenQueue() const {
  return std::make_unique<ThreadQueue>(threads_);
}

}  // namespace forage
