#!/usr/bin/env bash
# Figures fit for a paper: maps with axes in metres, the organism at the origin, reached cells
# dotted and a conditional map's first food ringed; profiles labelled in percent with absent
# (not zero) undefined ratios; histories and censuses with round ticks and titles that name the
# stage, run, world or organism; --scale MIN,MAX fixes a map's colours; every figure as PNG, SVG
# (text kept as text) or PDF, at --size and --dpi, the same bytes every time; another extension
# refused by name; --data writes the plotted numbers; outputs never reach inputs.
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
for label in ">x (m)<" ">y (m)<" ">-10<" ">-5<" ">10<" ">0<" ">start, heading +x<" "m/s (toward)<" "(away)<" \
  ">food reached<" ">genome " ": foraging map<" "5 x 5 grid, 24 cells"; do
  grep -qF "$label" m.svg && pass || fail "the map lacks the label $label"
done
cells=$(($(wc -l <m.csv) - 1))
[ "$cells" = 24 ] && pass || fail "m.csv has $cells cells, expected 24"
head -1 m.csv | grep -q "^cell,x_m,y_m,speed_m_per_s,absorbed,missed_first,seconds" && pass || fail "m.csv header: $(head -1 m.csv)"
reached=$(awk -F, 'NR > 1 && $5 == 1' m.csv | wc -l)
# A reached cell's dot and the legend's key are white circles with a black rim.
dots=$(grep -c '<circle .*fill="#ffffff" stroke="#000000"' m.svg)
[ "$reached" -gt 0 ] && [ "$dots" = "$((reached + 1))" ] && pass || fail "$reached cells reached but $dots dots drawn (with the legend's)"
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
grep -qF ">first food at (1, 0) m<" c.svg && grep -qF ">first food missed<" c.svg && pass || fail "the conditional map does not mark the first food"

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
for label in ">success (% of trials)<" ">ratio<" ">100<" ">20<" ">k, food sources reached<" ": foraging profile<" "4 trials of 3 random food sources"; do
  grep -qF "$label" p.svg && pass || fail "the profile lacks $label"
done
[ "$(sed -n 3p p.csv)" = $'2,0,\r' ] && pass || fail "p.csv: an undefined ratio is not empty: $(sed -n 3p p.csv)"
"$forage" profile "$walker" --foods 3 --trials 4 --timer 1 --threads 2 --json 2>/dev/null | grep -q '"k": 2, "success": 0, "ratio": null' && pass || fail "profile --json: an undefined ratio is not null"
"$forage" profile "$walker" --foods 3 --trials 4 --timer 1 --threads 2 2>/dev/null | grep -q "^2 .* -$" && pass || fail "the profile table shows an undefined ratio as a number"

# Histories: fitness, generation and the median.
"$forage" evolve --population 8 --generations 3 --seed 2 --db s.db >/dev/null 2>&1
expect history 0 "plot written to h.svg" "$forage" history --run 1 --db s.db --plot h.svg --data h.csv
for label in ">fitness<" ">generation<" ">median<" ">best<" ">mean<" ">run 1: stage 'built-in demo' (experiment 1), repeat 0<" ">0<" ">1<" ">2<"; do
  grep -qF "$label" h.svg && pass || fail "the history plot lacks $label"
done
grep -q 'font-family="DejaVu Sans' h.svg && pass || fail "the SVG names no proportional font"
# Every tick of a linear axis is a round number: 1, 2 or 5 times a power of ten.
/usr/bin/python3 - h.svg <<'PY' && pass || fail "a tick label is not a round number"
import re, sys
svg = open(sys.argv[1]).read()
for label in re.findall(r'text-anchor="middle" fill="#191919">([-0-9.]+)</text>', svg):
    v = abs(float(label))
    if v == 0: continue
    while v >= 10: v /= 10
    while v < 1: v *= 10
    assert round(v, 6) in (1, 2, 5) or float(label) == int(float(label)), label
PY
head -1 h.csv | grep -q "^generation,best,mean,median" && [ "$(($(wc -l <h.csv) - 1))" = 3 ] && pass || fail "h.csv: $(head -2 h.csv)"
expect history-png 0 "plot written to h.png" "$forage" history --run 1 --db s.db --plot h.png
head -c 8 h.png | od -An -c | grep -q "P   N   G" && pass || fail "h.png is not a PNG"
png_size() { /usr/bin/python3 -c 'import struct,sys; d=open(sys.argv[1],"rb").read(24); print("%dx%d" % struct.unpack(">II", d[16:24]))' "$1"; }
[ "$(png_size h.png)" = 800x480 ] && pass || fail "h.png is $(png_size h.png), not the default 800x480"
expect history-size 0 "plot written" "$forage" history --run 1 --db s.db --plot big.png --size 1200x700 --dpi 192
[ "$(png_size big.png)" = 2400x1400 ] && pass || fail "--size 1200x700 --dpi 192 gave $(png_size big.png)"
expect history-pdf 0 "plot written to h.pdf" "$forage" history --run 1 --db s.db --plot h.pdf
"$forage" history --run 1 --db s.db --plot again.pdf >/dev/null
head -c 5 h.pdf | grep -q "%PDF-" && cmp -s h.pdf again.pdf && pass || fail "h.pdf is not a PDF, or differs when drawn again"
expect stage-plot 0 "plot written to st.svg" "$forage" history --stage 1 --db s.db --plot st.svg
grep -qF ">stage 'built-in demo' (experiment 1): 1 repeat<" st.svg && grep -qF ">repeat 0 (run 1)<" st.svg && pass || fail "the stage plot does not name its stage and repeat"
# A world's census: time in seconds at round steps.
"$forage" world --db s.db --seconds 30 >/dev/null 2>&1
expect census 0 "plot written to w.svg" "$forage" history --world --db s.db --plot w.svg
for label in ">simulated time (s)<" ">population<" ">births<" ">deaths<" ">5<" ">30<" "): census<"; do
  grep -qF "$label" w.svg && pass || fail "the census lacks $label"
done
for format in png svg pdf; do
  "$forage" history --world --db s.db --plot "w1.$format" >/dev/null && "$forage" history --world --db s.db --plot "w2.$format" >/dev/null
  cmp -s "w1.$format" "w2.$format" && pass || fail "the census as $format differs when drawn again"
done

# Outputs never reach inputs; a figure forage cannot write, or a bad size, is refused before
# any work, the store unchanged.
before=$(sha256sum s.db)
expect plot-jpg 1 "--plot: out.jpg: forage draws figures as .png, .svg or .pdf, not .jpg" "$forage" history --run 1 --db s.db --plot out.jpg
expect map-tiff 1 "--out: m.tiff: forage draws figures as .png, .svg or .pdf, not .tiff" "$forage" map "$walker" --resolution 3 --out m.tiff
expect size-bad 1 "--size: '800' is not a figure size" "$forage" history --run 1 --db s.db --plot x.png --size 800
expect size-small 1 "--size: '20x20' is not a figure size" "$forage" profile "$walker" --out x.png --size 20x20
expect dpi-bad 1 "--dpi: 'nan' is not a resolution" "$forage" history --run 1 --db s.db --plot x.png --dpi nan
expect dpi-huge 1 "at most 100 million" "$forage" history --run 1 --db s.db --plot x.png --size 10000x10000 --dpi 1200
expect size-no-plot 1 "--size and --dpi shape the --plot figure; give --plot FILE too" "$forage" history --run 1 --db s.db --size 800x600
[ ! -e out.jpg ] && [ ! -e m.tiff ] && [ ! -e x.png ] && pass || fail "a refused figure was written"
expect data-is-store 1 "--data" "$forage" history --run 1 --db s.db --data s.db
expect data-is-plot 1 "--data" "$forage" history --run 1 --db s.db --plot same.png --data same.png
expect map-data-is-genome 1 "--data" "$forage" map "$walker" --resolution 3 --timer 1 --data "$walker"
[ "$(sha256sum s.db)" = "$before" ] && pass || fail "a refused --data changed the store"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
