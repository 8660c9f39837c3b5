#!/usr/bin/env bash
# "best" means one organism everywhere: the best of the last generation of the store's newest
# experiment (the highest fitness, the lowest id among equals, valid evaluations only). Checks
# that evolve's summary, lineage, show, map, watch, eval and assay all name the organism an
# independent SQL query names, that a newer experiment takes over, that `eval --organism` runs
# the stored protocol and seed (the stored trajectory, bit for bit) and says so, that options
# laid over it are named, and that the content hash of an evolution does not depend on threads.
# Usage: best_organism_test.sh FORAGE_BINARY SOURCE_DIR
set -u
forage=$1
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
source "$source_dir/tests/harness.sh"
cd "$work" || exit 1

sql() { "$forage" sql "$1" --db "$2" --csv | tail -n +2 | tr -d '\r'; }
# The definition, written independently of the code under test.
best_by_sql() {
  sql "SELECT e.organism_id FROM evaluations e JOIN runs r ON r.id = e.run_id
       WHERE e.valid = 1 AND r.experiment_id = (SELECT MAX(r2.experiment_id) FROM evaluations e2
         JOIN runs r2 ON r2.id = e2.run_id WHERE e2.valid = 1)
       ORDER BY e.generation DESC, e.fitness DESC, e.organism_id LIMIT 1" "$1"
}

"$forage" evolve --db s.db --population 12 --generations 3 --repeats 2 --threads 2 > evolve.out 2>&1 \
  && pass || fail "evolve: $(tail -3 evolve.out)"
want=$(best_by_sql s.db)
[ -n "$want" ] && pass || fail "no best organism by SQL"
grep -q "^best of the last generation: organism $want " evolve.out && pass \
  || fail "evolve's summary names another organism than $want: $(grep best evolve.out)"

expect lineage 0 "" "$forage" lineage best --db s.db
[ "$(tail -1 out | awk '{print $1}')" = "$want" ] && pass || fail "lineage best ends on $(tail -1 out), not $want"
expect lineage-says 0 "best: organism $want of s.db" "$forage" lineage best --db s.db
"$forage" show best --db s.db --genome > best.genome 2> /dev/null
"$forage" show "$want" --db s.db --genome > want.genome
[ -s want.genome ] && cmp -s best.genome want.genome && pass || fail "show best --genome is not organism $want's genome"
expect map 0 "organism $want" "$forage" map best --db s.db --resolution 3 --timer 2 --threads 2
expect assay 0 "organism $want" "$forage" assay best --db s.db --seeds 1-1 --directions 2 --threads 2
expect watch 0 "matches the store" "$forage" watch best --db s.db --out page.html
grep -q "organism $want, generation" page.html && pass || fail "watch best: the page is not organism $want's"
expect eval 0 "organism        $want, its evaluation in generation 2" "$forage" eval --organism best --db s.db
grep -q "^protocol        its experiment's: 2 directions x " out && pass || fail "eval --organism: no protocol line: $(head -3 out)"
grep -q "first food from activation, one shuffle seed per evaluation, food seed " out && pass \
  || fail "eval --organism: the protocol line lacks the engine-5 protocol"
stored=$(sql "SELECT trajectory_hash FROM evaluations WHERE organism_id = $want ORDER BY generation DESC LIMIT 1" s.db)
grep -q "^matches the store: trajectory $stored" out && pass || fail "eval --organism: not the stored trajectory $stored"
grep -q "^trajectory      $stored (engine version 5)" out && pass || fail "eval --organism: simulated another trajectory"
# The stored fitness, to the bit (the JSON prints 17 significant digits).
bits=$(sql "SELECT fitness FROM evaluations WHERE organism_id = $want ORDER BY generation DESC LIMIT 1" s.db)
"$forage" eval --organism "$want" --db s.db --json > a.json && "$forage" eval --organism "$want" --db s.db --json > b.json \
  && cmp -s a.json b.json && pass || fail "eval --organism --json: two runs differ"
python3 -c "
import json, sys
d = json.load(open('a.json'))
sys.exit(0 if abs(d['fitness'] - float('$bits')) <= 1e-9 * max(1, abs(d['fitness'])) else 1)" \
  && pass || fail "eval --organism: fitness differs from the stored $bits"

# Options laid over the stored protocol are named, and nothing is compared.
expect eval-changed 0 "changed         --foods --timer (not compared with the store)" \
  "$forage" eval --organism "$want" --db s.db --timer 3 --foods 1
grep -q "matches the store" out && fail "eval with a changed protocol still compares" || pass
grep -q "x 1 foods at .* timer 3 s" out && pass || fail "eval: the changed protocol is not the one printed: $(grep protocol out)"
expect watch-changed 0 "changed by --timer: not compared" "$forage" watch "$want" --db s.db --timer 3 --out changed.html

# Refusals, and the store unchanged.
before=$(sha256sum s.db)
expect two-genomes 1 "name two genomes; give one" "$forage" eval "$source_dir/tests/data/reference-walker.genome" --organism 3 --db s.db
expect description 1 "--description applies to a genome file" "$forage" eval --organism "$want" --db s.db --description "$source_dir/descriptions/ctrnn-walker.desc"
expect generation-file 1 "--generation applies to --organism" "$forage" eval "$source_dir/tests/data/reference-walker.genome" --generation 1
expect nothing 1 "give GENOME_FILE, or --organism ID with --db" "$forage" eval
expect no-store 1 "best: nope.db: no such store" "$forage" map best --db nope.db
[ -e nope.db ] && fail "best with no store made one" || pass
expect no-organism 1 "organism 999999" "$forage" eval --organism 999999 --db s.db
expect bad-id 1 "--organism" "$forage" eval --organism -4 --db s.db
[ "$(sha256sum s.db)" = "$before" ] && pass || fail "a refused command changed the store"

# A world's seed = "best" (the built-in world's) clones the same organism, and a world, which
# evaluates nothing, leaves "best" where it was.
expect world 0 "completed after 30 s" "$forage" world --db s.db --seconds 30
[ "$(sql "SELECT seed_organism FROM runs ORDER BY id DESC LIMIT 1" s.db)" = "$want" ] && pass \
  || fail "the world's founders are clones of $(sql "SELECT seed_organism FROM runs ORDER BY id DESC LIMIT 1" s.db), not of $want"
expect after-world 0 "best: organism $want of s.db" "$forage" lineage best --db s.db

# A newer experiment takes over "best", whatever the older one's fitness.
"$forage" evolve --db s.db --population 12 --generations 2 --seed 7 --threads 2 > evolve2.out 2>&1 \
  && pass || fail "second evolve: $(tail -3 evolve2.out)"
want2=$(best_by_sql s.db)
[ "$want2" != "$want" ] && pass || fail "the second experiment's best is still $want"
expect lineage-newest 0 "best: organism $want2 of s.db" "$forage" lineage best --db s.db

# The content hash of an evolution: the same on 1 and 2 threads, another for another seed.
"$forage" evolve --db one.db --population 12 --generations 3 --repeats 2 --threads 1 > /dev/null 2>&1
hash_of() { "$forage" verify --db "$1" | sed -n 's/^content hash of the evolution .*: \([0-9a-f]\{32\}\)$/\1/p'; }
h1=$(hash_of one.db)
h2=$(hash_of "$("$forage" sql "SELECT 1" --db s.db > /dev/null; echo s.db)")
[ -n "$h1" ] && pass || fail "verify printed no content hash"
"$forage" evolve --db two.db --population 12 --generations 3 --repeats 2 --threads 2 > /dev/null 2>&1
[ "$(hash_of two.db)" = "$h1" ] && pass || fail "content hash differs between 1 and 2 threads"
[ "$h2" != "$h1" ] && pass || fail "a store with another experiment has the same content hash"

finish
