#!/usr/bin/env bash
# Installs what is missing, builds forage, and runs its main job on the built-in default.
# Until the evolution loop lands, the main job is the genome layer: generate a random Sims
# walker from the built-in description, grow and summarise it, and breed from it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo > /dev/null
cmake --build build -j"$(nproc)" --target forage
out=$(mktemp -d)
echo "== forage genome random --seed 1 > parent.genome"
build/forage genome random --seed 1 > "$out/parent.genome"
echo "== forage genome show parent.genome --blocks"
build/forage genome show "$out/parent.genome" --blocks
echo "== forage genome mutate parent.genome --seed 2  (mutation events)"
build/forage genome mutate "$out/parent.genome" --seed 2 | tee "$out/child.genome" | grep '^# '
echo "== forage genome cross parent.genome child.genome --seed 3 --graft  (fix-ups)"
build/forage genome cross "$out/parent.genome" "$out/child.genome" --seed 3 --graft | grep '^# '
echo "== forage eval tests/data/reference-walker.genome  (a valid forager of the test suite)"
build/forage eval tests/data/reference-walker.genome
echo "== forage eval parent.genome"
build/forage eval "$out/parent.genome"
echo "(files in $out)"
