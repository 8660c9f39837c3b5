#!/usr/bin/env bash
# Query latency on a store of a million organisms: builds one (a real store made by forage,
# then a million synthetic births in 5000 generations of 200, each organism the child of the
# one 200 before it, each with an evaluation), then times `forage lineage` of the newest
# organism (a line of descent 5000 deep) and `forage history` of the run, against
# `forage sql "SELECT 1"` on the same store as the baseline (process start + open).
# Usage: bench/store_queries.sh [FORAGE_BINARY]   (takes about a minute)
set -euo pipefail
forage=$(realpath "${1:-build/forage}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
printf '[experiment]\ngenerations = 1\n[population]\nsize = 2\n[selection]\nelite = 1\nroulette = 0\n[evaluation]\ndirections = 1\ntimer = 0.1\nsettle_time = 0\n' > tiny.toml
"$forage" evolve --config tiny.toml --db big.db > /dev/null 2>&1
hash=$(sqlite3 big.db "SELECT hash FROM genomes LIMIT 1")
start=$(date +%s.%N)
sqlite3 big.db <<SQL
PRAGMA journal_mode = WAL;
BEGIN;
INSERT INTO runs (experiment_id, repeat, seed, generations) VALUES (1, 1, 1, 5000);
WITH RECURSIVE n(i) AS (SELECT 0 UNION ALL SELECT i + 1 FROM n WHERE i < 999999)
INSERT INTO organisms (id, run_id, birth_generation, birth_slot, genome_hash, operator, parent1, parent2,
                       rng_seed, rng_purpose, rng_run, rng_generation, rng_slot)
SELECT 1000 + i, 2, i / 200, i % 200, '$hash', CASE WHEN i < 200 THEN 'random' ELSE 'clone' END,
       CASE WHEN i < 200 THEN NULL ELSE 1000 + i - 200 END, NULL, 1, 5, 1, i / 200, i % 200 FROM n;
WITH RECURSIVE g(i) AS (SELECT 0 UNION ALL SELECT i + 1 FROM g WHERE i < 4999)
INSERT INTO generations (run_id, generation, food_seed, food_offsets) SELECT 2, i, i, '[]' FROM g;
INSERT INTO evaluations (run_id, generation, organism_id, food_seed, valid, invalid_reason, fitness, fitness_bits,
                         foods_absorbed, trajectory_hash, engine_version)
SELECT 2, birth_generation, id, 0, 1, NULL, (id % 997) * 0.5, 0, id % 4, '0', 1 FROM organisms WHERE run_id = 2;
COMMIT;
SQL
build=$(echo "$(date +%s.%N) - $start" | bc)
echo "built a store of $(sqlite3 big.db 'SELECT COUNT(*) FROM organisms') organisms in ${build} s ($(du -h big.db | cut -f1))"

time_of() {  # median wall time of 5 runs, in ms
  local times=()
  for _ in 1 2 3 4 5; do
    local t0 t1
    t0=$(date +%s%N)
    "$@" > /dev/null
    t1=$(date +%s%N)
    times+=($(( (t1 - t0) / 1000000 )))
  done
  printf '%s\n' "${times[@]}" | sort -n | sed -n 3p
}
newest=$(sqlite3 big.db "SELECT MAX(id) FROM organisms")
baseline=$(time_of "$forage" sql "SELECT 1" --db big.db)
lineage=$(time_of "$forage" lineage "$newest" --db big.db)
history=$(time_of "$forage" history --run 2 --db big.db)
echo "baseline (forage sql 'SELECT 1'): ${baseline} ms"
echo "forage lineage $newest (5000 ancestors): ${lineage} ms"
echo "forage history --run 2 (5000 generations x 200): ${history} ms"
