#include "run/key_ranking.h"

#include "run/plugin_loader.h"

#include <algorithm>

#include "engine/genome/description.h"
#include "engine/rng/philox_stream.h"
#include "engine/sim/evaluator.h"
#include "store/key_store.h"

namespace forage::run {

using store::KeyCandidate;
using store::KeyChoice;
using store::LineageStore;
using store::RunInfo;

EvaluationSpec ValidationSpec(const ExperimentConfig& stage, uint64_t validation_seed) {
  EvaluationSpec spec = stage.evaluation;
  spec.directions = 8;
  RandomStream stream(validation_seed, Purpose::kValidation);
  spec.food_seed = stream.NextU64() >> 1;
  return spec;
}

Result<KeyChoice> RankCandidates(LineageStore& store, int64_t experiment, uint64_t validation_seed,
                                 const Evaluator& evaluator) {
  if (Status s = RequirePlugins(store, experiment); !s.ok()) return s;
  Result<ExperimentConfig> config = store.StoredExperimentConfig(experiment);
  if (!config.ok()) return config.status();
  Result<std::string> description = store.ExperimentDescriptionText(experiment);
  if (!description.ok()) return description.status();
  Result<Description> d = ParseDescription(*description, "stored description");
  if (!d.ok()) return d.status();
  Result<std::vector<RunInfo>> runs = store.Runs();
  if (!runs.ok()) return runs.status();

  KeyChoice choice;
  choice.experiment = experiment;
  choice.validation_seed = validation_seed;
  std::vector<std::pair<int64_t, int64_t>> best;  // (run, organism)
  for (const RunInfo& run : *runs) {
    if (run.experiment_id != experiment) continue;
    if (!run.ended) {
      return Status::InvalidInput("stage " + std::to_string(experiment) + ": run " +
                                  std::to_string(run.id) +
                                  " is unfinished; resume it before choosing a key organism");
    }
    Result<std::optional<int64_t>> organism =
        store::BestOfGeneration(store, run.id, run.last_generation);
    if (!organism.ok()) return organism.status();
    if (*organism) best.push_back({run.id, **organism});
  }
  if (best.empty())
    return Status::NotFound("stage " + std::to_string(experiment) + " has no finished run");

  std::vector<Genome> genomes;
  for (const auto& [run, organism] : best) {
    Result<Genome> g = store.OrganismGenome(OrganismId::Stored(organism));
    if (!g.ok()) return g.status();
    genomes.push_back(std::move(g).value());
  }
  const EvaluationSpec spec = ValidationSpec(*config, validation_seed);
  std::vector<EvaluationJob> jobs;
  for (const Genome& g : genomes) jobs.push_back({&g, spec});
  Result<std::vector<EvaluationResult>> results =
      evaluator.EvaluateAll(jobs, config->physics, GrowthOptions::FromDescription(*d));
  if (!results.ok()) return results.status();
  for (size_t i = 0; i < best.size(); ++i) {
    KeyCandidate c;
    c.run = best[i].first;
    c.organism = best[i].second;
    const EvaluationResult& r = (*results)[i];
    double speed = 0;
    int reached = 0;
    for (const SimulationResult& s : r.simulations) {
      c.foods_absorbed += s.foods_absorbed;
      reached += s.foods_absorbed > 0 ? 1 : 0;
      if (!s.episodes.empty() && s.episodes[0].seconds > 0) {
        speed +=
            (s.episodes[0].start_distance - s.episodes[0].end_distance) / s.episodes[0].seconds;
      }
    }
    const double sims = static_cast<double>(std::max<size_t>(1, r.simulations.size()));
    c.first_food_success = reached / sims;
    c.approach_speed = speed / sims;
    choice.candidates.push_back(c);
  }
  std::stable_sort(choice.candidates.begin(), choice.candidates.end(),
                   [](const KeyCandidate& a, const KeyCandidate& b) {
                     if (a.foods_absorbed != b.foods_absorbed)
                       return a.foods_absorbed > b.foods_absorbed;
                     if (a.first_food_success != b.first_food_success)
                       return a.first_food_success > b.first_food_success;
                     if (a.approach_speed != b.approach_speed)
                       return a.approach_speed > b.approach_speed;
                     return a.organism < b.organism;
                   });
  for (size_t i = 0; i < choice.candidates.size(); ++i)
    choice.candidates[i].rank = static_cast<int>(i + 1);
  choice.organism = choice.candidates.front().organism;
  choice.chosen_by = "ranking";
  return choice;
}

Result<KeyChoice> ChooseKey(LineageStore& store, int64_t experiment, uint64_t validation_seed,
                            std::optional<OrganismId> by_hand, const Evaluator& evaluator) {
  Result<std::optional<int64_t>> existing = store::RecordedKey(store, experiment);
  if (!existing.ok()) return existing.status();
  if (*existing) {
    return Status::InvalidInput("stage " + std::to_string(experiment) +
                                " already has its key organism " + std::to_string(**existing) +
                                " (the store is append-only)");
  }
  if (by_hand) {
    Result<bool> belongs = store::IsOrganismOf(store, *by_hand, experiment);
    if (!belongs.ok()) return belongs.status();
    if (!*belongs) {
      return Status::InvalidInput("organism " + by_hand->text() + " is not an organism of stage " +
                                  std::to_string(experiment));
    }
  }
  Result<KeyChoice> choice = RankCandidates(store, experiment, validation_seed, evaluator);
  if (!choice.ok()) return choice.status();
  if (by_hand) {
    choice->organism = by_hand->stored();
    choice->chosen_by = "hand";
  }
  if (Status st = store::SaveKeyChoice(store, *choice); !st.ok()) return st;
  return choice;
}

}  // namespace forage::run
