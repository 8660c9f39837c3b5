#include "store/key_organism.h"

#include "store/seals.h"

#include <algorithm>

#include "engine/genome/description.h"
#include "engine/rng/philox_stream.h"
#include "engine/sim/worker_pool.h"
#include "store/store_rows.h"

namespace forage::store {

Result<int64_t> FindStage(LineageStore& store, const std::string& stage) {
  Result<Statement> s = store.db().Prepare(
      "SELECT id FROM experiments WHERE CAST(id AS TEXT) = ?1 OR name = ?1 ORDER BY (CAST(id AS "
      "TEXT) = ?1) DESC, id DESC LIMIT 1");
  if (!s.ok()) return s.status();
  s->Bind(1, stage);
  Result<bool> row = s->Step();
  if (!row.ok()) return row.status();
  if (!*row)
    return Status::NotFound("no stage (experiment) named or numbered '" + stage + "' in " +
                            store.path());
  return s->Int(0);
}

EvaluationSpec ValidationSpec(const ExperimentConfig& stage, uint64_t validation_seed) {
  EvaluationSpec spec = stage.evaluation;
  spec.directions = 8;
  RandomStream stream(validation_seed, Purpose::kValidation);
  spec.food_seed = stream.NextU64() >> 1;
  return spec;
}

Result<KeyChoice> RankCandidates(LineageStore& store, int64_t experiment, uint64_t validation_seed,
                                 unsigned threads) {
  Result<std::string> text = store.ExperimentConfigText(experiment);
  if (!text.ok()) return text.status();
  Result<ExperimentConfig> config = ParseExperimentConfig(*text, "stored config");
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
    Result<Statement> s = store.db().Prepare(
        "SELECT organism_id FROM evaluations WHERE run_id = ? AND generation = ? ORDER BY fitness "
        "DESC, organism_id LIMIT 1");
    if (!s.ok()) return s.status();
    s->Bind(1, run.id).Bind(2, run.last_generation);
    Result<bool> row = s->Step();
    if (!row.ok()) return row.status();
    if (*row) best.push_back({run.id, s->Int(0)});
  }
  if (best.empty())
    return Status::NotFound("stage " + std::to_string(experiment) + " has no finished run");

  std::vector<Genome> genomes;
  for (const auto& [run, organism] : best) {
    Result<Genome> g = store.OrganismGenome(organism);
    if (!g.ok()) return g.status();
    genomes.push_back(std::move(g).value());
  }
  const EvaluationSpec spec = ValidationSpec(*config, validation_seed);
  std::vector<EvaluationJob> jobs;
  for (const Genome& g : genomes) jobs.push_back({&g, spec});
  Result<std::vector<EvaluationResult>> results =
      EvaluateAll(jobs, config->physics, GrowthOptions::FromDescription(*d), threads);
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

Result<std::optional<int64_t>> RecordedKey(LineageStore& store, int64_t experiment) {
  Result<Statement> s =
      store.db().Prepare("SELECT organism_id FROM key_organisms WHERE experiment_id = ?");
  if (!s.ok()) return s.status();
  s->Bind(1, experiment);
  Result<bool> row = s->Step();
  if (!row.ok()) return row.status();
  if (!*row) return std::optional<int64_t>();
  return std::optional<int64_t>(s->Int(0));
}

Result<KeyChoice> ChooseKey(LineageStore& store, int64_t experiment, uint64_t validation_seed,
                            std::optional<int64_t> by_hand, unsigned threads) {
  Result<std::optional<int64_t>> existing = RecordedKey(store, experiment);
  if (!existing.ok()) return existing.status();
  if (*existing) {
    return Status::InvalidInput("stage " + std::to_string(experiment) +
                                " already has its key organism " + std::to_string(**existing) +
                                " (the store is append-only)");
  }
  if (by_hand) {
    Result<Statement> s = store.db().Prepare(
        "SELECT 1 FROM organisms o JOIN runs r ON r.id = o.run_id WHERE o.id = ? AND "
        "r.experiment_id = ?");
    if (!s.ok()) return s.status();
    s->Bind(1, *by_hand).Bind(2, experiment);
    Result<bool> row = s->Step();
    if (!row.ok()) return row.status();
    if (!*row) {
      return Status::InvalidInput("organism " + std::to_string(*by_hand) +
                                  " is not an organism of stage " + std::to_string(experiment));
    }
  }
  Result<KeyChoice> choice = RankCandidates(store, experiment, validation_seed, threads);
  if (!choice.ok()) return choice.status();
  if (by_hand) {
    choice->organism = *by_hand;
    choice->chosen_by = "hand";
  }
  Result<Transaction> txn = Transaction::Begin(store.db());
  if (!txn.ok()) return txn.status();
  TableRows rows{"key_candidates",
                 {"experiment_id", "validation_seed", "organism_id", "run_id", "foods_absorbed",
                  "first_food_success", "approach_speed", "rank"},
                 3,
                 {}};
  for (const KeyCandidate& c : choice->candidates) {
    rows.rows.push_back({experiment, static_cast<int64_t>(validation_seed), c.organism, c.run,
                         c.foods_absorbed, c.first_food_success, c.approach_speed,
                         int64_t{c.rank}});
  }
  if (Status s = InsertRows(store.db(), rows); !s.ok()) return s;
  TableRows key{
      "key_organisms", {"experiment_id", "organism_id", "chosen_by", "validation_seed"}, 1, {}};
  key.rows.push_back(
      {experiment, choice->organism, choice->chosen_by, static_cast<int64_t>(validation_seed)});
  if (Status s = InsertRows(store.db(), key); !s.ok()) return s;
  if (Status s = SealRecord(store.db(), "key_organisms", experiment); !s.ok()) return s;
  if (Status s = txn->Commit(); !s.ok()) return s;
  return choice;
}

}  // namespace forage::store
