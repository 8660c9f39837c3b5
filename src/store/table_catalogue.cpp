#include "store/table_catalogue.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace forage::store {
namespace {

// "name TYPE, name TYPE unsealed, name TYPE sealed-if-set": a table's columns in order. A type
// is what SQLite reports when the column is read (a view's computed hex or name is TEXT here and
// "" to SQLite). `unsealed`: a row id no seal digests; `sealed-if-set`: a column added after
// seals existed, digested only when it holds something.
std::vector<CatalogueColumn> Columns(std::string_view text) {
  std::vector<CatalogueColumn> columns;
  while (!text.empty()) {
    const size_t comma = text.find(", ");
    std::string_view item = text.substr(0, comma);
    text = comma == std::string_view::npos ? std::string_view() : text.substr(comma + 2);
    CatalogueColumn c;
    const size_t space = item.find(' ');
    c.name = item.substr(0, space);
    std::string_view rest = space == std::string_view::npos ? "" : item.substr(space + 1);
    const size_t flag = rest.find(' ');
    c.type = rest.substr(0, flag);
    const std::string_view seal = flag == std::string_view::npos ? "" : rest.substr(flag + 1);
    if (seal == "unsealed") {
      c.seal = ColumnSeal::kNever;
    } else if (seal == "sealed-if-set") {
      c.seal = ColumnSeal::kWhenNotEmpty;
    }
    columns.push_back(c);
  }
  return columns;
}

constexpr std::string_view kSealChain = "seal chain of its run or world";
constexpr std::string_view kRecordSeals = "records match their seals";

std::vector<StoredTable> Build() {
  const std::string_view run_rows = "run_id = ?";
  return {
      {.name = "experiments",
       .about = "one experiment (a stage): its config and description, as text and hashes",
       .columns = Columns("id INTEGER, name TEXT, config_text TEXT, config_hash TEXT, "
                          "description_text TEXT, description_hash TEXT, engine_version INTEGER, "
                          "build TEXT"),
       .scope = Scope::kExperiment,
       .sealing = Sealing::kRecord,
       .record_key = "id",
       .merge = Merge::kWithExperiment,
       .merge_rows = "id = ?",
       .exported = true,
       .verified_by = kRecordSeals},
      {.name = "experiment_plugins",
       .about = "the plugins an experiment's components came from, required on replay",
       .columns = Columns(
           "experiment_id INTEGER, name TEXT, version TEXT, file_hash TEXT, components TEXT"),
       .key = 2,
       .scope = Scope::kExperiment,
       .sealing = Sealing::kRecordPart,
       .sealed_when_present = true,
       .record_of = "experiments",
       .record_column = "experiment_id",
       .record_order = "name",
       .merge = Merge::kWithExperiment,
       .merge_rows = "experiment_id = ?",
       .exported = true,
       .verified_by = kRecordSeals},
      {.name = "runs",
       .about = "one run (a repeat) of an experiment, or one open world",
       .columns = Columns("id INTEGER, experiment_id INTEGER, repeat INTEGER, seed INTEGER, "
                          "seed_organism INTEGER, generations INTEGER"),
       .scope = Scope::kRun,
       .sealing = Sealing::kRecord,
       .record_key = "id",
       .merge = Merge::kWithRun,
       .merge_rows = "id = ?",
       .exported = true,
       .verified_by = kRecordSeals},
      {.name = "genomes",
       .about = "every genome once, packed against its parents' genomes",
       .rows_table = "genome_rows",
       .rows_columns = "id INTEGER, hash BLOB, size INTEGER, reference1 INTEGER, reference2 "
                       "INTEGER, reads INTEGER, data BLOB",
       .columns = Columns("id INTEGER, hash TEXT, size INTEGER, reference1 INTEGER, reference2 "
                          "INTEGER, reads INTEGER, stored_size INTEGER"),
       .scope = Scope::kStore,
       .merge = Merge::kGenomes,
       .exported = true,
       .verified_by = "genomes match their hashes"},
      {.name = "organisms",
       .about = "every organism: its birth, genome, parents and the key of its random stream",
       .rows_table = "organism_rows",
       .rows_columns = "id INTEGER, run_id INTEGER, birth_generation INTEGER, birth_slot "
                       "INTEGER, genome_id INTEGER, operator INTEGER, parent1 INTEGER, parent2 "
                       "INTEGER, rng_seed INTEGER, rng_purpose INTEGER, rng_run INTEGER, "
                       "rng_generation INTEGER, rng_slot INTEGER",
       .columns = Columns("id INTEGER, run_id INTEGER, birth_generation INTEGER, birth_slot "
                          "INTEGER, genome_hash TEXT, operator TEXT, parent1 INTEGER, parent2 "
                          "INTEGER, rng_seed INTEGER, rng_purpose INTEGER, rng_run INTEGER, "
                          "rng_generation INTEGER, rng_slot INTEGER"),
       .scope = Scope::kRun,
       .sealing = Sealing::kCommit,
       .commit_order = 5,
       .commit_rows = CommitRows::kBirths,
       .merge = Merge::kWithRun,
       .merge_rows = run_rows,
       .exported = true,
       .verified_by = kSealChain},
      {.name = "mutation_sites",
       .about = "each (phase, site, kind) of a run's variation events once (behind mutations)",
       .part_of = "mutations",
       .columns = Columns("run_id INTEGER, id INTEGER, phase TEXT, site TEXT, kind TEXT"),
       .key = 2,
       .scope = Scope::kRun,
       .verified_by = kSealChain},
      {.name = "mutation_values",
       .about = "each long replaced value of a run's variation events once (behind mutations)",
       .part_of = "mutations",
       .columns = Columns("id INTEGER, run_id INTEGER, value TEXT"),
       .scope = Scope::kRun,
       .verified_by = kSealChain},
      {.name = "mutations",
       .about = "every variation event of every birth: crossover, graft and mutation sites",
       .rows_table = "mutation_rows",
       .rows_columns = "organism_id INTEGER, ordinal INTEGER, site_id INTEGER, old_value TEXT, "
                       "old_value_id INTEGER, new_value TEXT",
       .columns = Columns("organism_id INTEGER, ordinal INTEGER, phase TEXT, site TEXT, kind "
                          "TEXT, old_value TEXT, new_value TEXT"),
       .key = 2,
       .scope = Scope::kRun,
       .sealing = Sealing::kCommit,
       .commit_order = 6,
       .commit_rows = CommitRows::kBornMutations,
       .merge = Merge::kWithRun,
       .merge_rows = "organism_id IN (SELECT id FROM organisms WHERE run_id = ?)",
       .exported = true,
       .verified_by = kSealChain},
      {.name = "generations",
       .about = "each generation's food seed and the food positions it gives",
       .columns =
           Columns("run_id INTEGER, generation INTEGER, food_seed INTEGER, food_offsets TEXT"),
       .key = 2,
       .scope = Scope::kRun,
       .sealing = Sealing::kCommit,
       .commit_order = 9,
       .commit_rows = CommitRows::kGeneration,
       .merge = Merge::kWithRun,
       .merge_rows = run_rows,
       .exported = true,
       .verified_by = kSealChain},
      {.name = "population",
       .about = "which organism holds each slot of each generation",
       .columns = Columns("run_id INTEGER, generation INTEGER, slot INTEGER, organism_id INTEGER"),
       .key = 3,
       .scope = Scope::kRun,
       .sealing = Sealing::kCommit,
       .commit_order = 8,
       .commit_rows = CommitRows::kGeneration,
       .merge = Merge::kWithRun,
       .merge_rows = run_rows,
       .exported = true,
       .verified_by = kSealChain},
      {.name = "evaluations",
       .about = "every evaluation: validity, fitness (and its bits), foods, trajectory hash",
       .rows_table = "evaluation_rows",
       .rows_columns = "run_id INTEGER, generation INTEGER, organism_id INTEGER, food_seed "
                       "INTEGER, valid INTEGER, invalid_reason TEXT, fitness REAL, fitness_bits "
                       "INTEGER, foods_absorbed INTEGER, trajectory_hash BLOB, engine_version "
                       "INTEGER",
       .columns = Columns("run_id INTEGER, generation INTEGER, organism_id INTEGER, food_seed "
                          "INTEGER, valid INTEGER, invalid_reason TEXT, fitness REAL, "
                          "fitness_bits INTEGER, foods_absorbed INTEGER, trajectory_hash TEXT, "
                          "engine_version INTEGER"),
       .key = 3,
       .scope = Scope::kRun,
       .sealing = Sealing::kCommit,
       .commit_order = 1,
       .commit_rows = CommitRows::kEvaluatedGeneration,
       .merge = Merge::kWithRun,
       .merge_rows = run_rows,
       .exported = true,
       .verified_by = kSealChain},
      {.name = "simulations",
       .about = "every simulation of an evaluation: its direction, foods, score terms, "
                "trajectory hash and checkpoints",
       .rows_table = "simulation_rows",
       .rows_columns = "run_id INTEGER, generation INTEGER, organism_id INTEGER, sim INTEGER, "
                       "direction REAL, foods TEXT, foods_absorbed INTEGER, steps INTEGER, w_l "
                       "REAL, w_s TEXT, w_r REAL, w REAL, log_w REAL, outcome INTEGER, "
                       "diverged_at_step INTEGER, trajectory_hash BLOB, checkpoints BLOB, "
                       "end_reason TEXT, checkpoint_bytes INTEGER",
       .columns = Columns("run_id INTEGER, generation INTEGER, organism_id INTEGER, sim INTEGER, "
                          "direction REAL, foods TEXT, foods_absorbed INTEGER, steps INTEGER, w_l "
                          "REAL, w_s TEXT, w_r REAL, w REAL, log_w REAL, outcome TEXT, "
                          "diverged_at_step INTEGER, trajectory_hash TEXT, checkpoints TEXT, "
                          "end_reason TEXT sealed-if-set"),
       .key = 4,
       .scope = Scope::kRun,
       .sealing = Sealing::kCommit,
       .commit_order = 2,
       .commit_rows = CommitRows::kEvaluatedGeneration,
       .merge = Merge::kWithRun,
       .merge_rows = run_rows,
       .exported = true,
       .verified_by = kSealChain},
      {.name = "selections",
       .about = "the survivors of each generation and how each was selected",
       .columns = Columns(
           "run_id INTEGER, generation INTEGER, slot INTEGER, organism_id INTEGER, method TEXT"),
       .key = 3,
       .scope = Scope::kRun,
       .sealing = Sealing::kCommit,
       .commit_order = 3,
       .commit_rows = CommitRows::kEvaluatedGeneration,
       .merge = Merge::kWithRun,
       .merge_rows = run_rows,
       .exported = true,
       .verified_by = kSealChain},
      {.name = "rejected_draws",
       .about = "births drawn again because they failed the validity test",
       .columns = Columns("run_id INTEGER, generation INTEGER, slot INTEGER, attempt INTEGER, "
                          "operator TEXT, parent1 INTEGER, parent2 INTEGER, reason TEXT"),
       .key = 4,
       .scope = Scope::kRun,
       .sealing = Sealing::kCommit,
       .commit_order = 7,
       .commit_rows = CommitRows::kGeneration,
       .sealed_when_present = true,
       .merge = Merge::kWithRun,
       .merge_rows = run_rows,
       .exported = true,
       .verified_by = kSealChain},
      {.name = "run_ends",
       .about = "a run that ended, with its number of generations",
       .columns = Columns("run_id INTEGER, generations INTEGER"),
       .scope = Scope::kRun,
       .sealing = Sealing::kCommit,
       .commit_order = 4,
       .commit_rows = CommitRows::kRunEnd,
       .merge = Merge::kWithRun,
       .merge_rows = run_rows,
       .exported = true,
       .verified_by = kSealChain},
      {.name = "seals",
       .about = "each commit's digest of its rows, table by table, chained through the run",
       .columns =
           Columns("run_id INTEGER, commit_index INTEGER, tables TEXT, digest TEXT, chain TEXT"),
       .key = 2,
       .scope = Scope::kRun,
       .sealing = Sealing::kSeal,
       .merge = Merge::kWithRun,
       .merge_rows = run_rows,
       .verified_by = kSealChain},
      {.name = "key_candidates",
       .about = "the organisms a stage's key organism was chosen from, with their measures",
       .columns = Columns("experiment_id INTEGER, validation_seed INTEGER, organism_id INTEGER, "
                          "run_id INTEGER, foods_absorbed INTEGER, first_food_success REAL, "
                          "approach_speed REAL, rank INTEGER"),
       .key = 3,
       .scope = Scope::kExperiment,
       .sealing = Sealing::kRecordPart,
       .record_of = "key_organisms",
       .record_column = "experiment_id",
       .record_order = "validation_seed, organism_id",
       .exported = true,
       .verified_by = kRecordSeals},
      {.name = "key_organisms",
       .about = "a stage's key organism: the one the next stage starts from",
       .columns = Columns("experiment_id INTEGER, organism_id INTEGER, chosen_by TEXT, "
                          "validation_seed INTEGER"),
       .scope = Scope::kExperiment,
       .sealing = Sealing::kRecord,
       .record_key = "experiment_id",
       .exported = true,
       .verified_by = kRecordSeals},
      {.name = "maps",
       .about = "a foraging map of an organism and its settings",
       .columns = Columns("id INTEGER, organism_id INTEGER, kind TEXT, resolution INTEGER, timer "
                          "REAL, settle_time REAL, absorption_radius REAL, first_x REAL, first_y "
                          "REAL, engine_version INTEGER, context_hash TEXT"),
       .scope = Scope::kAnalysis,
       .sealing = Sealing::kRecord,
       .record_key = "id",
       .exported = true,
       .verified_by = kRecordSeals},
      {.name = "map_cells",
       .about = "each cell of a foraging map: where the food was and what the organism did",
       .rows_table = "map_cell_rows",
       .rows_columns = "map_id INTEGER, cell INTEGER, x REAL, y REAL, speed REAL, absorbed "
                       "INTEGER, seconds REAL, missed_first INTEGER, trajectory_hash BLOB",
       .columns = Columns("map_id INTEGER, cell INTEGER, x REAL, y REAL, speed REAL, absorbed "
                          "INTEGER, seconds REAL, missed_first INTEGER, trajectory_hash TEXT"),
       .key = 2,
       .scope = Scope::kAnalysis,
       .sealing = Sealing::kRecordPart,
       .record_of = "maps",
       .record_column = "map_id",
       .record_order = "cell",
       .exported = true,
       .verified_by = kRecordSeals},
      {.name = "profiles",
       .about = "a foraging profile of an organism and its settings",
       .columns = Columns("id INTEGER, organism_id INTEGER, foods INTEGER, trials INTEGER, timer "
                          "REAL, settle_time REAL, absorption_radius REAL, seed INTEGER, "
                          "engine_version INTEGER, context_hash TEXT"),
       .scope = Scope::kAnalysis,
       .sealing = Sealing::kRecord,
       .record_key = "id",
       .exported = true,
       .verified_by = kRecordSeals},
      {.name = "profile_trials",
       .about = "each trial of a foraging profile: how many foods it absorbed",
       .columns = Columns("profile_id INTEGER, trial INTEGER, absorbed INTEGER"),
       .key = 2,
       .scope = Scope::kAnalysis,
       .sealing = Sealing::kRecordPart,
       .record_of = "profiles",
       .record_column = "profile_id",
       .record_order = "trial",
       .exported = true,
       .verified_by = kRecordSeals},
      {.name = "profile_rates",
       .about = "a foraging profile's success rate and ratio for each number of foods k",
       .columns = Columns("profile_id INTEGER, k INTEGER, success REAL, ratio REAL"),
       .key = 2,
       .scope = Scope::kAnalysis,
       .sealing = Sealing::kRecordPart,
       .record_of = "profiles",
       .record_column = "profile_id",
       .record_order = "k",
       .exported = true,
       .verified_by = kRecordSeals},
      {.name = "knockouts",
       .about = "a knockout analysis of an organism: its intact fitness and settings",
       .columns = Columns("id INTEGER, organism_id INTEGER, food_seed INTEGER, engine_version "
                          "INTEGER, context_hash TEXT, fitness REAL, foods_absorbed INTEGER, "
                          "trajectory_hash TEXT"),
       .scope = Scope::kAnalysis,
       .sealing = Sealing::kRecord,
       .record_key = "id",
       .exported = true,
       .verified_by = kRecordSeals},
      {.name = "knockout_results",
       .about = "each knockout of an analysis: what was silenced and the fitness left",
       .rows_table = "knockout_result_rows",
       .rows_columns = "knockout_id INTEGER, row INTEGER, target TEXT, neuron INTEGER, block "
                       "INTEGER, type TEXT, fitness REAL, foods_absorbed INTEGER, "
                       "trajectory_hash BLOB",
       .columns = Columns("knockout_id INTEGER, row INTEGER, target TEXT, neuron INTEGER, block "
                          "INTEGER, type TEXT, fitness REAL, foods_absorbed INTEGER, "
                          "trajectory_hash TEXT"),
       .key = 2,
       .scope = Scope::kAnalysis,
       .sealing = Sealing::kRecordPart,
       .record_of = "knockouts",
       .record_column = "knockout_id",
       .record_order = "row",
       .exported = true,
       .verified_by = kRecordSeals},
      {.name = "assays",
       .about = "a steering assay of an organism and its verdict",
       .columns = Columns("id INTEGER, organism_id INTEGER, engine_version INTEGER, context_hash "
                          "TEXT, protocol TEXT, steers INTEGER, p_value REAL, report TEXT"),
       .scope = Scope::kAnalysis,
       .sealing = Sealing::kRecord,
       .record_key = "id",
       .exported = true,
       .verified_by = kRecordSeals},
      {.name = "worlds",
       .about = "an open world's run: its epoch length and time step",
       .columns = Columns("run_id INTEGER, epoch_steps INTEGER, dt REAL"),
       .scope = Scope::kWorld,
       .merge = Merge::kWithRun,
       .merge_rows = run_rows,
       .exported = true,
       .verified_by = kSealChain},
      {.name = "world_epochs",
       .about = "a world's whole state at each epoch's end, to resume or replay from",
       .columns = Columns("id INTEGER unsealed, run_id INTEGER, epoch INTEGER, step INTEGER, "
                          "population INTEGER, state BLOB, state_hash BLOB"),
       .scope = Scope::kWorld,
       .sealing = Sealing::kCommit,
       .commit_order = 15,
       .commit_rows = CommitRows::kWorldEpoch,
       .merge = Merge::kWithRun,
       .merge_rows = run_rows,
       .verified_by = kSealChain},
      {.name = "world_births",
       .about = "each birth in a world: where, when, with what energy",
       .columns = Columns("organism_id INTEGER, run_id INTEGER, step INTEGER, x REAL, y REAL, "
                          "heading REAL, energy REAL"),
       .scope = Scope::kWorld,
       .sealing = Sealing::kCommit,
       .commit_order = 10,
       .commit_rows = CommitRows::kWorldSteps,
       .merge = Merge::kWithRun,
       .merge_rows = run_rows,
       .exported = true,
       .verified_by = kSealChain},
      {.name = "world_deaths",
       .about = "each death in a world: when, why, at what age and energy",
       .columns = Columns("organism_id INTEGER, run_id INTEGER, step INTEGER, cause TEXT, energy "
                          "REAL, age_steps INTEGER"),
       .scope = Scope::kWorld,
       .sealing = Sealing::kCommit,
       .commit_order = 11,
       .commit_rows = CommitRows::kWorldSteps,
       .merge = Merge::kWithRun,
       .merge_rows = run_rows,
       .exported = true,
       .verified_by = kSealChain},
      {.name = "world_items",
       .about = "each food item that appeared in a world",
       .columns = Columns("run_id INTEGER, item INTEGER, step INTEGER, x REAL, y REAL"),
       .key = 2,
       .scope = Scope::kWorld,
       .sealing = Sealing::kCommit,
       .commit_order = 12,
       .commit_rows = CommitRows::kWorldSteps,
       .merge = Merge::kWithRun,
       .merge_rows = run_rows,
       .exported = true,
       .verified_by = kSealChain},
      {.name = "world_absorptions",
       .about = "each food item eaten in a world: by whom, when, with what energy after",
       .columns = Columns("run_id INTEGER, item INTEGER, organism_id INTEGER, step INTEGER, "
                          "energy_after REAL"),
       .key = 2,
       .scope = Scope::kWorld,
       .sealing = Sealing::kCommit,
       .commit_order = 13,
       .commit_rows = CommitRows::kWorldSteps,
       .merge = Merge::kWithRun,
       .merge_rows = run_rows,
       .exported = true,
       .verified_by = kSealChain},
      {.name = "world_census",
       .about = "a world's population, energy and events, counted at regular steps",
       .columns = Columns("run_id INTEGER, step INTEGER, seconds REAL, population INTEGER, "
                          "energy REAL, births INTEGER, deaths INTEGER, absorptions INTEGER, "
                          "items INTEGER"),
       .key = 2,
       .scope = Scope::kWorld,
       .sealing = Sealing::kCommit,
       .commit_order = 14,
       .commit_rows = CommitRows::kWorldSteps,
       .merge = Merge::kWithRun,
       .merge_rows = run_rows,
       .exported = true,
       .verified_by = kSealChain},
      {.name = "world_ends",
       .about = "how a world's run ended (extinct, or stopped at its last epoch)",
       .columns = Columns("run_id INTEGER, epoch INTEGER, outcome TEXT"),
       .key = 2,
       .scope = Scope::kWorld,
       .sealing = Sealing::kCommit,
       .commit_order = 16,
       .commit_rows = CommitRows::kWorldEpoch,
       .merge = Merge::kWithRun,
       .merge_rows = run_rows,
       .exported = true,
       .verified_by = kSealChain},
      {.name = "executions",
       .about = "each command that wrote the store: how it ran and how it ended",
       .columns = Columns("id INTEGER, execution INTEGER, event TEXT, command TEXT, "
                          "experiment_id INTEGER, shard_index INTEGER, shard_count INTEGER, "
                          "evaluator TEXT, ranks INTEGER, threads INTEGER, hosts TEXT, machine "
                          "TEXT, at TEXT, evaluations INTEGER, wall_seconds REAL, outcome TEXT"),
       .scope = Scope::kStore,
       .merge = Merge::kRenumbered,
       .exported = true},
      {.name = "record_seals",
       .about = "the seal of each record written outside a run's commits",
       .columns = Columns("table_name TEXT, row_key INTEGER, digest TEXT"),
       .key = 2,
       .scope = Scope::kStore,
       .sealing = Sealing::kSeal,
       .merge = Merge::kWithRecord,
       .verified_by = kRecordSeals},
      {.name = "unfinished_jobs",
       .about = "scratch: the finished simulations of an interrupted measurement, deleted once "
                "the measurement is stored",
       .columns = Columns("organism_id INTEGER, measurement TEXT, job INTEGER, job_hash TEXT, "
                          "result BLOB"),
       .key = 3,
       .scope = Scope::kStore,
       .append_only = false},
  };
}

}  // namespace

std::vector<std::string> StoredTable::SealedColumns() const {
  std::vector<std::string> names;
  for (const CatalogueColumn& c : columns) {
    if (c.seal != ColumnSeal::kNever) names.emplace_back(c.name);
  }
  return names;
}

std::vector<std::string> StoredTable::ColumnNames() const {
  std::vector<std::string> names;
  for (const CatalogueColumn& c : columns) names.emplace_back(c.name);
  return names;
}

const std::vector<StoredTable>& Catalogue() {
  static const std::vector<StoredTable> tables = Build();
  return tables;
}

const StoredTable* FindStoredTable(std::string_view name) {
  for (const StoredTable& t : Catalogue()) {
    if (t.name == name || (!t.rows_table.empty() && t.rows_table == name)) return &t;
  }
  return nullptr;
}

const StoredTable& StoredTableOf(std::string_view name) {
  const StoredTable* t = FindStoredTable(name);
  if (t == nullptr) {
    // A name in forage's own code that the catalogue lacks: a defect, never an input.
    std::fprintf(stderr, "forage: internal error: no stored table '%.*s' in the catalogue\n",
                 static_cast<int>(name.size()), name.data());
    std::abort();
  }
  return *t;
}

std::vector<const StoredTable*> CommitTables() {
  std::vector<const StoredTable*> tables;
  for (const StoredTable& t : Catalogue()) {
    if (t.sealing == Sealing::kCommit) tables.push_back(&t);
  }
  std::sort(tables.begin(), tables.end(), [](const StoredTable* a, const StoredTable* b) {
    return a->commit_order < b->commit_order;
  });
  return tables;
}

}  // namespace forage::store
