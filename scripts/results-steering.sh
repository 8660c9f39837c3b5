#!/usr/bin/env bash
# Does evolution produce organisms that steer toward food? (docs/results.md) Evolves a stage
# config into a store (or finishes the store given, if it exists), then runs the steering assay
# (docs/foraging.md) on each repeat's final best: one food in each of 8 directions over seeds
# 1-5 (none of them a generation's food seed), intact and with the food sensors on a decoy,
# `steers` when a paired sign-flip test gives p < 0.01 and the organism approaches the food in
# at least 6 of the 8 directions. The same assay then runs on three controls, none of which may
# pass: a food-blind walker (tests/data/reference-walker.genome, whose brain never reads its food
# sensors), a sessile body (two blocks whose motors are driven with weight 0), and random walkers
# (the first valid genomes of `forage genome random`). For every repeat that steers, the two other
# ablations are shown too.
# Usage: scripts/results-steering.sh [CONFIG] [REPEATS] [GENERATIONS] [STORE]
#   defaults: experiments/demo/stage1.toml, 10 repeats, the config's generations,
#   results-steering.db. Environment: FORAGE (the binary), THREADS (0: every core),
#   FORAGE_DESCRIPTION=FILE to evolve genomes of that description (descriptions/ctrnn-walker.desc:
#   the CTRNN brain) under the same protocol, seeds and budget.
set -euo pipefail
cd "$(dirname "$0")/.."
forage=${FORAGE:-build/forage}
config=${1:-experiments/demo/stage1.toml}
repeats=${2:-10}
generations=${3:-}
db=${4:-results-steering.db}
threads=${THREADS:-0}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
if [ -n "${FORAGE_DESCRIPTION:-}" ]; then
  sed "s#^\[experiment\]\$#[experiment]\ndescription = \"$FORAGE_DESCRIPTION\"#" "$config" > "$tmp/config.toml"
  config=$tmp/config.toml
fi
if [ -e "$db" ]; then
  $forage resume --db "$db" --threads "$threads" > /dev/null 2>&1
else
  args=(--config "$config" --repeats "$repeats" --db "$db" --threads "$threads")
  [ -n "$generations" ] && args+=(--generations "$generations")
  $forage evolve "${args[@]}" > /dev/null 2>&1
fi
sql() { $forage sql "$1" --db "$db" --csv | tail -n +2 | tr -d '\r'; }
# One assay as a table row: verdict, directions approached, mean approach intact / ablated, p.
row() {
  python3 -c '
import json, sys
d = json.load(sys.stdin)
print("%-5s  %d/%d  %+6.2f m  %+6.2f m  %.2g" % ("yes" if d["steers"] else "no",
      d["directions_approached"], d["directions"], d["mean_intact"], d["mean_ablated"],
      d["p_value"]))'
}
echo "store $db: $(sql "SELECT COUNT(*) FROM runs") run(s), $(sql "SELECT COUNT(*) FROM organisms") organisms, $(sql "SELECT COUNT(*) FROM rejected_draws") rejected draws"
printf '%-4s %-9s %-6s %-6s %-10s %-10s %s\n' run organism steers dirs intact ablated p
steerers=()
steered=0
total=0
for run in $(sql "SELECT id FROM runs ORDER BY id"); do
  id=$(sql "SELECT organism_id FROM evaluations WHERE run_id = $run AND generation = (SELECT MAX(generation) FROM evaluations WHERE run_id = $run) ORDER BY fitness DESC, organism_id LIMIT 1")
  json=$($forage assay "$id" --db "$db" --threads "$threads" --json 2>/dev/null)
  printf '%-4s %-9s %s\n' "$run" "$id" "$(echo "$json" | row)"
  total=$((total + 1))
  if echo "$json" | grep -q '"steers": true'; then
    steered=$((steered + 1))
    steerers+=("$id")
  fi
done
echo "final bests that steer: $steered of $total"
for id in "${steerers[@]}"; do
  for ablation in zero frozen; do
    printf 'organism %s, ablation %-6s  %s\n' "$id" "$ablation" \
      "$($forage assay "$id" --db "$db" --threads "$threads" --ablation "$ablation" --json 2>/dev/null | row)"
  done
done
echo "controls (the same assay; none may steer):"
printf 'food-blind walker   %s\n' "$($forage assay tests/data/reference-walker.genome --threads "$threads" --json 2>/dev/null | row)"
sed -e 's/ weight -2$/ weight 0/' -e 's/ weight 0.125$/ weight 0/' -e 's/^\(  effector 0 kind neuron scope self branch 0 index 0\) weight 1$/\1 weight 0/' > "$tmp/sessile.genome" <<'EOF'
forage-genome 1
node 0 size 1 0.5 0.5 joint hinge dof0 -0.5 0.5 dof1 -0.5 0.5 recursion 1
  connection 0 to 1 face px u 0 v 0 orientation 0 scale 1 reflect no terminal no
  neuron 0 type Wave period 1.5 phase 0.25
    input 0 kind sensor scope global branch 0 index 1 weight 0.5
  effector 0 kind neuron scope self branch 0 index 0 weight 1
  effector 1 kind constant scope self branch 0 index 0 weight 0
node 1 size 1 0.5 0.5 joint hinge dof0 -1 1 dof1 -0.25 0.25 recursion 1
  effector 0 kind neuron scope parent branch 0 index 0 weight -2
  effector 1 kind sensor scope self branch 0 index 0 weight 0.125
global
EOF
printf 'sessile body        %s\n' "$($forage assay "$tmp/sessile.genome" --threads "$threads" --json 2>/dev/null | row)"
found=0
for seed in $(seq 1 200); do
  $forage genome random --seed "$seed" > "$tmp/random.genome" 2>/dev/null
  if $forage eval "$tmp/random.genome" --directions 1 --timer 0.1 --json 2>/dev/null | grep -q '"valid": true'; then
    printf 'random walker %-5s %s\n' "$seed" "$($forage assay "$tmp/random.genome" --threads "$threads" --json 2>/dev/null | row)"
    found=$((found + 1))
    [ "$found" -ge 5 ] && break
  fi
done
