-- Version 3: key organisms (docs/protocol.md section 7). The candidates of a stage are its runs' final
-- best organisms, each measured on a fixed, seeded validation set; the key organism is the
-- best of them, or one chosen by hand, and seeds the next stage.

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
