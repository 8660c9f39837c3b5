#include "run/evolution_driver.h"

#include "engine/genome/genome_check.h"

#include <chrono>
#include <map>

#include "engine/genome/description.h"
#include "engine/genome/genome_check.h"
#include "engine/util/hex.h"
#include "engine/util/stop_request.h"
#include "run/key_ranking.h"
#include "run/plugin_loader.h"
#include "store/key_store.h"

namespace forage::run {
namespace {

// The seed organism's genome, which must be one this experiment's description could have
// produced: variation keeps genomes valid only from valid ones (a Sims brain seeding a CTRNN
// experiment would breed networks of both kinds).
Result<Genome> SeedGenome(store::LineageStore& store, uint64_t organism, const Description& d) {
  Result<Genome> g = store.OrganismGenome(static_cast<int64_t>(organism));
  if (!g.ok()) return g.status().WithContext("population.seed_organism");
  if (Status s = CheckGenomeAgainst(*g, d); !s.ok()) {
    return s.WithContext("population.seed_organism: organism " + std::to_string(organism) +
                         " does not fit description \"" + d.name + "\"");
  }
  return g;
}

using store::LineageStore;
using store::RunInfo;

Status CompleteExperiment(LineageStore& store, int64_t experiment_id,
                          const ExperimentConfig& config, const Description& d,
                          const Evaluator& evaluator, const ProgressSink& progress, int* touched) {
  Result<std::vector<RunInfo>> runs = store.Runs();
  if (!runs.ok()) return runs.status();
  std::map<uint32_t, RunInfo> existing;
  for (const RunInfo& r : *runs) {
    if (r.experiment_id == experiment_id) existing[r.repeat] = r;
  }
  for (uint32_t repeat = 0; repeat < config.repeats; ++repeat) {
    const RunIdentity id{config.seed, repeat};
    RunInfo run;
    auto found = existing.find(repeat);
    if (found != existing.end()) {
      run = found->second;
      if (run.ended) continue;
    } else {
      Result<uint64_t> first = store.NextOrganismId();
      if (!first.ok()) return first.status();
      std::optional<Genome> seed_genome;
      std::optional<int64_t> seed_organism;
      if (config.seed_organism != 0) {
        Result<Genome> g = SeedGenome(store, config.seed_organism, d);
        if (!g.ok()) return g.status();
        seed_genome = std::move(g).value();
        seed_organism = static_cast<int64_t>(config.seed_organism);
      }
      const std::vector<Birth> births = InitialPopulation(
          config, d, id, *first, seed_genome ? &*seed_genome : nullptr, config.seed_organism);
      Result<int64_t> run_id =
          store.CreateRun(experiment_id, repeat, config.seed, seed_organism, config.generations,
                          births, FoodSeed(id, 0), config.evaluation);
      if (!run_id.ok()) return run_id.status();
      run.id = *run_id;
      run.repeat = repeat;
      run.generations = config.generations;
      run.last_generation = 0;
    }
    ++*touched;
    Result<std::vector<Member>> population = store.Population(run.id, run.last_generation);
    if (!population.ok()) return population.status();
    Result<uint64_t> next_id = store.NextOrganismId();
    if (!next_id.ok()) return next_id.status();
    std::vector<Member> members = std::move(population).value();
    uint64_t next = *next_id;
    const auto start = std::chrono::steady_clock::now();
    size_t evaluated = 0;
    for (auto g = static_cast<uint32_t>(run.last_generation); g < config.generations; ++g) {
      if (StopRequested() != 0) {
        return Status::Interrupted("stopped before generation " + std::to_string(g) + " of run " +
                                   std::to_string(run.id));
      }
      Result<GenerationOutcome> outcome = RunGeneration(config, d, id, g, members, next, evaluator);
      if (!outcome.ok()) return outcome.status();
      const bool last = g + 1 >= config.generations;
      if (Status s = store.AppendGeneration(run.id, *outcome, last, FoodSeed(id, g + 1),
                                            config.evaluation);
          !s.ok()) {
        return s;
      }
      next += outcome->births.size();
      members = std::move(outcome->next_population);
      evaluated += outcome->evaluated.size();
      if (progress) {
        Progress p;
        p.run_id = run.id;
        p.repeat = repeat;
        p.generation = g;
        p.generations = config.generations;
        double sum = 0;
        p.best = 0;
        for (const EvaluationResult& r : outcome->evaluations) {
          p.best = std::max(p.best, r.fitness);
          sum += r.fitness;
        }
        p.mean = outcome->evaluations.empty()
                     ? 0
                     : sum / static_cast<double>(outcome->evaluations.size());
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const uint32_t done = g + 1 - static_cast<uint32_t>(run.last_generation);
        p.evaluations_per_second = seconds > 0 ? static_cast<double>(evaluated) / seconds : 0;
        p.seconds_left = seconds / done * static_cast<double>(config.generations - g - 1);
        progress(p);
      }
    }
  }
  return Status::Ok();
}

Result<Description> ParseStoredDescription(const std::string& text) {
  return ParseDescription(text, "the experiment's stored description");
}

}  // namespace

Result<int64_t> Evolve(LineageStore& store, const ExperimentConfig& config,
                       const std::string& description_text, const Evaluator& evaluator,
                       const ProgressSink& progress) {
  if (Status s = ValidateConfig(config); !s.ok()) return s;
  Result<Description> d = ParseStoredDescription(description_text);
  if (!d.ok()) return d.status();
  if (config.seed_organism != 0) {  // refuse before anything is written
    Result<Genome> g = SeedGenome(store, config.seed_organism, *d);
    if (!g.ok()) return g.status();
  }
  Result<int64_t> experiment = store.CreateExperiment(config.name, CanonicalConfigText(config),
                                                      description_text, PluginsUsedBy(config));
  if (!experiment.ok()) return experiment.status();
  int touched = 0;
  if (Status s = CompleteExperiment(store, *experiment, config, *d, evaluator, progress, &touched);
      !s.ok())
    return s;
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
      int touched = 0;
      if (Status s =
              CompleteExperiment(store, experiment, config, *d, evaluator, progress, &touched);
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
  int touched = 0;
  for (int64_t experiment : *experiments) {
    if (Status s = RequirePlugins(store, experiment); !s.ok()) return s;
    Result<std::string> text = store.ExperimentConfigText(experiment);
    if (!text.ok()) return text.status();
    Result<ExperimentConfig> config =
        ParseExperimentConfig(*text, "stored config of experiment " + std::to_string(experiment));
    if (!config.ok()) return config.status();
    Result<std::string> description = store.ExperimentDescriptionText(experiment);
    if (!description.ok()) return description.status();
    Result<Description> d = ParseStoredDescription(*description);
    if (!d.ok()) return d.status();
    if (Status st =
            CompleteExperiment(store, experiment, *config, *d, evaluator, progress, &touched);
        !st.ok())
      return st;
  }
  return touched;
}

}  // namespace forage::run
