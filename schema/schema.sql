-- The full current schema of the lineage store (user_version 14), as SQLite holds it after
-- every file of migrations/ has been applied in order; a test proves the two agree. Migration
-- 10 calls forage's own SQL functions, so regenerate it from a new store:
--   forage evolve --generations 1 --population 4 --db new.db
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
  seed_organism INTEGER REFERENCES "organism_rows" (id),
  generations INTEGER NOT NULL,
  UNIQUE (experiment_id, repeat)
);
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
  organism_id INTEGER NOT NULL REFERENCES "organism_rows" (id),
  PRIMARY KEY (run_id, generation, slot),
  FOREIGN KEY (run_id, generation) REFERENCES generations (run_id, generation)
) WITHOUT ROWID;
CREATE TABLE selections (
  run_id INTEGER NOT NULL,
  generation INTEGER NOT NULL,
  slot INTEGER NOT NULL,
  organism_id INTEGER NOT NULL REFERENCES "organism_rows" (id),
  method TEXT NOT NULL CHECK (method IN ('elite', 'roulette', 'tournament')),
  PRIMARY KEY (run_id, generation, slot),
  FOREIGN KEY (run_id, generation) REFERENCES generations (run_id, generation)
) WITHOUT ROWID;
CREATE TABLE run_ends (
  run_id INTEGER PRIMARY KEY REFERENCES runs (id),
  generations INTEGER NOT NULL
);
CREATE TRIGGER experiments_append_only_update BEFORE UPDATE ON experiments BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: experiments'); END;
CREATE TRIGGER experiments_append_only_delete BEFORE DELETE ON experiments BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: experiments'); END;
CREATE TRIGGER runs_append_only_update BEFORE UPDATE ON runs BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: runs'); END;
CREATE TRIGGER runs_append_only_delete BEFORE DELETE ON runs BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: runs'); END;
CREATE TRIGGER generations_append_only_update BEFORE UPDATE ON generations BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: generations'); END;
CREATE TRIGGER generations_append_only_delete BEFORE DELETE ON generations BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: generations'); END;
CREATE TRIGGER population_append_only_update BEFORE UPDATE ON population BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: population'); END;
CREATE TRIGGER population_append_only_delete BEFORE DELETE ON population BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: population'); END;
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
  organism_id INTEGER NOT NULL REFERENCES "organism_rows" (id),
  run_id INTEGER NOT NULL REFERENCES runs (id),
  foods_absorbed INTEGER NOT NULL,
  first_food_success REAL NOT NULL,
  approach_speed REAL NOT NULL,
  rank INTEGER NOT NULL,
  PRIMARY KEY (experiment_id, validation_seed, organism_id)
) WITHOUT ROWID;
CREATE TABLE key_organisms (
  experiment_id INTEGER PRIMARY KEY REFERENCES experiments (id),
  organism_id INTEGER NOT NULL REFERENCES "organism_rows" (id),
  chosen_by TEXT NOT NULL CHECK (chosen_by IN ('ranking', 'hand')),
  validation_seed INTEGER NOT NULL
);
CREATE TRIGGER key_candidates_append_only_update BEFORE UPDATE ON key_candidates BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: key_candidates'); END;
CREATE TRIGGER key_candidates_append_only_delete BEFORE DELETE ON key_candidates BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: key_candidates'); END;
CREATE TRIGGER key_organisms_append_only_update BEFORE UPDATE ON key_organisms BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: key_organisms'); END;
CREATE TRIGGER key_organisms_append_only_delete BEFORE DELETE ON key_organisms BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: key_organisms'); END;
CREATE TABLE maps (
  id INTEGER PRIMARY KEY,
  organism_id INTEGER NOT NULL REFERENCES "organism_rows" (id),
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
CREATE TABLE profiles (
  id INTEGER PRIMARY KEY,
  organism_id INTEGER NOT NULL REFERENCES "organism_rows" (id),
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
  organism_id INTEGER NOT NULL REFERENCES "organism_rows" (id),
  food_seed INTEGER NOT NULL,
  engine_version INTEGER NOT NULL,
  context_hash TEXT NOT NULL,
  fitness REAL NOT NULL,
  foods_absorbed INTEGER NOT NULL,
  trajectory_hash TEXT NOT NULL,
  UNIQUE (organism_id, food_seed, engine_version, context_hash)
);
CREATE TRIGGER knockouts_append_only_update BEFORE UPDATE ON knockouts BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: knockouts'); END;
CREATE TRIGGER knockouts_append_only_delete BEFORE DELETE ON knockouts BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: knockouts'); END;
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
CREATE TABLE genome_rows (
  id INTEGER PRIMARY KEY,
  hash BLOB NOT NULL UNIQUE,       -- XXH3-128 of the canonical bytes, 16 bytes
  size INTEGER NOT NULL,           -- length of the canonical bytes
  reference1 INTEGER REFERENCES genome_rows (id) CHECK (reference1 < id),
  reference2 INTEGER REFERENCES genome_rows (id) CHECK (reference2 < id),
  reads INTEGER NOT NULL CHECK (reads BETWEEN 1 AND 64),  -- genomes read to unpack it
  data BLOB NOT NULL               -- zstd frame; prefix: reference2's bytes, reference1's bytes
);
CREATE TABLE "organism_rows" (
  id INTEGER PRIMARY KEY,
  run_id INTEGER NOT NULL REFERENCES runs (id),
  birth_generation INTEGER NOT NULL,
  birth_slot INTEGER NOT NULL,
  genome_id INTEGER NOT NULL REFERENCES genome_rows (id),
  operator INTEGER NOT NULL CHECK (operator BETWEEN 0 AND 4),  -- random clone crossover graft seeded
  parent1 INTEGER REFERENCES organism_rows (id),
  parent2 INTEGER REFERENCES organism_rows (id),
  rng_seed INTEGER NOT NULL,
  rng_purpose INTEGER NOT NULL,
  rng_run INTEGER NOT NULL,
  rng_generation INTEGER NOT NULL,
  rng_slot INTEGER NOT NULL
);
CREATE INDEX organisms_by_parent1 ON organism_rows (parent1);
CREATE INDEX organisms_by_run ON organism_rows (run_id, birth_generation);
CREATE TABLE mutation_sites (
  run_id INTEGER NOT NULL REFERENCES runs (id),
  id INTEGER NOT NULL,
  phase TEXT NOT NULL CHECK (phase IN ('splice', 'mutation')),
  site TEXT NOT NULL,
  kind TEXT NOT NULL,
  PRIMARY KEY (run_id, id),
  UNIQUE (run_id, phase, site, kind)
) WITHOUT ROWID;
CREATE TABLE mutation_values (
  id INTEGER PRIMARY KEY,  -- run_id * 2^32 + n: the run's n-th value
  run_id INTEGER NOT NULL REFERENCES runs (id),
  value TEXT NOT NULL
);
CREATE INDEX mutation_values_by_start ON mutation_values (run_id, substr(value, 1, 24));
CREATE TABLE mutation_rows (
  organism_id INTEGER NOT NULL REFERENCES organism_rows (id),
  ordinal INTEGER NOT NULL,
  site_id INTEGER NOT NULL,      -- in mutation_sites of the organism's run
  old_value TEXT,                -- NULL: the value is mutation_values' row old_value_id
  old_value_id INTEGER REFERENCES mutation_values (id),
  new_value TEXT NOT NULL,
  PRIMARY KEY (organism_id, ordinal),
  CHECK ((old_value IS NULL) <> (old_value_id IS NULL))
) WITHOUT ROWID;
CREATE TABLE evaluation_rows (
  run_id INTEGER NOT NULL,
  generation INTEGER NOT NULL,
  organism_id INTEGER NOT NULL REFERENCES organism_rows (id),
  food_seed INTEGER NOT NULL,
  valid INTEGER NOT NULL,
  invalid_reason TEXT,
  fitness REAL NOT NULL,
  fitness_bits INTEGER NOT NULL,
  foods_absorbed INTEGER NOT NULL,
  trajectory_hash BLOB NOT NULL,
  engine_version INTEGER NOT NULL,
  PRIMARY KEY (run_id, generation, organism_id),
  FOREIGN KEY (run_id, generation) REFERENCES generations (run_id, generation)
) WITHOUT ROWID;
CREATE TABLE simulation_rows (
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
  outcome INTEGER NOT NULL CHECK (outcome BETWEEN 0 AND 2),  -- completed diverged implausible
  diverged_at_step INTEGER NOT NULL,
  trajectory_hash BLOB NOT NULL,
  checkpoints BLOB NOT NULL,  -- 8 bytes per checkpoint
  end_reason TEXT NOT NULL, checkpoint_bytes INTEGER NOT NULL DEFAULT 8 CHECK (checkpoint_bytes IN (2, 8)),
  PRIMARY KEY (run_id, generation, organism_id, sim),
  FOREIGN KEY (run_id, generation, organism_id)
    REFERENCES evaluation_rows (run_id, generation, organism_id)
) WITHOUT ROWID;
CREATE TABLE map_cell_rows (
  map_id INTEGER NOT NULL REFERENCES maps (id),
  cell INTEGER NOT NULL,
  x REAL NOT NULL,
  y REAL NOT NULL,
  speed REAL NOT NULL,
  absorbed INTEGER NOT NULL,
  seconds REAL NOT NULL,
  missed_first INTEGER NOT NULL,
  trajectory_hash BLOB NOT NULL,
  PRIMARY KEY (map_id, cell)
) WITHOUT ROWID;
CREATE TABLE knockout_result_rows (
  knockout_id INTEGER NOT NULL REFERENCES knockouts (id),
  row INTEGER NOT NULL,
  target TEXT NOT NULL CHECK (target IN ('neuron', 'food sensors')),
  neuron INTEGER,
  block INTEGER,
  type TEXT,
  fitness REAL NOT NULL,
  foods_absorbed INTEGER NOT NULL,
  trajectory_hash BLOB NOT NULL,
  PRIMARY KEY (knockout_id, row)
) WITHOUT ROWID;
CREATE VIEW genomes AS
SELECT id, lower(hex(hash)) AS hash, size, reference1, reference2, reads,
       length(data) AS stored_size
FROM genome_rows;
CREATE VIEW organisms AS
SELECT o.id, o.run_id, o.birth_generation, o.birth_slot, lower(hex(g.hash)) AS genome_hash,
       CASE o.operator WHEN 0 THEN 'random' WHEN 1 THEN 'clone' WHEN 2 THEN 'crossover'
                       WHEN 3 THEN 'graft' WHEN 4 THEN 'seeded' END AS operator,
       o.parent1, o.parent2, o.rng_seed, o.rng_purpose, o.rng_run, o.rng_generation, o.rng_slot
FROM organism_rows o LEFT JOIN genome_rows g ON g.id = o.genome_id;
CREATE VIEW mutations AS
SELECT m.organism_id, m.ordinal, s.phase, s.site, s.kind,
       COALESCE(m.old_value, (SELECT v.value FROM mutation_values v WHERE v.id = m.old_value_id))
         AS old_value,
       m.new_value
FROM mutation_rows m JOIN organism_rows o ON o.id = m.organism_id
JOIN mutation_sites s ON s.run_id = o.run_id AND s.id = m.site_id;
CREATE VIEW evaluations AS
SELECT run_id, generation, organism_id, food_seed, valid, invalid_reason, fitness, fitness_bits,
       foods_absorbed, lower(hex(trajectory_hash)) AS trajectory_hash, engine_version
FROM evaluation_rows;
CREATE VIEW map_cells AS
SELECT map_id, cell, x, y, speed, absorbed, seconds, missed_first,
       lower(hex(trajectory_hash)) AS trajectory_hash
FROM map_cell_rows;
CREATE VIEW knockout_results AS
SELECT knockout_id, row, target, neuron, block, type, fitness, foods_absorbed,
       lower(hex(trajectory_hash)) AS trajectory_hash
FROM knockout_result_rows;
CREATE TRIGGER organisms_insert INSTEAD OF INSERT ON organisms BEGIN
  INSERT INTO organism_rows VALUES (
    NEW.id, NEW.run_id, NEW.birth_generation, NEW.birth_slot,
    (SELECT id FROM genome_rows WHERE hash = forage_unhex(NEW.genome_hash)),
    CASE NEW.operator WHEN 'random' THEN 0 WHEN 'clone' THEN 1 WHEN 'crossover' THEN 2
                      WHEN 'graft' THEN 3 WHEN 'seeded' THEN 4 END,
    NEW.parent1, NEW.parent2, NEW.rng_seed, NEW.rng_purpose, NEW.rng_run, NEW.rng_generation,
    NEW.rng_slot);
END;
CREATE TRIGGER mutations_insert INSTEAD OF INSERT ON mutations BEGIN
  SELECT RAISE(ABORT, 'mutations: no such organism')
  WHERE NOT EXISTS (SELECT 1 FROM organism_rows WHERE id = NEW.organism_id);
  INSERT INTO mutation_sites (run_id, id, phase, site, kind)
  SELECT o.run_id,
         1 + COALESCE((SELECT MAX(id) FROM mutation_sites WHERE run_id = o.run_id), 0),
         NEW.phase, NEW.site, NEW.kind
  FROM organism_rows o
  WHERE o.id = NEW.organism_id AND NOT EXISTS (
    SELECT 1 FROM mutation_sites s WHERE s.run_id = o.run_id AND s.phase = NEW.phase
                                     AND s.site = NEW.site AND s.kind = NEW.kind);
  INSERT INTO mutation_values (id, run_id, value)
  SELECT 1 + COALESCE((SELECT MAX(id) FROM mutation_values
                       WHERE id > o.run_id * 4294967296 AND id < (o.run_id + 1) * 4294967296),
                      o.run_id * 4294967296),
         o.run_id, NEW.old_value
  FROM organism_rows o
  WHERE o.id = NEW.organism_id AND length(NEW.old_value) >= 32 AND NOT EXISTS (
    SELECT 1 FROM mutation_values v
    WHERE v.run_id = o.run_id AND substr(v.value, 1, 24) = substr(NEW.old_value, 1, 24)
      AND +v.value = NEW.old_value);
  INSERT INTO mutation_rows
  SELECT NEW.organism_id, NEW.ordinal,
         (SELECT s.id FROM mutation_sites s WHERE s.run_id = o.run_id AND s.phase = NEW.phase
                                              AND s.site = NEW.site AND s.kind = NEW.kind),
         CASE WHEN length(NEW.old_value) >= 32 THEN NULL ELSE NEW.old_value END,
         (SELECT v.id FROM mutation_values v
          WHERE length(NEW.old_value) >= 32 AND v.run_id = o.run_id
            AND substr(v.value, 1, 24) = substr(NEW.old_value, 1, 24) AND +v.value = NEW.old_value),
         NEW.new_value
  FROM organism_rows o WHERE o.id = NEW.organism_id;
END;
CREATE TRIGGER evaluations_insert INSTEAD OF INSERT ON evaluations BEGIN
  INSERT INTO evaluation_rows VALUES (
    NEW.run_id, NEW.generation, NEW.organism_id, NEW.food_seed, NEW.valid, NEW.invalid_reason,
    NEW.fitness, NEW.fitness_bits, NEW.foods_absorbed, forage_unhex(NEW.trajectory_hash),
    NEW.engine_version);
END;
CREATE TRIGGER map_cells_insert INSTEAD OF INSERT ON map_cells BEGIN
  INSERT INTO map_cell_rows VALUES (
    NEW.map_id, NEW.cell, NEW.x, NEW.y, NEW.speed, NEW.absorbed, NEW.seconds, NEW.missed_first,
    forage_unhex(NEW.trajectory_hash));
END;
CREATE TRIGGER knockout_results_insert INSTEAD OF INSERT ON knockout_results BEGIN
  INSERT INTO knockout_result_rows VALUES (
    NEW.knockout_id, NEW.row, NEW.target, NEW.neuron, NEW.block, NEW.type, NEW.fitness,
    NEW.foods_absorbed, forage_unhex(NEW.trajectory_hash));
END;
CREATE INDEX evaluations_by_organism ON evaluation_rows (organism_id);
CREATE TRIGGER genome_rows_append_only_update BEFORE UPDATE ON genome_rows BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: genomes'); END;
CREATE TRIGGER genome_rows_append_only_delete BEFORE DELETE ON genome_rows BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: genomes'); END;
CREATE TRIGGER organism_rows_append_only_update BEFORE UPDATE ON organism_rows BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: organisms'); END;
CREATE TRIGGER organism_rows_append_only_delete BEFORE DELETE ON organism_rows BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: organisms'); END;
CREATE TRIGGER mutation_values_append_only_update BEFORE UPDATE ON mutation_values BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: mutations'); END;
CREATE TRIGGER mutation_values_append_only_delete BEFORE DELETE ON mutation_values BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: mutations'); END;
CREATE TRIGGER mutation_sites_append_only_update BEFORE UPDATE ON mutation_sites BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: mutations'); END;
CREATE TRIGGER mutation_sites_append_only_delete BEFORE DELETE ON mutation_sites BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: mutations'); END;
CREATE TRIGGER mutation_rows_append_only_update BEFORE UPDATE ON mutation_rows BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: mutations'); END;
CREATE TRIGGER mutation_rows_append_only_delete BEFORE DELETE ON mutation_rows BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: mutations'); END;
CREATE TRIGGER evaluation_rows_append_only_update BEFORE UPDATE ON evaluation_rows BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: evaluations'); END;
CREATE TRIGGER evaluation_rows_append_only_delete BEFORE DELETE ON evaluation_rows BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: evaluations'); END;
CREATE TRIGGER simulation_rows_append_only_update BEFORE UPDATE ON simulation_rows BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: simulations'); END;
CREATE TRIGGER simulation_rows_append_only_delete BEFORE DELETE ON simulation_rows BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: simulations'); END;
CREATE TRIGGER map_cell_rows_append_only_update BEFORE UPDATE ON map_cell_rows BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: map_cells'); END;
CREATE TRIGGER map_cell_rows_append_only_delete BEFORE DELETE ON map_cell_rows BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: map_cells'); END;
CREATE TRIGGER knockout_result_rows_append_only_update BEFORE UPDATE ON knockout_result_rows BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: knockout_results'); END;
CREATE TRIGGER knockout_result_rows_append_only_delete BEFORE DELETE ON knockout_result_rows BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: knockout_results'); END;
CREATE TRIGGER genomes_append_only_insert INSTEAD OF INSERT ON genomes BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: genomes'); END;
CREATE TRIGGER genomes_append_only_update INSTEAD OF UPDATE ON genomes BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: genomes'); END;
CREATE TRIGGER genomes_append_only_delete INSTEAD OF DELETE ON genomes BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: genomes'); END;
CREATE TRIGGER organisms_append_only_update INSTEAD OF UPDATE ON organisms BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: organisms'); END;
CREATE TRIGGER organisms_append_only_delete INSTEAD OF DELETE ON organisms BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: organisms'); END;
CREATE TRIGGER mutations_append_only_update INSTEAD OF UPDATE ON mutations BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: mutations'); END;
CREATE TRIGGER mutations_append_only_delete INSTEAD OF DELETE ON mutations BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: mutations'); END;
CREATE TRIGGER evaluations_append_only_update INSTEAD OF UPDATE ON evaluations BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: evaluations'); END;
CREATE TRIGGER evaluations_append_only_delete INSTEAD OF DELETE ON evaluations BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: evaluations'); END;
CREATE TRIGGER map_cells_append_only_update INSTEAD OF UPDATE ON map_cells BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: map_cells'); END;
CREATE TRIGGER map_cells_append_only_delete INSTEAD OF DELETE ON map_cells BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: map_cells'); END;
CREATE TRIGGER knockout_results_append_only_update INSTEAD OF UPDATE ON knockout_results BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: knockout_results'); END;
CREATE TRIGGER knockout_results_append_only_delete INSTEAD OF DELETE ON knockout_results BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: knockout_results'); END;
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
CREATE TABLE worlds (
  run_id INTEGER PRIMARY KEY REFERENCES runs (id),
  epoch_steps INTEGER NOT NULL CHECK (epoch_steps > 0),
  dt REAL NOT NULL
);
CREATE TABLE world_epochs (
  id INTEGER PRIMARY KEY,
  run_id INTEGER NOT NULL REFERENCES worlds (run_id),
  epoch INTEGER NOT NULL,
  step INTEGER NOT NULL,
  population INTEGER NOT NULL,
  state BLOB NOT NULL,       -- the whole world state (docs/world.md, "Epochs")
  state_hash BLOB NOT NULL,  -- XXH3-128 of state, 16 bytes
  UNIQUE (run_id, epoch)
);
CREATE TABLE world_births (
  organism_id INTEGER PRIMARY KEY REFERENCES organism_rows (id),
  run_id INTEGER NOT NULL REFERENCES worlds (run_id),
  step INTEGER NOT NULL,
  x REAL NOT NULL,           -- where its body was built (m), and the way it faced (rad)
  y REAL NOT NULL,
  heading REAL NOT NULL,
  energy REAL NOT NULL
);
CREATE INDEX world_births_by_step ON world_births (run_id, step);
CREATE TABLE world_deaths (
  organism_id INTEGER PRIMARY KEY REFERENCES organism_rows (id),
  run_id INTEGER NOT NULL REFERENCES worlds (run_id),
  step INTEGER NOT NULL,
  cause TEXT NOT NULL,       -- starved, old age, stillborn: ..., diverged, implausible: ...
  energy REAL NOT NULL,
  age_steps INTEGER NOT NULL
);
CREATE INDEX world_deaths_by_step ON world_deaths (run_id, step);
CREATE TABLE world_items (
  run_id INTEGER NOT NULL REFERENCES worlds (run_id),
  item INTEGER NOT NULL,     -- the food stream's number for it
  step INTEGER NOT NULL,     -- when it appeared
  x REAL NOT NULL,
  y REAL NOT NULL,
  PRIMARY KEY (run_id, item)
) WITHOUT ROWID;
CREATE TABLE world_absorptions (
  run_id INTEGER NOT NULL REFERENCES worlds (run_id),
  item INTEGER NOT NULL,
  organism_id INTEGER NOT NULL REFERENCES organism_rows (id),
  step INTEGER NOT NULL,
  energy_after REAL NOT NULL,
  PRIMARY KEY (run_id, item),
  FOREIGN KEY (run_id, item) REFERENCES world_items (run_id, item)
) WITHOUT ROWID;
CREATE TABLE world_census (
  run_id INTEGER NOT NULL REFERENCES worlds (run_id),
  step INTEGER NOT NULL,
  seconds REAL NOT NULL,
  population INTEGER NOT NULL,
  energy REAL NOT NULL,      -- the population's total
  births INTEGER NOT NULL,   -- since the previous census
  deaths INTEGER NOT NULL,
  absorptions INTEGER NOT NULL,
  items INTEGER NOT NULL,    -- lying on the ground
  PRIMARY KEY (run_id, step)
) WITHOUT ROWID;
CREATE TABLE world_ends (
  run_id INTEGER NOT NULL REFERENCES worlds (run_id),
  epoch INTEGER NOT NULL,    -- the last epoch stored
  outcome TEXT NOT NULL CHECK (outcome IN ('completed', 'extinct')),
  PRIMARY KEY (run_id, epoch)
) WITHOUT ROWID;
CREATE TRIGGER worlds_append_only_update BEFORE UPDATE ON worlds BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: worlds'); END;
CREATE TRIGGER worlds_append_only_delete BEFORE DELETE ON worlds BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: worlds'); END;
CREATE TRIGGER world_epochs_append_only_update BEFORE UPDATE ON world_epochs BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: world_epochs'); END;
CREATE TRIGGER world_epochs_append_only_delete BEFORE DELETE ON world_epochs BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: world_epochs'); END;
CREATE TRIGGER world_births_append_only_update BEFORE UPDATE ON world_births BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: world_births'); END;
CREATE TRIGGER world_births_append_only_delete BEFORE DELETE ON world_births BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: world_births'); END;
CREATE TRIGGER world_deaths_append_only_update BEFORE UPDATE ON world_deaths BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: world_deaths'); END;
CREATE TRIGGER world_deaths_append_only_delete BEFORE DELETE ON world_deaths BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: world_deaths'); END;
CREATE TRIGGER world_items_append_only_update BEFORE UPDATE ON world_items BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: world_items'); END;
CREATE TRIGGER world_items_append_only_delete BEFORE DELETE ON world_items BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: world_items'); END;
CREATE TRIGGER world_absorptions_append_only_update BEFORE UPDATE ON world_absorptions BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: world_absorptions'); END;
CREATE TRIGGER world_absorptions_append_only_delete BEFORE DELETE ON world_absorptions BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: world_absorptions'); END;
CREATE TRIGGER world_census_append_only_update BEFORE UPDATE ON world_census BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: world_census'); END;
CREATE TRIGGER world_census_append_only_delete BEFORE DELETE ON world_census BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: world_census'); END;
CREATE TRIGGER world_ends_append_only_update BEFORE UPDATE ON world_ends BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: world_ends'); END;
CREATE TRIGGER world_ends_append_only_delete BEFORE DELETE ON world_ends BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: world_ends'); END;
CREATE TABLE rejected_draws (
  run_id INTEGER NOT NULL REFERENCES runs (id),
  generation INTEGER NOT NULL,  -- the generation the draw would have been born into
  slot INTEGER NOT NULL,
  attempt INTEGER NOT NULL,     -- 0: the slot's first draw
  operator TEXT NOT NULL CHECK (operator IN ('random', 'clone', 'crossover', 'graft', 'seeded')),
  parent1 INTEGER,
  parent2 INTEGER,
  reason TEXT NOT NULL,
  PRIMARY KEY (run_id, generation, slot, attempt)
) WITHOUT ROWID;
CREATE TRIGGER rejected_draws_append_only_update BEFORE UPDATE ON rejected_draws BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: rejected_draws'); END;
CREATE TRIGGER rejected_draws_append_only_delete BEFORE DELETE ON rejected_draws BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: rejected_draws'); END;
CREATE TABLE assays (
  id INTEGER PRIMARY KEY,
  organism_id INTEGER NOT NULL REFERENCES "organism_rows" (id),
  engine_version INTEGER NOT NULL,
  context_hash TEXT NOT NULL,
  protocol TEXT NOT NULL,       -- directions, seeds, timer, distance, ablation: canonical text
  steers INTEGER NOT NULL CHECK (steers IN (0, 1)),
  p_value REAL NOT NULL,
  report TEXT NOT NULL,         -- the whole result as JSON (forage assay --json)
  UNIQUE (organism_id, engine_version, context_hash, protocol)
);
CREATE TRIGGER assays_append_only_update BEFORE UPDATE ON assays BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: assays'); END;
CREATE TRIGGER assays_append_only_delete BEFORE DELETE ON assays BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: assays'); END;
CREATE TABLE unfinished_jobs (
  organism_id INTEGER NOT NULL REFERENCES "organism_rows" (id),
  measurement TEXT NOT NULL,  -- which measurement: its kind and settings, canonical text
  job INTEGER NOT NULL,       -- the job's index within the measurement
  job_hash TEXT NOT NULL,     -- the job's input, hashed with the engine version
  result BLOB NOT NULL,       -- the evaluation result as the MPI evaluator sends it, then a
                              -- digest (32 hex digits) of job_hash and those bytes
  PRIMARY KEY (organism_id, measurement, job)
) WITHOUT ROWID;
CREATE VIEW simulations AS
SELECT s.run_id, s.generation, s.organism_id, s.sim, s.direction, s.foods, s.foods_absorbed,
       s.steps, s.w_l, s.w_s, s.w_r, s.w, s.log_w,
       CASE s.outcome WHEN 0 THEN 'completed' WHEN 1 THEN 'diverged' WHEN 2 THEN 'implausible'
       END AS outcome,
       s.diverged_at_step, lower(hex(s.trajectory_hash)) AS trajectory_hash,
       (WITH RECURSIVE c (k, list) AS (
          SELECT 0, ''
          UNION ALL
          SELECT k + 1, list || CASE WHEN k > 0 THEN ', ' ELSE '' END || '"' ||
                        lower(hex(substr(s.checkpoints, s.checkpoint_bytes * k + 1,
                                         s.checkpoint_bytes))) || '"'
          FROM c WHERE k < length(s.checkpoints) / s.checkpoint_bytes)
        SELECT '[' || list || ']' FROM c ORDER BY k DESC LIMIT 1) AS checkpoints,
       s.end_reason
FROM simulation_rows s;
CREATE TRIGGER simulations_insert INSTEAD OF INSERT ON simulations BEGIN
  SELECT RAISE(ABORT, 'simulations: checkpoints of unequal widths')
  WHERE length(replace(replace(replace(replace(NEW.checkpoints, '[', ''), ']', ''), '"', ''),
                       ', ', ''))
        != (length(NEW.checkpoints) - length(replace(NEW.checkpoints, '"', ''))) / 2 *
           (CASE WHEN NEW.checkpoints = '[]' THEN 0
                 ELSE instr(substr(NEW.checkpoints, 3), '"') - 1 END);
  INSERT INTO simulation_rows (
    run_id, generation, organism_id, sim, direction, foods, foods_absorbed, steps, w_l, w_s, w_r,
    w, log_w, outcome, diverged_at_step, trajectory_hash, checkpoints, end_reason,
    checkpoint_bytes)
  VALUES (
    NEW.run_id, NEW.generation, NEW.organism_id, NEW.sim, NEW.direction, NEW.foods,
    NEW.foods_absorbed, NEW.steps, NEW.w_l, NEW.w_s, NEW.w_r, NEW.w, NEW.log_w,
    CASE NEW.outcome WHEN 'completed' THEN 0 WHEN 'diverged' THEN 1 WHEN 'implausible' THEN 2 END,
    NEW.diverged_at_step, forage_unhex(NEW.trajectory_hash),
    forage_unhex(replace(replace(replace(replace(NEW.checkpoints, '[', ''), ']', ''), '"', ''),
                         ', ', '')),
    NEW.end_reason,
    CASE WHEN NEW.checkpoints = '[]' THEN 2
         ELSE (instr(substr(NEW.checkpoints, 3), '"') - 1) / 2 END);
END;
CREATE TRIGGER simulations_append_only_update INSTEAD OF UPDATE ON simulations BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: simulations'); END;
CREATE TRIGGER simulations_append_only_delete INSTEAD OF DELETE ON simulations BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: simulations'); END;
