#!/usr/bin/env bash
# forage map and forage profile end to end: PNGs written, cell counts, conditional maps, the
# same output twice, and clear refusals. Usage: forage_cli_test.sh FORAGE_BINARY SOURCE_DIR
set -u
forage=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
reference=$(cd "$2" && pwd)/tests/data/reference-walker.genome
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0
failed=0
fail() { echo "FAIL: $*"; failed=$((failed + 1)); }
pass() { passed=$((passed + 1)); }
cd "$work"
png() { [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ]; }

"$forage" map "$reference" --resolution 11 --timer 1 --out map.png > map.out 2> map.err && pass || fail "map: $(tail -2 map.err)"
grep -q "112 cells" map.out && pass || fail "map: not 112 cells: $(cat map.out)"
png map.png && pass || fail "map: not a PNG"
grep -q "map: 112/112 simulations" map.err && pass || fail "map: no progress on stderr"
"$forage" map "$reference" --resolution 11 --timer 1 --json > a.json 2>/dev/null
"$forage" map "$reference" --resolution 11 --timer 1 --json --threads 1 > b.json 2>/dev/null
cmp -s a.json b.json && pass || fail "map: different cells on 1 thread and all cores"
[ "$(grep -o '"x": ' a.json | wc -l)" -eq 112 ] && pass || fail "map --json: not 112 cells"
"$forage" map "$reference" --resolution 5 --timer 1 --conditional 0.5,0 --out cond.png > cond.out 2>/dev/null && png cond.png && pass || fail "conditional map"
"$forage" map "$reference" --resolution 5 --timer 0.5 --conditional 9,9 --json 2>/dev/null | grep -q '"missed_first": true' && pass || fail "conditional map: missed first food not marked"
"$forage" profile "$reference" --trials 10 --foods 3 --timer 2 --out profile.png > profile.out 2>/dev/null && png profile.png && pass || fail "profile"
grep -q "^k   success  ratio" profile.out && [ "$(grep -c '%' profile.out)" -eq 3 ] && pass || fail "profile: table"
"$forage" profile "$reference" --trials 10 --foods 3 --timer 2 --json 2>/dev/null | grep -q '"k": 3' && pass || fail "profile --json"

expect_error() {
  local name=$1 fragment=$2; shift 2
  "$@" > out 2>&1
  [ $? -ne 0 ] && grep -qF -- "$fragment" out && pass || fail "$name: $(head -c 300 out)"
}
expect_error resolution "--resolution: '1' is not an integer in [2, 1001]" "$forage" map "$reference" --resolution 1
expect_error timer "--timer: 0 s is outside [0.02, 3600] seconds" "$forage" map "$reference" --timer 0
expect_error timer-denormal "--timer: 1e-320 s is outside [0.02, 3600] seconds" "$forage" map "$reference" --timer 1e-320
expect_error conditional "--conditional: 'a,b' is not X,Y in metres" "$forage" map "$reference" --conditional a,b
expect_error organism "nothing.db: no such store" "$forage" map 12 --db nothing.db
expect_error trials "--trials: '0' is not an integer in [1, 100000]" "$forage" profile "$reference" --trials 0
expect_error missing "missing.genome: cannot open" "$forage" profile missing.genome
# Maps and profiles of a stored organism are stored, and redrawn from the store at once.
printf '[experiment]\ngenerations = 2\n[population]\nsize = 8\n[selection]\nelite = 1\nroulette = 1\n[evaluation]\ndirections = 1\ntimer = 1.0\n' > tiny.toml
"$forage" evolve --config tiny.toml --db s.db > /dev/null 2>&1
id=$(sqlite3 s.db "SELECT organism_id FROM evaluations WHERE valid = 1 LIMIT 1")
"$forage" map "$id" --db s.db --resolution 5 --timer 1 --json > first.json 2> first.err
"$forage" map "$id" --db s.db --resolution 5 --timer 1 --json --out again.png > second.json 2> second.err
cmp -s first.json second.json && grep -q "found in s.db, drawn without simulating" second.err && pass || fail "stored map not reused: $(cat second.err)"
[ "$(sqlite3 s.db 'SELECT COUNT(*) FROM map_cells')" = "$(grep -o '"x": ' first.json | wc -l)" ] && pass || fail "map cells not stored"
"$forage" profile "$id" --db s.db --trials 4 --foods 2 --timer 1 > p1.out 2>/dev/null
"$forage" profile "$id" --db s.db --trials 4 --foods 2 --timer 1 > p2.out 2> p2.err
cmp -s p1.out p2.out && grep -q "found in s.db" p2.err && pass || fail "stored profile not reused"
[ "$(sqlite3 s.db 'SELECT COUNT(*) FROM profile_rates')" = "2" ] && pass || fail "profile rates not stored"
"$forage" history --run 1 --db s.db --plot history.png > /dev/null && png history.png && pass || fail "history --plot"
"$forage" history --stage 1 --db s.db --plot stage.png > stage.out && png stage.png && grep -q "^run  generation  best" stage.out && pass || fail "history --stage --plot"
# A stored organism is mapped and profiled under its experiment's physics, not the defaults:
# the same genome from a file (built-in physics) gives other cells.
printf '[experiment]\ngenerations = 1\n[population]\nsize = 8\n[selection]\nelite = 1\nroulette = 1\n[evaluation]\ndirections = 1\ntimer = 1.0\n[physics]\ngravity = -3.0\nfriction = 0.3\n' > light.toml
"$forage" evolve --config light.toml --db light.db > /dev/null 2>&1 || fail "evolve under other physics"
lid=$(sqlite3 light.db "SELECT organism_id FROM evaluations WHERE valid = 1 ORDER BY fitness DESC LIMIT 1")
"$forage" show "$lid" --db light.db --genome > light.genome
"$forage" map "$lid" --db light.db --resolution 3 --timer 1 --json > stored-physics.json 2>/dev/null
"$forage" map light.genome --resolution 3 --timer 1 --json > default-physics.json 2>/dev/null
[ -s stored-physics.json ] && ! cmp -s stored-physics.json default-physics.json && pass || fail "map of a stored organism ignored its experiment's physics"
[ "$(sqlite3 light.db 'SELECT COUNT(*) FROM maps WHERE context_hash IS NOT NULL')" = 1 ] && pass || fail "stored map lacks its context"
"$forage" profile "$lid" --db light.db --trials 3 --foods 1 --timer 1 --json > stored-profile.json 2>/dev/null
"$forage" verify --db light.db > verify.out 2>&1 && pass || fail "verify after map and profile: $(grep problem verify.out | head -3)"
# Knockout: every neuron, then the food sensors; stored for a stored organism and shown again
# without simulating; --json as documented.
"$forage" knockout "$id" --db s.db --json > k1.json 2>/dev/null && pass || fail "knockout of a stored organism"
"$forage" knockout "$id" --db s.db --json > k2.json 2> k2.err
cmp -s k1.json k2.json && grep -q "found in s.db, shown without simulating" k2.err && pass || fail "stored knockout not reused: $(cat k2.err)"
python3 -c "
import json, sys
d = json.load(open('k1.json'))
assert isinstance(d['fitness'], float) and d['knockouts'][-1]['target'] == 'food sensors'
assert all(k['target'] == 'neuron' and isinstance(k['neuron'], int) for k in d['knockouts'][:-1])
" && pass || fail "knockout --json shape: $(head -c 300 k1.json)"
[ "$(sqlite3 s.db 'SELECT COUNT(*) FROM knockout_results')" = "$(python3 -c "import json; print(len(json.load(open('k1.json'))['knockouts']))")" ] && pass || fail "knockout rows not stored"
"$forage" knockout "$reference" > kfile.out 2>&1 && grep -q "food sensors" kfile.out && pass || fail "knockout of a genome file: $(tail -2 kfile.out)"
"$forage" verify --db s.db > kverify.out 2>&1 && pass || fail "verify after knockout: $(grep problem kverify.out | head -3)"
# Knockout with another ablation: shown, not stored.
"$forage" knockout "$id" --db s.db --ablation zero --json > kz.json 2> kz.err && grep -q '"ablation": "zero"' kz.json && grep -q "shown, not stored" kz.err && pass || fail "knockout --ablation zero: $(cat kz.err)"
[ "$(sqlite3 s.db 'SELECT COUNT(*) FROM knockouts')" = 1 ] && pass || fail "a non-default ablation was stored"
# The steering assay: a food-blind walker does not steer (every paired difference is 0, p = 1);
# stored for a stored organism and shown again without simulating; the same on 1 thread.
"$forage" assay "$reference" --seeds 1-2 --json > a1.json 2>/dev/null && pass || fail "assay of a genome file"
python3 -c "
import json
d = json.load(open('a1.json'))
assert d['steers'] is False and d['p_value'] == 1 and len(d['intact']) == 8 and d['intact'] == d['ablated'], d
" && pass || fail "assay of the food-blind reference walker: $(head -c 400 a1.json)"
"$forage" assay "$reference" --seeds 1-2 --json --threads 1 > a1t.json 2>/dev/null
cmp -s a1.json a1t.json && pass || fail "assay: different on 1 thread"
"$forage" assay "$reference" --seeds 1-2 > a1.txt 2>/dev/null && grep -q "^does not steer: approaches food in" a1.txt && [ "$(grep -c ' deg ' a1.txt)" = 8 ] && pass || fail "assay table: $(cat a1.txt)"
"$forage" assay "$id" --db s.db --seeds 1-1 --directions 4 --json > as1.json 2>/dev/null && pass || fail "assay of a stored organism"
"$forage" assay "$id" --db s.db --seeds 1-1 --directions 4 --json > as2.json 2> as2.err
cmp -s as1.json as2.json && grep -q "found in s.db, shown without simulating" as2.err && pass || fail "stored assay not reused: $(cat as2.err)"
"$forage" assay "$id" --db s.db --seeds 1-1 --directions 4 > as3.txt 2>/dev/null && grep -q "steer" as3.txt && pass || fail "stored assay as a table: $(cat as3.txt)"
[ "$(sqlite3 s.db "SELECT COUNT(*) FROM assays WHERE json_extract(report, '\$.directions') = 4")" = 1 ] && pass || fail "assay row not stored"
"$forage" verify --db s.db > averify.out 2>&1 && pass || fail "verify after assay: $(grep problem averify.out | head -3)"

# The built-in demo forages: a shortened run (6 of its 20 generations) already has organisms
# that absorb food (the seed is fixed, so this is the same run every time).
"$forage" evolve --db demo.db --generations 6 > /dev/null 2>&1 || fail "shortened demo"
absorbed=$(sqlite3 demo.db "SELECT MAX(foods_absorbed) FROM evaluations")
[ "${absorbed:-0}" -ge 1 ] && pass || fail "the built-in demo absorbed no food in 6 generations"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
