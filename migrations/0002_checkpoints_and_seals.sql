-- Version 2: trajectory checkpoints, so that a replay that differs can locate the first
-- differing step, and per-commit seals forming a hash chain, so that lost, duplicated or
-- altered generations are detected (docs/replay.md).

ALTER TABLE simulations ADD COLUMN checkpoints TEXT NOT NULL DEFAULT '[]';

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
