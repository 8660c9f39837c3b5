-- Version 10: the compact layout. The tables a user queries keep their names and columns, as
-- views; the rows behind them are stored in *_rows tables in a denser form:
--   genome_rows      every genome once, by integer id, as a zstd frame against its parents'
--                    genomes (filled by forage_pack_genomes(), see src/store/genome_rows.h);
--   organism_rows    genome_id instead of the 32-digit hash text, the operator as a code;
--   mutation_rows    each (phase, site, kind) once, in mutation_sites, and each long
--                    replaced value once, in mutation_values;
--   evaluation_rows, simulation_rows, map_cell_rows, knockout_result_rows
--                    trajectory hashes as 8-byte blobs, checkpoints as one blob of 8-byte
--                    hashes, the outcome as a code.
-- The views render every value exactly as the previous layout stored it (hashes as lowercase
-- hex, checkpoints as a JSON array), so queries, seals and replay see the same rows. Inserting
-- into a view stores the row through its INSTEAD OF trigger; forage_unhex() is forage's own
-- function and refuses anything but lowercase hex. Foreign keys are off while this runs, and
-- forage checks them all before it commits.

DROP VIEW fitness_history;
DROP VIEW organism_summary;
DROP VIEW line_of_descent;

CREATE TABLE genome_rows (
  id INTEGER PRIMARY KEY,
  hash BLOB NOT NULL UNIQUE,       -- XXH3-128 of the canonical bytes, 16 bytes
  size INTEGER NOT NULL,           -- length of the canonical bytes
  reference1 INTEGER REFERENCES genome_rows (id) CHECK (reference1 < id),
  reference2 INTEGER REFERENCES genome_rows (id) CHECK (reference2 < id),
  reads INTEGER NOT NULL CHECK (reads BETWEEN 1 AND 64),  -- genomes read to unpack it
  data BLOB NOT NULL               -- zstd frame; prefix: reference2's bytes, reference1's bytes
);
SELECT forage_pack_genomes();

-- Renaming first makes SQLite rewrite every foreign key that names the old table; the table is
-- then rebuilt under the new name (SQLite's documented procedure for changing a table).
ALTER TABLE organisms RENAME TO organism_rows;
CREATE TABLE organism_rows_compact (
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
INSERT INTO organism_rows_compact
SELECT o.id, o.run_id, o.birth_generation, o.birth_slot, g.id,
       CASE o.operator WHEN 'random' THEN 0 WHEN 'clone' THEN 1 WHEN 'crossover' THEN 2
                       WHEN 'graft' THEN 3 WHEN 'seeded' THEN 4 END,
       o.parent1, o.parent2, o.rng_seed, o.rng_purpose, o.rng_run, o.rng_generation, o.rng_slot
FROM organism_rows o JOIN genome_rows g ON g.hash = forage_unhex(o.genome_hash)
ORDER BY o.id;
DROP TABLE organism_rows;
ALTER TABLE organism_rows_compact RENAME TO organism_rows;
CREATE INDEX organisms_by_parent1 ON organism_rows (parent1);
CREATE INDEX organisms_by_run ON organism_rows (run_id, birth_generation);
DROP TABLE genomes;

-- The other rebuilt tables are renamed away and copied back in through the views' INSERT
-- triggers below, so that a converted store is stored exactly as forage now writes one.
ALTER TABLE mutations RENAME TO mutations_previous;
ALTER TABLE evaluations RENAME TO evaluations_previous;
ALTER TABLE simulations RENAME TO simulations_previous;
ALTER TABLE map_cells RENAME TO map_cells_previous;
ALTER TABLE knockout_results RENAME TO knockout_results_previous;

-- Each run numbers its own sites and values (1, 2, ... in the order its organisms first use
-- them), so that no id depends on which of several runs in flight committed first.
CREATE TABLE mutation_sites (
  run_id INTEGER NOT NULL REFERENCES runs (id),
  id INTEGER NOT NULL,
  phase TEXT NOT NULL CHECK (phase IN ('splice', 'mutation')),
  site TEXT NOT NULL,
  kind TEXT NOT NULL,
  PRIMARY KEY (run_id, id),
  UNIQUE (run_id, phase, site, kind)
) WITHOUT ROWID;
-- A replaced value of 32 characters or more is a whole removed or collected part, and the same
-- part is often removed from many descendants: it is stored once per run, found through the
-- index on its first 24 characters. (The lookups compare +v.value, since SQLite would otherwise
-- substitute the searched value for the column and no longer see the indexed expression.)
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
  end_reason TEXT NOT NULL,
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

-- The tables as users and forage read them.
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
                        lower(hex(substr(s.checkpoints, 8 * k + 1, 8))) || '"'
          FROM c WHERE k < length(s.checkpoints) / 8)
        SELECT '[' || list || ']' FROM c ORDER BY k DESC LIMIT 1) AS checkpoints,
       s.end_reason
FROM simulation_rows s;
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
CREATE TRIGGER simulations_insert INSTEAD OF INSERT ON simulations BEGIN
  INSERT INTO simulation_rows VALUES (
    NEW.run_id, NEW.generation, NEW.organism_id, NEW.sim, NEW.direction, NEW.foods,
    NEW.foods_absorbed, NEW.steps, NEW.w_l, NEW.w_s, NEW.w_r, NEW.w, NEW.log_w,
    CASE NEW.outcome WHEN 'completed' THEN 0 WHEN 'diverged' THEN 1 WHEN 'implausible' THEN 2 END,
    NEW.diverged_at_step, forage_unhex(NEW.trajectory_hash),
    forage_unhex(replace(replace(replace(replace(NEW.checkpoints, '[', ''), ']', ''), '"', ''),
                         ', ', '')),
    NEW.end_reason);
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

INSERT INTO mutations SELECT * FROM mutations_previous ORDER BY organism_id, ordinal;
INSERT INTO evaluations SELECT * FROM evaluations_previous ORDER BY run_id, generation, organism_id;
INSERT INTO simulations
SELECT run_id, generation, organism_id, sim, direction, foods, foods_absorbed, steps, w_l, w_s,
       w_r, w, log_w, outcome, diverged_at_step, trajectory_hash, checkpoints, end_reason
FROM simulations_previous ORDER BY run_id, generation, organism_id, sim;
INSERT INTO map_cells SELECT * FROM map_cells_previous ORDER BY map_id, cell;
INSERT INTO knockout_results SELECT * FROM knockout_results_previous ORDER BY knockout_id, row;
DROP TABLE mutations_previous;
DROP TABLE simulations_previous;
DROP TABLE evaluations_previous;
DROP TABLE map_cells_previous;
DROP TABLE knockout_results_previous;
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

-- A view refuses a change as its table did before, naming the log. Genomes are stored only by
-- forage, which packs them.
CREATE TRIGGER genomes_append_only_insert INSTEAD OF INSERT ON genomes BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: genomes'); END;
CREATE TRIGGER genomes_append_only_update INSTEAD OF UPDATE ON genomes BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: genomes'); END;
CREATE TRIGGER genomes_append_only_delete INSTEAD OF DELETE ON genomes BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: genomes'); END;
CREATE TRIGGER organisms_append_only_update INSTEAD OF UPDATE ON organisms BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: organisms'); END;
CREATE TRIGGER organisms_append_only_delete INSTEAD OF DELETE ON organisms BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: organisms'); END;
CREATE TRIGGER mutations_append_only_update INSTEAD OF UPDATE ON mutations BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: mutations'); END;
CREATE TRIGGER mutations_append_only_delete INSTEAD OF DELETE ON mutations BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: mutations'); END;
CREATE TRIGGER evaluations_append_only_update INSTEAD OF UPDATE ON evaluations BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: evaluations'); END;
CREATE TRIGGER evaluations_append_only_delete INSTEAD OF DELETE ON evaluations BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: evaluations'); END;
CREATE TRIGGER simulations_append_only_update INSTEAD OF UPDATE ON simulations BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: simulations'); END;
CREATE TRIGGER simulations_append_only_delete INSTEAD OF DELETE ON simulations BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: simulations'); END;
CREATE TRIGGER map_cells_append_only_update INSTEAD OF UPDATE ON map_cells BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: map_cells'); END;
CREATE TRIGGER map_cells_append_only_delete INSTEAD OF DELETE ON map_cells BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: map_cells'); END;
CREATE TRIGGER knockout_results_append_only_update INSTEAD OF UPDATE ON knockout_results BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: knockout_results'); END;
CREATE TRIGGER knockout_results_append_only_delete INSTEAD OF DELETE ON knockout_results BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: knockout_results'); END;

-- The summaries of version 1, over the views.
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

-- Every organism's ancestors along first parents (the parent that keeps the root), crossing
-- runs through seeded organisms. On a large store prefer the parameterised query of
-- docs/sql.md, which starts from one organism.
CREATE VIEW line_of_descent AS
WITH RECURSIVE descent (organism_id, ancestor_id, depth) AS (
  SELECT id, id, 0 FROM organisms
  UNION ALL
  SELECT d.organism_id, o.parent1, d.depth + 1
  FROM descent d JOIN organisms o ON o.id = d.ancestor_id
  WHERE o.parent1 IS NOT NULL
)
SELECT organism_id, ancestor_id, depth FROM descent;

