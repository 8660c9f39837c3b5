// The lineage store: one SQLite file, append-only, one transaction per generation. Opening
// refuses files that are not forage stores and stores newer than this build; writing takes
// the writer lock so that a second writer is refused at once, and refuses a damaged store.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/evolve/evolution.h"
#include "engine/evolve/experiment_config.h"
#include "engine/evolve/organism_id.h"
#include "engine/genome/description.h"
#include "engine/genome/genome.h"
#include "engine/sim/build_fingerprint.h"
#include "engine/sim/physics_config.h"
#include "store/sqlite.h"
#include "store/writer_lock.h"

namespace forage::store {

// A stored organism with what it is simulated under: its experiment's physics and genome
// description. Every command that simulates or grows a stored organism starts here.
struct OrganismContext {
  OrganismId organism;
  int64_t experiment_id = 0;
  Genome genome;
  PhysicsConfig physics;
  Description description;
  std::string context_hash;  // ContextHash(physics, description text)
};

// Identifies the physics and description a map or profile was computed under.
std::string ContextHash(const PhysicsConfig& physics, const std::string& description_text);
// The context of the built-in physics and description (a genome file's context).
std::string DefaultContextHash();

// A plugin whose components an experiment used (run/plugin_loader.h).
struct PluginUse {
  std::string name, version, file_hash;
  std::string components;  // "fitness displacement", comma-separated
};

struct ExecutionStart;  // executions.h
class GenomeRows;       // genome_rows.h

struct RunInfo {
  int64_t id = 0;
  int64_t experiment_id = 0;
  uint32_t repeat = 0;
  uint64_t seed = 0;
  std::optional<OrganismId> seed_organism;
  uint32_t generations = 0;  // planned
  bool ended = false;
  int64_t last_generation = -1;  // the last generation whose population is stored
  bool last_evaluated = false;
};

class LineageStore {
 public:
  // kRead never writes (not even a pragma). kCreate makes a new store when nothing exists at
  // the path, or appends to the store there; kAppend appends to an existing store only; both
  // take the writer lock and run SQLite's quick check first. kMigrate is kAppend that also
  // accepts an older schema: it copies the file to PATH.v<N>.bak, migrates it and seals the
  // commits the older schema could not seal.
  enum class Mode { kRead, kCreate, kAppend, kMigrate };

  static Result<std::unique_ptr<LineageStore>> Open(const std::string& path, Mode mode);
  ~LineageStore();

  const std::string& path() const { return path_; }

  // The experiment and the plugins it uses, sealed together; with `start`, the execution that
  // creates it too (executions.h), in the same transaction, its id in `execution`. Numbered
  // `id` when given (it must be free: a world batch's shard numbers as the whole batch), else
  // the next.
  Result<int64_t> CreateExperiment(const std::string& name, const std::string& config_text,
                                   const std::string& description_text,
                                   const std::vector<PluginUse>& plugins = {},
                                   const ExecutionStart* start = nullptr,
                                   int64_t* execution = nullptr,
                                   std::optional<int64_t> id = std::nullopt);
  // The run row (numbered `run_id`, which must be free), generation 0 (its food seed and
  // offsets) and its population, in one transaction.
  Result<int64_t> CreateRun(int64_t run_id, int64_t experiment_id, uint32_t repeat, uint64_t seed,
                            std::optional<int64_t> seed_organism, uint32_t generations,
                            const std::vector<Birth>& births,
                            const std::vector<RejectedDraw>& rejected, uint64_t food_seed,
                            const EvaluationSpec& spec);
  // One generation: its evaluations, then (unless it was the last) its survivors, the births
  // and population of the next generation, or the run's end. One transaction.
  Status AppendGeneration(int64_t run_id, const GenerationOutcome& outcome, bool last,
                          uint64_t next_food_seed, const EvaluationSpec& spec);

  Result<OrganismId> NextOrganismId();
  Result<int64_t> NextRunId();
  Result<std::vector<RunInfo>> Runs();
  Result<std::string> ExperimentConfigText(int64_t experiment_id);
  // The experiment's config as it ran: its stored text parsed, with the protocol of the engine
  // that created it (an experiment of engine 4 or before: ApplyLegacyProtocol).
  Result<ExperimentConfig> StoredExperimentConfig(int64_t experiment_id);
  Result<int> ExperimentEngineVersion(int64_t experiment_id);
  Result<std::string> ExperimentDescriptionText(int64_t experiment_id);
  Result<std::vector<Member>> Population(int64_t run_id, int64_t generation);
  Result<Genome> OrganismGenome(OrganismId organism);
  // Ok when the commit of the organism's birth still holds what was sealed (seals.h): what a
  // command that reads one organism checks first. Organism() does it itself.
  Status CheckOrganismSealed(OrganismId organism);
  Result<OrganismContext> Organism(OrganismId organism);

  // What replay, verify and resume read: the experiments of evolution (a world's experiment,
  // whose config is a world config, is not one; world_store.h reads those).
  Result<std::vector<int64_t>> ExperimentIds();
  // The id the next experiment gets, worlds' included.
  Result<int64_t> NextExperimentId();
  // The build fingerprint an experiment was written by.
  Result<std::string> ExperimentBuild(int64_t experiment_id);
  // Every distinct build fingerprint in the store.
  Result<std::vector<std::string>> Builds();
  struct NamedExperiment {
    int64_t id = 0;
    std::string config_text, config_hash;
  };
  // The first experiment of that name, if any.
  Result<std::optional<NamedExperiment>> ExperimentNamed(const std::string& name);
  // The first organism id born into `generation` (where its newborns were numbered from):
  // the next free id when it has none yet.
  Result<OrganismId> FirstBornId(int64_t run_id, int64_t generation);
  Result<bool> HasOrganism(OrganismId organism);
  // Whether run `run_id` and the organism ids [first, first + count) are all unused.
  Result<bool> RunNumbersFree(int64_t run_id, OrganismId first, uint64_t count);
  struct EvaluationKey {
    int64_t run = 0, generation = 0;
    uint64_t food_seed = 0;
  };
  // An organism's stored evaluations, by generation (only `generation`'s when given).
  Result<std::vector<EvaluationKey>> EvaluationKeys(OrganismId organism,
                                                    std::optional<int64_t> generation);
  // The organisms of a run's generation whose evaluation was valid, by id.
  Result<std::vector<OrganismId>> ValidlyEvaluated(int64_t run_id, int64_t generation);
  Result<int64_t> SchemaVersion();
  // A reader's snapshot ended and a new one taken, so that what writers committed since is
  // seen, consistent with itself as before. False when the schema changed meanwhile (a newer
  // forage migrated the store): the reader must open the store again. A writer's store sees
  // its own commits already and is left as it is.
  Result<bool> RenewSnapshot();
  // Births and their genomes and mutations, born into commit `commit` of run `run_id`,
  // inside the caller's transaction (the world writer's; generations use their own).
  Status AppendBirths(int64_t run_id, uint32_t commit, const std::vector<Birth>& births) {
    return InsertBirths(run_id, commit, births);
  }
  // Whether the store has open worlds' tables (schema version 11 on).
  bool has_worlds() const { return has_worlds_; }
  // Whether the store has the compact layout (version 10 on), else the previous one (read only).
  bool compact() const { return compact_; }
  // The experiment an organism was born in.
  Result<int64_t> ExperimentOf(OrganismId organism);
  Result<std::vector<PluginUse>> ExperimentPlugins(int64_t experiment_id);

 private:
  friend class StoreAccess;  // store_access.h: the handle, for the store library only
  LineageStore(std::optional<WriterLock> lock, Database db, std::string path, bool compact);
  GenomeRows& Genomes();
  Status InsertBirths(int64_t run_id, uint32_t generation, const std::vector<Birth>& births);
  Status InsertGeneration(int64_t run_id, uint32_t generation, uint64_t food_seed,
                          const EvaluationSpec& spec, const std::vector<Member>& population);

  std::optional<WriterLock> lock_;  // declared first: released after db_ closes
  Database db_;
  std::string path_;
  bool compact_;  // schema version 10 or later (genome_rows.h), else the previous layout
  bool has_worlds_ = false;
  std::unique_ptr<GenomeRows> genomes_;
};

}  // namespace forage::store
