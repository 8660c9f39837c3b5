#!/usr/bin/env bash
# Installs what is missing, builds forage, and runs its main job on the built-in default: a
# short evolution into the lineage store lineage.db, then the line of descent of the best
# organism it found, the run's fitness history (and its plot), the best organism's foraging
# map, and the steering assay's verdict on it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo > /dev/null
cmake --build build -j"$(nproc)" --target forage
echo "== forage evolve --db lineage.db   (the built-in demo: experiments/demo/default.toml)"
build/forage evolve --db lineage.db
run=$(build/forage sql "SELECT MAX(id) AS run FROM runs" --db lineage.db | tail -1)
echo "== forage history --run $run --db lineage.db --plot history.png"
build/forage history --run "$run" --db lineage.db --plot history.png
best=$(build/forage sql "SELECT organism_id FROM evaluations WHERE run_id = $run ORDER BY generation DESC, fitness DESC, organism_id LIMIT 1" --db lineage.db | tail -1)
echo "== forage map $best --db lineage.db --resolution 11 --out map.png"
build/forage map "$best" --db lineage.db --resolution 11 --out map.png
echo "== forage assay $best --db lineage.db   (does it steer toward food, or only walk? docs/foraging.md)"
build/forage assay "$best" --db lineage.db
echo "== written: lineage.db (the store), history.png (fitness per generation), map.png (the foraging map of organism $best)"
