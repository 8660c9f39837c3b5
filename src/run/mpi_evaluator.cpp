#include "run/mpi_evaluator.h"

#include <cstdlib>
#include <cstring>

#ifdef FORAGE_WITH_MPI
#include <mpi.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <deque>
#include <map>
#include <optional>
#include <thread>

#include <xxhash.h>
#include "engine/sim/evaluation_codec.h"
#include "engine/sim/ode_runtime.h"
#include "engine/sim/thread_queue.h"
#include "engine/util/bytes.h"
#include "engine/util/stop_request.h"
#include "run/plugin_loader.h"
#include "run/world_epoch_runner.h"
#endif

namespace forage::run {
namespace {

MpiWorld world;

}  // namespace

const MpiWorld& Mpi() {
  return world;
}

#ifndef FORAGE_WITH_MPI

MpiWorld StartMpi(int*, char***) {
  return world;
}
Result<std::unique_ptr<WorldEpochRunner>> MakeMpiWorldRunner(unsigned, size_t) {
  return Status::InvalidInput("this forage was built without MPI");
}
int RunMpiWorker() {
  return 0;
}
void StopMpi() {}

#else

namespace {

enum Tag : int {
  kSetup = 1,        // rank 0 -> worker: threads, plugins
  kHello = 2,        // worker -> rank 0: threads, host
  kJobs = 3,         // rank 0 -> worker: jobs
  kResult = 4,       // worker -> rank 0: one job's result or failure
  kPlugins = 5,      // rank 0 -> worker: plugins loaded since the setup
  kStop = 6,         // rank 0 -> worker
  kBye = 7,          // worker -> rank 0
  kWorldJob = 8,     // rank 0 -> worker: one epoch of a world
  kWorldResult = 9,  // worker -> rank 0: what the epoch did, or why it failed
};

uint64_t JobHash(std::string_view bytes) {
  return XXH3_64bits(bytes.data(), bytes.size());
}

void Send(int to, Tag tag, const std::string& bytes) {
  MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD);
}

std::string Receive(const MPI_Status& probed) {
  int count = 0;
  MPI_Get_count(&probed, MPI_BYTE, &count);
  std::string bytes(static_cast<size_t>(count), '\0');
  MPI_Recv(bytes.data(), count, MPI_BYTE, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return bytes;
}

// Polls rather than blocks: a blocked MPI receive spins a core, which an oversubscribed node
// (or rank 0's own evaluation threads) needs.
std::optional<MPI_Status> Poll(int source) {
  int flag = 0;
  MPI_Status status;
  MPI_Iprobe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
  if (flag == 0) return std::nullopt;
  return status;
}

void Nap() {
  std::this_thread::sleep_for(std::chrono::microseconds(200));
}

std::string PluginList() {
  ByteWriter w;
  const std::vector<LoadedPlugin> plugins = LoadedPlugins();
  w.U32(static_cast<uint32_t>(plugins.size()));
  for (const LoadedPlugin& p : plugins) {
    w.Text(p.path);
    w.Text(p.file_hash);
  }
  return w.Take();
}

Status LoadPluginList(ByteReader& r) {
  const uint32_t n = r.Count(8);
  for (uint32_t i = 0; i < n && !r.failed(); ++i) {
    const std::string path = r.Text();
    const std::string hash = r.Text();
    Result<LoadedPlugin> p = LoadPlugin(path);
    if (!p.ok()) return p.status();
    if (p->file_hash != hash) {
      return Status::InvalidInput("plugin " + path + " on rank " + std::to_string(world.rank) +
                                  " hashes to " + p->file_hash + ", rank 0's to " + hash);
    }
  }
  return Status::Ok();
}

std::string Host() {
  char name[256] = {};
  gethostname(name, sizeof name - 1);
  return name;
}

// What rank 0 knows of the other ranks, from their hello.
struct Worker {
  unsigned threads = 1;
  std::string host;
  size_t outstanding = 0;
};
std::vector<Worker> workers;  // index = rank; [0] is rank 0 itself
size_t plugins_sent = 0;
bool set_up = false;
uint64_t next_item = 1;  // job ids on the wire: unique for the process's lifetime

Status SetUp(unsigned threads) {
  if (set_up) return Status::Ok();
  workers.assign(static_cast<size_t>(world.size), Worker{});
  workers[0].threads = threads == 0 ? std::max(1u, std::thread::hardware_concurrency()) : threads;
  workers[0].host = Host();
  ByteWriter w;
  w.U32(threads);
  std::string setup = w.Take() + PluginList();
  plugins_sent = LoadedPlugins().size();
  for (int r = 1; r < world.size; ++r) Send(r, kSetup, setup);
  for (int answered = 1; answered < world.size;) {
    MPI_Status status;
    MPI_Probe(MPI_ANY_SOURCE, kHello, MPI_COMM_WORLD, &status);
    const std::string bytes = Receive(status);
    ByteReader r(bytes);
    const uint8_t ok = r.U8();
    if (ok == 0) {
      return Status::InvalidInput("rank " + std::to_string(status.MPI_SOURCE) +
                                  " cannot evaluate: " + r.Text());
    }
    workers[static_cast<size_t>(status.MPI_SOURCE)].threads = std::max(1u, r.U32());
    workers[static_cast<size_t>(status.MPI_SOURCE)].host = r.Text();
    ++answered;
  }
  set_up = true;
  return Status::Ok();
}

void SendNewPlugins() {
  if (LoadedPlugins().size() == plugins_sent) return;
  const std::string list = PluginList();
  for (int r = 1; r < world.size; ++r) Send(r, kPlugins, list);
  plugins_sent = LoadedPlugins().size();
}

class MpiQueue : public EvaluationQueue {
 public:
  explicit MpiQueue(unsigned local_threads) : local_(local_threads) {}

  Status Submit(uint64_t tag, std::vector<EvaluationJob> jobs, const PhysicsConfig& physics,
                const GrowthOptions& growth) override {
    for (size_t i = 0; i < jobs.size(); ++i) {
      if (Status s = Validate(jobs[i].spec); !s.ok())
        return s.WithContext("job " + std::to_string(i));
    }
    SendNewPlugins();
    auto e = std::make_shared<Entry>();
    e->tag = tag;
    e->jobs = std::move(jobs);
    e->physics = physics;
    e->growth = growth;
    e->results.resize(e->jobs.size());
    e->left = e->jobs.size();
    entries_.push_back(e);
    if (e->left == 0) done_.push_back(e);
    for (size_t i = 0; i < e->jobs.size(); ++i) pending_.push_back({e, i});
    Pump();
    return Status::Ok();
  }

  Result<Done> Next() override {
    if (entries_.empty()) return Status::Internal("no batch in flight");
    while (done_.empty()) {
      if (StopRequested() != 0)
        return Status::Interrupted("stopped on request before evaluating everything");
      bool progressed = Pump();
      while (std::optional<Result<Done>> local = local_.TryNext()) {
        progressed = true;
        if (!local->ok()) return local->status();
        Item item = local_items_.at((*local)->tag);
        local_items_.erase((*local)->tag);
        --workers[0].outstanding;
        Place(item, std::move((*local)->results[0]));
      }
      while (std::optional<MPI_Status> probed = Poll(MPI_ANY_SOURCE)) {
        progressed = true;
        if (Status s = OnMessage(*probed); !s.ok()) return s;
      }
      if (!progressed) Nap();
    }
    std::shared_ptr<Entry> e = done_.front();
    done_.pop_front();
    entries_.erase(std::find(entries_.begin(), entries_.end(), e));
    if (!e->failure.ok()) return e->failure;
    return Done{e->tag, std::move(e->results)};
  }

  size_t in_flight() const override { return entries_.size(); }

 private:
  struct Entry {
    uint64_t tag = 0;
    std::vector<EvaluationJob> jobs;
    PhysicsConfig physics;
    GrowthOptions growth;
    std::vector<EvaluationResult> results;
    Status failure;
    size_t left = 0;
  };
  struct Item {
    std::shared_ptr<Entry> entry;
    size_t index = 0;
  };
  struct Remote {
    Item item;
    int rank = 0;
    uint64_t genome_hash = 0, spec_hash = 0;
  };

  // Tops every rank up to twice its threads: a thread that finishes finds its next job
  // already there, and no rank holds more than it can start soon.
  bool Pump() {
    bool sent = false;
    while (!pending_.empty() && workers[0].outstanding < 2 * size_t{workers[0].threads}) {
      Item item = pending_.front();
      pending_.pop_front();
      const uint64_t id = next_item++;
      const EvaluationJob& job = item.entry->jobs[item.index];
      if (Status s = local_.Submit(id, {job}, item.entry->physics, item.entry->growth); !s.ok()) {
        Fail(item, s);
        continue;
      }
      local_items_.emplace(id, item);
      ++workers[0].outstanding;
      sent = true;
    }
    for (int r = 1; r < world.size && !pending_.empty(); ++r) {
      Worker& w = workers[static_cast<size_t>(r)];
      const size_t room = 2 * size_t{w.threads} - std::min(w.outstanding, 2 * size_t{w.threads});
      if (room == 0) continue;
      ByteWriter message;
      std::vector<std::string> encoded;
      for (size_t k = 0; k < room && !pending_.empty(); ++k) {
        Item item = pending_.front();
        pending_.pop_front();
        const uint64_t id = next_item++;
        const EvaluationJob& job = item.entry->jobs[item.index];
        uint64_t genome_hash = 0;
        encoded.push_back(
            EncodeJob(id, job, item.entry->physics, item.entry->growth, &genome_hash));
        remote_.emplace(id, Remote{item, r, genome_hash,
                                   SpecHash64(job.spec, item.entry->physics, item.entry->growth)});
      }
      message.U32(static_cast<uint32_t>(encoded.size()));
      for (const std::string& e : encoded) message.Text(e);
      Send(r, kJobs, message.Take());
      w.outstanding += encoded.size();
      sent = true;
    }
    return sent;
  }

  Status OnMessage(const MPI_Status& probed) {
    const std::string bytes = Receive(probed);
    if (probed.MPI_TAG != kResult) return Status::Ok();  // a late hello or bye: nothing to do
    const int rank = probed.MPI_SOURCE;
    ByteReader r(bytes);
    const uint64_t id = r.U64();
    const uint8_t ok = r.U8();
    const uint64_t genome_hash = r.U64();
    const uint64_t spec_hash = r.U64();
    const std::string payload = r.Text();
    auto found = remote_.find(id);
    if (found == remote_.end()) return Status::Ok();  // a result of an abandoned queue
    Remote job = found->second;
    remote_.erase(found);
    --workers[static_cast<size_t>(rank)].outstanding;
    if (r.failed()) {
      return Status::Internal("rank " + std::to_string(rank) + " sent a malformed result");
    }
    if (ok == 0) {
      Fail(job.item, Status::InvalidInput("rank " + std::to_string(rank) + ": " + payload));
      return Status::Ok();
    }
    if (rank != job.rank || genome_hash != job.genome_hash || spec_hash != job.spec_hash) {
      return Status::Internal("rank " + std::to_string(rank) +
                              " returned a result for genome hash " + std::to_string(genome_hash) +
                              " and spec hash " + std::to_string(spec_hash) + " where job " +
                              std::to_string(id) + " (sent to rank " + std::to_string(job.rank) +
                              ") has " + std::to_string(job.genome_hash) + " and " +
                              std::to_string(job.spec_hash) + ": refused, nothing of it is stored");
    }
    Result<EvaluationResult> result = DecodeResult(payload);
    if (!result.ok()) return result.status().WithContext("rank " + std::to_string(rank));
    Place(job.item, std::move(result).value());
    return Status::Ok();
  }

  void Place(const Item& item, EvaluationResult result) {
    item.entry->results[item.index] = std::move(result);
    if (--item.entry->left == 0) done_.push_back(item.entry);
  }
  void Fail(const Item& item, const Status& s) {
    if (item.entry->failure.ok()) item.entry->failure = s;
    if (--item.entry->left == 0) done_.push_back(item.entry);
  }

  ThreadQueue local_;
  std::deque<Item> pending_;
  std::map<uint64_t, Item> local_items_;
  std::map<uint64_t, Remote> remote_;
  std::deque<std::shared_ptr<Entry>> entries_, done_;
};

class MpiEvaluator : public Evaluator {
 public:
  // Every rank's threads are settled by SetUp before this is made; rank 0's are workers[0]'s.
  Result<std::vector<EvaluationResult>> EvaluateAll(const std::vector<EvaluationJob>& jobs,
                                                    const PhysicsConfig& physics,
                                                    const GrowthOptions& growth) const override {
    if (const Status& s = OdeSelfCheck(); !s.ok()) return s;
    std::unique_ptr<EvaluationQueue> queue = OpenQueue();
    if (Status s = queue->Submit(0, jobs, physics, growth); !s.ok()) return s;
    Result<EvaluationQueue::Done> done = queue->Next();
    if (!done.ok()) return done.status();
    return std::move(done->results);
  }
  std::string Describe() const override {
    return std::to_string(world.size) + " ranks x " + std::to_string(workers[0].threads) +
           (workers[0].threads == 1 ? " thread" : " threads");
  }
  EvaluatorFacts Facts() const override {
    EvaluatorFacts f{"mpi", world.size, workers[0].threads, {}};
    for (const Worker& w : workers) f.hosts.push_back(w.host);
    return f;
  }
  unsigned Capacity() const override {
    unsigned total = 0;
    for (const Worker& w : workers) total += w.threads;
    return total;
  }
  std::unique_ptr<EvaluationQueue> OpenQueue() const override {
    return std::make_unique<MpiQueue>(workers[0].threads);
  }
};

class MpiEvaluatorFactory : public EvaluatorFactory {
 public:
  Result<std::unique_ptr<Evaluator>> Make(const EvaluatorOptions& options) const override {
    if (!world.active) return Status::InvalidInput("the mpi evaluator runs only under mpirun");
    if (Status s = SetUp(options.threads); !s.ok()) return s;
    return std::unique_ptr<Evaluator>(std::make_unique<MpiEvaluator>());
  }
};

// World epochs on every rank: rank 0's own threads take the first jobs, then each rank up to
// its threads, so that no rank holds an epoch it cannot start at once.
class MpiWorldRunner : public WorldEpochRunner {
 public:
  explicit MpiWorldRunner(size_t worlds)
      : local_(LocalRunnerFor(workers[0].threads, worlds)), outstanding_(workers.size(), 0) {}

  unsigned Capacity() const override {
    unsigned total = local_->Capacity();
    for (size_t r = 1; r < workers.size(); ++r) total += workers[r].threads;
    return total;
  }

  Status Submit(uint64_t tag, WorldEpochJob job) override {
    SendNewPlugins();
    for (size_t r = 0; r < workers.size(); ++r) {
      if (outstanding_[r] >= (r == 0 ? local_->Capacity() : workers[r].threads)) continue;
      ++outstanding_[r];
      if (r == 0) return local_->Submit(tag, std::move(job));
      const uint64_t id = next_item++;
      const std::string bytes = EncodeWorldEpochJob(job);
      ByteWriter w;
      w.U64(id);
      w.Text(bytes);
      Send(static_cast<int>(r), kWorldJob, w.Take());
      remote_.emplace(id, Remote{tag, static_cast<int>(r), JobHash(bytes)});
      return Status::Ok();
    }
    return Status::Internal("more world epochs submitted than the ranks run at once");
  }

  Result<WorldEpochDone> Next() override {
    for (;;) {
      if (std::optional<WorldEpochDone> d = local_->TryNext()) {
        --outstanding_[0];
        return std::move(*d);
      }
      if (std::optional<MPI_Status> probed = Poll(MPI_ANY_SOURCE)) {
        const std::string bytes = Receive(*probed);
        if (probed->MPI_TAG != kWorldResult) continue;  // a late hello or bye
        Result<std::optional<WorldEpochDone>> d = OnResult(probed->MPI_SOURCE, bytes);
        if (!d.ok()) return d.status();
        if (*d) return std::move(**d);
        continue;
      }
      if (StopRequested() != 0) return Status::Interrupted("stopped between epochs");
      Nap();
    }
  }

  std::string Describe() const override {
    return std::to_string(world.size) + " ranks x " + local_->Describe();
  }

 private:
  struct Remote {
    uint64_t tag = 0;
    int rank = 0;
    uint64_t job_hash = 0;
  };

  Result<std::optional<WorldEpochDone>> OnResult(int rank, const std::string& bytes) {
    ByteReader r(bytes);
    const uint64_t id = r.U64();
    const uint8_t ok = r.U8();
    const uint64_t job_hash = r.U64();
    const std::string payload = r.Text();
    auto found = remote_.find(id);
    if (found == remote_.end()) return std::optional<WorldEpochDone>();  // abandoned
    const Remote job = found->second;
    remote_.erase(found);
    --outstanding_[static_cast<size_t>(rank)];
    if (r.failed()) {
      return Status::Internal("rank " + std::to_string(rank) + " sent a malformed world epoch");
    }
    if (rank != job.rank || job_hash != job.job_hash) {
      return Status::Internal("rank " + std::to_string(rank) +
                              " returned a world epoch for job hash " + std::to_string(job_hash) +
                              " where job " + std::to_string(id) + " (sent to rank " +
                              std::to_string(job.rank) + ") has " + std::to_string(job.job_hash) +
                              ": refused, nothing of it is stored");
    }
    WorldEpochDone d;
    d.tag = job.tag;
    if (ok == 0) {
      d.status = Status::InvalidInput("rank " + std::to_string(rank) + ": " + payload);
      return std::optional<WorldEpochDone>(std::move(d));
    }
    Result<WorldEpochOutcome> outcome = DecodeWorldEpochOutcome(payload);
    if (!outcome.ok()) return outcome.status().WithContext("rank " + std::to_string(rank));
    d.outcome = std::move(outcome).value();
    return std::optional<WorldEpochDone>(std::move(d));
  }

  std::unique_ptr<LocalWorldRunner> local_;
  std::vector<size_t> outstanding_;  // by rank
  std::map<uint64_t, Remote> remote_;
};

bool LaunchedByMpirun() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"}) {
    if (std::getenv(name) != nullptr) return true;
  }
  return false;
}

// One job on a worker: the decoded job owns what the evaluation points to.
struct WorkerJob {
  OwnedJob job;
  uint64_t genome_hash = 0, spec_hash = 0;
};

void SendWorldResult(uint64_t id, bool ok, uint64_t job_hash, const std::string& payload) {
  ByteWriter w;
  w.U64(id);
  w.U8(ok ? 1 : 0);
  w.U64(job_hash);
  w.Text(payload);
  Send(0, kWorldResult, w.Take());
}

void SendResult(uint64_t id, bool ok, uint64_t genome_hash, uint64_t spec_hash,
                const std::string& payload) {
  ByteWriter w;
  w.U64(id);
  w.U8(ok ? 1 : 0);
  w.U64(genome_hash);
  w.U64(spec_hash);
  w.Text(payload);
  Send(0, kResult, w.Take());
}

}  // namespace

MpiWorld StartMpi(int* argc, char*** argv) {
  if (!LaunchedByMpirun()) return world;
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &world.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &world.size);
  world.active = world.size > 1;
  if (!world.active) {
    MPI_Finalize();  // one rank: a single process in every respect
    return world;
  }
  Status s = Evaluators().Register({"mpi", "every rank's threads, jobs handed out one at a time",
                                    std::string(kBuiltinOrigin), true,
                                    std::make_shared<MpiEvaluatorFactory>(), "", "", ""});
  (void)s;
  return world;
}

Result<std::unique_ptr<WorldEpochRunner>> MakeMpiWorldRunner(unsigned threads, size_t worlds) {
  if (!world.active) return Status::InvalidInput("the mpi world runner runs only under mpirun");
  if (const Status& s = OdeSelfCheck(); !s.ok()) return s;
  if (Status s = SetUp(threads); !s.ok()) return s;
  return std::unique_ptr<WorldEpochRunner>(std::make_unique<MpiWorldRunner>(worlds));
}

int RunMpiWorker() {
  // A signal to the job (mpirun forwards it to every rank) is rank 0's to act on: it stops at
  // the next safe point, says what was kept and how to go on, and then stops each worker. A
  // worker ended by the signal itself would fail the generation in flight and lose the hint.
  for (int s : {SIGINT, SIGTERM, SIGHUP}) ::signal(s, SIG_IGN);
  MPI_Status status;
  MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
  std::string bytes = Receive(status);
  if (status.MPI_TAG == kStop) {  // rank 0 ran a command that evaluates nothing
    Send(0, kBye, "");
    MPI_Finalize();
    return 0;
  }
  ByteReader setup(bytes);
  const unsigned threads = setup.U32();
  Status loaded = LoadPluginList(setup);
  {
    ByteWriter hello;
    hello.U8(loaded.ok() ? 1 : 0);
    if (!loaded.ok()) {
      hello.Text(loaded.message());
    } else {
      hello.U32(threads == 0 ? std::max(1u, std::thread::hardware_concurrency()) : threads);
      hello.Text(Host());
    }
    Send(0, kHello, hello.Take());
  }
  const char* fault = std::getenv("FORAGE_FAULT_WRONG_GENOME");
  const bool wrong_genome = fault != nullptr && std::atoi(fault) == world.rank;
  {
    const unsigned resolved =
        threads == 0 ? std::max(1u, std::thread::hardware_concurrency()) : threads;
    ThreadQueue queue(resolved);
    std::map<uint64_t, WorkerJob> jobs;
    // World epochs, on threads of their own made at the first: most jobs evaluate organisms.
    std::unique_ptr<LocalWorldRunner> world_epochs;
    std::map<uint64_t, uint64_t> world_jobs;  // wire id -> the job's hash
    for (bool stopping = false; !stopping;) {
      bool progressed = false;
      while (std::optional<MPI_Status> probed = Poll(0)) {
        progressed = true;
        bytes = Receive(*probed);
        if (probed->MPI_TAG == kStop) {
          stopping = true;
          break;
        }
        ByteReader r(bytes);
        if (probed->MPI_TAG == kPlugins) {
          if (Status s = LoadPluginList(r); !s.ok()) loaded = s;
          continue;
        }
        if (probed->MPI_TAG == kWorldJob) {
          const uint64_t id = r.U64();
          const std::string job_bytes = r.Text();
          const uint64_t hash = JobHash(job_bytes) ^ (wrong_genome ? 1 : 0);
          Result<WorldEpochJob> job = DecodeWorldEpochJob(job_bytes);
          if (r.failed() || !job.ok() || !loaded.ok()) {
            SendWorldResult(id, false, hash,
                            r.failed()  ? std::string("a malformed world epoch job")
                            : !job.ok() ? job.status().message()
                                        : loaded.message());
            continue;
          }
          if (!world_epochs) world_epochs = std::make_unique<LocalWorldRunner>(resolved, 1);
          world_jobs[id] = hash;
          (void)world_epochs->Submit(id, std::move(job).value());
          continue;
        }
        if (probed->MPI_TAG != kJobs) continue;
        const uint32_t n = r.Count(4);
        for (uint32_t k = 0; k < n && !r.failed(); ++k) {
          const std::string encoded = r.Text();
          Result<OwnedJob> job = DecodeJob(encoded);
          if (!job.ok()) {  // answer for the job's id, so that rank 0 fails it, not waits
            ByteReader head(encoded);
            (void)head.U32();
            SendResult(head.U64(), false, 0, 0, job.status().message());
            continue;
          }
          WorkerJob& w = jobs[job->id];
          w.job = std::move(job).value();
          w.genome_hash = w.job.genome_hash;
          w.spec_hash = SpecHash64(w.job.spec, w.job.physics, w.job.growth);
          if (!loaded.ok()) {
            SendResult(w.job.id, false, w.genome_hash, w.spec_hash, loaded.message());
            jobs.erase(w.job.id);
            continue;
          }
          EvaluationJob e{&w.job.genome, w.job.spec, w.job.knockout ? &*w.job.knockout : nullptr};
          if (Status s = queue.Submit(w.job.id, {e}, w.job.physics, w.job.growth); !s.ok()) {
            SendResult(w.job.id, false, w.genome_hash, w.spec_hash, s.message());
            jobs.erase(w.job.id);
          }
        }
      }
      while (world_epochs) {
        std::optional<WorldEpochDone> done = world_epochs->TryNext();
        if (!done) break;
        progressed = true;
        const uint64_t hash = world_jobs[done->tag];
        world_jobs.erase(done->tag);
        SendWorldResult(
            done->tag, done->status.ok(), hash,
            done->status.ok() ? EncodeWorldEpochOutcome(done->outcome) : done->status.message());
      }
      while (std::optional<Result<EvaluationQueue::Done>> done = queue.TryNext()) {
        progressed = true;
        if (!done->ok()) continue;  // only a stop request fails a whole batch here
        auto found = jobs.find((*done)->tag);
        if (found == jobs.end()) continue;
        // Fault injection for the tests: FORAGE_FAULT_WRONG_GENOME=RANK makes that rank
        // answer as if it had evaluated another genome, which rank 0 must refuse.
        const uint64_t reported = found->second.genome_hash ^ (wrong_genome ? 1 : 0);
        SendResult(found->first, true, reported, found->second.spec_hash,
                   EncodeResult((*done)->results[0]));
        jobs.erase(found);
      }
      if (!progressed) Nap();
    }
  }  // the queue finishes the jobs it started and joins its threads
  Send(0, kBye, "");
  MPI_Finalize();
  return 0;
}

void StopMpi() {
  if (!world.active || world.rank != 0) return;
  for (int r = 1; r < world.size; ++r) Send(r, kStop, "");
  for (int left = world.size - 1; left > 0;) {  // late results are drained, then each bye
    MPI_Status status;
    MPI_Probe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    (void)Receive(status);
    if (status.MPI_TAG == kBye) --left;
  }
  MPI_Finalize();
}

#endif

}  // namespace forage::run
