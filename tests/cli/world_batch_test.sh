#!/usr/bin/env bash
# Many worlds at once (forage world --seeds A-B): one batch run one world at a time, on two
# threads, and (with "mpi") on 2 and 3 MPI ranks gives the same store row for row and the same
# content hash; a batch killed with -9 (also under mpirun) or stopped with SIGINT resumes to
# it; a rank that answers for another epoch is refused with nothing of it stored; each world of
# a batch lives as the single world of its seed does (only its organism ids differ); the
# batch's job-array shards merge, in any order, to the same store, and merge refuses a missing,
# doubled, unfinished or foreign shard; bad --seeds and --shard are refused, naming the value,
# with no store made.
# Usage: world_batch_test.sh FORAGE_BINARY SOURCE_DIR [mpi]
set -u
forage=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
source_dir=$(cd "$2" && pwd)
with_mpi=${3:-}
work=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null; rm -rf "$work"' EXIT
source "$source_dir/tests/harness.sh"
rows="$source_dir/tests/scale/store_rows.sh"
cd "$work" || exit 1
cp "$source_dir/tests/data/demo-forager.genome" forager.genome

cat > batch.toml <<'TOML'
[world]
name = "batch"
seed = 1
seconds = 16.0
size = 14.0
epoch = 2.0
census = 2.0
[food]
patches = 4
patch_items = 4
patch_radius = 1.0
clearance = 0.5
energy = 40.0
[energy]
basal = 1.0
motor = 0.0001
reproduce_at = 110.0
max_age = 16.0
[population]
seed = ""
genome = "forager.genome"
founders = 4
cap = 30
TOML

same() {  # same NAME A.db B.db
  bash "$rows" "$forage" "$2" >"$2.rows" 2>&1
  bash "$rows" "$forage" "$3" >"$3.rows" 2>&1
  if [ "$(wc -l <"$2.rows")" -gt 100 ] && cmp -s "$2.rows" "$3.rows"; then
    pass
  else
    fail "$1: $2 and $3 differ: $(diff "$2.rows" "$3.rows" | head -4)"
  fi
}
content() { "$forage" verify --db "$1" | sed -n 's/^content hash of the evolution .*: \([0-9a-f]\{32\}\)$/\1/p'; }
# waits until NAME.db holds at least N epochs beyond the founders', or the job ends
wait_epochs() {
  for _ in $(seq 1 600); do
    [ -s "$1" ] && [ "$(sqlite3 "$1" 'SELECT COUNT(*) FROM world_epochs WHERE epoch > 0' 2>/dev/null || echo 0)" -ge "$2" ] && return 0
    kill -0 "$3" 2>/dev/null || return 1
    sleep 0.05
  done
  return 1
}

expect batch-1 0 "world 3 (seed 3) completed after 16 s" \
  "$forage" world --config batch.toml --seeds 1-3 --db one.db --threads 1
grep -q "worlds 1-3 (seeds 1-3, on 1 world at once x 1 thread)" out && pass || fail "the batch line does not say how it runs: $(grep -m1 seeds out)"
[ "$(sqlite3 one.db 'SELECT COUNT(DISTINCT run_id) FROM world_births WHERE step > 0')" = 3 ] && pass ||
  fail "not every world of the batch gave birth: the checks below would test little"
[ "$(sqlite3 one.db 'SELECT group_concat(seed) FROM (SELECT r.seed FROM runs r JOIN worlds w ON w.run_id = r.id ORDER BY r.id)')" = "1,2,3" ] &&
  pass || fail "the batch's runs do not hold seeds 1, 2, 3 in order"
# World i's organisms from the store's next id + i x 2^32.
[ "$(sqlite3 one.db 'SELECT group_concat(m) FROM (SELECT MIN(organism_id) AS m FROM world_births GROUP BY run_id ORDER BY run_id)')" = "1,4294967297,8589934593" ] &&
  pass || fail "the worlds' founders are not numbered from their blocks: $(sqlite3 one.db 'SELECT run_id, MIN(organism_id) FROM world_births GROUP BY run_id')"
expect batch-2 0 "on 2 worlds at once x 1 thread" \
  "$forage" world --config batch.toml --seeds 1-3 --db two.db --threads 2
same threads-2 one.db two.db
h=$(content one.db)
[ -n "$h" ] && [ "$(content two.db)" = "$h" ] && pass || fail "content hashes differ: $h $(content two.db)"
expect verify 0 "verified: no problem found" "$forage" verify --db one.db
expect replay 0 "identical" "$forage" replay world --run 2 --epoch 3 --db one.db
expect history 0 "population" "$forage" history --world --run 3 --db one.db

# A world of a batch lives as the single world of its seed: the same census, step for step.
"$forage" world --config batch.toml --seed 2 --db single.db >/dev/null 2>&1 || fail "single world of seed 2"
census="SELECT step, seconds, population, energy, births, deaths, absorptions, items FROM world_census"
[ "$(sqlite3 one.db "$census WHERE run_id = 2 ORDER BY step")" = "$(sqlite3 single.db "$census ORDER BY step")" ] &&
  pass || fail "world 2 of the batch lives otherwise than the single world of seed 2"
[ "$(sqlite3 single.db 'SELECT MIN(organism_id) FROM world_births')" = 1 ] && pass || fail "a single world no longer numbers from the store's next id"

# ---- kill -9 in the middle, resumed on more threads: the uninterrupted store ----
"$forage" world --config batch.toml --seeds 1-3 --db killed.db --threads 2 >/dev/null 2>&1 &
pid=$!
wait_epochs killed.db 4 $pid
kill -9 $pid 2>/dev/null && pass || fail "the batch ended before it could be killed"
wait $pid 2>/dev/null
left=$(sqlite3 killed.db "SELECT COUNT(*) FROM world_epochs WHERE epoch > 0")
[ "$left" -lt 24 ] && pass || fail "the batch had finished ($left epochs) before the kill"
expect resume-killed 0 "" "$forage" resume --db killed.db --threads 3
same killed one.db killed.db

# ---- SIGINT: stopped between epochs, says how to go on, resumes to the same store ----
"$forage" world --config batch.toml --seeds 1-3 --db stopped.db --threads 1 >stop.out 2>&1 &
pid=$!
wait_epochs stopped.db 2 $pid
kill -INT $pid
wait $pid
rc=$?
[ $rc -ne 0 ] && grep -q "forage resume --db stopped.db" stop.out && pass || fail "SIGINT: exit $rc, $(tail -2 stop.out)"
expect resume-stopped 0 "" "$forage" resume --db stopped.db
same stopped one.db stopped.db

# ---- job-array shards of the batch, merged in any order: the same store ----
for k in 0 1; do
  "$forage" world --config batch.toml --seeds 1-3 --shard "$k/2" --db "shard-$k.db" --threads 1 >"shard-$k.out" 2>&1 ||
    fail "shard $k/2: $(tail -2 "shard-$k.out")"
done
grep -q "worlds 1, 3 (seeds 1-3, shard 0/2" shard-0.out && pass || fail "shard 0/2 does not run worlds 1 and 3: $(grep -m1 seeds shard-0.out)"
[ "$(sqlite3 shard-1.db 'SELECT group_concat(id) FROM runs')" = 2 ] && pass || fail "shard 1/2 holds runs $(sqlite3 shard-1.db 'SELECT group_concat(id) FROM runs')"
expect merge 0 "merged 2 shard(s) of the world batch from experiment 1 into merged.db: 3 world(s)" \
  "$forage" merge --db merged.db shard-1.db shard-0.db
same merged one.db merged.db
[ "$(content merged.db)" = "$h" ] && pass || fail "merged: content hash $(content merged.db), not $h"
merge_bad() {  # merge_bad NAME FRAGMENT SHARD...
  local name=$1 fragment=$2
  shift 2
  expect "$name" 1 "$fragment" "$forage" merge --db m2.db "$@"
  [ ! -e m2.db ] && pass || { fail "$name left m2.db behind"; rm -f m2.db; }
}
merge_bad merge-missing "merge: shard 0/2 is missing" shard-1.db
merge_bad merge-twice "shard-1.db: is given twice (also as shard-1.db)" shard-0.db shard-1.db "$work/shard-1.db"
merge_bad merge-not-shard "one.db: is not a shard of a world batch" shard-0.db one.db
merge_bad merge-evolution "one.db: is not a shard" one.db shard-0.db
"$forage" world --config batch.toml --seeds 1-3 --shard 1/2 --seconds 8 --db other-1.db --threads 1 >/dev/null 2>&1 || fail "shard of another length"
merge_bad merge-other-setup "other-1.db: its worlds are set up otherwise than shard-0.db's" shard-0.db other-1.db
expect merge-into-full 1 "but the batch's first world is numbered 1, 1 and 1 (merge into the store the shards were made from" \
  "$forage" merge --db one.db shard-0.db shard-1.db
# Shards of a store that held an evolution: merged into a copy of that store, not another's.
"$forage" evolve --population 8 --generations 2 --repeats 1 --seed 1 --db origin.db --threads 1 >/dev/null 2>&1 || fail "origin evolution"
"$forage" evolve --population 8 --generations 2 --repeats 1 --seed 2 --db stranger.db --threads 1 >/dev/null 2>&1 || fail "stranger evolution"
for k in 0 1; do
  cp origin.db "after-$k.db"
  "$forage" world --config batch.toml --seeds 1-3 --shard "$k/2" --db "after-$k.db" --threads 1 >/dev/null 2>&1 || fail "shard $k/2 after an evolution"
done
cp origin.db joined.db
expect merge-after-evolution 0 "merged 2 shard(s) of the world batch from experiment 2 into joined.db: 3 world(s)" \
  "$forage" merge --db joined.db after-0.db after-1.db
expect merge-after-verify 0 "verified: no problem found" "$forage" verify --db joined.db
cp stranger.db stranger-copy.db
expect merge-foreign-origin 1 "after-0.db: experiment 1 before the batch differs from stranger-copy.db's" \
  "$forage" merge --db stranger-copy.db after-0.db after-1.db
cmp -s stranger.db stranger-copy.db && pass || fail "a refused merge changed the store it was to go into"

# A shard stopped part way: refused until resumed, which runs its own worlds only.
"$forage" world --config batch.toml --seeds 1-3 --shard 0/2 --db part-0.db --threads 1 >/dev/null 2>&1 &
pid=$!
wait_epochs part-0.db 2 $pid
kill -INT $pid
wait $pid
merge_bad merge-unfinished "part-0.db: shard 0/2 is unfinished (world 1 has reached epoch" part-0.db shard-1.db
expect resume-shard 0 "" "$forage" resume --db part-0.db
[ "$(sqlite3 part-0.db 'SELECT group_concat(run_id) FROM worlds')" = "1,3" ] && pass || fail "the resumed shard holds worlds $(sqlite3 part-0.db 'SELECT group_concat(run_id) FROM worlds')"
expect merge-resumed 0 "merged 2 shard(s)" "$forage" merge --db m3.db shard-1.db part-0.db
same merged-resumed one.db m3.db

# ---- bad --seeds: refused before any store is made ----
bad() {  # bad NAME FRAGMENT ARGS...
  local name=$1 fragment=$2
  shift 2
  expect "$name" 1 "$fragment" "$forage" world --config batch.toml --db bad.db "$@"
  [ ! -e bad.db ] && pass || { fail "$name left bad.db behind"; rm -f bad.db; }
}
not_range="' is not A-B with A <= B, at most 1000 seeds (e.g. 1-5)"
bad seeds-reversed "--seeds: '5-3$not_range" --seeds 5-3
bad seeds-word "--seeds: 'x$not_range" --seeds x
bad seeds-empty "--seeds: an empty value" --seeds ''
bad seeds-negative "--seeds: '-3$not_range" --seeds=-3
bad seeds-three "--seeds: '1-2-3$not_range" --seeds 1-2-3
bad seeds-open "--seeds: '4-$not_range" --seeds 4-
bad seeds-huge "--seeds: '1-18446744073709551616$not_range" --seeds 1-18446744073709551616
bad seeds-many "--seeds: '1-1001$not_range" --seeds 1-1001
bad seeds-and-seed "--seed 4 and --seeds 1-2: give one" --seed 4 --seeds 1-2
bad shard-no-seeds "--shard 0/2: a shard runs some worlds of a batch; give --seeds A-B" --shard 0/2
bad shard-too-many "--shard 0/4: a batch of 3 world(s) has at most that many shards" --seeds 1-3 --shard 0/4
bad shard-index "--shard: '2/2' is not I/N with 0 <= I < N" --seeds 1-3 --shard 2/2
bad seeds-control "--seeds: '1-2\x1b[31m$not_range" --seeds $'1-2\e[31m'

if [ "$with_mpi" = mpi ]; then
  # OpenMPI refuses root unless told twice; CI runs as root. Oversubscribe: 3 ranks on 2 cores.
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  export OMPI_MCA_rmaps_base_oversubscribe=1 OMPI_MCA_mpi_yield_when_idle=1
  mpirun=(mpirun --oversubscribe)
  expect ranks-2 0 "on 2 ranks x 1 world at once" \
    "${mpirun[@]}" -np 2 "$forage" world --config batch.toml --seeds 1-3 --db ranks2.db --threads 1
  same ranks-2 one.db ranks2.db
  expect ranks-3 0 "world 3 (seed 3) completed" \
    "${mpirun[@]}" -np 3 "$forage" world --config batch.toml --seeds 1-3 --db ranks3.db --threads 1
  same ranks-3 one.db ranks3.db
  [ "$(content ranks3.db)" = "$h" ] && pass || fail "3 ranks: content hash $(content ranks3.db), not $h"

  # One world (no batch) on 2 ranks: the single-process store of that world.
  expect ranks-single 0 "world 1 completed after 16 s" \
    "${mpirun[@]}" -np 2 "$forage" world --config batch.toml --seed 2 --db ranks-single.db --threads 2
  same ranks-single single.db ranks-single.db

  # kill -9 of mpirun mid-batch, resumed on 2 ranks.
  "${mpirun[@]}" -np 2 "$forage" world --config batch.toml --seeds 1-3 --db mkilled.db --threads 1 >/dev/null 2>&1 &
  pid=$!
  wait_epochs mkilled.db 4 $pid
  kill -9 $pid 2>/dev/null && pass || fail "the MPI batch ended before it could be killed"
  wait $pid 2>/dev/null
  sleep 1  # the orphaned ranks notice their launcher is gone
  expect ranks-resume 0 "" "${mpirun[@]}" -np 2 "$forage" resume --db mkilled.db --threads 1
  same ranks-killed one.db mkilled.db

  # A rank that answers for another epoch's job: refused, nothing of it stored.
  expect wrong-epoch 1 "returned a world epoch for job hash" \
    env FORAGE_FAULT_WRONG_GENOME=1 "${mpirun[@]}" -np 2 "$forage" world --config batch.toml --seeds 1-3 --db wrong.db --threads 1
  grep -q "refused, nothing of it is stored" out && pass || fail "wrong epoch: $(tail -2 out)"
  expect wrong-verify 0 "verified: no problem found" "$forage" verify --db wrong.db
  expect wrong-resume 0 "" "$forage" resume --db wrong.db
  same wrong one.db wrong.db
fi

finish
