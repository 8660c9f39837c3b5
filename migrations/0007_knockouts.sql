-- Version 7: knockout analyses (forage knockout) of stored organisms: the intact evaluation
-- and one row per knockout (each neuron, then the food sensors), on one food seed, under the
-- organism's experiment's physics and description (context_hash), so that a stored analysis
-- is shown again without simulating.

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
