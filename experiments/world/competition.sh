#!/usr/bin/env bash
# Who takes over a world founded by two lines? Five clones of a steerer and five of its
# food-blind twin (the same genome, food sensors on a decoy: rival.control = "food-blind") in
# the built-in world, over ten world seeds. Each organism belongs to its founder's line through
# the stored births; `forage history --world` counts each line's living at every census.
# Test: the steerer's line holds more than half of the living at the end in at least 9 of 10
# seeds (a one-sided sign test against even odds: p = 11/1024 = 0.011 at 9, 0.001 at 10).
# Usage: experiments/world/competition.sh [FORAGE] [WORK_DIR] [SECONDS] [GENOME] [SEEDS]
# (docs/results.md, "Competition"; GENOME defaults to the quickstart's steerer)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
forage=${1:-build/forage}
work=${2:-world-competition}
seconds=${3:-600}
genome=${4:-$here/../../examples/foragers/stage1-forager-56545.genome}
seeds=${5:-"1 2 3 4 5 6 7 8 9 10"}
forage=$(cd "$(dirname "$forage")" && pwd)/$(basename "$forage")
mkdir -p "$work"
cp "$genome" "$work/steerer.genome"
cd "$work"

sed -e 's/^seed = "best"/seed = ""\ngenome = "steerer.genome"/' -e 's/^founders = 10/founders = 5/' \
  "$here/default.toml" > contest.toml
printf '\n[rival]\nfounders = 5\ncontrol = "food-blind"\n' >> contest.toml
for seed in $seeds; do
  [ -s "contest-$seed.db" ] && continue
  "$forage" world --config contest.toml --db "contest-$seed.db" --seed "$seed" --seconds "$seconds" \
    > "contest-$seed.out" 2> "contest-$seed.err" &
  # two worlds at a time: one per core
  [ $(jobs -r | wc -l) -ge 2 ] && wait -n
done
wait

# Each line's living at every minute, from forage history --world (its CSV).
printf '%4s %-8s' seed line
for m in $(seq 1 $((${seconds%.*} / 60))); do printf ' %4s' "${m}m"; done
printf '  %s\n' "content hash"
won=0
for seed in $seeds; do
  "$forage" history --world --db "contest-$seed.db" --data "contest-$seed.csv" > /dev/null
  hash=$("$forage" verify --db "contest-$seed.db" 2>/dev/null | sed -n 's/^content hash.*: \([0-9a-f]*\)$/\1/p')
  for line in steerer blind; do
    col=$([ $line = steerer ] && echo 8 || echo 9)
    printf '%4s %-8s' "$seed" "$line"
    awk -F, -v c=$col 'NR > 1 && $1 % 60 == 0 { printf " %4s", $c }' "contest-$seed.csv"
    [ $line = steerer ] && printf '  %s' "$hash"
    echo
  done
  last=$(tail -1 "contest-$seed.csv")
  steerers=$(echo "$last" | cut -d, -f8)
  blind=$(echo "$last" | cut -d, -f9)
  [ "$steerers" -gt "$blind" ] && won=$((won + 1))
done
n=$(echo $seeds | wc -w)
echo
echo "the steerer's line holds more than half of the living at the end in $won of $n seeds"
