-- Version 6: a simulation the plausibility monitor ended (a root faster than 20 m/s, a block
-- deep in the ground, energy gained while motors hold still) has the outcome 'implausible' and
-- its reason in end_reason ('' otherwise). SQLite cannot alter a CHECK constraint, so the
-- table's definition is edited in place: SQLite's documented procedure for a change that
-- leaves every stored row valid (forage then increments PRAGMA schema_version, so that the
-- connection reads the new definition).
ALTER TABLE simulations ADD COLUMN end_reason TEXT NOT NULL DEFAULT '';
PRAGMA writable_schema = ON;
UPDATE sqlite_master
SET sql = replace(sql, 'CHECK (outcome IN (''completed'', ''diverged''))',
                  'CHECK (outcome IN (''completed'', ''diverged'', ''implausible''))')
WHERE type = 'table' AND name = 'simulations';
PRAGMA writable_schema = OFF;
