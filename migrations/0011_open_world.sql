-- Version 11: open worlds (docs/world.md). A world is a run whose experiment's config is a
-- world config; its organisms are organisms (born by cloning with mutation, parent1 the
-- parent, birth_generation the commit that stored the birth), and these tables hold the rest
-- of its events. Commit 0 stores the founders and epoch 0's state; commit c >= 1 stores what
-- happened in steps ((c-1) P, c P] (P = epoch_steps) and epoch c's state.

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
