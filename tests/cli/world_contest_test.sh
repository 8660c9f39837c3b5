#!/usr/bin/env bash
# End-to-end checks of ecology worlds: a patchy world founded by two lines (a forager and its
# food-blind twin). Each line's living, as history --world and the competition script report
# them, must match what a recursive SQL query finds in the stored births and deaths, and add
# up to the census's own count of the living; a world killed with -9 and resumed must equal an
# uninterrupted one row for row; an island world gives the same store on 1 and 2 threads; bad
# rival, patch, island and sensor settings are refused, naming the key, with no store made;
# the controls script sums up its four worlds as their stores say.
# Usage: world_contest_test.sh FORAGE_BINARY SOURCE_DIR
set -u
forage=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
source_dir=$(cd "$2" && pwd)
work=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null; rm -rf "$work"' EXIT
passed=0
failed=0
fail() { echo "FAIL: $*"; failed=$((failed + 1)); }
pass() { passed=$((passed + 1)); }
cd "$work"
cp "$source_dir/tests/data/demo-forager.genome" forager.genome

cat > contest.toml <<'TOML'
[world]
name = "contest"
seed = 4
seconds = 24.0
size = 14.0
epoch = 4.0
census = 2.0
[food]
patches = 4
patch_items = 4
patch_radius = 1.0
clearance = 0.5
energy = 40.0
[energy]
basal = 1.0
motor = 0.0001
reproduce_at = 110.0
max_age = 16.0
[population]
seed = ""
genome = "forager.genome"
founders = 4
cap = 30
[rival]
founders = 4
control = "food-blind"
TOML

dump() { sqlite3 "$1" .dump | grep -v "^INSERT INTO executions "; }

"$forage" world --config contest.toml --db whole.db > whole.out 2> whole.err && pass || fail "contest world: $(tail -3 whole.err)"
births=$(sqlite3 whole.db "SELECT COUNT(*) FROM world_births WHERE step > 0")
deaths=$(sqlite3 whole.db "SELECT COUNT(*) FROM world_deaths")
[ "$births" -ge 3 ] && [ "$deaths" -ge 3 ] && pass || fail "contest world: only $births births and $deaths deaths: the check below would test little"

# Each organism's line, by a recursive query over the stored births: founders 0-3 (in id
# order) are the population's, 4-7 the rival's; a child is in its parent's line.
lines_sql="WITH RECURSIVE founders (id, line) AS (
    SELECT organism_id, CASE WHEN ROW_NUMBER() OVER (ORDER BY organism_id) <= 4 THEN 0 ELSE 1 END
    FROM world_births WHERE step = 0),
  line (id, l) AS (SELECT id, line FROM founders UNION ALL
    SELECT o.id, line.l FROM organisms o JOIN line ON o.parent1 = line.id
    JOIN world_births b ON b.organism_id = o.id AND b.step > 0)
  SELECT c.seconds, SUM(line.l = 0), SUM(line.l = 1) FROM world_census c
  JOIN world_births b ON b.step <= c.step JOIN line ON line.id = b.organism_id
  LEFT JOIN world_deaths d ON d.organism_id = b.organism_id
  WHERE d.step IS NULL OR d.step > c.step GROUP BY c.step ORDER BY c.step"
sqlite3 -csv whole.db "$lines_sql" > sql_lines.csv
"$forage" history --world --db whole.db --data history.csv > history.out 2>&1 && pass || fail "history --world: $(cat history.out)"
head -1 history.csv | tr -d '\r' | grep -q ",population_line,rival_line,rival_share$" && pass || fail "history --world: no line columns: $(head -1 history.csv)"
# Censuses where nobody is alive have no SQL row: compare the censuses with someone alive.
awk -F, 'NR > 1 && $2 > 0 { printf "%s,%s,%s\n", $1, $8, $9 }' history.csv > history_lines.csv
[ -s sql_lines.csv ] && diff <(sed 's/\.0,/,/' sql_lines.csv) history_lines.csv > lines.diff && pass || fail "history's lines differ from the stored births: $(head -5 lines.diff)"
awk -F, 'NR > 1 && $8 + $9 != $2 { bad = 1 } END { exit bad }' history.csv && pass || fail "the lines' living do not add up to the census's population"
"$forage" history --world --db whole.db --json > history.json 2>&1 && grep -q '"rival_share"' history.json && pass || fail "history --world --json: no rival_share"
"$forage" history --world --db whole.db --plot lines.png > /dev/null 2>&1 && [ -s lines.png ] && pass || fail "history --world --plot"
"$forage" replay world --db whole.db --epoch 2 > replay.out 2>&1 && grep -q "^identical" replay.out && pass || fail "replay of a contest epoch: $(cat replay.out)"
"$forage" verify --db whole.db > verify.out 2>&1 && pass || fail "verify a contest world: $(tail -3 verify.out)"

# ---- the competition script's counts are the stored births' ----
bash "$source_dir/experiments/world/competition.sh" "$forage" script 60 "$work/forager.genome" "1 2" > script.out 2> script.err && pass || fail "competition.sh: $(tail -3 script.err)"
for seed in 1 2; do
  for line in 0 1; do
    name=$([ $line = 0 ] && echo steerer || echo blind)
    reported=$(awk -v s=$seed -v n=$name '$1 == s && $2 == n { print $3 }' script.out)
    stored=$(sqlite3 "script/contest-$seed.db" "SELECT COUNT(*) FROM world_births b JOIN organisms o ON o.id = b.organism_id
      LEFT JOIN world_deaths d ON d.organism_id = b.organism_id
      WHERE b.step <= 3000 AND (d.step IS NULL OR d.step > 3000) AND b.organism_id IN (
        WITH RECURSIVE line (id) AS (
          SELECT organism_id FROM (SELECT organism_id, ROW_NUMBER() OVER (ORDER BY organism_id) AS n
            FROM world_births WHERE step = 0) WHERE (n <= 5) = ($line = 0)
          UNION ALL SELECT o.id FROM organisms o JOIN line ON o.parent1 = line.id)
        SELECT id FROM line)")
    [ -n "$reported" ] && [ "$reported" = "$stored" ] && pass || fail "competition.sh seed $seed line $name: reported '$reported' at 1 min, the stored births give $stored"
  done
done
grep -q "^the steerer's line holds more than half of the living at the end in [0-2] of 2 seeds$" script.out && pass || fail "competition.sh: no verdict: $(tail -2 script.out)"

# ---- the controls script: four kinds, each in its own world, summed up ----
bash "$source_dir/experiments/world/controls.sh" "$forage" controls 30 "$work/forager.genome" "1" > controls.out 2> controls.err && pass || fail "controls.sh: $(tail -3 controls.err)"
for kind in steerer food-blind sessile walker; do
  alive=$(sqlite3 "controls/$kind-1.db" "SELECT population FROM world_epochs ORDER BY epoch DESC LIMIT 1")
  n=$([ "$alive" -gt 0 ] && echo 1 || echo 0)
  grep -q "^  $kind $n$" controls.out && pass || fail "controls.sh: '$kind' summary is not the store's ($n alive worlds): $(grep "^  $kind" controls.out)"
  grep -q "^$kind  *1 .* [0-9a-f]\{32\}$" controls.out && pass || fail "controls.sh: no row with a content hash for $kind"
done
sqlite3 controls/sessile-1.db "SELECT config_text FROM experiments" | grep -qx 'control = "sessile"' && pass || fail "controls.sh: the sessile world is not sessile"

# ---- kill -9 in the middle, resumed: the same store as the uninterrupted one ----
"$forage" world --config contest.toml --db killed.db > /dev/null 2>&1 &
pid=$!
for _ in $(seq 1 200); do
  # (sqlite3 would make the file if it were not there yet)
  [ -s killed.db ] && [ "$(sqlite3 killed.db 'SELECT COUNT(*) FROM world_epochs' 2>/dev/null || echo 0)" -ge 3 ] && break
  sleep 0.02
done
kill -9 $pid 2>/dev/null && killed=1 || killed=0
wait $pid 2>/dev/null
last=$(sqlite3 killed.db "SELECT MAX(epoch) FROM world_epochs")
echo "killed: $killed, at epoch $last of 6"
"$forage" resume --db killed.db > resume.out 2>&1 && pass || fail "resume a killed contest: $(tail -3 resume.out)"
[ "$(dump whole.db)" = "$(dump killed.db)" ] && pass || fail "a killed and resumed contest differs from the uninterrupted one"

# ---- islands: the same store on 1 and 2 threads ----
sed -e 's/^census = 2.0/census = 2.0\ncollisions = false\nislands = true/' -e 's/^founders = 4$/founders = 12/' \
  -e 's/^cap = 30/cap = 60/' contest.toml > islands.toml
"$forage" world --config islands.toml --db islands1.db --threads 1 > /dev/null 2> islands1.err && pass || fail "island world, 1 thread: $(tail -3 islands1.err)"
"$forage" world --config islands.toml --db islands2.db --threads 2 > /dev/null 2> islands2.err && pass || fail "island world, 2 threads: $(tail -3 islands2.err)"
[ "$(sqlite3 islands1.db 'SELECT MAX(population) FROM world_census')" -ge 16 ] && pass || fail "island world: too few organisms to share a step between threads"
[ "$(dump islands1.db)" = "$(dump islands2.db)" ] && pass || fail "an island world on 2 threads differs from 1 thread"
"$forage" replay world --db islands1.db --epoch 3 --threads 2 > ireplay.out 2>&1 && grep -q "^identical" ireplay.out && pass || fail "replay of an island epoch on 2 threads: $(cat ireplay.out)"
"$forage" world --config islands.toml --db islands3.db --threads x > threads.out 2>&1 && fail "--threads x accepted" || { grep -q "\-\-threads: 'x'" threads.out && [ ! -e islands3.db ] && pass || fail "--threads x: $(cat threads.out)"; }

# ---- bad settings: refused naming the key, no store made ----
bad() {  # bad NAME EXPECTED < CONFIG  (not in a pipeline: it counts in this shell)
  cat > "$1.toml"
  if "$forage" world --config "$1.toml" --db "$1.db" > "$1.out" 2>&1; then
    fail "$1: accepted"
  elif ! grep -q "$2" "$1.out"; then
    fail "$1: message lacks '$2': $(cat "$1.out")"
  elif [ -e "$1.db" ]; then
    fail "$1: a refused world left a store file behind"
  else
    pass
  fi
}
bad bad_control "rival.control" < <(sed 's/^control = "food-blind"/control = "blind"/' contest.toml)
bad too_many "exceeds population.cap" < <(sed 's/^founders = 4$/founders = 40/' contest.toml)
bad missing_rival "rival.genome" < <((cat contest.toml; echo 'genome = "missing.genome"'))
bad unknown_rival "rival.seed" < <((cat contest.toml; echo 'seed = "99999"'))
bad wide_patch "food.patch_radius" < <(sed 's/^patch_radius = 1.0/patch_radius = 9.0/' contest.toml)
bad nan_clearance "food.clearance" < <(sed 's/^clearance = 0.5/clearance = nan/' contest.toml)
bad colliding_islands "world.islands" < <(sed 's/^census = 2.0/census = 2.0\nislands = true/' contest.toml)
mkfifo fifo.genome
bad fifo_rival "rival.genome: ./fifo.genome: a FIFO" < <((cat contest.toml; echo 'genome = "fifo.genome"'))
head -c 300 /dev/urandom > binary.genome
bad binary_rival "rival.genome" < <((cat contest.toml; echo 'genome = "binary.genome"'))
bad unknown_sensors "world.sensors: no sensor set 'nope'" < <(sed 's/^census = 2.0/census = 2.0\nsensors = "nope"/' contest.toml)

echo "world_contest_test: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
