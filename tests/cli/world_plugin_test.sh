#!/usr/bin/env bash
# A world senses as its founders evolved to: seeded from an evolution whose sensor set is a
# plugin's (the example plugin `bearing`), the world senses with it, records the plugin with its
# experiment, and refuses to found, resume or replay without it, naming the plugin; with it,
# an epoch replays identically.
# Usage: world_plugin_test.sh FORAGE_BINARY BEARING_PLUGIN SOURCE_DIR
set -u
forage=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
bearing=$(cd "$(dirname "$2")" && pwd)/$(basename "$2")
source_dir=$(cd "$3" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0
failed=0
fail() { echo "FAIL: $*"; failed=$((failed + 1)); }
pass() { passed=$((passed + 1)); }
cd "$work"

sed -e 's/^timer = 10.0/timer = 4.0\nsensors = "bearing"/' "$source_dir/experiments/demo/default.toml" > bearing.toml
"$forage" --plugin "$bearing" evolve --config bearing.toml --generations 2 --population 12 --db p.db > evolve.out 2>&1 && pass || fail "evolve with bearing: $(tail -3 evolve.out)"
cat > world.toml <<'TOML'
[world]
seconds = 6.0
size = 14.0
epoch = 2.0
census = 1.0
[food]
patches = 3
[population]
founders = 6
cap = 20
TOML
before=$(sqlite3 p.db "SELECT COUNT(*) FROM runs")
"$forage" world --config world.toml --db p.db > nop.out 2>&1 && fail "a world of bearing founders ran without the plugin" || { grep -q "bearing" nop.out && pass || fail "refusal without the plugin does not name it: $(cat nop.out)"; }
[ "$(sqlite3 p.db 'SELECT COUNT(*) FROM runs')" = "$before" ] && pass || fail "a refused world left a run in the store"
"$forage" --plugin "$bearing" world --config world.toml --db p.db --seconds 4 > world.out 2>&1 && pass || fail "world with bearing: $(tail -3 world.out)"
experiment=$(sqlite3 p.db "SELECT experiment_id FROM runs r JOIN worlds w ON w.run_id = r.id")
sqlite3 p.db "SELECT config_text FROM experiments WHERE id = $experiment" | grep -qx 'sensors = "bearing"' && pass || fail "the world's stored config does not name its sensor set"
sqlite3 p.db "SELECT name FROM experiment_plugins WHERE experiment_id = $experiment" | grep -qx bearing && pass || fail "the world's experiment does not record the plugin"
# The world's lines join the evolution's: every founder hangs under the seed organism, in the
# store and in the ALife phylogeny export, where world organisms carry their death time.
best=$(sqlite3 p.db "SELECT organism_id FROM evaluations WHERE valid = 1 ORDER BY generation DESC, fitness DESC, organism_id LIMIT 1")
[ "$(sqlite3 p.db "SELECT COUNT(*) FROM world_births b JOIN organisms o ON o.id = b.organism_id WHERE b.step = 0 AND o.parent1 = $best")" = 6 ] && pass || fail "the founders do not hang under the seed organism $best"
"$forage" export phylogeny --db p.db --out phylogeny.csv > /dev/null 2>&1 && pass || fail "export phylogeny"
founder=$(sqlite3 p.db "SELECT MIN(organism_id) FROM world_births")
grep -q "^$founder,\"\?\[$best\]" phylogeny.csv && pass || fail "phylogeny: founder $founder does not name $best: $(grep "^$founder," phylogeny.csv)"
dead=$(sqlite3 p.db "SELECT organism_id || ',' || step * 0.02 FROM world_deaths LIMIT 1")
[ -z "$dead" ] || { python3 - phylogeny.csv "$dead" <<'PY' && pass || fail "phylogeny: a dead world organism's destruction_time is not its death"
import csv, sys
organism, died = sys.argv[2].split(",")
row = next(r for r in csv.DictReader(open(sys.argv[1])) if r["id"] == organism)
sys.exit(0 if abs(float(row["destruction_time"]) - float(died)) < 1e-9 and row["time_unit"] == "second" else 1)
PY
}
"$forage" resume --db p.db --seconds 6 > rnop.out 2>&1 && fail "resume without the plugin ran" || { grep -q "bearing" rnop.out && pass || fail "resume without the plugin: $(cat rnop.out)"; }
"$forage" --plugin "$bearing" resume --db p.db --seconds 6 > resume.out 2>&1 && grep -q "1 world(s) resumed" resume.out && pass || fail "resume with the plugin: $(cat resume.out)"
"$forage" replay world --db p.db --epoch 1 > pnop.out 2>&1 && fail "replay without the plugin ran" || { grep -q "bearing" pnop.out && pass || fail "replay without the plugin: $(cat pnop.out)"; }
"$forage" --plugin "$bearing" replay world --db p.db --epoch 1 > replay.out 2>&1 && grep -q "^identical" replay.out && pass || fail "replay with the plugin: $(cat replay.out)"
# A config may name the seed's set, never another.
sed 's/^seconds = 6.0/seconds = 6.0\nsensors = "paper2"/' world.toml > other.toml
"$forage" --plugin "$bearing" world --config other.toml --db p.db > other.out 2>&1 && fail "a world.sensors other than the seed's was accepted" || { grep -q "world.sensors" other.out && pass || fail "other sensors: $(cat other.out)"; }

echo "world_plugin_test: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
