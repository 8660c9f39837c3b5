#!/usr/bin/env bash
# End-to-end checks of `forage genome ...`: good runs give stable output, and every bad
# input gives a message naming the file or value, a non-zero exit, and leaves every input
# file byte-identical. Usage: genome_cli_test.sh FORAGE_BINARY
set -u
forage=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0
failed=0

fail() { echo "FAIL: $*"; failed=$((failed + 1)); }
pass() { passed=$((passed + 1)); }

# expect_ok NAME COMMAND...: exit 0
expect_ok() {
  local name=$1; shift
  if "$@" > "$work/out" 2> "$work/err"; then pass; else fail "$name: exit $? ($(head -c 300 "$work/err"))"; fi
}

# expect_error NAME FRAGMENT COMMAND...: non-zero exit, FRAGMENT on stderr, files in
# $work/inputs unchanged.
expect_error() {
  local name=$1 fragment=$2; shift 2
  local before after
  before=$(cd "$work/inputs" && sha256sum * | sha256sum)
  "$@" > "$work/out" 2> "$work/err"
  local rc=$?
  after=$(cd "$work/inputs" && sha256sum * | sha256sum)
  if [ $rc -eq 0 ]; then fail "$name: exit 0, expected an error"; return; fi
  if ! grep -qF -- "$fragment" "$work/err"; then fail "$name: stderr lacks '$fragment': $(head -c 300 "$work/err")"; return; fi
  if [ "$before" != "$after" ]; then fail "$name: an input file changed"; return; fi
  pass
}

mkdir -p "$work/inputs"
in=$work/inputs

# ---- good runs ----
expect_ok random "$forage" genome random --seed 42
cp "$work/out" "$in/a.genome"
"$forage" genome random --seed 42 > "$work/again"
cmp -s "$in/a.genome" "$work/again" && pass || fail "random: same seed gave different output"
"$forage" genome random --seed 43 > "$in/b.genome"
cmp -s "$in/a.genome" "$in/b.genome" && fail "random: different seeds gave the same genome" || pass

expect_ok show "$forage" genome show "$in/a.genome" --blocks
grep -q "^genome      [0-9a-f]\{32\}$" "$work/out" && pass || fail "show: no content hash line"
grep -q "^sensors " "$work/out" && grep -q "^effectors " "$work/out" && grep -q "^neurons " "$work/out" \
  && pass || fail "show: missing sensor/effector/neuron counts"

expect_ok mutate "$forage" genome mutate "$in/a.genome" --seed 7
cp "$work/out" "$work/mutant"
grep -q "^# mutant of " "$work/mutant" && pass || fail "mutate: no header"
expect_ok mutant-is-a-genome "$forage" genome show "$work/mutant"

expect_ok cross "$forage" genome cross "$in/a.genome" "$in/b.genome" --seed 3
cp "$work/out" "$work/child"
expect_ok child-is-a-genome "$forage" genome show "$work/child"
expect_ok graft "$forage" genome cross "$in/a.genome" "$in/b.genome" --seed 3 --graft
grep -q "^# graft of " "$work/out" && pass || fail "graft: no header"

expect_ok to-binary "$forage" genome convert "$in/a.genome" --to binary --out "$work/a.bin"
expect_ok from-binary "$forage" genome convert "$work/a.bin" --to text
grep -v '^#' "$in/a.genome" > "$work/a.stripped"
cmp -s "$work/out" "$work/a.stripped" && pass || fail "convert: text -> binary -> text changed the genome"
expect_ok show-binary "$forage" genome show "$work/a.bin"
cat "$in/a.genome" | "$forage" genome show - > /dev/null 2>&1 && pass || fail "show: standard input"

expect_ok description-show "$forage" description show
cp "$work/out" "$in/walker.desc"
expect_ok description-check "$forage" description show "$in/walker.desc"

# ---- bad inputs ----
printf '' > "$in/empty.genome"
printf 'forage-genome 1\nnode 0 size 1 1' > "$in/truncated.genome"
head -c 64 /dev/urandom > "$in/garbage.genome"
sed 's/recursion 1$/recursion 100/; s/recursion 2$/recursion 100/; s/recursion 3$/recursion 100/' "$in/a.genome" > "$in/recursive.genome"
sed '0,/ to [0-9]* / s// to 9 /' "$in/a.genome" > "$in/dangling.genome"
sed '0,/size [0-9.]* / s//size nan /' "$in/a.genome" > "$in/nan.genome"
sed 's/^part node {$/part nodes {/' "$in/walker.desc" > "$in/typo.desc"
sed 's/count 2..4/count 2..1000000000/' "$in/walker.desc" > "$in/bomb.desc"
mkdir -p "$work/a-directory"

expect_error missing-file "no-such.genome: cannot open" "$forage" genome show "$work/no-such.genome"
expect_error directory "a directory, expected a regular file" "$forage" genome show "$work/a-directory"
expect_error empty "empty.genome:1:1: empty file" "$forage" genome show "$in/empty.genome"
expect_error truncated "truncated.genome:2" "$forage" genome show "$in/truncated.genome"
expect_error garbage "garbage.genome" "$forage" genome show "$in/garbage.genome"
expect_error recursion "recursion limit 100 is outside [1, 16]" "$forage" genome show "$in/recursive.genome"
expect_error dangling "dangling reference to node 9" "$forage" genome mutate "$in/dangling.genome" --seed 1
expect_error nan "'nan' is not a finite number" "$forage" genome cross "$in/a.genome" "$in/nan.genome" --seed 1
expect_error seed-letters "--seed: '12abc' is not an unsigned 64-bit integer" "$forage" genome random --seed 12abc
expect_error seed-negative "--seed: '-1'" "$forage" genome random --seed -1
expect_error seed-float "--seed: '1e99'" "$forage" genome random --seed 1e99
expect_error seed-overflow "--seed: '18446744073709551616'" "$forage" genome random --seed 18446744073709551616
expect_error description-typo "typo.desc:" "$forage" genome random --seed 1 --description "$in/typo.desc"
expect_error description-bomb "exceeds the hard limit of 64" "$forage" genome random --seed 1 --description "$in/bomb.desc"
expect_error description-check-bad "unknown part 'nodes'" "$forage" description show "$in/typo.desc"
expect_error unknown-subcommand "" "$forage" genome frobnicate
expect_error convert-bad-format "" "$forage" genome convert "$in/a.genome" --to yaml

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
