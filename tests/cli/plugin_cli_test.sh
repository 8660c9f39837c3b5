#!/usr/bin/env bash
# Plugins end to end (docs/plugins.md): the example plugin loads from the build tree and its
# fitness is recomputed from what `eval --json` reports; an experiment evolved with it records
# the plugin, replays identically with it and is refused without it (replay, verify, resume,
# map), naming the plugin; a plugin for another ABI, a library that is no plugin, and paths
# that are no files are refused with messages naming them.
# A second test plugin registers a food placement; a store evolved with both records both.
# Plugins that crash while they load (a truncated file, a null write, an exception), and two
# plugins registering one name, are refused by name, and forage goes on unharmed. Reading
# commands read a plugin's store without the plugin.
# A sensor set plugin loads beside them; one whose layout a genome could not address is refused.
# Usage: plugin_cli_test.sh FORAGE DISPLACEMENT_SO BAD_ABI_SO NOT_A_PLUGIN_SO RING_SO
#        RING_COPY_SO CRASHING_SO THROWING_SO TOO_MANY_SENSORS_SO BEARING_SO
set -u
forage=$1
plugin=$2
bad_abi=$3
not_plugin=$4
ring=$5
ring_copy=$6
crashing=$7
throwing=$8
too_many=$9
bearing=${10}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
source "$(dirname "${BASH_SOURCE[0]}")/../harness.sh"
reference=$(cd "$(dirname "$0")/../data" && pwd)/reference-walker.genome

expect builtins 0 "built-in" "$forage" plugins
for row in "controller  sims " "controller  ctrnn " "sensors     paper " "fitness     a " \
  "placement   directional " "evaluator   local "; do
  grep -qF -- "$row" "$work/out" && pass || fail "forage plugins lacks the built-in row '$row'"
done
expect listed 0 "fitness     displacement    plugin displacement 1.0" "$forage" --plugin "$plugin" plugins
expect listed-file 0 "plugin displacement 1.0: " "$forage" --plugin="$plugin" plugins
expect twice-is-once 0 "displacement" "$forage" --plugin "$plugin" --plugin "$plugin" plugins
[ "$(grep -c '^plugin displacement' "$work/out")" = 1 ] && pass || fail "a plugin loaded twice is listed twice"

# The plugin's fitness is the mean of the per-simulation displacements eval --json reports.
"$forage" eval --json "$reference" >"$work/eval.json" || fail "eval --json"
mean=$(grep -o '"displacement": [-0-9.e]*' "$work/eval.json" | awk '{s += $2; n++} END {printf "%.12f", s / n}')
got=$("$forage" --plugin "$plugin" eval --json --fitness displacement "$reference" | grep -o '"fitness": [-0-9.e]*' | awk '{printf "%.12f", $2}')
[ -n "$mean" ] && [ "$mean" = "$got" ] && pass || fail "displacement fitness $got is not the mean displacement $mean"
expect unknown-without 1 "unknown fitness function 'displacement'" "$forage" eval --fitness displacement "$reference"

# An experiment evolved with the plugin, loaded by its config.
mkdir -p "$work/cfg"
cp "$plugin" "$work/cfg/displacement.so"
cat >"$work/cfg/walk.toml" <<'TOML'
[experiment]
seed = 3
generations = 3
[population]
size = 12
[evaluation]
fitness = "displacement"
directions = 1
timer = 2.0
settle_time = 0.5
[plugins]
load = ["displacement.so"]
TOML
expect evolve 0 "stored in" "$forage" evolve --config "$work/cfg/walk.toml" --db "$work/s.db" --threads 2
hash=$("$forage" --plugin "$work/cfg/displacement.so" plugins | awk '/^plugin displacement/ {print $NF}' | tr -d ')')
expect recorded 0 "displacement|1.0|$hash|fitness displacement" sqlite3 "$work/s.db" "SELECT name, version, file_hash, components FROM experiment_plugins"
expect canonical-leaves-plugins-out 0 "0" sqlite3 "$work/s.db" "SELECT instr(config_text, 'plugins') FROM experiments"
expect replay-with 0 "identical" "$forage" --plugin "$plugin" replay run 1 --db "$work/s.db"
expect verify-with 0 "verified: no problem found" "$forage" --plugin "$plugin" verify --db "$work/s.db" --replay 1
for cmd in "replay run 1" "verify" "resume" "map 5 --resolution 3 --out $work/map.png"; do
  # shellcheck disable=SC2086
  expect "refused-without: $cmd" 1 "was evolved with plugins this forage does not have:
  plugin 'displacement' 1.0 (file hash $hash; fitness displacement) is not loaded: give its file with --plugin FILE.so" \
    "$forage" $cmd --db "$work/s.db"
done
[ ! -e "$work/map.png" ] && pass || fail "map wrote an output without the plugin"
# The refused resume's execution says it was refused, not completed or failed.
expect refused-recorded 0 "refused" sqlite3 "$work/s.db" "SELECT outcome FROM executions WHERE event = 'end' AND command = 'resume' ORDER BY id DESC LIMIT 1"
# Reading needs no plugin: show, lineage and export read the store, and show says what
# re-simulating the organism would need.
expect show-without 0 "re-simulating it (replay, map, watch, eval --organism) needs:
  plugin 'displacement' 1.0 (file hash $hash; fitness displacement) is not loaded" "$forage" show 5 --db "$work/s.db"
expect show-genome-without 0 "hash " "$forage" show 5 --genome --db "$work/s.db"
expect lineage-without 0 "random" "$forage" lineage 5 --db "$work/s.db"
expect show-with 0 "evaluations (" "$forage" --plugin "$plugin" show 5 --db "$work/s.db"
grep -q "re-simulating it" "$work/out" && fail "show with the plugin still says it is needed" || pass
# Another build of the plugin (other bytes) is refused too.
cp "$plugin" "$work/other.so" && printf 'x' >>"$work/other.so"
expect refused-other 1 "differs from the loaded one: version 1.0, file hash" "$forage" --plugin "$work/other.so" replay run 1 --db "$work/s.db"

# A plugin's food placement, beside the other plugin's fitness: both are recorded.
sed 's/^directions = 1$/directions = 2\nplacement = "ring"/' "$work/cfg/walk.toml" >"$work/cfg/ring.toml"
expect evolve-ring 0 "stored in" "$forage" --plugin "$ring" evolve --config "$work/cfg/ring.toml" --db "$work/r.db" --threads 2
expect recorded-two 0 "ring|0.1|" sqlite3 "$work/r.db" "SELECT name, version, file_hash, components FROM experiment_plugins ORDER BY name"
grep -qF "displacement|1.0|" "$work/out" && grep -qF "|placement ring" "$work/out" && pass ||
  fail "both plugins not recorded: $(cat "$work/out")"
expect ring-replay 0 "identical" "$forage" --plugin "$ring" --plugin "$plugin" replay run 1 --db "$work/r.db"
expect ring-refused 1 "plugin 'ring' 0.1" "$forage" --plugin "$plugin" replay run 1 --db "$work/r.db"
expect ring-listed 0 "placement   ring" "$forage" --plugin "$ring" plugins
# The simulations really used the ring: directional placement would put simulation 0's first
# food on the x axis (|y| within the 1 cm noise), the ring at a drawn angle.
expect ring-foods 0 "1" sqlite3 "$work/r.db" "SELECT abs(json_extract(foods, '\$[0][1]')) > 0.5 FROM simulations WHERE sim = 0 ORDER BY organism_id LIMIT 1"

# What is not a usable plugin.
expect bad-abi 1 "built for plugin ABI version 3, but this forage has ABI version 2" "$forage" --plugin "$bad_abi" plugins
expect not-a-plugin 1 "not a forage plugin (it lacks forage_plugin_abi_version" "$forage" --plugin "$not_plugin" plugins
expect missing 1 "plugin $work/none.so: cannot open it" "$forage" --plugin "$work/none.so" plugins
expect device 1 "plugin /dev/null: a device, not a shared library file" "$forage" --plugin /dev/null plugins
expect directory 1 "a directory, not a shared library file" "$forage" --plugin "$work" plugins
printf 'not an ELF file' >"$work/text.so"
expect garbage 1 "plugin $work/text.so: cannot load it" "$forage" --plugin "$work/text.so" plugins
# Plugins that would take forage down are tested in a child process first.
for size in 200 4096 10000; do
  head -c $size "$plugin" >"$work/truncated-$size.so"
  expect truncated-$size 1 "plugin $work/truncated-$size.so: " "$forage" --plugin "$work/truncated-$size.so" plugins
  grep -qE "cannot load it|crashed while it loaded" "$work/out" && pass || fail "truncated-$size: $(cat "$work/out")"
done
expect crashing 1 "plugin $crashing: crashed while it loaded (SIGSEGV); forage tested it in a child process and did not load it" \
  "$forage" --plugin "$crashing" plugins
expect throwing 1 "plugin $throwing: its registration threw an exception: the plugin's own failure" \
  "$forage" --plugin "$throwing" plugins
expect too-many-sensors 1 "plugin $too_many: sensor set 'too-many' lays out 3 local and 3 global sensor(s) for 1 block(s) (at most 3 and 2" \
  "$forage" --plugin "$too_many" plugins
expect bearing 0 "plugin bearing 1.0" "$forage" --plugin "$bearing" --plugin "$plugin" plugins
grep -q "^sensors  *bearing" "$work/out" && pass || fail "bearing: not listed as a sensor set: $(cat "$work/out")"
expect crash-then-good 1 "crashed while it loaded" "$forage" --plugin "$crashing" --plugin "$plugin" plugins
expect two-of-one-name 1 "plugin $ring_copy: food placement 'ring' is already registered by plugin ring 0.1" \
  "$forage" --plugin "$ring" --plugin "$ring_copy" plugins
expect one-of-the-name 0 "placement   ring" "$forage" --plugin "$ring_copy" plugins
sed 's/displacement.so/absent.so/' "$work/cfg/walk.toml" >"$work/cfg/bad.toml"
expect config-missing-plugin 1 "plugin $work/cfg/absent.so: cannot open it" \
  "$forage" evolve --config "$work/cfg/bad.toml" --db "$work/t.db"
[ ! -e "$work/t.db" ] && pass || fail "a refused plugin still created a store"

finish
