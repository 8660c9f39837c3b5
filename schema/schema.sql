-- The full current schema of the lineage store (user_version 9), as SQLite holds it after
-- every file of migrations/ has been applied in order; a test proves the two agree. Regenerate
-- it with: for f in migrations/*.sql; do sqlite3 new.db < $f; done;
--   sqlite3 new.db "SELECT sql || ';' FROM sqlite_master WHERE sql IS NOT NULL ORDER BY rowid"

CREATE TABLE experiments (
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL,
  config_text TEXT NOT NULL,
  config_hash TEXT NOT NULL,
  description_text TEXT NOT NULL,
  description_hash TEXT NOT NULL,
  engine_version INTEGER NOT NULL,
  build TEXT NOT NULL
);
CREATE TABLE runs (
  id INTEGER PRIMARY KEY,
  experiment_id INTEGER NOT NULL REFERENCES experiments (id),
  repeat INTEGER NOT NULL,
  seed INTEGER NOT NULL,
  seed_organism INTEGER REFERENCES organisms (id),
  generations INTEGER NOT NULL,
  UNIQUE (experiment_id, repeat)
);
CREATE TABLE genomes (
  hash TEXT PRIMARY KEY,
  bytes BLOB NOT NULL
) WITHOUT ROWID;
CREATE TABLE organisms (
  id INTEGER PRIMARY KEY,
  run_id INTEGER NOT NULL REFERENCES runs (id),
  birth_generation INTEGER NOT NULL,
  birth_slot INTEGER NOT NULL,
  genome_hash TEXT NOT NULL REFERENCES genomes (hash),
  operator TEXT NOT NULL CHECK (operator IN ('random', 'clone', 'crossover', 'graft', 'seeded')),
  parent1 INTEGER REFERENCES organisms (id),
  parent2 INTEGER REFERENCES organisms (id),
  rng_seed INTEGER NOT NULL,
  rng_purpose INTEGER NOT NULL,
  rng_run INTEGER NOT NULL,
  rng_generation INTEGER NOT NULL,
  rng_slot INTEGER NOT NULL
);
CREATE INDEX organisms_by_parent1 ON organisms (parent1);
CREATE INDEX organisms_by_run ON organisms (run_id, birth_generation);
CREATE TABLE mutations (
  organism_id INTEGER NOT NULL REFERENCES organisms (id),
  ordinal INTEGER NOT NULL,
  phase TEXT NOT NULL CHECK (phase IN ('splice', 'mutation')),
  site TEXT NOT NULL,
  kind TEXT NOT NULL,
  old_value TEXT NOT NULL,
  new_value TEXT NOT NULL,
  PRIMARY KEY (organism_id, ordinal)
) WITHOUT ROWID;
CREATE TABLE generations (
  run_id INTEGER NOT NULL REFERENCES runs (id),
  generation INTEGER NOT NULL,
  food_seed INTEGER NOT NULL,
  food_offsets TEXT NOT NULL,
  PRIMARY KEY (run_id, generation)
) WITHOUT ROWID;
CREATE TABLE population (
  run_id INTEGER NOT NULL,
  generation INTEGER NOT NULL,
  slot INTEGER NOT NULL,
  organism_id INTEGER NOT NULL REFERENCES organisms (id),
  PRIMARY KEY (run_id, generation, slot),
  FOREIGN KEY (run_id, generation) REFERENCES generations (run_id, generation)
) WITHOUT ROWID;
CREATE TABLE evaluations (
  run_id INTEGER NOT NULL,
  generation INTEGER NOT NULL,
  organism_id INTEGER NOT NULL REFERENCES organisms (id),
  food_seed INTEGER NOT NULL,
  valid INTEGER NOT NULL,
  invalid_reason TEXT,
  fitness REAL NOT NULL,
  fitness_bits INTEGER NOT NULL,
  foods_absorbed INTEGER NOT NULL,
  trajectory_hash TEXT NOT NULL,
  engine_version INTEGER NOT NULL,
  PRIMARY KEY (run_id, generation, organism_id),
  FOREIGN KEY (run_id, generation) REFERENCES generations (run_id, generation)
) WITHOUT ROWID;
CREATE INDEX evaluations_by_organism ON evaluations (organism_id);
CREATE TABLE simulations (
  run_id INTEGER NOT NULL,
  generation INTEGER NOT NULL,
  organism_id INTEGER NOT NULL,
  sim INTEGER NOT NULL,
  direction REAL,
  foods TEXT NOT NULL,
  foods_absorbed INTEGER NOT NULL,
  steps INTEGER NOT NULL,
  w_l REAL NOT NULL,
  w_s TEXT NOT NULL,
  w_r REAL NOT NULL,
  w REAL NOT NULL,
  log_w REAL NOT NULL,
  outcome TEXT NOT NULL CHECK (outcome IN ('completed', 'diverged', 'implausible')),
  diverged_at_step INTEGER NOT NULL,
  trajectory_hash TEXT NOT NULL, checkpoints TEXT NOT NULL DEFAULT '[]', end_reason TEXT NOT NULL DEFAULT '',
  PRIMARY KEY (run_id, generation, organism_id, sim),
  FOREIGN KEY (run_id, generation, organism_id) REFERENCES evaluations (run_id, generation, organism_id)
) WITHOUT ROWID;
CREATE TABLE selections (
  run_id INTEGER NOT NULL,
  generation INTEGER NOT NULL,
  slot INTEGER NOT NULL,
  organism_id INTEGER NOT NULL REFERENCES organisms (id),
  method TEXT NOT NULL CHECK (method IN ('elite', 'roulette', 'tournament')),
  PRIMARY KEY (run_id, generation, slot),
  FOREIGN KEY (run_id, generation) REFERENCES generations (run_id, generation)
) WITHOUT ROWID;
CREATE TABLE run_ends (
  run_id INTEGER PRIMARY KEY REFERENCES runs (id),
  generations INTEGER NOT NULL
);
CREATE VIEW fitness_history AS
WITH ranked AS (
  SELECT run_id, generation, fitness, foods_absorbed,
         ROW_NUMBER() OVER (PARTITION BY run_id, generation ORDER BY fitness) AS rank,
         COUNT(*) OVER (PARTITION BY run_id, generation) AS n
  FROM evaluations
)
SELECT run_id, generation, MAX(fitness) AS best, AVG(fitness) AS mean,
       AVG(CASE WHEN rank IN ((n + 1) / 2, (n + 2) / 2) THEN fitness END) AS median,
       MAX(foods_absorbed) AS max_foods_absorbed, n AS organisms
FROM ranked
GROUP BY run_id, generation;
CREATE VIEW organism_summary AS
SELECT o.id, o.run_id, o.birth_generation, o.operator, o.parent1, o.parent2, o.genome_hash,
       (SELECT COUNT(*) FROM mutations m WHERE m.organism_id = o.id AND m.phase = 'mutation') AS mutations,
       (SELECT COUNT(*) FROM evaluations e WHERE e.organism_id = o.id) AS evaluations,
       (SELECT MAX(e.fitness) FROM evaluations e WHERE e.organism_id = o.id) AS best_fitness,
       (SELECT MAX(e.foods_absorbed) FROM evaluations e WHERE e.organism_id = o.id) AS max_foods_absorbed
FROM organisms o;
CREATE VIEW line_of_descent AS
WITH RECURSIVE descent (organism_id, ancestor_id, depth) AS (
  SELECT id, id, 0 FROM organisms
  UNION ALL
  SELECT d.organism_id, o.parent1, d.depth + 1
  FROM descent d JOIN organisms o ON o.id = d.ancestor_id
  WHERE o.parent1 IS NOT NULL
)
SELECT organism_id, ancestor_id, depth FROM descent;
CREATE TRIGGER experiments_append_only_update BEFORE UPDATE ON experiments BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: experiments'); END;
CREATE TRIGGER experiments_append_only_delete BEFORE DELETE ON experiments BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: experiments'); END;
CREATE TRIGGER runs_append_only_update BEFORE UPDATE ON runs BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: runs'); END;
CREATE TRIGGER runs_append_only_delete BEFORE DELETE ON runs BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: runs'); END;
CREATE TRIGGER genomes_append_only_update BEFORE UPDATE ON genomes BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: genomes'); END;
CREATE TRIGGER genomes_append_only_delete BEFORE DELETE ON genomes BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: genomes'); END;
CREATE TRIGGER organisms_append_only_update BEFORE UPDATE ON organisms BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: organisms'); END;
CREATE TRIGGER organisms_append_only_delete BEFORE DELETE ON organisms BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: organisms'); END;
CREATE TRIGGER mutations_append_only_update BEFORE UPDATE ON mutations BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: mutations'); END;
CREATE TRIGGER mutations_append_only_delete BEFORE DELETE ON mutations BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: mutations'); END;
CREATE TRIGGER generations_append_only_update BEFORE UPDATE ON generations BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: generations'); END;
CREATE TRIGGER generations_append_only_delete BEFORE DELETE ON generations BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: generations'); END;
CREATE TRIGGER population_append_only_update BEFORE UPDATE ON population BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: population'); END;
CREATE TRIGGER population_append_only_delete BEFORE DELETE ON population BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: population'); END;
CREATE TRIGGER evaluations_append_only_update BEFORE UPDATE ON evaluations BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: evaluations'); END;
CREATE TRIGGER evaluations_append_only_delete BEFORE DELETE ON evaluations BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: evaluations'); END;
CREATE TRIGGER simulations_append_only_update BEFORE UPDATE ON simulations BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: simulations'); END;
CREATE TRIGGER simulations_append_only_delete BEFORE DELETE ON simulations BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: simulations'); END;
CREATE TRIGGER selections_append_only_update BEFORE UPDATE ON selections BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: selections'); END;
CREATE TRIGGER selections_append_only_delete BEFORE DELETE ON selections BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: selections'); END;
CREATE TRIGGER run_ends_append_only_update BEFORE UPDATE ON run_ends BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: run_ends'); END;
CREATE TRIGGER run_ends_append_only_delete BEFORE DELETE ON run_ends BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: run_ends'); END;
CREATE TABLE seals (
  run_id INTEGER NOT NULL REFERENCES runs (id),
  commit_index INTEGER NOT NULL,
  tables TEXT NOT NULL,
  digest TEXT NOT NULL,
  chain TEXT NOT NULL,
  PRIMARY KEY (run_id, commit_index)
) WITHOUT ROWID;
CREATE TRIGGER seals_append_only_update BEFORE UPDATE ON seals BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: seals'); END;
CREATE TRIGGER seals_append_only_delete BEFORE DELETE ON seals BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: seals'); END;
CREATE TABLE key_candidates (
  experiment_id INTEGER NOT NULL REFERENCES experiments (id),
  validation_seed INTEGER NOT NULL,
  organism_id INTEGER NOT NULL REFERENCES organisms (id),
  run_id INTEGER NOT NULL REFERENCES runs (id),
  foods_absorbed INTEGER NOT NULL,
  first_food_success REAL NOT NULL,
  approach_speed REAL NOT NULL,
  rank INTEGER NOT NULL,
  PRIMARY KEY (experiment_id, validation_seed, organism_id)
) WITHOUT ROWID;
CREATE TABLE key_organisms (
  experiment_id INTEGER PRIMARY KEY REFERENCES experiments (id),
  organism_id INTEGER NOT NULL REFERENCES organisms (id),
  chosen_by TEXT NOT NULL CHECK (chosen_by IN ('ranking', 'hand')),
  validation_seed INTEGER NOT NULL
);
CREATE TRIGGER key_candidates_append_only_update BEFORE UPDATE ON key_candidates BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: key_candidates'); END;
CREATE TRIGGER key_candidates_append_only_delete BEFORE DELETE ON key_candidates BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: key_candidates'); END;
CREATE TRIGGER key_organisms_append_only_update BEFORE UPDATE ON key_organisms BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: key_organisms'); END;
CREATE TRIGGER key_organisms_append_only_delete BEFORE DELETE ON key_organisms BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: key_organisms'); END;
CREATE TABLE maps (
  id INTEGER PRIMARY KEY,
  organism_id INTEGER NOT NULL REFERENCES organisms (id),
  kind TEXT NOT NULL CHECK (kind IN ('map', 'conditional')),
  resolution INTEGER NOT NULL,
  timer REAL NOT NULL,
  settle_time REAL NOT NULL,
  absorption_radius REAL NOT NULL,
  first_x REAL NOT NULL,
  first_y REAL NOT NULL,
  engine_version INTEGER NOT NULL, context_hash TEXT,
  UNIQUE (organism_id, kind, resolution, timer, settle_time, absorption_radius, first_x, first_y, engine_version)
);
CREATE TABLE map_cells (
  map_id INTEGER NOT NULL REFERENCES maps (id),
  cell INTEGER NOT NULL,
  x REAL NOT NULL,
  y REAL NOT NULL,
  speed REAL NOT NULL,
  absorbed INTEGER NOT NULL,
  seconds REAL NOT NULL,
  missed_first INTEGER NOT NULL,
  trajectory_hash TEXT NOT NULL,
  PRIMARY KEY (map_id, cell)
) WITHOUT ROWID;
CREATE TABLE profiles (
  id INTEGER PRIMARY KEY,
  organism_id INTEGER NOT NULL REFERENCES organisms (id),
  foods INTEGER NOT NULL,
  trials INTEGER NOT NULL,
  timer REAL NOT NULL,
  settle_time REAL NOT NULL,
  absorption_radius REAL NOT NULL,
  seed INTEGER NOT NULL,
  engine_version INTEGER NOT NULL, context_hash TEXT,
  UNIQUE (organism_id, foods, trials, timer, settle_time, absorption_radius, seed, engine_version)
);
CREATE TABLE profile_trials (
  profile_id INTEGER NOT NULL REFERENCES profiles (id),
  trial INTEGER NOT NULL,
  absorbed INTEGER NOT NULL,
  PRIMARY KEY (profile_id, trial)
) WITHOUT ROWID;
CREATE TABLE profile_rates (
  profile_id INTEGER NOT NULL REFERENCES profiles (id),
  k INTEGER NOT NULL,
  success REAL NOT NULL,
  ratio REAL NOT NULL,
  PRIMARY KEY (profile_id, k)
) WITHOUT ROWID;
CREATE TRIGGER maps_append_only_update BEFORE UPDATE ON maps BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: maps'); END;
CREATE TRIGGER maps_append_only_delete BEFORE DELETE ON maps BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: maps'); END;
CREATE TRIGGER map_cells_append_only_update BEFORE UPDATE ON map_cells BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: map_cells'); END;
CREATE TRIGGER map_cells_append_only_delete BEFORE DELETE ON map_cells BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: map_cells'); END;
CREATE TRIGGER profiles_append_only_update BEFORE UPDATE ON profiles BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: profiles'); END;
CREATE TRIGGER profiles_append_only_delete BEFORE DELETE ON profiles BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: profiles'); END;
CREATE TRIGGER profile_trials_append_only_update BEFORE UPDATE ON profile_trials BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: profile_trials'); END;
CREATE TRIGGER profile_trials_append_only_delete BEFORE DELETE ON profile_trials BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: profile_trials'); END;
CREATE TRIGGER profile_rates_append_only_update BEFORE UPDATE ON profile_rates BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: profile_rates'); END;
CREATE TRIGGER profile_rates_append_only_delete BEFORE DELETE ON profile_rates BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: profile_rates'); END;
CREATE TABLE record_seals (
  table_name TEXT NOT NULL,
  row_key INTEGER NOT NULL,
  digest TEXT NOT NULL,
  PRIMARY KEY (table_name, row_key)
) WITHOUT ROWID;
CREATE TRIGGER record_seals_append_only_update BEFORE UPDATE ON record_seals BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: record_seals'); END;
CREATE TRIGGER record_seals_append_only_delete BEFORE DELETE ON record_seals BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: record_seals'); END;
CREATE TABLE knockouts (
  id INTEGER PRIMARY KEY,
  organism_id INTEGER NOT NULL REFERENCES organisms (id),
  food_seed INTEGER NOT NULL,
  engine_version INTEGER NOT NULL,
  context_hash TEXT NOT NULL,
  fitness REAL NOT NULL,
  foods_absorbed INTEGER NOT NULL,
  trajectory_hash TEXT NOT NULL,
  UNIQUE (organism_id, food_seed, engine_version, context_hash)
);
CREATE TABLE knockout_results (
  knockout_id INTEGER NOT NULL REFERENCES knockouts (id),
  row INTEGER NOT NULL,
  target TEXT NOT NULL CHECK (target IN ('neuron', 'food sensors')),
  neuron INTEGER,
  block INTEGER,
  type TEXT,
  fitness REAL NOT NULL,
  foods_absorbed INTEGER NOT NULL,
  trajectory_hash TEXT NOT NULL,
  PRIMARY KEY (knockout_id, row)
) WITHOUT ROWID;
CREATE TRIGGER knockouts_append_only_update BEFORE UPDATE ON knockouts BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: knockouts'); END;
CREATE TRIGGER knockouts_append_only_delete BEFORE DELETE ON knockouts BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: knockouts'); END;
CREATE TRIGGER knockout_results_append_only_update BEFORE UPDATE ON knockout_results BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: knockout_results'); END;
CREATE TRIGGER knockout_results_append_only_delete BEFORE DELETE ON knockout_results BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: knockout_results'); END;
CREATE TABLE experiment_plugins (
  experiment_id INTEGER NOT NULL REFERENCES experiments (id),
  name TEXT NOT NULL,
  version TEXT NOT NULL,
  file_hash TEXT NOT NULL,
  components TEXT NOT NULL,
  PRIMARY KEY (experiment_id, name)
) WITHOUT ROWID;
CREATE TRIGGER experiment_plugins_append_only_update BEFORE UPDATE ON experiment_plugins BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: experiment_plugins'); END;
CREATE TRIGGER experiment_plugins_append_only_delete BEFORE DELETE ON experiment_plugins BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: experiment_plugins'); END;
CREATE TABLE executions (
  id INTEGER PRIMARY KEY,
  execution INTEGER NOT NULL,  -- the id of the execution's start row
  event TEXT NOT NULL CHECK (event IN ('start', 'end')),
  command TEXT NOT NULL,       -- evolve, resume, stages, merge
  experiment_id INTEGER REFERENCES experiments (id),
  shard_index INTEGER,         -- evolve --shard I/N: this store holds repeats r = I mod N
  shard_count INTEGER,
  evaluator TEXT NOT NULL,     -- local, mpi
  ranks INTEGER NOT NULL,
  threads INTEGER NOT NULL,    -- per rank
  hosts TEXT NOT NULL,         -- JSON array of host names, rank 0 first
  machine TEXT NOT NULL,       -- rank 0's CPU and C library
  at TEXT NOT NULL,            -- UTC, ISO 8601
  evaluations INTEGER,         -- end rows: evaluations this execution computed
  wall_seconds REAL,           -- end rows
  outcome TEXT                 -- end rows: completed, stopped, failed
);
CREATE TRIGGER executions_append_only_update BEFORE UPDATE ON executions BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: executions'); END;
CREATE TRIGGER executions_append_only_delete BEFORE DELETE ON executions BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: executions'); END;
