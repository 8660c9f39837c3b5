#!/usr/bin/env bash
# The command line as a new user meets it: `forage` alone and `forage help` list the commands,
# `forage help COMMAND` shows that command's help, an unknown command is named as such (with a
# near miss suggested), numeric options show their type in --help, and progress written to a
# log (not a terminal) holds no carriage return.
# Usage: command_line_test.sh FORAGE SOURCE_DIR
set -u
forage=$1
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
source "$(dirname "${BASH_SOURCE[0]}")/../harness.sh"

expect bare 0 "Commands:" "$forage"
grep -q "^  evolve  " "$work/out" && grep -q "^  map  " "$work/out" && pass || fail "bare: commands not listed"
expect help 0 "  replay        Re-simulate" "$forage" help
expect help-command 0 "Usage: forage map [OPTIONS] TARGET" "$forage" help map
expect help-nested 0 "Usage: forage replay run [OPTIONS] RUN" "$forage" help replay run
expect help-unknown 1 "'nope' is not a command; 'forage help' lists them" "$forage" help nope
expect unknown 1 "forage: error: 'frobnicate' is not a command; 'forage help' lists them" "$forage" frobnicate
expect near-miss 1 "'evolv' is not a command (did you mean 'evolve'?)" "$forage" evolv
expect types-evolve 0 "--generations INT" "$forage" evolve --help
grep -q -- "--threads INT=0" "$work/out" && grep -q -- "--seed INT" "$work/out" && pass || fail "evolve --help: $(grep -- '--threads\|--seed' "$work/out")"
expect types-map 0 "--timer SECONDS=60" "$forage" map --help
grep -q -- "--resolution INT=11" "$work/out" && pass || fail "map --help: no --resolution INT"
if grep -q " TEXT" "$work/out"; then fail "map --help still shows TEXT: $(grep ' TEXT' "$work/out")"; else pass; fi
expect version 0 "forage 0.1.0" "$forage" --version

# Progress into a log: plain lines, no carriage returns.
"$forage" map "$source_dir/tests/data/reference-walker.genome" --resolution 5 --timer 1 --threads 2 --out "$work/m.png" 2>"$work/progress.log" >/dev/null
grep -q "map: 24/24 simulations" "$work/progress.log" && pass || fail "no progress in the log: $(cat "$work/progress.log")"
if grep -q $'\r' "$work/progress.log"; then fail "the log holds carriage returns"; else pass; fi
"$forage" evolve --population 6 --generations 2 --db "$work/s.db" 2>"$work/evolve.log" >/dev/null
grep -q "repeat 1 of 1" "$work/evolve.log" && ! grep -q $'\r' "$work/evolve.log" && pass || fail "evolve's log: $(head -c 300 "$work/evolve.log")"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
