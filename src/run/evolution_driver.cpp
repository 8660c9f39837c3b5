#include "run/evolution_driver.h"

#include "engine/genome/genome_check.h"

#include <algorithm>
#include <chrono>
#include <map>

#include "engine/genome/description.h"
#include "engine/genome/genome_check.h"
#include "engine/util/hex.h"
#include "engine/util/stop_request.h"
#include "run/key_ranking.h"
#include "run/plugin_loader.h"
#include "store/executions.h"
#include "store/key_store.h"

namespace forage::run {
namespace {

// The seed organism's genome, which must be one this experiment's description could have
// produced: variation keeps genomes valid only from valid ones (a Sims brain seeding a CTRNN
// experiment would breed networks of both kinds).
Result<Genome> SeedGenome(store::LineageStore& store, uint64_t organism, const Description& d) {
  Result<Genome> g = store.OrganismGenome(OrganismId(organism));
  if (!g.ok()) return g.status().WithContext("population.seed_organism");
  if (Status s = CheckGenomeAgainst(*g, d); !s.ok()) {
    return s.WithContext("population.seed_organism: organism " + std::to_string(organism) +
                         " does not fit description \"" + d.name + "\"");
  }
  return g;
}

using store::LineageStore;
using store::RunInfo;

// Where an experiment's runs and organisms are numbered from (evolution.h): run r is
// `first_run + r`, its organisms the block from `first_organism + r * OrganismsPerRun`. Read
// back from any run already stored, so that a resumed or sharded experiment numbers exactly as
// one uninterrupted process does.
struct Bases {
  int64_t first_run = 0;
  uint64_t first_organism = 0;
};

// The ids every experiment with runs has reserved: past the end of its last repeat's block,
// whether or not those runs exist yet (a killed experiment resumes into them).
Result<Bases> ReservedEnd(LineageStore& store, const std::vector<RunInfo>& runs) {
  Result<int64_t> run = store.NextRunId();
  if (!run.ok()) return run.status();
  Result<OrganismId> organism = store.NextOrganismId();
  if (!organism.ok()) return organism.status();
  Bases end{*run, organism->value()};
  std::map<int64_t, const RunInfo*> one_run;  // per experiment, any of its runs
  for (const RunInfo& r : runs) one_run.emplace(r.experiment_id, &r);
  for (const auto& [experiment, r] : one_run) {
    Result<std::string> text = store.ExperimentConfigText(experiment);
    if (!text.ok()) return text.status();
    Result<ExperimentConfig> config = ParseExperimentConfig(*text, "stored config");
    if (!config.ok()) return config.status();
    Result<OrganismId> first_born = store.FirstBornId(r->id, 0);
    if (!first_born.ok()) return first_born.status();
    const uint64_t first = first_born->value();
    const uint64_t per_run = OrganismsPerRun(*config);
    end.first_run = std::max(end.first_run, r->id - int64_t{r->repeat} + config->repeats);
    end.first_organism =
        std::max(end.first_organism, first + (uint64_t{config->repeats} - r->repeat) * per_run);
  }
  return end;
}

Result<Bases> ExperimentBases(LineageStore& store, const std::map<uint32_t, RunInfo>& existing,
                              const std::vector<RunInfo>& all_runs,
                              const ExperimentConfig& config) {
  if (!existing.empty()) {
    const RunInfo& r = existing.begin()->second;
    Result<OrganismId> first = store.FirstBornId(r.id, 0);
    if (!first.ok()) return first.status();
    return Bases{r.id - int64_t{r.repeat},
                 first->value() - uint64_t{r.repeat} * OrganismsPerRun(config)};
  }
  return ReservedEnd(store, all_runs);
}

// What an invocation did, for its messages and its executions row.
struct Tally {
  int touched = 0;  // runs continued or begun
  uint64_t evaluated = 0;
};

// Ends an execution's row however the work ended.
class ExecutionRecord {
 public:
  ExecutionRecord(LineageStore& store, int64_t execution)
      : store_(store), execution_(execution), start_(std::chrono::steady_clock::now()) {}
  Status End(const Status& outcome, const Tally& tally) {
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    // Refused: turned down for its input (a missing plugin, a bad config) before anything
    // was evaluated; failed: an error once work had begun.
    const bool refused = (outcome.code() == Status::Code::kInvalidInput ||
                          outcome.code() == Status::Code::kNotFound) &&
                         tally.evaluated == 0;
    const char* what = outcome.ok()                                   ? "completed"
                       : outcome.code() == Status::Code::kInterrupted ? "stopped"
                       : refused                                      ? "refused"
                                                                      : "failed";
    Status ended = store::EndExecution(store_, execution_, tally.evaluated, seconds, what);
    return outcome.ok() ? ended : outcome;
  }

 private:
  LineageStore& store_;
  int64_t execution_;
  std::chrono::steady_clock::time_point start_;
};

store::ExecutionStart StartOf(const char* command, const Evaluator& evaluator, const Shard& shard) {
  store::ExecutionStart start;
  start.command = command;
  start.evaluator = evaluator.Facts();
  if (shard.count > 1 || shard.given) {
    start.shard_index = shard.index;
    start.shard_count = shard.count;
  }
  return start;
}

// One run in flight: its population and the generation being evaluated.
struct ActiveRun {
  RunInfo info;
  RunIdentity id;
  uint64_t first_organism = 0;
  uint64_t next_id = 0;  // the first id of the next generation's births
  std::vector<Member> members;
  GenerationJobs jobs;
};

// What completing an experiment's runs shares: the store, the experiment, the numbers its
// runs and organisms take, and the evaluator's queue. A run becomes active when its population
// is submitted, and stays so until its last generation is stored.
class ExperimentCompletion {
 public:
  ExperimentCompletion(LineageStore& store, int64_t experiment_id, const ExperimentConfig& config,
                       const Description& d, const Evaluator& evaluator)
      : store_(store),
        experiment_id_(experiment_id),
        config_(config),
        d_(d),
        evaluator_(evaluator),
        growth_(GrowthOptions::FromDescription(d)),
        per_run_(OrganismsPerRun(config)),
        births_(BirthsPerGeneration(config)) {}

  // The runs the experiment already has, and where its numbers begin.
  Status Load() {
    Result<std::vector<RunInfo>> runs = store_.Runs();
    if (!runs.ok()) return runs.status();
    for (const RunInfo& r : *runs) {
      if (r.experiment_id == experiment_id_) existing_[r.repeat] = r;
    }
    Result<Bases> bases = ExperimentBases(store_, existing_, *runs, config_);
    if (!bases.ok()) return bases.status();
    bases_ = *bases;
    return Status::Ok();
  }

  // This shard's unfinished repeats, in repeat order, and the evaluations they have left.
  std::vector<uint32_t> Todo(const Shard& shard, uint64_t& evaluations_left) const {
    std::vector<uint32_t> todo;
    for (uint32_t repeat = 0; repeat < config_.repeats; ++repeat) {
      if (repeat % shard.count != shard.index) continue;
      auto found = existing_.find(repeat);
      if (found != existing_.end() && found->second.ended) continue;
      todo.push_back(repeat);
      const int64_t from = found != existing_.end() ? found->second.last_generation : 0;
      evaluations_left +=
          uint64_t{config_.population} * static_cast<uint64_t>(config_.generations - from);
    }
    return todo;
  }

  // Opens the evaluator's queue.
  void Open() { queue_ = evaluator_.OpenQueue(); }
  EvaluationQueue& queue() { return *queue_; }
  std::map<uint32_t, ActiveRun>& active() { return active_; }

  // Resumes or starts run `repeat` and submits its current generation.
  Status Activate(uint32_t repeat, Tally& tally) {
    ActiveRun a;
    a.id = RunIdentity{config_.seed, repeat};
    a.first_organism = bases_.first_organism + uint64_t{repeat} * per_run_;
    auto found = existing_.find(repeat);
    if (Status s = found != existing_.end() ? Resume(a, found->second) : Start(a, repeat); !s.ok())
      return s;
    ++tally.touched;
    Result<std::vector<Member>> population = store_.Population(a.info.id, a.info.last_generation);
    if (!population.ok()) return population.status();
    a.members = std::move(population).value();
    a.jobs =
        PrepareGeneration(config_, a.id, static_cast<uint32_t>(a.info.last_generation), a.members);
    if (Status s = queue_->Submit(repeat, a.jobs.jobs, config_.physics, growth_); !s.ok()) return s;
    active_.emplace(repeat, std::move(a));
    return Status::Ok();
  }

  // Stores the generation an evaluated run finished and submits its next one, or retires
  // the run after its last. The generation's outcome, for the progress line.
  Result<GenerationOutcome> Finish(EvaluationQueue::Done done) {
    ActiveRun& a = active_.at(static_cast<uint32_t>(done.tag));
    const uint32_t g = a.jobs.generation;
    Result<GenerationOutcome> outcome = FinishGeneration(
        config_, d_, a.id, a.members, std::move(a.jobs), std::move(done.results), a.next_id);
    if (!outcome.ok()) return outcome.status();
    const bool last = g + 1 >= config_.generations;
    if (!last && outcome->births.size() != births_) {
      return Status::Internal(
          "generation " + std::to_string(g) + " of run " + std::to_string(a.info.id) + " bred " +
          std::to_string(outcome->births.size()) + " organisms, not " + std::to_string(births_));
    }
    if (Status s = store_.AppendGeneration(a.info.id, *outcome, last, FoodSeed(a.id, g + 1),
                                           config_.evaluation);
        !s.ok()) {
      return s;
    }
    if (last) {
      active_.erase(static_cast<uint32_t>(done.tag));
      return outcome;
    }
    a.next_id += outcome->births.size();
    a.members = std::move(outcome->next_population);
    a.jobs = PrepareGeneration(config_, a.id, g + 1, a.members);
    if (Status s = queue_->Submit(done.tag, a.jobs.jobs, config_.physics, growth_); !s.ok())
      return s;
    return outcome;
  }

 private:
  // A run stored before: it goes on from its last generation, its next births numbered where
  // they were reserved (or, if another experiment took those numbers, at fresh ones).
  Status Resume(ActiveRun& a, const RunInfo& info) {
    a.info = info;
    Result<OrganismId> first = store_.FirstBornId(a.info.id, 0);
    if (!first.ok()) return first.status();
    a.first_organism = first->value();
    const auto g = static_cast<uint32_t>(a.info.last_generation);
    a.next_id = FirstIdBornInto(config_, a.first_organism, g + 1);
    const uint64_t left =
        uint64_t{births_} * (config_.generations - 1 - std::min(g, config_.generations - 1));
    if (left > 0) {
      Result<bool> free = store_.RunNumbersFree(0, OrganismId(a.next_id), left);
      if (!free.ok()) return free.status();
      if (!*free) {
        Result<Bases> fresh = Fresh(left);
        if (!fresh.ok()) return fresh.status();
        a.next_id = fresh->first_organism;
      }
    }
    return Status::Ok();
  }

  // A new run: its generation 0 drawn (or seeded) and stored.
  Status Start(ActiveRun& a, uint32_t repeat) {
    std::optional<int64_t> seed_organism;
    if (config_.seed_organism != 0) {
      if (!seed_genome_) {  // read once, for every repeat it seeds
        Result<Genome> g = SeedGenome(store_, config_.seed_organism, d_);
        if (!g.ok()) return g.status();
        seed_genome_ = std::move(g).value();
      }
      seed_organism = static_cast<int64_t>(config_.seed_organism);
    }
    int64_t run_number = bases_.first_run + int64_t{repeat};
    // A store written before ids were fixed may have given these numbers to another
    // experiment (one begun before this one was resumed): then take the next free ones.
    Result<bool> free = store_.RunNumbersFree(run_number, OrganismId(a.first_organism), per_run_);
    if (!free.ok()) return free.status();
    if (!*free) {
      Result<Bases> fresh = Fresh(per_run_);
      if (!fresh.ok()) return fresh.status();
      run_number = fresh->first_run;
      a.first_organism = fresh->first_organism;
    }
    a.next_id = a.first_organism + config_.population;
    std::vector<RejectedDraw> rejected;
    Result<std::vector<Birth>> born = InitialPopulation(config_, d_, a.id, a.first_organism,
                                                        seed_genome_ ? &*seed_genome_ : nullptr,
                                                        config_.seed_organism, &rejected);
    if (!born.ok()) return born.status();
    Result<int64_t> run_id = store_.CreateRun(run_number, experiment_id_, repeat, config_.seed,
                                              seed_organism, config_.generations, *born, rejected,
                                              FoodSeed(a.id, 0), config_.evaluation);
    if (!run_id.ok()) return run_id.status();
    a.info.id = *run_id;
    a.info.repeat = repeat;
    a.info.generations = config_.generations;
    a.info.last_generation = 0;
    return Status::Ok();
  }

  // Numbers no experiment has reserved and no run of this invocation has taken yet.
  Result<Bases> Fresh(uint64_t organisms) {
    Result<std::vector<RunInfo>> now = store_.Runs();
    if (!now.ok()) return now.status();
    Result<Bases> end = ReservedEnd(store_, *now);
    if (!end.ok()) return end.status();
    Bases fresh{std::max(end->first_run, taken_until_.first_run),
                std::max(end->first_organism, taken_until_.first_organism)};
    taken_until_ = {fresh.first_run + 1, fresh.first_organism + organisms};
    return fresh;
  }

  LineageStore& store_;
  const int64_t experiment_id_;
  const ExperimentConfig& config_;
  const Description& d_;
  const Evaluator& evaluator_;
  const GrowthOptions growth_;
  const uint64_t per_run_;
  const uint32_t births_;
  std::map<uint32_t, RunInfo> existing_;
  Bases bases_{0, 0};
  Bases taken_until_{0, 0};
  std::optional<Genome> seed_genome_;
  std::unique_ptr<EvaluationQueue> queue_;
  std::map<uint32_t, ActiveRun> active_;
};

// The progress line of a generation just stored.
Progress ProgressOf(const ActiveRun& a, const GenerationOutcome& outcome, uint32_t generation,
                    const ExperimentConfig& config, size_t in_flight, double evaluations_per_second,
                    uint64_t evaluations_left, const Evaluator& evaluator) {
  Progress p;
  p.run_id = a.info.id;
  p.repeat = a.info.repeat;
  p.repeats = config.repeats;
  p.in_flight = in_flight;
  p.generation = generation;
  p.generations = config.generations;
  double sum = 0;
  p.best = 0;
  for (const EvaluationResult& r : outcome.evaluations) {
    p.best = std::max(p.best, r.fitness);
    sum += r.fitness;
  }
  p.mean = outcome.evaluations.empty() ? 0 : sum / static_cast<double>(outcome.evaluations.size());
  p.evaluations_per_second = evaluations_per_second;
  p.seconds_left = evaluations_per_second > 0
                       ? static_cast<double>(evaluations_left) / evaluations_per_second
                       : 0;
  p.evaluator = evaluator.Describe();
  return p;
}

Status CompleteExperiment(LineageStore& store, int64_t experiment_id,
                          const ExperimentConfig& config, const Description& d,
                          const Evaluator& evaluator, const ProgressSink& progress, Tally* tally,
                          const Shard& shard) {
  ExperimentCompletion completion(store, experiment_id, config, d, evaluator);
  if (Status s = completion.Load(); !s.ok()) return s;
  uint64_t evaluations_left = 0;
  const std::vector<uint32_t> todo = completion.Todo(shard, evaluations_left);
  // Enough runs in flight that every evaluator slot has work while a generation ends (a
  // generation's selection waits for its slowest evaluation, and a second run's jobs fill that
  // wait), but no more: each holds its population in memory. Which runs are in flight changes
  // no row.
  const size_t window = std::clamp<size_t>(
      std::max<size_t>(2, (4 * size_t{evaluator.Capacity()} + config.population - 1) /
                              std::max(1u, config.population)),
      1, std::max<size_t>(1, todo.size()));
  completion.Open();
  std::map<uint32_t, ActiveRun>& active = completion.active();
  size_t next_todo = 0;
  const auto start = std::chrono::steady_clock::now();
  uint64_t evaluated = 0;
  while (!active.empty() || next_todo < todo.size()) {
    while (active.size() < window && next_todo < todo.size() && StopRequested() == 0) {
      if (Status s = completion.Activate(todo[next_todo++], *tally); !s.ok()) return s;
    }
    if (StopRequested() != 0) {
      const uint32_t repeat = !active.empty() ? active.begin()->first : todo[next_todo];
      return Status::Interrupted("stopped with repeat " + std::to_string(repeat) + " unfinished");
    }
    Result<EvaluationQueue::Done> done = completion.queue().Next();
    if (!done.ok()) return done.status();
    const ActiveRun run = [&] {  // what the progress line names, before Finish moves on
      const ActiveRun& a = active.at(static_cast<uint32_t>(done->tag));
      ActiveRun named;
      named.info = a.info;
      return named;
    }();
    const GenerationJobs& jobs = active.at(static_cast<uint32_t>(done->tag)).jobs;
    const uint32_t g = jobs.generation;
    const size_t count = jobs.jobs.size();
    const size_t in_flight = active.size();
    Result<GenerationOutcome> outcome = completion.Finish(std::move(done).value());
    if (!outcome.ok()) return outcome.status();
    evaluated += count;
    tally->evaluated += count;
    evaluations_left -= std::min<uint64_t>(evaluations_left, config.population);
    if (progress) {
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      progress(ProgressOf(run, *outcome, g, config, in_flight,
                          seconds > 0 ? static_cast<double>(evaluated) / seconds : 0,
                          evaluations_left, evaluator));
    }
  }
  return Status::Ok();
}

Result<Description> ParseStoredDescription(const std::string& text) {
  return ParseDescription(text, "the experiment's stored description");
}

}  // namespace

Status ResolveSeedKey(LineageStore& store, ExperimentConfig& config) {
  if (config.seed_key_of.empty()) return Status::Ok();
  Result<int64_t> stage = store::FindStage(store, config.seed_key_of);
  if (!stage.ok()) return stage.status().WithContext("population.seed_organism");
  Result<std::optional<int64_t>> key = store::RecordedKey(store, *stage);
  if (!key.ok()) return key.status();
  if (!*key) {
    return Status::InvalidInput("population.seed_organism: stage '" + config.seed_key_of +
                                "' has no key organism yet (forage key --stage ...)");
  }
  config.seed_organism = static_cast<uint64_t>(**key);
  config.seed_key_of.clear();
  return Status::Ok();
}

Result<int64_t> Evolve(LineageStore& store, const ExperimentConfig& config,
                       const std::string& description_text, const Evaluator& evaluator,
                       const ProgressSink& progress, const Shard& shard) {
  if (Status s = ValidateConfig(config); !s.ok()) return s;
  Result<Description> d = ParseStoredDescription(description_text);
  if (!d.ok()) return d.status();
  std::optional<Genome> seed;
  if (config.seed_organism != 0) {  // refuse before anything is written
    Result<Genome> g = SeedGenome(store, config.seed_organism, *d);
    if (!g.ok()) return g.status();
    seed = std::move(g).value();
  }
  {
    // The first slot's draws, as the first run will make them: a description (or a seed
    // organism) that cannot produce a valid organism is refused before anything is written.
    ExperimentConfig first = config;
    first.population = 1;
    Result<std::vector<Birth>> drawn =
        InitialPopulation(first, *d, RunIdentity{config.seed, 0}, 1, seed ? &*seed : nullptr,
                          config.seed_organism, nullptr);
    if (!drawn.ok()) return drawn.status();
  }
  const store::ExecutionStart start = StartOf("evolve", evaluator, shard);
  int64_t execution = 0;
  Result<int64_t> experiment =
      store.CreateExperiment(config.name, CanonicalConfigText(config), description_text,
                             PluginsUsedBy(config, d->controller), &start, &execution);
  if (!experiment.ok()) return experiment.status();
  ExecutionRecord record(store, execution);
  Tally tally;
  const Status s =
      CompleteExperiment(store, *experiment, config, *d, evaluator, progress, &tally, shard);
  if (Status ended = record.End(s, tally); !ended.ok()) return ended;
  return *experiment;
}

Result<std::vector<int64_t>> RunStages(LineageStore& store, const std::vector<StageSpec>& stages,
                                       uint64_t validation_seed, const Evaluator& evaluator,
                                       const ProgressSink& progress,
                                       const std::function<void(const std::string&)>& say) {
  std::vector<int64_t> experiments;
  uint64_t key = 0;
  for (size_t i = 0; i < stages.size(); ++i) {
    ExperimentConfig config = stages[i].config;
    if (i > 0) {  // transfer: clones of the previous key organism
      config.seed_organism = key;
      config.seed_key_of.clear();
    }
    if (Status s = ValidateConfig(config); !s.ok())
      return s.WithContext("stage '" + config.name + "'");
    Result<Description> d = ParseStoredDescription(stages[i].description_text);
    if (!d.ok()) return d.status();
    const std::string canonical = CanonicalConfigText(config);
    Result<std::optional<LineageStore::NamedExperiment>> found = store.ExperimentNamed(config.name);
    if (!found.ok()) return found.status();
    if (*found && (*found)->config_text != canonical) {
      // Running a changed stage into the same store would give two experiments one name,
      // and the plan's later stages would transfer from whichever was found first.
      return Status::InvalidInput(
          "stage '" + config.name + "': the store already holds experiment " +
          std::to_string((*found)->id) + " of this name with config hash " + (*found)->config_hash +
          ", but the plan's config now hashes to " + Xxh128Hex(canonical) +
          "; restore the stage's config, rename the stage, or use another store");
    }
    int64_t experiment = 0;
    if (*found) {
      experiment = (*found)->id;
      if (say)
        say("stage '" + config.name + "': experiment " + std::to_string(experiment) +
            " already in the store; continuing it");
      // An experiment continues under the protocol it began with (its stored config is the
      // plan's, checked above, read with the protocol of the engine that stored it).
      Result<ExperimentConfig> stored = store.StoredExperimentConfig(experiment);
      if (!stored.ok()) return stored.status();
      Tally tally;
      if (Status s = CompleteExperiment(store, experiment, *stored, *d, evaluator, progress, &tally,
                                        Shard{});
          !s.ok())
        return s;
    } else {
      if (say)
        say("stage '" + config.name + "'" +
            (i > 0 ? ": seeded with clones of key organism " + std::to_string(key) : ""));
      Result<int64_t> created =
          Evolve(store, config, stages[i].description_text, evaluator, progress);
      if (!created.ok()) return created.status();
      experiment = *created;
    }
    Result<std::optional<int64_t>> recorded = store::RecordedKey(store, experiment);
    if (!recorded.ok()) return recorded.status();
    if (*recorded) {
      key = static_cast<uint64_t>(**recorded);
    } else {
      Result<store::KeyChoice> choice =
          ChooseKey(store, experiment, validation_seed, std::nullopt, evaluator);
      if (!choice.ok()) return choice.status();
      key = static_cast<uint64_t>(choice->organism);
    }
    if (say) say("stage '" + config.name + "': key organism " + std::to_string(key));
    experiments.push_back(experiment);
  }
  return experiments;
}

Result<int> Resume(LineageStore& store, const Evaluator& evaluator, const ProgressSink& progress) {
  Result<std::vector<int64_t>> experiments = store.ExperimentIds();
  if (!experiments.ok()) return experiments.status();
  Result<int64_t> execution = store::StartExecution(store, StartOf("resume", evaluator, Shard{}));
  if (!execution.ok()) return execution.status();
  ExecutionRecord record(store, *execution);
  Tally tally;
  const auto resume = [&]() -> Status {
    for (int64_t experiment : *experiments) {
      if (Status s = RequirePlugins(store, experiment); !s.ok()) return s;
      Result<ExperimentConfig> config = store.StoredExperimentConfig(experiment);
      if (!config.ok()) return config.status();
      Result<std::string> description = store.ExperimentDescriptionText(experiment);
      if (!description.ok()) return description.status();
      Result<Description> d = ParseStoredDescription(*description);
      if (!d.ok()) return d.status();
      // A job-array shard holds only its own repeats, and resumes only those.
      Result<std::optional<store::ShardOf>> shard = store::ExperimentShard(store, experiment);
      if (!shard.ok()) return shard.status();
      const Shard own = *shard ? Shard{(*shard)->index, (*shard)->count} : Shard{};
      if (Status st =
              CompleteExperiment(store, experiment, *config, *d, evaluator, progress, &tally, own);
          !st.ok())
        return st;
    }
    return Status::Ok();
  };
  if (Status s = record.End(resume(), tally); !s.ok()) return s;
  return tally.touched;
}

}  // namespace forage::run
