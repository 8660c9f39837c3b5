#!/usr/bin/env bash
# End-to-end checks of the store commands: evolve, kill -9 at random moments and resume to a
# store identical row for row to an uninterrupted run; show, lineage, history and sql; and
# refusals that leave the store untouched. Usage: store_cli_test.sh FORAGE_BINARY
set -u
forage=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
work=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null; rm -rf "$work"' EXIT
passed=0
failed=0
fail() { echo "FAIL: $*"; failed=$((failed + 1)); }
pass() { passed=$((passed + 1)); }
cd "$work"

cat > stage.toml <<'TOML'
[experiment]
name = "kill test"
seed = 11
generations = 24
repeats = 2
[population]
size = 24
[selection]
elite = 2
roulette = 3
tournament = 1
[evaluation]
directions = 1
timer = 3.0
settle_time = 1.0
TOML

dump() { sqlite3 "$1" .dump | grep -v "^INSERT INTO executions "; }

# ---- uninterrupted reference ----
"$forage" evolve --config stage.toml --db whole.db --threads 1 > whole.out 2> whole.err && pass || fail "evolve: $(tail -3 whole.err)"
grep -q "^experiment 1 stored in whole.db" whole.out && pass || fail "evolve: no summary"
grep -q "^line of descent of organism" whole.out && pass || fail "evolve: no lineage of the best"
grep -q "generation 24/24" whole.err && pass || fail "evolve: no progress on stderr"

# ---- killed at random moments, resumed ----
kills=0
for attempt in 1 2 3 4; do
  if [ ! -s killed.db ]; then
    rm -f killed.db killed.db-wal killed.db-shm
    "$forage" evolve --config stage.toml --db killed.db --threads 1 > /dev/null 2>&1 &
  else
    "$forage" resume --db killed.db --threads 2 > /dev/null 2>&1 &
  fi
  pid=$!
  sleep "0.$((RANDOM % 9 + 1))"
  if kill -9 $pid 2>/dev/null; then kills=$((kills + 1)); fi
  wait $pid 2>/dev/null
  # A killed store holds whole generations: every stored generation has its full population.
  if [ -s killed.db ]; then
    partial=$(sqlite3 killed.db "SELECT COUNT(*) FROM (SELECT run_id, generation, COUNT(*) n FROM population GROUP BY 1, 2) WHERE n <> 24" 2>/dev/null || echo 0)
    [ "$partial" = "0" ] && pass || fail "a killed store holds a partial generation"
  fi
done
experiments=$(sqlite3 killed.db "SELECT COUNT(*) FROM experiments" 2>/dev/null || echo 0)
if [ "$experiments" != "1" ]; then
  # Killed before the experiment was recorded: nothing to resume; start again.
  rm -f killed.db killed.db-wal killed.db-shm
  "$forage" evolve --config stage.toml --db killed.db --threads 2 > /dev/null 2>&1 || fail "evolve again"
fi
"$forage" resume --db killed.db > resume.out 2>&1 && pass || fail "resume: $(tail -3 resume.out)"
echo "killed $kills time(s) before resuming"
[ "$(dump whole.db)" = "$(dump killed.db)" ] && pass || fail "resumed store differs from the uninterrupted one ($kills kills)"
"$forage" resume --db killed.db > again.out 2>&1 && grep -q "^0 run(s) resumed" again.out && pass || fail "resume of a finished store did something"

# ---- queries ----
best=$(sqlite3 whole.db "SELECT organism_id FROM evaluations WHERE run_id = 1 ORDER BY generation DESC, fitness DESC LIMIT 1")
"$forage" show "$best" --db whole.db > show.out && pass || fail "show"
grep -q "^birth" show.out && grep -q "^mutations" show.out && grep -q "^evaluations" show.out && pass || fail "show: sections"
"$forage" show "$best" --db whole.db --json | grep -q '"birth": \[{"id": ' && pass || fail "show --json"
"$forage" lineage "$best" --db whole.db > lineage.out && pass || fail "lineage"
head -1 lineage.out | grep -q "^id  *stage  *run  *generation  *operator  *mutations  *best_fitness  *foods_absorbed" && pass || fail "lineage: header"
sed -n 2p lineage.out | grep -q " random " && pass || fail "lineage: oldest first, from a random ancestor"
tail -1 lineage.out | grep -q "^$best " && pass || fail "lineage: ends at the organism"
"$forage" lineage "$best" --db whole.db --json | grep -q '"operator": "random"' && pass || fail "lineage --json"
"$forage" history --run 1 --db whole.db > history.out && [ "$(wc -l < history.out)" -eq 25 ] && pass || fail "history: 24 generations"
"$forage" history --run 2 --db whole.db --json | grep -q '"generation": 23' && pass || fail "history --json"
"$forage" sql "SELECT COUNT(*) AS runs FROM runs" --db whole.db | tail -1 | grep -q "^2" && pass || fail "sql"
"$forage" sql "SELECT run_id, generation, best FROM fitness_history WHERE generation = 0" --db whole.db --json | grep -q '"best": ' && pass || fail "sql --json"

# ---- refusals that leave the store as it was ----
before=$(sha256sum whole.db)
expect_error() {
  local name=$1 fragment=$2; shift 2
  "$@" > out 2> err
  local rc=$?
  if [ $rc -eq 0 ]; then fail "$name: exit 0"; return; fi
  grep -qF -- "$fragment" err || { fail "$name: stderr lacks '$fragment': $(head -c 300 err)"; return; }
  [ "$(sha256sum whole.db)" = "$before" ] || { fail "$name: the store changed"; return; }
  pass
}
expect_error injection-id "organism: '1 OR 1=1' is not an id" "$forage" show "1 OR 1=1" --db whole.db
expect_error negative-id "organism: '-1' is not an id" "$forage" lineage --db whole.db -- -1
expect_error id-letters "organism: '12abc' is not an id" "$forage" lineage 12abc --db whole.db
expect_error unknown-organism "no organism 999999 in whole.db" "$forage" show 999999 --db whole.db
expect_error unknown-run "no run 77 in whole.db" "$forage" history --run 77 --db whole.db
expect_error sql-delete "refused" "$forage" sql "DELETE FROM organisms" --db whole.db
expect_error sql-attach "refused" "$forage" sql "ATTACH DATABASE 'x.db' AS x" --db whole.db
expect_error sql-pragma "refused" "$forage" sql "PRAGMA writable_schema = 1" --db whole.db
expect_error sql-two "one statement only" "$forage" sql "SELECT 1; DROP TABLE runs" --db whole.db
expect_error sql-runaway "time limit" "$forage" sql "WITH RECURSIVE r(i) AS (SELECT 1 UNION ALL SELECT i + 1 FROM r) SELECT COUNT(*) FROM r" --db whole.db --time-limit 0.5
expect_error missing-store "nothing.db: no such store" "$forage" lineage 1 --db nothing.db
echo "just text" > text.db
expect_error text-store "text.db: not a forage lineage store" "$forage" lineage 1 --db text.db
sqlite3 foreign.db "CREATE TABLE t (x); PRAGMA application_id = 42;"
expect_error foreign-store "another application (application_id 42)" "$forage" evolve --db foreign.db
expect_error bad-config "stage-typo.toml:2: key 'population.sise': unknown key" sh -c "printf '[population]\nsise = 3\n' > stage-typo.toml; '$forage' evolve --config stage-typo.toml --db whole.db"
expect_error overrides "after the command-line overrides: survivors 6" "$forage" evolve --config stage.toml --db whole.db --population 4
expect_error bad-seed "--seed: '-3'" "$forage" evolve --db whole.db --seed -3

# A second writer is refused while the first runs.
"$forage" evolve --config stage.toml --db busy.db --threads 1 > /dev/null 2>&1 &
writer=$!
sleep 0.3
"$forage" resume --db busy.db > second.out 2>&1
rc=$?
kill -9 $writer 2>/dev/null; wait $writer 2>/dev/null
[ $rc -ne 0 ] && grep -q "another forage process (pid $writer) is writing this store" second.out && pass || fail "second writer: rc $rc, $(head -c 300 second.out)"

# ---- a killed experiment, another evolved into the same store, then the first resumed ----
# The second must take numbers past everything the first has reserved, so that the first's
# remaining repeats and generations still find theirs free.
"$forage" evolve --config stage.toml --db two.db --threads 1 > /dev/null 2>&1 &
first=$!
for _ in $(seq 1 300); do
  n=$("$forage" sql "SELECT count(*) FROM generations" --db two.db 2>/dev/null | tail -1)
  [ "${n:-0}" -ge 3 ] && break
  sleep 0.05
done
kill -9 $first 2>/dev/null; wait $first 2>/dev/null
"$forage" evolve --seed 4 --generations 3 --population 8 --db two.db --threads 2 > /dev/null 2>&1 && pass || fail "a second experiment beside a killed one"
"$forage" resume --db two.db --threads 2 > resume2.out 2>&1 && pass || fail "resume beside a later experiment: $(tail -2 resume2.out)"
"$forage" verify --db two.db > verify2.out 2>&1 && pass || fail "verify after resume beside a later experiment: $(tail -3 verify2.out)"
[ "$(dump whole.db | grep -c '^INSERT INTO evaluation_rows ')" = "$(sqlite3 two.db "SELECT count(*) FROM evaluations e JOIN runs r ON r.id = e.run_id WHERE r.experiment_id = 1")" ] && pass || fail "the resumed experiment has not every evaluation"

# The catalogue of stored tables, and any exported table as CSV in key order.
refused() {  # refused NAME FRAGMENT COMMAND...: a non-zero exit whose stderr holds FRAGMENT
  local name=$1 fragment=$2; shift 2
  if "$@" > out 2> err; then fail "$name: exit 0"; return; fi
  grep -qF -- "$fragment" err && pass || fail "$name: stderr lacks '$fragment': $(head -c 300 err)"
}
"$forage" tables --json > tables.json && pass || fail "tables --json"
[ "$(python3 -c 'import json,sys; print(len(json.load(open("tables.json"))))')" = "$(sqlite3 whole.db "SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name NOT LIKE 'sqlite_%'")" ] && pass || fail "tables: not one row per stored table"
"$forage" tables simulations > table.out && grep -q "end_reason  *TEXT  *no   *when not empty" table.out && grep -q "a view over simulation_rows" table.out && pass || fail "tables simulations: $(head -c 300 table.out)"
refused tables-unknown "no stored table 'nope'" "$forage" tables nope
"$forage" export table simulations --run 1 --db whole.db > sims.csv && pass || fail "export table simulations"
[ "$(($(wc -l < sims.csv) - 1))" = "$(sqlite3 whole.db "SELECT count(*) FROM simulations WHERE run_id = 1")" ] && pass || fail "export table: not every simulation of run 1"
[ "$(head -1 sims.csv | tr -d '\r')" = "run_id,generation,organism_id,sim,direction,foods,foods_absorbed,steps,w_l,w_s,w_r,w,log_w,outcome,diverged_at_step,trajectory_hash,checkpoints,end_reason" ] && pass || fail "export table: header $(head -1 sims.csv)"
"$forage" export table simulations --run 1 --db whole.db | cmp -s - sims.csv && pass || fail "export table: other bytes the second time"
refused export-scratch "unfinished_jobs is not exported" "$forage" export table unfinished_jobs --db whole.db
refused export-no-name "name the table" "$forage" export table --db whole.db
refused export-name-elsewhere "goes only with 'export table'" "$forage" export organisms simulations --db whole.db
refused export-not-a-table "'fitness_history' is not a table of the lineage store" "$forage" export table fitness_history --db whole.db
refused export-run-scope "--run applies to a table with a run_id column" "$forage" export table genomes --run 1 --db whole.db

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
