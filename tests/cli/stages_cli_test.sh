#!/usr/bin/env bash
# Staged experiments end to end (seconds): a two-stage experiment runs; the second stage starts
# as clones of the first stage's recorded key organism; lineage crosses the stage boundary;
# killing and re-running mid-way gives the same store as an uninterrupted run; key choice by
# hand and its refusals. Usage: stages_cli_test.sh FORAGE_BINARY
set -u
forage=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
work=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null; rm -rf "$work"' EXIT
passed=0
failed=0
fail() { echo "FAIL: $*"; failed=$((failed + 1)); }
pass() { passed=$((passed + 1)); }
cd "$work"
cat > one.toml <<'TOML'
[experiment]
seed = 3
generations = 8
repeats = 2
[population]
size = 16
[selection]
elite = 2
roulette = 2
[evaluation]
directions = 1
timer = 3.0
settle_time = 0.5
TOML
sed 's/directions = 1/directions = 2/' one.toml > two.toml
printf 'validation_seed = 7\n[[stage]]\nname = "locomotion"\nconfig = "one.toml"\n[[stage]]\nname = "two directions"\nconfig = "two.toml"\n' > plan.toml

"$forage" stages --config plan.toml --db whole.db > whole.out 2> whole.err && pass || fail "stages: $(tail -3 whole.err)"
key=$(sqlite3 whole.db "SELECT organism_id FROM key_organisms WHERE experiment_id = 1")
[ -n "$key" ] && pass || fail "no key organism recorded for stage 1"
grep -q "stage 'two directions': seeded with clones of key organism $key" whole.err && pass || fail "stage 2 not seeded from the key"
# Stage 2's generation 0 is made of exact clones of the key organism.
clones=$(sqlite3 whole.db "SELECT COUNT(*) FROM organisms o JOIN runs r ON r.id = o.run_id WHERE r.experiment_id = 2 AND o.birth_generation = 0 AND o.operator = 'seeded' AND o.parent1 = $key AND o.genome_hash = (SELECT genome_hash FROM organisms WHERE id = $key)")
[ "$clones" = "32" ] && pass || fail "stage 2 generation 0: $clones of 32 are clones of the key"
[ "$(sqlite3 whole.db "SELECT COUNT(*) FROM runs WHERE experiment_id = 2 AND seed_organism = $key")" = "2" ] && pass || fail "stage 2 runs do not name their seed organism"
last=$(sqlite3 whole.db "SELECT organism_id FROM key_organisms WHERE experiment_id = 2")
"$forage" lineage "$last" --db whole.db > lineage.out && pass || fail "lineage"
grep -q " locomotion .* random " lineage.out && grep -q " two directions .* seeded " lineage.out && pass || fail "lineage does not cross the stage boundary: $(cat lineage.out)"
head -1 lineage.out | grep -q "^id  *stage  *run  *generation" && pass || fail "lineage: no stage column"
"$forage" verify --db whole.db > verify.out && pass || fail "verify: $(tail -3 verify.out)"

# Killed mid-way and run again: the same store.
rm -f killed.db*
for attempt in 1 2 3; do
  "$forage" stages --config plan.toml --db killed.db > /dev/null 2>&1 &
  pid=$!
  sleep "0.$((RANDOM % 6 + 2))"
  kill -9 $pid 2>/dev/null
  wait $pid 2>/dev/null
  [ "$(sqlite3 killed.db 'SELECT COUNT(*) FROM experiments' 2>/dev/null || echo 0)" = "0" ] && rm -f killed.db*
done
"$forage" stages --config plan.toml --db killed.db > killed.out 2>&1 && pass || fail "stages after kills: $(tail -3 killed.out)"
[ "$(sqlite3 whole.db .dump | grep -v "^INSERT INTO executions ")" = "$(sqlite3 killed.db .dump | grep -v "^INSERT INTO executions ")" ] && pass || fail "killed and re-run staged experiment differs from the uninterrupted one"
"$forage" stages --config plan.toml --db killed.db 2>&1 | grep -q "already in the store; continuing it" && pass || fail "a finished staged experiment was run again"
[ "$(sqlite3 killed.db 'SELECT COUNT(*) FROM experiments')" = "2" ] && pass || fail "re-running created experiments"

# Choosing by hand, once.
"$forage" evolve --config one.toml --db hand.db > /dev/null 2>&1
pick=$(sqlite3 hand.db "SELECT id FROM organisms ORDER BY id DESC LIMIT 1")
"$forage" key --stage 1 --organism "$pick" --db hand.db > key.out && grep -q "key organism of stage 1: $pick (chosen by hand)" key.out && pass || fail "key by hand: $(cat key.out)"
grep -q "^rank  *organism  *run  *foods_absorbed  *first_food_success  *approach_speed" key.out && pass || fail "key: candidate table"
"$forage" key --stage 1 --db hand.db > again.out 2>&1; [ $? -ne 0 ] && grep -q "already has its key organism $pick" again.out && pass || fail "second key accepted"
"$forage" key --stage nowhere --db hand.db > none.out 2>&1; [ $? -ne 0 ] && grep -q "no stage (experiment) named or numbered 'nowhere'" none.out && pass || fail "unknown stage"
printf '[[stage]]\nname = "a"\n' > broken.toml
"$forage" stages --config broken.toml --db x.db > broken.out 2>&1; [ $? -ne 0 ] && grep -q "every \[\[stage\]\] needs name and config" broken.out && pass || fail "broken plan: $(cat broken.out)"
# A single stage seeded with "key of STAGE".
sed 's/^size = 16$/size = 16\nseed_organism = "key of locomotion"/' two.toml > keyed.toml
"$forage" evolve --config keyed.toml --db whole.db --repeats 1 --generations 2 > keyed.out 2>&1 && pass || fail "key of: $(tail -3 keyed.out)"
[ "$(sqlite3 whole.db "SELECT seed_organism FROM runs WHERE id = (SELECT MAX(id) FROM runs)")" = "$key" ] && pass || fail "key of: not seeded from the key"
"$forage" evolve --config keyed.toml --db hand2.db > nokey.out 2>&1; [ $? -ne 0 ] && grep -q "no stage (experiment) named or numbered 'locomotion'" nokey.out && pass || fail "key of a missing stage: $(cat nokey.out)"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
