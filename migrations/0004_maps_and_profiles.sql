-- Version 4: foraging maps and profiles (docs/protocol.md section 8), so that they are queryable and a
-- stored one is redrawn instantly instead of re-simulated.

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
  engine_version INTEGER NOT NULL,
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
  engine_version INTEGER NOT NULL,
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
