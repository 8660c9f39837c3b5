#!/usr/bin/env bash
# Figures fit for a paper: maps with axes in metres, the organism at the origin, reached cells
# dotted and a conditional map's first food ringed; profiles labelled in percent with absent
# (not zero) undefined ratios; histories labelled with the median drawn; --scale MIN,MAX fixes
# a map's colours; *.svg writes SVG; --data writes the plotted numbers; outputs never reach
# inputs.
# Usage: figures_test.sh FORAGE SOURCE_DIR
set -u
forage=$1
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
source "$(dirname "${BASH_SOURCE[0]}")/../harness.sh"
cd "$work" || exit 1
forager=$source_dir/tests/data/demo-forager.genome
walker=$source_dir/tests/data/reference-walker.genome

expect map-svg 0 "map written to m.svg" "$forage" map "$forager" --resolution 5 --threads 2 --out m.svg --data m.csv
head -c 200 m.svg | grep -q "<svg " && pass || fail "m.svg is not SVG: $(head -c 100 m.svg)"
for label in ">x (m)<" ">y (m)<" ">-10<" ">10<" ">0<" ">heading<" "m/s (toward)<" "m/s (away)<"; do
  grep -qF "$label" m.svg && pass || fail "the map lacks the label $label"
done
cells=$(($(wc -l <m.csv) - 1))
[ "$cells" = 24 ] && pass || fail "m.csv has $cells cells, expected 24"
head -1 m.csv | grep -q "^cell,x_m,y_m,speed_m_per_s,absorbed,missed_first,seconds" && pass || fail "m.csv header: $(head -1 m.csv)"
reached=$(awk -F, 'NR > 1 && $5 == 1' m.csv | wc -l)
dots=$(grep -c 'width="30" height="30" fill="#ffffff"' m.svg)
[ "$reached" -gt 0 ] && [ "$dots" = "$reached" ] && pass || fail "$reached cells reached but $dots dots drawn"
"$forage" map "$forager" --resolution 5 --threads 2 --json 2>/dev/null >m.json
/usr/bin/python3 - m.json m.csv <<'PY' && pass || fail "--data differs from --json"
import csv, json, sys
cells = json.load(open(sys.argv[1]))
rows = list(csv.DictReader(open(sys.argv[2], newline="")))
assert len(cells) == len(rows)
for c, r in zip(cells, rows):
    assert float(r["x_m"]) == c["x"] and float(r["y_m"]) == c["y"]
    assert float(r["speed_m_per_s"]) == c["speed"] and (r["absorbed"] == "1") == c["absorbed"]
PY
expect conditional 0 "map written" "$forage" map "$walker" --resolution 3 --timer 1 --conditional 1,0 --threads 2 --out c.svg
grep -qF ">first food<" c.svg && pass || fail "the conditional map does not mark the first food"

# --scale fixes the colours: the same map under two scales differs, under the same one not.
"$forage" map "$walker" --resolution 3 --timer 1 --threads 2 --scale -1,1 --out s1.png >/dev/null 2>&1
"$forage" map "$walker" --resolution 3 --timer 1 --threads 2 --scale -1,1 --out s1again.png >/dev/null 2>&1
"$forage" map "$walker" --resolution 3 --timer 1 --threads 2 --scale -0.01,0.01 --out s2.png >/dev/null 2>&1
cmp -s s1.png s1again.png && ! cmp -s s1.png s2.png && pass || fail "--scale does not fix the colour scale"
expect scale-printed 0 "colour scale -0.500 to +2.000 m/s" "$forage" map "$walker" --resolution 3 --timer 1 --threads 2 --scale -0.5,2 --out s3.png
expect scale-order 1 "--scale: '1,-1' is not MIN,MAX in m/s with MIN < 0 < MAX" "$forage" map "$walker" --scale 1,-1 --out x.png
expect scale-text 1 "--scale: 'fast' is not a speed > 0" "$forage" map "$walker" --scale fast --out x.png
expect scale-nan 1 "--scale: 'nan,1'" "$forage" map "$walker" --scale nan,1 --out x.png

# Profiles: percent and ratio labelled; a ratio after a rate of 0 is absent, not 0.
expect profile 0 "profile written to p.svg" "$forage" profile "$walker" --foods 3 --trials 4 --timer 1 --threads 2 --out p.svg --data p.csv
grep -qF ">success (% of trials)<" p.svg && grep -qF ">ratio<" p.svg && grep -qF ">50 %<" p.svg && pass || fail "the profile lacks its labels"
[ "$(sed -n 3p p.csv)" = $'2,0,\r' ] && pass || fail "p.csv: an undefined ratio is not empty: $(sed -n 3p p.csv)"
"$forage" profile "$walker" --foods 3 --trials 4 --timer 1 --threads 2 --json 2>/dev/null | grep -q '"k": 2, "success": 0, "ratio": null' && pass || fail "profile --json: an undefined ratio is not null"
"$forage" profile "$walker" --foods 3 --trials 4 --timer 1 --threads 2 2>/dev/null | grep -q "^2 .* -$" && pass || fail "the profile table shows an undefined ratio as a number"

# Histories: fitness, generation and the median.
"$forage" evolve --population 8 --generations 3 --seed 2 --db s.db >/dev/null 2>&1
expect history 0 "plot written to h.svg" "$forage" history --run 1 --db s.db --plot h.svg --data h.csv
for label in ">fitness (log scale)<" ">generation<" ">median<" ">best<" ">mean<"; do
  grep -qF "$label" h.svg && pass || fail "the history plot lacks $label"
done
head -1 h.csv | grep -q "^generation,best,mean,median" && [ "$(($(wc -l <h.csv) - 1))" = 3 ] && pass || fail "h.csv: $(head -2 h.csv)"
expect history-png 0 "plot written to h.png" "$forage" history --run 1 --db s.db --plot h.png
head -c 8 h.png | od -An -c | grep -q "P   N   G" && pass || fail "h.png is not a PNG"

# Outputs never reach inputs.
before=$(sha256sum s.db)
expect data-is-store 1 "--data" "$forage" history --run 1 --db s.db --data s.db
expect data-is-plot 1 "--data" "$forage" history --run 1 --db s.db --plot same.png --data same.png
expect map-data-is-genome 1 "--data" "$forage" map "$walker" --resolution 3 --timer 1 --data "$walker"
[ "$(sha256sum s.db)" = "$before" ] && pass || fail "a refused --data changed the store"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
