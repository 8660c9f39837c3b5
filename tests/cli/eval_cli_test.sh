#!/usr/bin/env bash
# End-to-end checks of `forage eval`: the summary, --json and --trace outputs, the same bits
# on every run, and clear refusals of bad input. Usage: eval_cli_test.sh FORAGE_BINARY SOURCE_DIR
set -u
forage=$1
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0
failed=0
fail() { echo "FAIL: $*"; failed=$((failed + 1)); }
pass() { passed=$((passed + 1)); }
reference=$source_dir/tests/data/reference-walker.genome

expect_error() {
  local name=$1 fragment=$2; shift 2
  local before after
  before=$(sha256sum "$reference")
  "$@" > "$work/out" 2> "$work/err"
  local rc=$?
  after=$(sha256sum "$reference")
  if [ $rc -eq 0 ]; then fail "$name: exit 0, expected an error"; return; fi
  if ! grep -qF -- "$fragment" "$work/err"; then fail "$name: stderr lacks '$fragment': $(head -c 300 "$work/err")"; return; fi
  [ "$before" = "$after" ] || { fail "$name: the genome file changed"; return; }
  pass
}

"$forage" eval "$reference" > "$work/summary" && pass || fail "eval: non-zero exit"
grep -q "^fitness (a) " "$work/summary" && pass || fail "eval: no fitness line"
grep -q "^trajectory      973316259a573350" "$work/summary" && pass || fail "eval: golden trajectory hash changed"

"$forage" eval "$reference" --json > "$work/a.json" && "$forage" eval "$reference" --json > "$work/b.json" \
  && cmp -s "$work/a.json" "$work/b.json" && pass || fail "eval --json: two runs differ"
for key in '"valid": true' '"invalid_reason": null' '"fitness": ' '"trajectory_hash": "' '"engine_version": 5' \
           '"simulations": [' '"direction": ' '"foods": [[' '"foods_absorbed": ' '"steps": ' '"W_l": ' \
           '"W_s": [' '"W_r": ' '"W": '; do
  grep -qF -- "$key" "$work/a.json" && pass || fail "eval --json lacks $key"
done

"$forage" eval "$reference" --directions 1 --timer 1 --trace "$work/trace.csv" > /dev/null && pass || fail "eval --trace failed"
head -1 "$work/trace.csv" | grep -q "^sim,step,t,phase,root_x,root_y,root_z,food_index,food_x,food_y,distance,absorbed" \
  && pass || fail "trace: header"
rows=$(($(wc -l < "$work/trace.csv") - 1))
[ "$rows" -eq 150 ] && pass || fail "trace: expected 100 settle + 50 active rows, found $rows"
[ "$(grep -c ',settle,' "$work/trace.csv")" -eq 100 ] && pass || fail "trace: settle rows"

"$forage" eval "$reference" --random-placement --fitness c --foods 2 > /dev/null && pass || fail "eval random placement"

printf 'forage-genome 1\nnode 0 size 1' > "$work/broken.genome"
expect_error missing-genome "missing.genome: cannot open" "$forage" eval "$work/missing.genome"
expect_error malformed-genome "broken.genome:2" "$forage" eval "$work/broken.genome"
expect_error unknown-fitness "--fitness: unknown fitness function 'd' (expected a, b or c, or a plugin's" "$forage" eval "$reference" --fitness d
expect_error directions "directions 3 is not one of 1, 2, 4, 8" "$forage" eval "$reference" --directions 3
expect_error directions-text "--directions: 'four' is not an integer" "$forage" eval "$reference" --directions four
expect_error negative-noise "--noise: -0.5 is negative" "$forage" eval "$reference" --noise -0.5
expect_error timer-zero "--timer: 0 s is outside [0.02, 3600] seconds" "$forage" eval "$reference" --timer 0
expect_error timer-negative "--timer: -3 s is outside [0.02, 3600] seconds" "$forage" eval "$reference" --timer -3
expect_error timer-nan "--timer: 'nan' is not a finite number" "$forage" eval "$reference" --timer nan
expect_error noise-and-random "--noise and --random-placement exclude each other" "$forage" eval "$reference" --noise 0.1 --random-placement
expect_error radius "--radius: 0 must be > 0 metres" "$forage" eval "$reference" --radius 0
expect_error settle "--settle: -1 must be >= 0 seconds" "$forage" eval "$reference" --settle -1
"$forage" eval "$reference" --directions 1 --timer 1 --radius 0.5 --settle 0 --food-distance 0.2 --json > "$work/r.json" \
  && grep -qF '"foods_absorbed": 3' "$work/r.json" && pass || fail "eval: food inside the radius was not absorbed"
expect_error seed "--seed: '1e99' is not an integer" "$forage" eval "$reference" --seed 1e99
[ ! -e "$work/never.csv" ] && pass || fail "a refused eval left a trace file"
"$forage" eval "$reference" --timer 0 --trace "$work/never.csv" > /dev/null 2>&1
[ ! -e "$work/never.csv" ] && [ ! -e "$work/never.csv.tmp-forage" ] && pass || fail "a refused eval left a trace file"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
