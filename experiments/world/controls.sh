#!/usr/bin/env bash
# Does foraging decide who persists in the built-in world? Ten clones of a steerer against
# three controls, each in worlds of its own over ten world seeds (none of them seen in
# evolution): the steerer's food-blind twin (the same body and brain, food sensors on a
# decoy: population.control = "food-blind"), its sessile twin (the same body, motors held
# still for life: "sessile"), and a random walker (a valid random genome whose brain never
# reads its food sensors). One store per world, to replay, watch or query.
# Usage: experiments/world/controls.sh [FORAGE] [WORK_DIR] [SECONDS] [GENOME] [SEEDS] [CONFIG]
# (docs/results.md, "Open worlds"; GENOME defaults to the quickstart's steerer, CONFIG to the
# built-in world, experiments/world/default.toml; any world config whose population is seeded
# with `seed = "best"` works)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
forage=${1:-build/forage}
work=${2:-world-controls}
seconds=${3:-600}
genome=${4:-$here/../../examples/foragers/stage1-forager-56545.genome}
seeds=${5:-"1 2 3 4 5 6 7 8 9 10"}
world=$(cd "$(dirname "${6:-$here/default.toml}")" && pwd)/$(basename "${6:-$here/default.toml}")
forage=$(cd "$(dirname "$forage")" && pwd)/$(basename "$forage")
mkdir -p "$work"
cp "$genome" "$work/steerer.genome"
cp "$here/../../tests/data/reference-walker.genome" "$work/walker.genome"
cd "$work"

# The built-in world, seeded from a genome file, under each control.
config() {  # config NAME GENOME CONTROL
  sed -e 's/^seed = "best"/seed = ""\ngenome = "'"$2"'"\ncontrol = "'"$3"'"/' \
    "$world" > "$1.toml"
}
config steerer steerer.genome none
config food-blind steerer.genome food-blind
config sessile steerer.genome sessile
config walker walker.genome none
kinds="steerer food-blind sessile walker"
run() {  # run KIND SEED
  [ -s "$1-$2.db" ] && return 0
  "$forage" world --config "$1.toml" --db "$1-$2.db" --seed "$2" --seconds "$seconds" \
    > "$1-$2.out" 2> "$1-$2.err"
}
for seed in $seeds; do
  for kind in $kinds; do run "$kind" "$seed" & done
  wait
done

printf '%-10s %4s %9s %7s %6s %9s %7s %7s %s\n' kind seed outcome "end (s)" alive "max alive" births eaten "content hash"
for kind in $kinds; do
  for seed in $seeds; do
    db="$kind-$seed.db"
    hash=$("$forage" verify --db "$db" 2>/dev/null | sed -n 's/^content hash.*: \([0-9a-f]*\)$/\1/p')
    sqlite3 "$db" "SELECT '$kind', $seed,
        (SELECT outcome FROM world_ends ORDER BY epoch DESC LIMIT 1),
        (SELECT MAX(step) * (SELECT dt FROM worlds) FROM world_epochs),
        (SELECT population FROM world_epochs ORDER BY epoch DESC LIMIT 1),
        (SELECT MAX(population) FROM world_census),
        (SELECT COUNT(*) FROM world_births WHERE step > 0),
        (SELECT COUNT(*) FROM world_absorptions), '$hash'" |
      awk -F'|' '{ printf "%-10s %4s %9s %7.0f %6s %9s %7s %7s %s\n", $1, $2, $3, $4, $5, $6, $7, $8, $9 }'
  done
done
echo
echo "persisted (alive at the end) of $(echo $seeds | wc -w) seeds:"
for kind in $kinds; do
  n=0
  for seed in $seeds; do
    alive=$(sqlite3 "$kind-$seed.db" "SELECT population FROM world_epochs ORDER BY epoch DESC LIMIT 1")
    [ "$alive" -gt 0 ] && n=$((n + 1))
  done
  echo "  $kind $n"
done
