-- Version 8: the plugins whose components an experiment used (forage --plugin, [plugins]
-- load), each by name, version and the hash of its file, sealed with the experiment: replay,
-- verify, resume and map refuse to run without the same plugins.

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
