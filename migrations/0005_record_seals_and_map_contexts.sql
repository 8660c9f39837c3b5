-- Version 5: seals for the rows outside a run's commits (experiments, runs, key organisms,
-- maps, profiles), so that verify catches a changed config, seed or name; and the physics and
-- description a stored map or profile was computed under, so that it is found again only
-- under the same ones (NULL: stored before version 5, under the built-in defaults).

CREATE TABLE record_seals (
  table_name TEXT NOT NULL,
  row_key INTEGER NOT NULL,
  digest TEXT NOT NULL,
  PRIMARY KEY (table_name, row_key)
) WITHOUT ROWID;
CREATE TRIGGER record_seals_append_only_update BEFORE UPDATE ON record_seals BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: record_seals'); END;
CREATE TRIGGER record_seals_append_only_delete BEFORE DELETE ON record_seals BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: record_seals'); END;

ALTER TABLE maps ADD COLUMN context_hash TEXT;
ALTER TABLE profiles ADD COLUMN context_hash TEXT;
