#!/usr/bin/env bash
# Evidence of conditional movement (docs/results.md): runs the demo's first foraging stage
# (experiments/demo/stage1.toml, here 10 repeats), then evaluates each repeat's final best on
# the 4 primary directions (10 s, one food, a seed none evolved on) twice: intact, and with its
# food sensors knocked out (the food-blind control). In each direction it counts an approach
# when the organism ends at least 1 m closer to the food. A repeat shows conditional movement
# when, intact, it approaches the food in two opposite directions (0 and 180 degrees, or 90 and
# 270) and approaches in more directions than its food-blind control: walking one way, even
# diagonally past two foods, does not pass; heading for the food does.
# Usage: scripts/results-conditional.sh [STORE]   (a few minutes on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
forage=${FORAGE:-build/forage}
# FORAGE_DESCRIPTION=FILE evolves genomes of that description (for example
# descriptions/ctrnn-walker.desc, the CTRNN brain) under the same protocol, seeds and budget.
db=${1:-results-conditional.db}
rm -f "$db" "$db-wal" "$db-shm"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
config=experiments/demo/stage1.toml
if [ -n "${FORAGE_DESCRIPTION:-}" ]; then
  sed "s#^\[experiment\]\$#[experiment]\ndescription = \"$FORAGE_DESCRIPTION\"#" "$config" > "$tmp/config.toml"
  config=$tmp/config.toml
fi
$forage evolve --config "$config" --repeats 10 --db "$db" > /dev/null 2>&1
# The directions (0..3) in which the genome ends >= 1 m closer, as a string like "0 2".
approaches() {
  $forage eval "$tmp/g" --directions 4 --foods 1 --timer 10 --seed 99 --json "$@" \
    | grep -o '"first_food_start_distance": [0-9.e+-]*, "first_food_end_distance": [0-9.e+-]*' \
    | awk '{gsub(",", ""); if ($2 - $4 >= 1.0) printf "%d ", NR - 1}'
}
conditional=0
runs=$($forage sql "SELECT id FROM runs ORDER BY id" --db "$db" | tail -n +2)
printf 'run  organism  intact_directions  food_blind_directions  conditional\n'
for run in $runs; do
  last=$($forage sql "SELECT MAX(generation) FROM evaluations WHERE run_id = $run" --db "$db" | tail -1)
  id=$($forage sql "SELECT organism_id FROM evaluations WHERE run_id = $run AND generation = $last ORDER BY fitness DESC, organism_id LIMIT 1" --db "$db" | tail -1)
  $forage show "$id" --genome --db "$db" > "$tmp/g"
  intact=$(approaches)
  blind=$(approaches --no-food-sensors)
  opposite=no
  for pair in "0 2" "1 3"; do
    set -- $pair
    case " $intact" in *" $1 "*) case " $intact" in *" $2 "*) opposite=yes ;; esac ;; esac
  done
  verdict=no
  if [ "$opposite" = yes ] && [ "$(echo $intact | wc -w)" -gt "$(echo $blind | wc -w)" ]; then
    verdict=yes
    conditional=$((conditional + 1))
  fi
  echo "$run  $id  [${intact% }]  [${blind% }]  $verdict"
done
echo "repeats whose final best heads for food in opposite directions, beyond its food-blind control: $conditional of $(echo "$runs" | wc -w)"
