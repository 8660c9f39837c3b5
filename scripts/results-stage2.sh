#!/usr/bin/env bash
# Toward sequences (docs/results.md): the paper's stage 2 seeded with a stage-1 steerer. Evolves
# the paper's stage 1 for seed 3069's repeat 1 (25 generations: organism 7925, the first steerer
# found) and then examples/foragers/stage2-from-7925.toml into one store (a store given that
# exists is measured as it is), then for
# each stage-2 run's final best, its seed organism and their food-blind twins:
#  - sequences in evolution: simulations of the final generation that absorbed 1, 2 and 3 foods;
#  - the steering assay (seeds 1-5, 8 directions, decoy control);
#  - the foraging profile, 100 trials of up to 10 random foods with 60 s each (the k-th food's
#    success rate; the paper's 7420 reaches the first 99 % of the time, 7513 91 %), intact and
#    with the food sensors on a decoy.
# Usage: scripts/results-stage2.sh [STORE]   (default results-stage2.db; about 40 CPU-minutes of
# evolution for 4 repeats, each repeat 10,000 evaluations)
set -euo pipefail
cd "$(dirname "$0")/.."
forage=${FORAGE:-build/forage}
db=${1:-results-stage2.db}
threads=${THREADS:-0}
# A store that exists is analysed as it is (one stopped at a budget too: `forage resume` ends it).
if [ ! -e "$db" ]; then
  $forage evolve --config experiments/paper/stage1-3069.toml --repeats 20 --shard 1/20 \
    --generations 25 --db "$db" --threads "$threads" > /dev/null 2>&1
  $forage evolve --config examples/foragers/stage2-from-7925.toml --db "$db" --threads "$threads" > /dev/null 2>&1
fi
sql() { $forage sql "$1" --db "$db" --csv | tail -n +2 | tr -d '\r'; }
experiment=$(sql "SELECT MAX(id) FROM experiments")
seed=$(sql "SELECT seed_organism FROM runs WHERE experiment_id = $experiment LIMIT 1")
echo "store $db: $(sql "SELECT COUNT(*) FROM runs") runs, $(sql "SELECT COUNT(*) FROM evaluations") evaluations"
$forage verify --db "$db" | grep '^content hash\|^verified\|problem'
assay_row() {
  $forage assay "$1" --db "$db" --threads "$threads" --json 2>/dev/null | python3 -c '
import json, sys
d = json.load(sys.stdin)
print("%-5s %d/%d %+6.2f %+6.2f %.2g" % ("yes" if d["steers"] else "no", d["directions_approached"],
      d["directions"], d["mean_intact"], d["mean_ablated"], d["p_value"]))'
}
# The success rates of foods 1, 2, 3 and 10 of a profile.
profile_row() {
  $forage profile "$1" --db "$db" --trials 100 --foods 10 --threads "$threads" --json "${@:2}" 2>/dev/null | python3 -c '
import json, sys
d = json.load(sys.stdin)
r = {x["k"]: x["success"] for x in d}
print("  ".join("%3.0f %%" % (100 * r.get(k, 0)) for k in (1, 2, 3, 10)))'
}
printf '%-5s %-9s %-16s %-28s %-22s %s\n' run organism "final gen 1/2/3" "steers dirs intact decoy p" "profile k=1 2 3 10" "food-blind k=1 2 3 10"
printf '%-5s %-9s %-16s %-28s %-22s %s\n' seed "$seed" - "$(assay_row "$seed")" "$(profile_row "$seed")" "$(profile_row "$seed" --ablation decoy)"
# Finished runs only (a store stopped at a budget holds unfinished ones: forage resume ends them).
for run in $(sql "SELECT r.id FROM runs r WHERE r.experiment_id = $experiment AND (SELECT MAX(generation) FROM evaluations WHERE run_id = r.id) = r.generations - 1 ORDER BY r.id"); do
  last=$(sql "SELECT MAX(generation) FROM evaluations WHERE run_id = $run")
  best=$(sql "SELECT organism_id FROM evaluations WHERE run_id = $run AND generation = $last AND valid = 1 ORDER BY fitness DESC, organism_id LIMIT 1")
  foods=$(sql "SELECT SUM(foods_absorbed >= 1) || '/' || SUM(foods_absorbed >= 2) || '/' || SUM(foods_absorbed >= 3) FROM simulations WHERE run_id = $run AND generation = $last")
  printf '%-5s %-9s %-16s %-28s %-22s %s\n' "$run" "$best" "$foods (g$last)" "$(assay_row "$best")" "$(profile_row "$best")" "$(profile_row "$best" --ablation decoy)"
done
