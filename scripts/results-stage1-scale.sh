#!/usr/bin/env bash
# The paper's stage 1 at the paper's scale (docs/results.md): 20 repeats of 200 organisms for 40
# generations of experiments/paper/stage1-3069.toml, run as shards (one process per core, as a
# job array would) and merged, or in the store given if it exists. Then:
#  - steering: `forage assay` (seeds 1-5, 8 directions, decoy control) on each repeat's best of
#    generation 24 (what the quickstart's 25 generations end on) and of generation 39 (the last);
#  - locomotion, dated by a criterion random genomes do not pass: the mean displacement of the
#    root over the four simulations of an evaluation (its stored protocol and seed, `forage eval
#    --organism`), against the largest of the generation-0 organisms of two repeats (400 random
#    valid genomes); a repeat moves from the first generation whose best exceeds it;
#  - the store's size, evaluations, rejected draws and content hash.
# Usage: scripts/results-stage1-scale.sh [STORE] [SHARDS]   (defaults results-stage1.db, nproc)
#   About 1.1 CPU-hours of evolution at 20 evaluations per second per core.
set -euo pipefail
cd "$(dirname "$0")/.."
forage=${FORAGE:-build/forage}
db=${1:-results-stage1.db}
shards=${2:-$(nproc)}
config=experiments/paper/stage1-3069.toml
if [ ! -e "$db" ]; then
  pids=()
  for ((i = 0; i < shards; ++i)); do
    $forage evolve --config "$config" --repeats 20 --generations 40 --shard "$i/$shards" \
      --db "$db.shard$i" --threads 1 > "$db.shard$i.log" 2>&1 &
    pids+=($!)
  done
  for pid in "${pids[@]}"; do wait "$pid"; done
  shard_files=()
  for ((i = 0; i < shards; ++i)); do shard_files+=("$db.shard$i"); done
  $forage merge --db "$db" "${shard_files[@]}"
fi
sql() { $forage sql "$1" --db "$db" --csv | tail -n +2 | tr -d '\r'; }
best_of() { sql "SELECT organism_id FROM evaluations WHERE run_id = $1 AND generation = $2 AND valid = 1 ORDER BY fitness DESC, organism_id LIMIT 1"; }
# Mean root displacement (m) over the simulations of an organism's evaluation in generation G.
displacement() {
  $forage eval --organism "$1" --generation "$2" --db "$db" --json 2>/dev/null |
    python3 -c 'import json, sys; s = json.load(sys.stdin)["simulations"]; print("%.4f" % (sum(x["displacement"] for x in s) / len(s)))'
}
assay_row() {
  $forage assay "$1" --db "$db" --threads 0 --json 2>/dev/null | python3 -c '
import json, sys
d = json.load(sys.stdin)
print("%-5s %d/%d %+6.2f %+6.2f %.2g" % ("yes" if d["steers"] else "no", d["directions_approached"],
      d["directions"], d["mean_intact"], d["mean_ablated"], d["p_value"]))'
}

echo "store $db: $(sql "SELECT COUNT(*) FROM runs") runs, $(sql "SELECT COUNT(*) FROM organisms") organisms, $(sql "SELECT COUNT(*) FROM evaluations") evaluations, $(sql "SELECT COUNT(*) FROM rejected_draws") rejected draws, $(du -m "$db" | cut -f1) MB"
$forage verify --db "$db" | grep '^content hash\|^verified\|problem'

# The random baseline: every generation-0 organism of the first two runs.
random_moves=()
for run in $(sql "SELECT id FROM runs ORDER BY id LIMIT 2"); do
  for id in $(sql "SELECT organism_id FROM evaluations WHERE run_id = $run AND generation = 0 AND valid = 1 ORDER BY organism_id"); do
    random_moves+=("$(displacement "$id" 0)")
  done
done
baseline=$(printf '%s\n' "${random_moves[@]}" | sort -g | tail -1)
echo "random valid genomes (generation 0 of runs 1-2, ${#random_moves[@]} of them): mean displacement $(printf '%s\n' "${random_moves[@]}" | python3 -c '
import sys
v = sorted(float(x) for x in sys.stdin)
q = lambda p: v[min(len(v) - 1, int(p * len(v)))]
print("median %.2f m, 90th percentile %.2f m, 99th %.2f m, largest %.2f m" % (q(0.5), q(0.9), q(0.99), v[-1]))')"
echo "locomotion criterion: mean displacement above $baseline m, the largest of them"

printf '%-4s %-24s %-9s %-32s %-9s %s\n' run "moves from generation" "best g24" "steers dirs intact decoy p" "best g39" "steers dirs intact decoy p"
steer24=0
steer39=0
total=0
for run in $(sql "SELECT id FROM runs ORDER BY id"); do
  dated=never
  for g in $(seq 0 39); do
    id=$(best_of "$run" "$g")
    if python3 -c "import sys; sys.exit(0 if $(displacement "$id" "$g") > $baseline else 1)"; then
      dated=$g
      break
    fi
  done
  b24=$(best_of "$run" 24)
  b39=$(best_of "$run" 39)
  r24=$(assay_row "$b24")
  r39=$(assay_row "$b39")
  printf '%-4s %-24s %-9s %-32s %-9s %s\n' "$run" "$dated" "$b24" "$r24" "$b39" "$r39"
  total=$((total + 1))
  [[ $r24 == yes* ]] && steer24=$((steer24 + 1))
  [[ $r39 == yes* ]] && steer39=$((steer39 + 1))
done
echo "bests that steer: $steer24 of $total at generation 24, $steer39 of $total at generation 39"
