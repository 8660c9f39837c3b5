-- Version 9: how each command that wrote to the store ran, and nothing else: the evaluator,
-- ranks, threads and hosts, the shard of a job array, rank 0's machine, wall time. A row when
-- an execution starts and one when it ends (a killed execution has no end row). No other
-- table holds any of it, so stores made by any number of processes on any machines compare
-- equal row for row once this table is set aside.

CREATE TABLE executions (
  id INTEGER PRIMARY KEY,
  execution INTEGER NOT NULL,  -- the id of the execution's start row
  event TEXT NOT NULL CHECK (event IN ('start', 'end')),
  command TEXT NOT NULL,       -- evolve, resume, stages, merge
  experiment_id INTEGER REFERENCES experiments (id),
  shard_index INTEGER,         -- evolve --shard I/N: this store holds repeats r = I mod N
  shard_count INTEGER,
  evaluator TEXT NOT NULL,     -- local, mpi
  ranks INTEGER NOT NULL,
  threads INTEGER NOT NULL,    -- per rank
  hosts TEXT NOT NULL,         -- JSON array of host names, rank 0 first
  machine TEXT NOT NULL,       -- rank 0's CPU and C library
  at TEXT NOT NULL,            -- UTC, ISO 8601
  evaluations INTEGER,         -- end rows: evaluations this execution computed
  wall_seconds REAL,           -- end rows
  outcome TEXT                 -- end rows: completed, stopped, failed
);
CREATE TRIGGER executions_append_only_update BEFORE UPDATE ON executions BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: executions'); END;
CREATE TRIGGER executions_append_only_delete BEFORE DELETE ON executions BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: executions'); END;
