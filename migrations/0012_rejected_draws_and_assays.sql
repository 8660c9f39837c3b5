-- Engine 5. Births that fail the validity test are drawn again; each rejected draw is kept here
-- (never a population member), so that how many were rejected, and why, is one query. And the
-- steering assay: does an organism use its food sensors to approach food?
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
