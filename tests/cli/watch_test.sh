#!/usr/bin/env bash
# forage watch end to end, in a real browser (Debian's headless Chromium, software WebGL): the
# page loads with no error, shows as many frames as steps were simulated, and draws the
# creature (a screenshot differs from one with the creature hidden); a stored organism's
# trajectory is checked against the store; the page is the same bytes twice; bad inputs are
# refused with nothing written.
# Usage: watch_test.sh FORAGE SOURCE_DIR
set -u
forage=$1
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
source "$(dirname "${BASH_SOURCE[0]}")/../harness.sh"
cd "$work" || exit 1
walker=$source_dir/tests/data/reference-walker.genome
browser() {  # browser ARGS... URL: headless Chromium with software WebGL, its log on stderr
  chromium --headless --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader \
    --enable-logging=stderr --v=0 --window-size=800,600 --virtual-time-budget=3000 "$@" 2>>browser.log
}

expect watch-genome 0 "wrote w.html: 4 simulation(s), 2400 frames" "$forage" watch "$walker" --out w.html
"$forage" watch "$walker" --out again.html >/dev/null 2>&1
cmp -s w.html again.html && pass || fail "two pages of the same evaluation differ"
# (three.js credits sites in its comments; what would load is a src or href.)
if grep -qE '(src|href)="(https?:)?//' w.html; then fail "the page loads from the network"; else pass; fi

# Without --sim the page opens on the first simulation that absorbs food: the stage-1 steerer
# reaches a food 5 m away in 30 s only toward 135 degrees (sim 3) of the eight.
steerer=$source_dir/tests/data/stage1-steerer.genome
absorbed=$("$forage" eval "$steerer" --food-distance 5 --timer 30 --directions 8 --json |
  python3 -c "import json, sys; print([s['foods_absorbed'] for s in json.load(sys.stdin)['simulations']])")
[ "$absorbed" = "[0, 0, 0, 1, 0, 0, 0, 0]" ] && pass || fail "the steerer's absorptions changed: $absorbed"
expect watch-opens 0 "it opens on sim 3 (1 of 2 foods absorbed)" \
  "$forage" watch "$steerer" --food-distance 5 --timer 30 --directions 8 --out opens.html
grep -q '"initial_simulation": 3,' opens.html && pass || fail "the page does not open on sim 3"
expect watch-sim0 0 "it opens on sim 0 (0 of 1 foods absorbed)" \
  "$forage" watch "$steerer" --food-distance 5 --timer 30 --directions 8 --sim 0 --out zero.html

# The food-blind twin: toward 90 degrees only the intact steerer reaches a food 4 m away in 30 s.
expect watch-intact 0 "it opens on sim 2 (1 of 2 foods absorbed)" \
  "$forage" watch "$steerer" --food-distance 4 --timer 30 --directions 8 --out intact.html
expect watch-blind 0 "it opens on sim 3 (1 of 2 foods absorbed)" \
  "$forage" watch "$steerer" --food-distance 4 --timer 30 --directions 8 --ablation decoy --out blind.html
grep -q "food sensors ablated (decoy)" blind.html && pass || fail "the blind page does not say it is ablated"
expect watch-bad-ablation 1 "--ablation" "$forage" watch "$steerer" --ablation none --out bad.html
[ -e bad.html ] && fail "a refused watch wrote bad.html" || pass

# Frames: the settle steps (2 s at 50 Hz) plus the steps eval counts, for the simulation shown.
steps=$("$forage" eval "$walker" --json | python3 -c "import json, sys; print(json.load(sys.stdin)['simulations'][2]['steps'])")
"$forage" watch "$walker" --sim 2 --out s2.html >/dev/null 2>&1
browser --dump-dom "file://$work/s2.html#paused" >dom.html
grep -q 'data-ready="1"' dom.html && pass || fail "the page never finished loading: $(tail -5 browser.log)"
frames=$(grep -o 'id="frame-count">[0-9]*' dom.html | grep -o '[0-9]*$')
[ "$frames" = "$((100 + steps))" ] && pass || fail "the page shows ${frames:-no} frames, $((100 + steps)) steps were simulated"
grep -q 'id="errors"></div>' dom.html && pass || fail "the page reported errors: $(grep -o 'id="errors">[^<]*' dom.html)"
if grep -qi "uncaught\|CONSOLE.*error" browser.log; then fail "console errors: $(grep -i 'uncaught\|CONSOLE' browser.log | head -3)"; else pass; fi

# The creature is drawn: the same frame with the creature hidden looks different.
browser --screenshot="$work/shown.png" "file://$work/w.html#paused" >/dev/null
browser --screenshot="$work/hidden.png" "file://$work/w.html#paused-no-creature" >/dev/null
[ -s shown.png ] && [ -s hidden.png ] && ! cmp -s shown.png hidden.png && pass ||
  fail "the screenshot does not show the creature (shown and hidden look the same)"

# A stored organism: checked against the store.
"$forage" evolve --population 8 --generations 3 --seed 2 --db s.db >/dev/null 2>&1
organism=$("$forage" sql "SELECT organism_id FROM evaluations WHERE valid = 1 ORDER BY fitness DESC LIMIT 1" --db s.db | tail -1)
expect watch-stored 0 "matches the store" "$forage" watch "$organism" --db s.db --out o.html
grep -q "organism $organism, generation" o.html && pass || fail "the page does not name the organism"
first=$("$forage" sql "SELECT min(generation) FROM evaluations WHERE organism_id = $organism" --db s.db | tail -1)
expect watch-generation 0 "matches the store (generation $first of run 1)" "$forage" watch "$organism" --db s.db --generation "$first" --out o0.html
cp s.db t.db
for t in $(sqlite3 t.db "SELECT name FROM sqlite_master WHERE type = 'trigger'"); do sqlite3 t.db "DROP TRIGGER $t"; done
sqlite3 t.db "UPDATE evaluation_rows SET trajectory_hash = zeroblob(8) WHERE organism_id = $organism"
expect watch-tampered 1 "the trajectory differs from the store (stored 0000000000000000" "$forage" watch "$organism" --db t.db --out t.html

# Refusals, with nothing written.
before=$(sha256sum s.db)
expect out-is-store 1 "--out" "$forage" watch "$organism" --db s.db --out s.db
[ "$(sha256sum s.db)" = "$before" ] && pass || fail "watch --out s.db changed the store"
expect out-is-genome 1 "--out" "$forage" watch "$walker" --out "$walker"
expect sim-range 1 "--sim 4: the evaluation has simulations 0..3" "$forage" watch "$walker" --sim 4 --out x.html
expect spec-on-organism 1 "--description applies to a genome file" "$forage" watch "$organism" --db s.db --description "$source_dir/descriptions/ctrnn-walker.desc" --out x.html
expect generation-on-file 1 "--generation applies to a stored organism" "$forage" watch "$walker" --generation 1 --out x.html
expect no-organism 1 "no organism 99999 in s.db" "$forage" watch 99999 --db s.db --out x.html
printf 'not a genome\n' >bad.genome
expect bad-genome 1 "bad.genome:1:1" "$forage" watch bad.genome --out x.html
expect huge 1 "more than a page can carry" "$forage" watch "$walker" --directions 8 --foods 100 --timer 600 --out x.html
expect no-out 1 "--out is required" "$forage" watch "$walker"
expect empty-out 1 "--out" "$forage" watch "$walker" --out ''
[ ! -e x.html ] && pass || fail "a refused watch wrote x.html"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
