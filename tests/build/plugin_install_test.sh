#!/usr/bin/env bash
# The plugin API stands alone: after cmake --install, the example plugins (a fitness function,
# a sensor set and a controller) build from the installed sources with nothing but the flags
# `pkg-config --cflags forage-plugin` gives (no header of the checkout), the installed forage
# loads them, and a store evolved with the sensor set verifies, replays as identical, and is
# refused without the plugin. Built as docs/plugins.md says, the same source gives the same
# bytes, and so the same recorded file hash, in any folder.
# Usage: plugin_install_test.sh BUILD_DIR
set -u
build=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
source "$(dirname "${BASH_SOURCE[0]}")/../harness.sh"
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" > "$work/install.log" 2>&1 && pass || fail "cmake --install failed: $(tail -3 "$work/install.log")"
forage=$prefix/bin/forage
export PKG_CONFIG_PATH=$prefix/share/pkgconfig
for f in include/forage/plugin.h include/forage/engine/sim/sensor_set.h share/pkgconfig/forage-plugin.pc \
  share/forage/plugins/displacement/displacement.cpp share/forage/plugins/bearing/bearing.cpp \
  share/forage/plugins/ctrnn-tanh/ctrnn-tanh.cpp; do
  [ -e "$prefix/$f" ] && pass || fail "not installed: $f"
done
cflags=$(pkg-config --cflags forage-plugin) && pass || fail "pkg-config does not know forage-plugin"
includedir=$(pkg-config --variable=includedir forage-plugin)

# build DIR NAME: the installed example NAME, built in DIR as docs/plugins.md says.
build_plugin() {
  mkdir -p "$1" && cp "$prefix/share/forage/plugins/$2/$2.cpp" "$1/" &&
    (cd "$1" && g++ -O2 -g -shared $cflags -ffile-prefix-map="$PWD"=. \
      -ffile-prefix-map="$includedir"=forage-include "$2.cpp" -o "$2.so" 2> build.err)
}
build_plugin "$work/a/bearing" bearing && pass || fail "bearing does not build against the installed headers: $(head -5 "$work/a/bearing/build.err")"
build_plugin "$work/a/displacement" displacement && pass || fail "displacement does not build against the installed headers: $(head -5 "$work/a/displacement/build.err")"
build_plugin "$work/a/ctrnn-tanh" ctrnn-tanh && pass || fail "ctrnn-tanh does not build against the installed headers: $(head -5 "$work/a/ctrnn-tanh/build.err")"
build_plugin "$work/elsewhere/deeper/bearing" bearing && pass || fail "bearing does not build in another folder"
cmp -s "$work/a/bearing/bearing.so" "$work/elsewhere/deeper/bearing/bearing.so" && pass || fail "the same plugin built in two folders differs: its file hash would too"

cd "$work" || exit 1
expect listed 0 "sensors     bearing" "$forage" --plugin a/bearing/bearing.so --plugin a/displacement/displacement.so plugins
grep -q "displacement" "$work/out" && pass || fail "plugins: displacement not listed"
cat > bearing.toml <<'TOML'
[experiment]
seed = 5
generations = 2
[population]
size = 8
[selection]
elite = 1
roulette = 2
tournament = 1
[evaluation]
directions = 2
timer = 4.0
settle_time = 0.5
sensors = "bearing"
[plugins]
load = ["a/bearing/bearing.so"]
TOML
expect evolve 0 "stored in" "$forage" evolve --config bearing.toml --db s.db --threads 2
[ "$(sqlite3 s.db "SELECT name || ' ' || components FROM experiment_plugins")" = "bearing sensors bearing" ] && pass || fail "the store does not record the sensor set's plugin: $(sqlite3 s.db 'SELECT * FROM experiment_plugins')"
expect verify 0 "verified: no problem found" "$forage" --plugin a/bearing/bearing.so verify --db s.db --replay 3
expect replay 0 "identical" "$forage" --plugin a/bearing/bearing.so replay run 1 --db s.db
expect without 1 "plugin 'bearing' 1.0" "$forage" replay run 1 --db s.db
grep -q "is not loaded: give its file with --plugin FILE.so" "$work/out" && pass || fail "without the plugin: $(cat "$work/out")"
# The same evolution on one thread and through the elsewhere-built copy: the same rows.
sed 's#a/bearing/bearing.so#elsewhere/deeper/bearing/bearing.so#' bearing.toml > elsewhere.toml
expect evolve-elsewhere 0 "stored in" "$forage" evolve --config elsewhere.toml --db t.db --threads 1
rows() { sqlite3 "$1" "SELECT organism_id, fitness_bits, trajectory_hash FROM evaluations ORDER BY 1"; }
[ "$(rows s.db)" = "$(rows t.db)" ] && [ -n "$(rows s.db)" ] && pass || fail "a sensor set plugin gave other evaluations on one thread"
# A control: the same evolution sensing with the paper's set evaluates otherwise, so the
# plugin's sensors are what the brains read.
grep -v 'sensors = "bearing"' bearing.toml | grep -v '^\[plugins\]\|^load' > paper.toml
expect evolve-paper 0 "stored in" "$forage" evolve --config paper.toml --db p.db --threads 2
[ "$(rows s.db)" != "$(rows p.db)" ] && pass || fail "the bearing sensors changed no evaluation"

# A controller from a plugin: a description names it, its genomes carry the ctrnn's neurons, the
# store records it and replays with it; reading needs no plugin; the built-in ctrnn, the
# control, evaluates otherwise.
sed 's/^controller ctrnn$/controller ctrnn-tanh/' "$prefix/share/forage/descriptions/ctrnn-walker.desc" > tanh.desc
grep -q "^controller ctrnn-tanh$" tanh.desc && pass || fail "no controller line to change in ctrnn-walker.desc"
cp "$prefix/share/forage/descriptions/ctrnn-walker.desc" ctrnn.desc
write_config() {  # write_config DESCRIPTION PLUGINS...
  local description=$1; shift
  printf '[experiment]\nseed = 9\ngenerations = 2\ndescription = "%s"\n[population]\nsize = 8\n[selection]\nelite = 1\nroulette = 2\ntournament = 1\n[evaluation]\ndirections = 2\ntimer = 4.0\nsettle_time = 0.5\n' "$description"
  if [ $# -gt 0 ]; then printf '[plugins]\nload = ["%s"]\n' "$1"; fi
}
write_config tanh.desc a/ctrnn-tanh/ctrnn-tanh.so > tanh.toml
write_config ctrnn.desc > ctrnn.toml
expect tanh-evolve 0 "stored in" "$forage" evolve --config tanh.toml --db tanh.db --threads 2
[ "$(sqlite3 tanh.db "SELECT name || ' ' || components FROM experiment_plugins")" = "ctrnn-tanh controller ctrnn-tanh" ] && pass || fail "the store does not record the controller's plugin: $(sqlite3 tanh.db 'SELECT * FROM experiment_plugins')"
expect tanh-verify 0 "verified: no problem found" "$forage" --plugin a/ctrnn-tanh/ctrnn-tanh.so verify --db tanh.db --replay 3
expect tanh-replay 0 "identical" "$forage" --plugin a/ctrnn-tanh/ctrnn-tanh.so replay run 1 --db tanh.db
expect tanh-without 1 "plugin 'ctrnn-tanh' 1.0" "$forage" replay run 1 --db tanh.db
best=$(sqlite3 tanh.db "SELECT organism_id FROM evaluations WHERE valid = 1 ORDER BY fitness DESC, organism_id LIMIT 1")
expect tanh-show-without 0 "re-simulating it" "$forage" show "$best" --db tanh.db
grep -q "controller  *ctrnn-tanh\|ctrnn-tanh" "$work/out" && pass || fail "show: the genome's controller is not named: $(head -5 "$work/out")"
expect ctrnn-evolve 0 "stored in" "$forage" evolve --config ctrnn.toml --db ctrnn.db --threads 2
[ "$(rows tanh.db)" != "$(rows ctrnn.db)" ] && pass || fail "the tanh controller changed no evaluation"
# The same evolution again on one thread: the same rows.
expect tanh-again 0 "stored in" "$forage" evolve --config tanh.toml --db tanh1.db --threads 1
[ "$(rows tanh.db)" = "$(rows tanh1.db)" ] && pass || fail "a controller plugin gave other evaluations on one thread"
# A genome naming an unknown controller is refused where nothing stored excuses it.
sed 's/^controller ctrnn$/controller ctrnn-tanhh/' ctrnn.desc > typo.desc
write_config typo.desc > typo.toml
expect typo 1 "unknown controller 'ctrnn-tanhh'" "$forage" evolve --config typo.toml --db typo.db
finish
