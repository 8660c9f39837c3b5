#include "run/stored_evaluation.h"

#include "engine/evolve/experiment_config.h"
#include "engine/genome/description.h"
#include "run/plugin_loader.h"
#include "store/store_rows.h"

namespace forage::run {

Result<std::vector<store::LineageStore::EvaluationKey>> StoredEvaluationKeys(
    store::LineageStore& store, OrganismId organism, std::optional<int64_t> generation) {
  Result<std::vector<store::LineageStore::EvaluationKey>> keys =
      store.EvaluationKeys(organism, generation);
  if (!keys.ok() || !keys->empty()) return keys;
  Result<bool> exists = store.HasOrganism(organism);
  if (!exists.ok()) return exists.status();
  if (!*exists) return Status::NotFound("no organism " + organism.text() + " in " + store.path());
  return Status::NotFound(
      "organism " + organism.text() + " has no stored evaluation" +
      (generation ? " in generation " + std::to_string(*generation) : std::string()));
}

Result<StoredEvaluation> LoadStoredEvaluation(store::LineageStore& store, OrganismId organism,
                                              std::optional<int64_t> generation) {
  Result<std::vector<store::LineageStore::EvaluationKey>> keys =
      StoredEvaluationKeys(store, organism, generation);
  if (!keys.ok()) return keys.status();
  const store::LineageStore::EvaluationKey key = keys->back();
  StoredEvaluation e;
  e.run = key.run;
  e.generation = key.generation;
  Result<std::vector<store::RunInfo>> runs = store.Runs();
  if (!runs.ok()) return runs.status();
  int64_t experiment = 0;
  for (const store::RunInfo& r : *runs) {
    if (r.id == key.run) experiment = r.experiment_id;
  }
  if (Status s = RequirePlugins(store, experiment); !s.ok()) return s;
  // Under the protocol the experiment ran (an engine-4 store: its own).
  Result<ExperimentConfig> config = store.StoredExperimentConfig(experiment);
  if (!config.ok()) return config.status();
  Result<std::string> description_text = store.ExperimentDescriptionText(experiment);
  if (!description_text.ok()) return description_text.status();
  Result<Description> description = ParseDescription(*description_text, "stored description");
  if (!description.ok()) return description.status();
  if (Status sealed = store.CheckOrganismSealed(organism); !sealed.ok()) return sealed;
  Result<Genome> genome = store.OrganismGenome(organism);
  if (!genome.ok()) return genome.status();
  e.genome = std::move(genome).value();
  e.spec = config->evaluation;
  e.spec.food_seed = key.food_seed;
  e.physics = config->physics;
  e.growth = GrowthOptions::FromDescription(*description);
  const store::TableRows shape{"evaluations", {"trajectory_hash", "fitness"}, 0, {}};
  Result<store::TableRows> row =
      store::StoredRows(store, shape, "run_id = ? AND generation = ? AND organism_id = ?",
                        {key.run, key.generation, organism.stored()});
  if (!row.ok()) return row.status();
  if (row->rows.size() != 1 || !std::holds_alternative<std::string>(row->rows[0][0]) ||
      !std::holds_alternative<double>(row->rows[0][1])) {
    return Status::InvalidInput(store.path() + ": the evaluations row of organism " +
                                organism.text() + ", generation " + std::to_string(key.generation) +
                                " is missing or malformed");
  }
  e.trajectory_hash = std::get<std::string>(row->rows[0][0]);
  e.fitness = std::get<double>(row->rows[0][1]);
  return e;
}

}  // namespace forage::run
