-- Version 14: short checkpoints. A simulation keeps one checkpoint of its trajectory hash every
-- 50 steps, as before, but a new row stores only the first 16 bits (2 bytes) of each instead of
-- all 64. The full 64-bit trajectory hash of each simulation still proves that a replay is the
-- same trajectory; the checkpoints only say where a different one first departed, and 16 bits
-- do that except with probability 2^-16 per 50-step window (then the divergence is placed in a
-- later window). Rows stored before this version keep their 8-byte checkpoints: checkpoint_bytes
-- says which a row holds, and the view renders each row at its own width, so every seal made
-- before still holds.
ALTER TABLE simulation_rows ADD COLUMN
  checkpoint_bytes INTEGER NOT NULL DEFAULT 8 CHECK (checkpoint_bytes IN (2, 8));

DROP TRIGGER simulations_insert;
DROP VIEW simulations;
CREATE VIEW simulations AS
SELECT s.run_id, s.generation, s.organism_id, s.sim, s.direction, s.foods, s.foods_absorbed,
       s.steps, s.w_l, s.w_s, s.w_r, s.w, s.log_w,
       CASE s.outcome WHEN 0 THEN 'completed' WHEN 1 THEN 'diverged' WHEN 2 THEN 'implausible'
       END AS outcome,
       s.diverged_at_step, lower(hex(s.trajectory_hash)) AS trajectory_hash,
       (WITH RECURSIVE c (k, list) AS (
          SELECT 0, ''
          UNION ALL
          SELECT k + 1, list || CASE WHEN k > 0 THEN ', ' ELSE '' END || '"' ||
                        lower(hex(substr(s.checkpoints, s.checkpoint_bytes * k + 1,
                                         s.checkpoint_bytes))) || '"'
          FROM c WHERE k < length(s.checkpoints) / s.checkpoint_bytes)
        SELECT '[' || list || ']' FROM c ORDER BY k DESC LIMIT 1) AS checkpoints,
       s.end_reason
FROM simulation_rows s;

-- A row's width is its first checkpoint's (4 hex digits: 2 bytes; 16: 8 bytes, as merge copies
-- a row of an older store); every checkpoint of a row has the same width.
CREATE TRIGGER simulations_insert INSTEAD OF INSERT ON simulations BEGIN
  SELECT RAISE(ABORT, 'simulations: checkpoints of unequal widths')
  WHERE length(replace(replace(replace(replace(NEW.checkpoints, '[', ''), ']', ''), '"', ''),
                       ', ', ''))
        != (length(NEW.checkpoints) - length(replace(NEW.checkpoints, '"', ''))) / 2 *
           (CASE WHEN NEW.checkpoints = '[]' THEN 0
                 ELSE instr(substr(NEW.checkpoints, 3), '"') - 1 END);
  INSERT INTO simulation_rows (
    run_id, generation, organism_id, sim, direction, foods, foods_absorbed, steps, w_l, w_s, w_r,
    w, log_w, outcome, diverged_at_step, trajectory_hash, checkpoints, end_reason,
    checkpoint_bytes)
  VALUES (
    NEW.run_id, NEW.generation, NEW.organism_id, NEW.sim, NEW.direction, NEW.foods,
    NEW.foods_absorbed, NEW.steps, NEW.w_l, NEW.w_s, NEW.w_r, NEW.w, NEW.log_w,
    CASE NEW.outcome WHEN 'completed' THEN 0 WHEN 'diverged' THEN 1 WHEN 'implausible' THEN 2 END,
    NEW.diverged_at_step, forage_unhex(NEW.trajectory_hash),
    forage_unhex(replace(replace(replace(replace(NEW.checkpoints, '[', ''), ']', ''), '"', ''),
                         ', ', '')),
    NEW.end_reason,
    CASE WHEN NEW.checkpoints = '[]' THEN 2
         ELSE (instr(substr(NEW.checkpoints, 3), '"') - 1) / 2 END);
END;
CREATE TRIGGER simulations_append_only_update INSTEAD OF UPDATE ON simulations BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: simulations'); END;
CREATE TRIGGER simulations_append_only_delete INSTEAD OF DELETE ON simulations BEGIN SELECT RAISE(ABORT, 'the lineage store is append-only: simulations'); END;
