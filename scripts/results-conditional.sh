#!/usr/bin/env bash
# Evidence of conditional movement (docs/results.md): runs the demo's first foraging stage
# (experiments/demo/stage1.toml, here 10 repeats), then evaluates each repeat's final best on
# the 4 primary directions and counts the directions in which it gets at least 1 m closer to
# the food. A repeat shows conditional movement when that happens in 2 or more directions: its
# trajectory then depends on where the food is.
# Usage: scripts/results-conditional.sh [STORE]   (a few minutes on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
forage=build/forage
db=${1:-results-conditional.db}
rm -f "$db" "$db-wal" "$db-shm"
$forage evolve --config experiments/demo/stage1.toml --repeats 10 --db "$db" > /dev/null 2>&1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
conditional=0
runs=$($forage sql "SELECT id FROM runs ORDER BY id" --db "$db" | tail -n +2)
printf 'run  organism  closer_by_1m_in_directions\n'
for run in $runs; do
  last=$($forage sql "SELECT MAX(generation) FROM evaluations WHERE run_id = $run" --db "$db" | tail -1)
  id=$($forage sql "SELECT organism_id FROM evaluations WHERE run_id = $run AND generation = $last ORDER BY fitness DESC, organism_id LIMIT 1" --db "$db" | tail -1)
  $forage show "$id" --genome --db "$db" > "$tmp/g"
  n=$($forage eval "$tmp/g" --directions 4 --foods 1 --timer 10 --seed 99 --json \
      | grep -o '"first_food_start_distance": [0-9.e+-]*, "first_food_end_distance": [0-9.e+-]*' \
      | awk '{gsub(",", ""); if ($2 - $4 >= 1.0) n++} END {print n + 0}')
  echo "$run  $id  $n"
  [ "$n" -ge 2 ] && conditional=$((conditional + 1))
done
echo "repeats whose final best approaches the food in 2 or more of 4 directions: $conditional of $(echo "$runs" | wc -w)"
