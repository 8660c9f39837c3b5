#!/usr/bin/env bash
# Does a population of clones of the built-in demo's best forager persist in the default
# world for 30 simulated minutes, against clones of a random valid walker? Five world seeds
# each; every world goes to one store, so any of them can be replayed, watched or queried.
# Usage: experiments/world/persistence.sh [FORAGE] [WORK_DIR] [SECONDS] [FOOD_ENERGY]
# (docs/results.md; FOOD_ENERGY overrides food.energy, 80 in the built-in world)
set -eu
forage=${1:-build/forage}
work=${2:-world-persistence}
seconds=${3:-1800}
food_energy=${4:-80.0}
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$work"
forage=$(cd "$(dirname "$forage")" && pwd)/$(basename "$forage")
cd "$work"

# The demo's best forager: the built-in demo, as the README's first command runs it.
[ -s demo.db ] || "$forage" evolve --db demo.db > demo.out 2>&1
best=$("$forage" sql "SELECT organism_id FROM evaluations WHERE valid = 1 ORDER BY fitness DESC, organism_id LIMIT 1" --db demo.db | tail -1)
"$forage" show "$best" --db demo.db --genome > forager.genome
# A random valid walker: the first random genome (seeds 1, 2, ...) that the evaluation accepts.
for s in $(seq 1 100); do
  "$forage" genome random --seed "$s" > walker.genome
  if "$forage" eval walker.genome --json 2>/dev/null | grep -q '"valid": true'; then break; fi
done
echo "forager: organism $best of demo.db; walker: random genome seed $s"

# The default world, seeded from each genome file.
for kind in forager walker; do
  sed -e 's/^seed = "best"/seed = ""\ngenome = "'$kind'.genome"/' \
      -e "s/^energy = [0-9.]*\$/energy = $food_energy/" "$here/default.toml" > "$kind.toml"
done
run() {  # run KIND SEED
  "$forage" world --config "$1.toml" --db "$1-$2.db" --seed "$2" --seconds "$seconds" > "$1-$2.out" 2> "$1-$2.err"
}
for seed in 1 2 3 4 5; do
  run forager "$seed" & run walker "$seed" & wait
done

printf '%-8s %4s %8s %11s %8s %8s %11s %12s\n' genome seed outcome "end (s)" alive births deaths "max alive"
for kind in forager walker; do
  for seed in 1 2 3 4 5; do
    db="$kind-$seed.db"
    sqlite3 "$db" "SELECT '$kind', $seed,
        (SELECT outcome FROM world_ends ORDER BY epoch DESC LIMIT 1),
        (SELECT MAX(step) * (SELECT dt FROM worlds) FROM world_epochs),
        (SELECT population FROM world_epochs ORDER BY epoch DESC LIMIT 1),
        (SELECT COUNT(*) FROM world_births WHERE step > 0),
        (SELECT COUNT(*) FROM world_deaths),
        (SELECT MAX(population) FROM world_census)" |
      awk -F'|' '{ printf "%-8s %4s %8s %11.0f %8s %8s %11s %12s\n", $1, $2, $3, $4, $5, $6, $7, $8 }'
  done
done
