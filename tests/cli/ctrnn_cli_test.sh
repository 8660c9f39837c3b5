#!/usr/bin/env bash
# The CTRNN controller end to end: experiments/demo/ctrnn.toml evolves into a store that
# replays and verifies bit for bit, is the same row for row on one thread and on two, and
# whose organisms `forage show` and `forage genome show` name as ctrnn; an exported genome
# evaluates to its stored fitness; a Sims genome is refused as a seed of a CTRNN experiment.
# Usage: ctrnn_cli_test.sh FORAGE SOURCE_DIR
set -u
forage=$1
cd "$2" || exit 1  # the config names its description relative to the repository
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
source "$(dirname "${BASH_SOURCE[0]}")/../harness.sh"

small=(--generations 3 --population 12)
expect evolve-1 0 "stored in" "$forage" evolve --config experiments/demo/ctrnn.toml "${small[@]}" --db "$work/one.db" --threads 1
expect evolve-2 0 "stored in" "$forage" evolve --config experiments/demo/ctrnn.toml "${small[@]}" --db "$work/two.db" --threads 2
rows="SELECT o.id, o.genome_hash, e.generation, e.fitness, e.valid, e.trajectory_hash FROM organisms o JOIN evaluations e ON e.organism_id = o.id ORDER BY o.id, e.generation"
"$forage" sql "$rows" --db "$work/one.db" >"$work/one.txt" 2>&1
"$forage" sql "$rows" --db "$work/two.db" >"$work/two.txt" 2>&1
[ "$(wc -l <"$work/one.txt")" -gt 12 ] && cmp -s "$work/one.txt" "$work/two.txt" && pass ||
  fail "one thread and two threads wrote different stores"

expect replay 0 "identical" "$forage" replay run 1 --db "$work/one.db" --threads 2
grep -q "differ" "$work/out" && fail "replay reports a difference: $(grep differ "$work/out" | head -2)" || pass
expect verify 0 "verified: no problem found" "$forage" verify --db "$work/one.db" --threads 2

best=$("$forage" sql "SELECT organism_id FROM evaluations WHERE generation = 2 AND valid ORDER BY fitness DESC, organism_id LIMIT 1" --db "$work/one.db" | tail -1)
expect show 0 "ctrnn controller" "$forage" show "$best" --db "$work/one.db"
expect show-json 0 '"controller": "ctrnn"' "$forage" show "$best" --db "$work/one.db" --json
"$forage" show "$best" --genome --db "$work/one.db" >"$work/best.genome"
head -2 "$work/best.genome" | grep -qx "controller ctrnn" && pass || fail "the exported genome does not name its controller"
expect info 0 "controller  ctrnn" "$forage" genome show "$work/best.genome" --description descriptions/ctrnn-walker.desc
expect info-fits 0 "every value within its declared range" "$forage" genome show "$work/best.genome" --description descriptions/ctrnn-walker.desc
expect description 0 "controller ctrnn" "$forage" description show descriptions/ctrnn-walker.desc

# The best organism replays alone, bit for bit.
expect replay-organism 0 "identical" "$forage" replay organism "$best" --generation 2 --db "$work/one.db"

# A Sims organism cannot seed a CTRNN experiment; the refusal leaves the store as it was.
expect sims-store 0 "stored in" "$forage" evolve --generations 1 --population 8 --db "$work/mixed.db" --threads 2
before=$("$forage" sql "SELECT count(*) FROM experiments" --db "$work/mixed.db" | tail -1)
sed 's/^\[population\]$/[population]\nseed_organism = 1/' experiments/demo/ctrnn.toml >"$work/seeded.toml"
expect sims-seed 1 "controller is sims" \
  "$forage" evolve --config "$work/seeded.toml" --generations 1 --population 8 --db "$work/mixed.db"
after=$("$forage" sql "SELECT count(*) FROM experiments" --db "$work/mixed.db" | tail -1)
[ "$before" = "$after" ] && pass || fail "a refused seed changed the store ($before -> $after experiments)"
expect sims-show 0 "the genome's controller is sims, but description \"ctrnn-walker\" evolves ctrnn" \
  "$forage" genome show tests/data/reference-walker.genome --description descriptions/ctrnn-walker.desc
finish
