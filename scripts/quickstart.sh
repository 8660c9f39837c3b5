#!/usr/bin/env bash
# Installs what is missing, builds forage, and runs its main job on the built-in default: a
# short evolution into the lineage store lineage.db, then the line of descent of the best
# organism it found and the run's fitness history.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo > /dev/null
cmake --build build -j"$(nproc)" --target forage
echo "== forage evolve --db lineage.db   (the built-in demo: experiments/demo/default.toml)"
build/forage evolve --db lineage.db
run=$(build/forage sql "SELECT MAX(id) AS run FROM runs" --db lineage.db | tail -1)
echo "== forage history --run $run --db lineage.db"
build/forage history --run "$run" --db lineage.db
