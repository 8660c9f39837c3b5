#!/usr/bin/env bash
# Installs what is missing, builds forage, and evolves foragers from nothing: the paper's own
# stage 1 (experiments/paper/stage1-3069.toml: 200 organisms, food 10 m away in 4 directions,
# 10 s to reach it) for 25 generations, one repeat, into the lineage store lineage.db (about
# 4 minutes on 2 cores). Then it shows what evolved: the best organism's line of descent, the
# run's fitness history (history.png), the steering assay on food seeds evolution never saw
# (does it approach food, and more than its food-blind twin?), its foraging map (map.png)
# beside the food-blind twin's (map-blind.png), and a page (watch.html) on which it reaches
# food, beside its food-blind twin's page on the same simulation (watch-blind.html).
#
# Which repeat, and why: seed 3069's repeat 13 (--shard 13/20 of 20 repeats runs only that
# one). docs/results.md measures all 20 repeats of this protocol: 13 of them end on a steerer
# by generation 24, and repeat 13's is the strongest (food approached in 8 of 8 directions, by
# 3.3 m in 10 s, against -1.3 m food-blind). Another repeat would most often end on a weaker
# steerer, and 7 of 20 on none; the quickstart shows what the protocol can do, and the rate says
# how often it does.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo > /dev/null
cmake --build build -j"$(nproc)" --target forage
forage=build/forage
db=lineage.db
if [ -e "$db" ]; then
  echo "== $db exists: finishing it (forage resume); remove it to evolve again from nothing"
  $forage resume --db "$db"
  echo "== forage lineage best --db $db   (the best organism: the best of the last generation)"
  $forage lineage best --db "$db"
else
  echo "== forage evolve --config experiments/paper/stage1-3069.toml --repeats 20 --shard 13/20 --generations 25 --db $db"
  $forage evolve --config experiments/paper/stage1-3069.toml --repeats 20 --shard 13/20 \
    --generations 25 --db "$db"
fi
run=$($forage sql "SELECT MAX(id) AS run FROM runs" --db "$db" --csv | tail -1 | tr -d '\r')
echo "== forage history --run $run --db $db --plot history.png"
$forage history --run "$run" --db "$db" --plot history.png > /dev/null
echo "wrote history.png"
echo "== forage assay best --db $db --seeds 6-15   (does it steer? docs/foraging.md)"
$forage assay best --db "$db" --seeds 6-15
echo "== forage map best --db $db --out map.png, and with its food sensors on a decoy (the control)"
$forage map best --db "$db" --out map.png
$forage map best --db "$db" --ablation decoy --out map-blind.png
echo "== forage watch best --db $db --food-distance 4 --timer 30 --directions 8 --out watch.html"
page=$($forage watch best --db "$db" --food-distance 4 --timer 30 --directions 8 --out watch.html)
echo "$page"
sim=$(echo "$page" | sed -n 's/.*it opens on sim \([0-9]*\) .*/\1/p')
echo "== the same simulation with its food sensors on a decoy: --ablation decoy --sim $sim --out watch-blind.html"
$forage watch best --db "$db" --food-distance 4 --timer 30 --directions 8 --ablation decoy --sim "$sim" \
  --out watch-blind.html
echo "== written: $db (the store), history.png, map.png, map-blind.png, watch.html, watch-blind.html (open them in a browser)"
