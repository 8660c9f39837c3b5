#!/usr/bin/env bash
# The bad-input catalogue (docs/bad-inputs.md), end to end: every command against careless
# and hostile inputs. Each row must exit non-zero, print its message, and leave every file
# of the work folder byte-identical (SQLite's -wal/-shm housekeeping and writer locks aside).
# Then the cases that need timing: a second writer through a link, kill -9 with the WAL
# deleted, SIGINT/SIGTERM/SIGHUP and resume, a read-only store read by another user.
# Usage: bad_inputs_test.sh FORAGE_BINARY SOURCE_DIR
set -u
forage=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
source_dir=$(cd "$2" && pwd)
work=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null; chmod -R u+w "$work" 2>/dev/null; rm -rf "$work"' EXIT
passed=0
failed=0
fail() { echo "FAIL: $*"; failed=$((failed + 1)); }
pass() { passed=$((passed + 1)); }
mkdir "$work/f"
cd "$work/f"

snapshot() {
  find . \( -type f -o -type l \) ! -name '*.lock' ! -name '*-shm' ! -name '*-wal' -print0 | sort -z |
    xargs -0 -r sha256sum 2>/dev/null
  find . -maxdepth 1 -printf '%f %y\n' | grep -v -e '\.lock ' -e '-shm ' -e '-wal ' | sort
}

# refuse_live NAME FRAGMENT COMMAND...: as refuse, for a store another process is writing.
refuse_live() {
  local name=$1 fragment=$2
  shift 2
  timeout 60 "$@" > "$work/out" 2> "$work/err" < /dev/null
  local rc=$?
  if [ $rc -eq 0 ]; then fail "$name: exit 0, expected a refusal"; return; fi
  grep -qF -- "$fragment" "$work/err" && pass || fail "$name: stderr lacks '$fragment': $(head -c 400 "$work/err")"
}

# refuse NAME FRAGMENT COMMAND...: non-zero exit, FRAGMENT on stderr, nothing changed.
refuse() {
  local name=$1 fragment=$2
  shift 2
  local before after rc
  before=$(snapshot)
  timeout 60 "$@" > "$work/out" 2> "$work/err" < /dev/null
  rc=$?
  after=$(snapshot)
  if [ $rc -eq 0 ]; then fail "$name: exit 0, expected a refusal"; return; fi
  if [ $rc -eq 124 ]; then fail "$name: hung (killed after 60 s)"; return; fi
  if [ $rc -ge 128 ]; then fail "$name: died of signal $((rc - 128)): $(head -c 300 "$work/err")"; return; fi
  if ! grep -qF -- "$fragment" "$work/err"; then
    fail "$name: stderr lacks '$fragment': $(head -c 400 "$work/err")"
    return
  fi
  if [ "$before" != "$after" ]; then
    fail "$name: files changed: $(diff <(echo "$before") <(echo "$after") | head -5)"
    return
  fi
  pass
}

# A small stage: 8 organisms, 1 direction, 2 s timers. Usage: stage_config NAME SEED GENERATIONS
stage_config() {
  printf '[experiment]\nname = "%s"\nseed = %s\ngenerations = %s\n[population]\nsize = 8\n' "$1" "$2" "$3"
  printf '[selection]\nelite = 2\nroulette = 2\ntournament = 0\n'
  printf '[evaluation]\ndirections = 1\ntimer = 2.0\nsettle_time = 0.5\n'
}

# ---- fixtures ----
stage_config tiny 3 3 > tiny.toml
"$forage" evolve --config tiny.toml --db s.db --threads 1 > /dev/null 2>&1 || fail "fixture: evolve"
"$forage" genome random --seed 7 > g.txt || fail "fixture: genome"
"$forage" genome random --seed 8 > h.txt
organism=$(sqlite3 s.db "SELECT MIN(organism_id) FROM evaluations WHERE valid = 1")
mkfifo fifo
mkdir folder
ln -s s.db store-link
ln -s missing dangling
ln s.db hard.db
: > empty.db
printf 'not a database at all, just text\n' > text.db
printf 'PK\003\004binary\000\001\002' > binary.txt
cp "$source_dir/descriptions/sims-walker.desc" walker.desc
printf '# a comment with a NUL \000 byte\n' | cat - walker.desc > nul.desc
cp s.db damaged.db
# Garbage over one b-tree page (an index's root), the same bytes every run.
page=$(sqlite3 damaged.db "SELECT rootpage FROM sqlite_master WHERE name = 'organisms_by_run'")
size=$(sqlite3 damaged.db "PRAGMA page_size")
head -c "$size" /dev/zero | tr '\0' 'x' | dd of=damaged.db bs="$size" seek=$((page - 1)) count=1 conv=notrunc 2> /dev/null
printf '[experiment]\nname = "a\\nb"\n' > newline-name.toml
printf '[experiment]\nname = "a\\u001b[2Jb"\n' > escape-name.toml
printf '[experiment]\nname = "a\\u0000b"\n' > nul-name.toml
printf '[experiment]\nname = "del\\u007f"\n' > del-name.toml

# ---- outputs never destroy inputs ----
refuse out-is-store "is s.db, an input" "$forage" map "$organism" --db s.db --out s.db --resolution 2 --timer 1
refuse out-is-store-link "an input of this command" "$forage" map "$organism" --db s.db --out store-link --resolution 2 --timer 1
refuse out-is-hard-link "an input of this command" "$forage" profile "$organism" --db s.db --out hard.db --trials 1 --foods 1
refuse out-is-wal "an input of this command" "$forage" map "$organism" --db s.db --out s.db-wal --resolution 2 --timer 1
refuse out-is-shm "an input of this command" "$forage" profile "$organism" --db s.db --out s.db-shm --trials 1
refuse plot-is-store "an input of this command" "$forage" history --run 1 --db s.db --plot s.db
refuse stage-plot-is-store "an input of this command" "$forage" history --stage tiny --db s.db --plot store-link
refuse map-out-is-genome "an input of this command" "$forage" map g.txt --out g.txt --resolution 2 --timer 1
refuse trace-is-genome "an input of this command" "$forage" eval g.txt --trace g.txt --timer 1
refuse trace-is-description "an input of this command" "$forage" eval g.txt --description walker.desc --trace walker.desc --timer 1
refuse convert-out-is-input "an input of this command" "$forage" genome convert g.txt --to binary --out g.txt
# A store that is not an input of the command is still never replaced, nor its side files.
refuse trace-onto-store "s.db is an SQLite database (a lineage store?)" "$forage" eval g.txt --trace s.db --timer 1
refuse convert-onto-store "is an SQLite database" "$forage" genome convert g.txt --to text --out s.db
refuse genome-map-onto-store "is an SQLite database" "$forage" map g.txt --db s.db --out s.db --resolution 2 --timer 1
refuse genome-map-onto-store-link "is an SQLite database" "$forage" map g.txt --out store-link --resolution 2 --timer 1
refuse trace-onto-wal "belongs to the SQLite database s.db" "$forage" eval g.txt --trace s.db-wal --timer 1
refuse watch-onto-journal "belongs to the SQLite database" "$forage" watch g.txt --out s.db-journal --timer 1 --directions 1
refuse out-fifo "is a FIFO" "$forage" genome convert g.txt --out fifo
refuse out-device "is a device" "$forage" eval g.txt --trace /dev/null --timer 1
refuse out-directory "is a directory" "$forage" history --run 1 --db s.db --plot folder
refuse out-dangling "dangling symbolic link" "$forage" genome convert g.txt --out dangling
refuse out-no-folder "no such folder" "$forage" genome convert g.txt --out nowhere/g.txt
refuse out-empty "--out: an empty path" "$forage" genome convert g.txt --out ''
refuse plot-empty "--plot: an empty path" "$forage" history --run 1 --db s.db --plot ''
refuse trace-empty "--trace: an empty path" "$forage" eval g.txt --trace ''
refuse stdout-full "cannot write to standard output" sh -c "'$forage' genome random --seed 1 > /dev/full"
refuse stdout-full-sql "cannot write to standard output" sh -c "'$forage' sql 'SELECT * FROM organisms' --db s.db > /dev/full"
refuse stdout-closed "cannot write to standard output" sh -c "'$forage' genome show g.txt >&-"

# ---- empty option values are mistakes, never "the default" ----
for args in "evolve --seed ''" "evolve --generations ''" "evolve --population ''" "world --seed ''" \
  "resume --seconds ''" "watch 1 --from ''" "export --run ''" "export --stage ''" "export --format ''" \
  "map 1 --conditional ''" "evolve --generations="; do
  eval "set -- $args"
  refuse "empty-value-$1-$2" "an empty value; give one" "$forage" "$@" --db s.db
done
refuse timer-denormal "--timer: 1e-320 s is outside" "$forage" map g.txt --timer 1e-320
# ---- option errors read like forage's own, with the nearest option ----
refuse option-typo "forage: error: The following arguments were not expected" "$forage" evolve --thread 2 --db new.db
grep -q "did you mean --threads" "$work/err" && pass || fail "option-typo: no did-you-mean: $(cat "$work/err")"
# ---- help, usage and --version to a full or closed stdout are errors too ----
refuse help-full "cannot write to standard output" sh -c "'$forage' help > /dev/full"
refuse help-command-full "cannot write to standard output" sh -c "'$forage' help evolve > /dev/full"
refuse option-help-full "cannot write to standard output" sh -c "'$forage' evolve --help > /dev/full"
refuse version-full "cannot write to standard output" sh -c "'$forage' --version > /dev/full"
refuse usage-closed "cannot write to standard output" sh -c "'$forage' >&-"

# ---- a finished world's store is left as it was by a refused resume, execution rows included ----
cp s.db wo.db
"$forage" world --db wo.db --seconds 30 > /dev/null 2>&1 || fail "world fixture"
before=$(sha256sum wo.db)
for seconds in nan -30 0 1e308 inf; do
  refuse "resume-seconds-$seconds" "$seconds" "$forage" resume --db wo.db --seconds "$seconds"
  grep -q "expected a number of seconds in\|is not a finite number" "$work/err" && pass || fail "resume --seconds $seconds: $(cat "$work/err")"
done
[ "$(sha256sum wo.db)" = "$before" ] && pass || fail "a refused resume --seconds changed the store"
printf '[world]\nname = "w\\u007fdel"\n' > del-world.toml
refuse world-name-del "world.name" "$forage" world --config del-world.toml --db wd.db
printf '[world]\nname = "w\\u009bc1"\n' > c1-world.toml
refuse world-name-c1 "world.name" "$forage" world --config c1-world.toml --db wd.db
[ ! -e wd.db ] && pass || fail "a refused world config left wd.db"
# ---- a FIFO where SQLite looks for a journal would block every command: refused instead ----
cp s.db fj.db
mkfifo fj.db-journal
refuse fifo-journal-show "fj.db-journal: a FIFO where SQLite keeps" timeout 20 "$forage" show 1 --db fj.db
refuse fifo-journal-evolve "fj.db-journal: a FIFO where SQLite keeps" timeout 20 "$forage" evolve --config tiny.toml --db fj.db
refuse fifo-journal-sql "fj.db-journal: a FIFO where SQLite keeps" timeout 20 "$forage" sql "SELECT 1" --db fj.db
rm -f fj.db-journal
# ---- user-supplied names are escaped in every message, never sent raw to the terminal ----
esc_name=$(printf 'n\033]0;title\007.db')
"$forage" evolve --config tiny.toml --db "$esc_name" --threads 1 > "$work/out" 2>&1
! grep -q "$(printf '\033')" "$work/out" && grep -qF 'n\x1b]0;title\x07.db' "$work/out" && pass || fail "a control character in a path reached the terminal raw"
"$forage" evolve --config tiny.toml --db "$esc_name" --threads 1 > "$work/out" 2> "$work/err"
grep -qF "appending experiment 2 to n\x1b]0;title\x07.db, which holds 1 already" "$work/err" && pass || fail "evolve on an existing store did not say it appends: $(head -2 "$work/err")"
# ---- an SQL text that starts with '-' goes after '--', and forage says so ----
refuse sql-dash "a value that starts with '-' goes after '--'" "$forage" sql "$(printf -- '--note\nSELECT 1')" --db s.db
"$forage" sql --db s.db -- "$(printf -- '--note\nSELECT 7')" > "$work/out" 2>&1 && grep -q 7 "$work/out" && pass || fail "sql after --: $(cat "$work/out")"

# ---- sql --time-limit holds inside one slow function call too ----
refuse sql-instr-time-limit "time limit of 1 s" timeout 60 "$forage" sql "SELECT instr(hex(zeroblob(30000000)) || 'b', hex(zeroblob(10000000)) || 'b')" --db s.db --time-limit 1
refuse sql-replace-time-limit "time limit of 1 s" timeout 60 "$forage" sql "SELECT length(replace(hex(zeroblob(30000000)), hex(zeroblob(10000000)) || 'b', 'x'))" --db s.db --time-limit 1
# ---- another user reads a store whose WAL is pending in a folder they cannot write ----
if [ "$(id -u)" = 0 ] && command -v setpriv > /dev/null; then
  mkdir -p ro-folder
  stage_config slow 5 5000 > slow.toml
  "$forage" evolve --config slow.toml --db ro-folder/live.db --threads 1 > /dev/null 2>&1 &
  live=$!
  for _ in $(seq 100); do [ -s ro-folder/live.db-wal ] && [ "$(sqlite3 ro-folder/live.db 'SELECT COUNT(*) FROM generations' 2>/dev/null)" -ge 2 ] 2>/dev/null && break; sleep 0.1; done
  kill -9 $live; wait $live 2> /dev/null
  rm -f ro-folder/live.db-shm
  chmod 755 ro-folder; chmod 644 ro-folder/*
  want=$(cp ro-folder/live.db wal-copy.db && cp ro-folder/live.db-wal wal-copy.db-wal && sqlite3 wal-copy.db "SELECT COUNT(*) FROM generations")
  got=$(setpriv --reuid=nobody --regid=nogroup --clear-groups "$forage" sql "SELECT COUNT(*) FROM generations" --db ro-folder/live.db --csv 2> "$work/err" | tail -1 | tr -d '\r')
  [ -n "$want" ] && [ "$got" = "$want" ] && pass || fail "a pending WAL in a folder the reader cannot write: read $got of $want generations: $(cat "$work/err")"
  [ ! -e ro-folder/live.db-shm ] && pass || fail "the reader wrote a -shm beside another user's store"
fi

# ---- figures are PNG, SVG or PDF; another extension is refused by name, before any work ----
refuse plot-gif "forage draws figures as .png, .svg or .pdf, not .gif" "$forage" history --run 1 --db s.db --plot out.gif
refuse map-jpg "forage draws figures as .png, .svg or .pdf, not .jpg" "$forage" map g.txt --resolution 2 --out x.jpg
[ ! -e out.gif ] && [ ! -e x.jpg ] && pass || fail "a refused figure was written"
# ---- a world's run is named as a world, with the command that reads it ----
world_run=$(sqlite3 wo.db "SELECT MAX(id) FROM runs")
refuse history-world-run "is an open world, not an evolution" "$forage" history --run "$world_run" --db wo.db
refuse export-world-run "use forage history --world --run $world_run" "$forage" export organisms --run "$world_run" --db wo.db
refuse export-csv-dropped "not expected: --csv" "$forage" export organisms --db s.db --csv

# ---- the store ----
refuse db-empty-path "--db: an empty path" "$forage" evolve --config tiny.toml --db ''
refuse db-empty-path-show "--db: an empty path" "$forage" show 1 --db ''
refuse config-empty-path "--config: an empty path" "$forage" evolve --config '' --db new.db
refuse damaged-evolve "the store is damaged" "$forage" evolve --config tiny.toml --db damaged.db
refuse damaged-resume "the store is damaged" "$forage" resume --db damaged.db
refuse empty-resume "an empty file, not a forage lineage store" "$forage" resume --db empty.db
refuse empty-migrate "an empty file, not a forage lineage store" "$forage" migrate --db empty.db
refuse empty-evolve "an empty file, not a forage lineage store" "$forage" evolve --config tiny.toml --db empty.db
refuse empty-show "an empty file, not a forage lineage store" "$forage" show 1 --db empty.db
refuse missing-resume "no such store (only evolve and stages create stores)" "$forage" resume --db none.db
refuse missing-key "no such store" "$forage" key --stage 1 --db none.db
refuse missing-map "no such store" "$forage" map 1 --db none.db --resolution 2
refuse text-store "not a forage lineage store (not an SQLite database)" "$forage" verify --db text.db
refuse fifo-store "a FIFO, expected a store file" "$forage" show 1 --db fifo
refuse fifo-store-evolve "a FIFO, expected a store file" "$forage" evolve --config tiny.toml --db fifo
refuse device-store "a device, expected a store file" "$forage" sql "SELECT 1" --db /dev/zero
refuse dangling-store "a dangling symbolic link" "$forage" evolve --config tiny.toml --db dangling
refuse folder-store "a directory, expected a store file" "$forage" lineage 1 --db folder
for case in newline escape nul del; do
  refuse "$case-in-name" "control character" "$forage" evolve --config "$case-name.toml" --db new.db
done

# ---- forage sql ----
for q in "" " " ";" "-- comment" "/* nothing */" " ; ; "; do
  refuse "sql-empty '$q'" "an empty statement" "$forage" sql "$q" --db s.db
done
refuse sql-printf-bomb "string or blob too big" "$forage" sql "SELECT printf('%.*c', 2000000000, 'x')" --db s.db
refuse sql-format-bomb "string or blob too big" "$forage" sql "SELECT format('%2000000000d', 1)" --db s.db
refuse sql-zeroblob "string or blob too big" "$forage" sql "SELECT zeroblob(1000000000)" --db s.db
refuse sql-repeat "string or blob too big" "$forage" sql "SELECT length(replace(hex(zeroblob(40000000)), '0', '00'))" --db s.db
refuse sql-write "refused" "$forage" sql "DELETE FROM organisms" --db s.db
refuse sql-two "one statement only" "$forage" sql "SELECT 1; SELECT 2" --db s.db

# ---- inputs ----
refuse fifo-genome "a FIFO, expected a regular file" "$forage" genome show fifo
refuse fifo-description "a FIFO, expected a regular file" "$forage" genome random --description fifo
refuse fifo-config "a FIFO, expected a regular file" "$forage" evolve --config fifo --db new.db
refuse fifo-stage-plan "a FIFO, expected a regular file" "$forage" stages --config fifo --db new.db
refuse device-genome "a device, expected a regular file" "$forage" eval /dev/zero
refuse folder-genome "a directory, expected a regular file" "$forage" genome show folder
refuse empty-genome-name "an empty path" "$forage" genome show ''
refuse nul-description "NUL byte in a comment" "$forage" description show nul.desc
refuse binary-genome "" "$forage" genome show binary.txt
refuse mutate-needs-seed "--seed is required" "$forage" genome mutate g.txt
refuse cross-needs-seed "--seed is required" "$forage" genome cross g.txt h.txt
refuse sql-id "not an id" "$forage" show "1 OR 1=1" --db s.db
refuse knockout-fifo "a FIFO, expected a regular file" "$forage" knockout fifo
refuse knockout-missing-store "no such store" "$forage" knockout 1 --db none.db
refuse knockout-unknown-organism "no organism 99999" "$forage" knockout 99999 --db s.db
refuse knockout-seed "--seed: '-1' is not an integer" "$forage" knockout g.txt --seed -1
refuse knockout-ablation "--ablation: 'none' is not an ablation (expected zero, frozen or decoy)" "$forage" knockout 1 --db s.db --ablation none
refuse eval-ablation "--ablation: 'NaN' is not an ablation" "$forage" eval g.txt --ablation NaN
refuse map-ablation "--ablation: 'ZERO' is not an ablation" "$forage" map 1 --db s.db --ablation ZERO
refuse assay-fifo "a FIFO, expected a regular file" "$forage" assay fifo
refuse assay-missing-store "no such store" "$forage" assay 1 --db none.db
refuse assay-unknown-organism "no organism 99999" "$forage" assay 99999 --db s.db
refuse assay-seeds-reversed "--seeds: '5-1' is not A-B with A <= B" "$forage" assay 1 --db s.db --seeds 5-1
refuse assay-seeds-nan "--seeds: 'nan' is not A-B" "$forage" assay 1 --db s.db --seeds nan
refuse assay-seeds-huge "at most 1000 seeds" "$forage" assay 1 --db s.db --seeds 1-99999999999
refuse assay-directions "directions 3 is not one of 1, 2, 4, 8" "$forage" assay 1 --db s.db --directions 3
refuse assay-directions-text "--directions: 'eight' is not an integer" "$forage" assay 1 --db s.db --directions eight
refuse assay-ablation "--ablation: 'blind' is not an ablation" "$forage" assay 1 --db s.db --ablation blind

# ---- a changed stage of a stage plan ----
mkdir plan
cp tiny.toml plan/one.toml
printf '[[stage]]\nname = "one"\nconfig = "one.toml"\n' > plan/plan.toml
"$forage" stages --config plan/plan.toml --db plan.db --threads 1 > /dev/null 2>&1 || fail "stage plan fixture"
sed -i 's/seed = 3/seed = 4/' plan/one.toml
refuse stage-config-changed "already holds experiment 1 of this name with config hash" "$forage" stages --config plan/plan.toml --db plan.db
[ "$(sqlite3 plan.db 'SELECT COUNT(*) FROM experiments')" = 1 ] && pass || fail "a changed stage created an experiment"

# ---- migrate binds the backup path ----
mkdir "it's here"
sqlite3 "it's here/o'ld.db" < "$(dirname "${BASH_SOURCE[0]}")/../data/engine3-store.sql"
sqlite3 "it's here/o'ld.db" "DROP TABLE executions; DROP TABLE experiment_plugins; DROP TABLE record_seals; ALTER TABLE maps DROP COLUMN context_hash; ALTER TABLE profiles DROP COLUMN context_hash; ALTER TABLE simulations DROP COLUMN end_reason; DROP TABLE knockout_results; DROP TABLE knockouts; PRAGMA user_version = 4;"
if "$forage" migrate --db "it's here/o'ld.db" > "$work/out" 2>&1 && [ -s "it's here/o'ld.db.v4.bak" ]; then pass; else fail "migrate with an apostrophe: $(cat "$work/out")"; fi
"$forage" verify --db "it's here/o'ld.db" > "$work/out" 2>&1 && pass || fail "verify after migrate: $(grep problem "$work/out" | head -3)"

# ---- verify: tampering is found, and named ----
tamper() {  # tamper NAME FRAGMENT SQL
  cp s.db t.db
  sqlite3 t.db "$3" 2> /dev/null
  if "$forage" verify --db t.db > "$work/out" 2>&1; then fail "verify passed $1"; return; fi
  grep -qF -- "$2" "$work/out" && pass || fail "verify $1: lacks '$2': $(grep problem "$work/out" | head -3)"
}
unlock() { echo "DROP TRIGGER $1_append_only_update; DROP TRIGGER $1_append_only_delete;"; }
tamper config-text "experiments row id 1: config_text does not match" "$(unlock experiments) UPDATE experiments SET config_text = replace(config_text, 'seed = 3', 'seed = 4')"
tamper description-text "description_text does not match" "$(unlock experiments) UPDATE experiments SET description_text = description_text || ' '"
tamper build "experiments row id 1: the stored rows differ from what was sealed" "$(unlock experiments) UPDATE experiments SET build = 'forged'"
tamper name "experiments row id 1: the stored rows differ" "$(unlock experiments) UPDATE experiments SET name = 'renamed'"
tamper run-seed "runs row id 1: the stored row differs" "$(unlock runs) UPDATE runs SET seed = 99"
tamper trigger-dropped "schema: trigger organisms_append_only_delete is missing" "DROP TRIGGER organisms_append_only_delete"
tamper seal-dropped "commit 1 (evaluation of generation 0, births of generation 1): no seal" "$(unlock seals) DELETE FROM seals WHERE commit_index = 1"
tamper table-dropped "the check could not run" "$(unlock selections) DROP TABLE selections"
tamper orphan "population row (run_id 1, generation 0, slot 0): organism_id 9999 refers to no row of organism_rows" "$(unlock population) UPDATE population SET organism_id = 9999 WHERE generation = 0 AND slot = 0"

# ---- replay cannot say identical for a truncated run ----
replay_refuses() {  # NAME FRAGMENT SQL
  cp s.db t.db
  sqlite3 t.db "$3" 2> /dev/null
  if "$forage" replay run 1 --db t.db > "$work/out" 2>&1; then fail "replay identical after $1"; return; fi
  grep -qF -- "$2" "$work/out" && pass || fail "replay $1: lacks '$2': $(tail -3 "$work/out")"
}
last=$(sqlite3 s.db "SELECT MAX(generation) FROM generations")
replay_refuses run-end-deleted "is not complete" "$(unlock run_ends) DELETE FROM run_ends"
replay_refuses last-generation-deleted "sealed, but the run holds only" "$(unlock run_ends) $(unlock evaluations) $(unlock simulations) DELETE FROM run_ends; DELETE FROM simulations WHERE generation = $last; DELETE FROM evaluations WHERE generation = $last"
replay_refuses seal-deleted "no seal" "$(unlock seals) DELETE FROM seals WHERE commit_index = 2"

# ---- verify --replay counts valid evaluations only ----
"$forage" verify --db s.db --replay 100 > "$work/out" 2>&1 || fail "verify --replay: $(tail -3 "$work/out")"
valid=$(sqlite3 s.db "SELECT COUNT(*) FROM evaluations WHERE valid = 1")
grep -q "run 1: $valid valid evaluation(s) re-simulated bit for bit: ok" "$work/out" && pass || fail "verify --replay counted other than the $valid valid evaluations: $(grep re-simulated "$work/out")"

# ---- a second writer through a symlink or a hard link is refused at once ----
stage_config slow 5 5000 > slow.toml
"$forage" evolve --config slow.toml --db w.db --threads 1 > /dev/null 2>&1 &
writer=$!
for _ in $(seq 100); do [ -s w.db ] && [ "$(sqlite3 w.db 'SELECT COUNT(*) FROM generations' 2>/dev/null)" -ge 2 ] 2>/dev/null && break; sleep 0.1; done
ln -s w.db w-link.db
ln w.db w-hard.db
refuse_live second-writer-symlink "another forage process (pid $writer) is writing this store" "$forage" resume --db w-link.db
refuse_live second-writer-hard-link "is writing this store" "$forage" resume --db w-hard.db

# ---- readers during a write read one snapshot: never a false verdict of tampering ----
raced=0
for _ in $(seq 4); do
  "$forage" replay run 1 --db w.db > "$work/out" 2>&1
  rc=$?
  if grep -q "sealed, but the run holds only\|no seal" "$work/out"; then
    fail "replay run during a write saw tampering: $(grep -m1 'sealed\|no seal' "$work/out")"
  elif [ $rc -ne 0 ] && ! grep -q "is being written now (forage pid $writer)\|finished while this replay read it" "$work/out"; then
    fail "replay run during a write: exit $rc without saying the run is being written: $(tail -2 "$work/out")"
  else
    raced=$((raced + 1))
  fi
  g=$(sqlite3 w.db "SELECT MAX(generation) FROM generations")
  "$forage" replay generation --run 1 --gen "$g" --db w.db > "$work/out" 2>&1 ||
    fail "replay generation $g during a write: $(tail -2 "$work/out")"
done
[ $raced -eq 4 ] && pass
tail -1 "$work/out" | grep -q "^identical$" && pass || fail "replay generation during a write: $(tail -1 "$work/out")"

# ---- kill -9, then the WAL deleted: the main file holds what was committed, but for the
# generation whose checkpoint the kill interrupted. A reader's snapshot can hold checkpoints
# back, so the kill waits for a checkpoint made after the last reader of this test closed: the
# main file's modification time changes only when the writer, now alone, checkpoints. ----
# Two changes: the first may finish a checkpoint that began while a reader was open.
for _ in 1 2; do
  stamp=$(stat -c %y w.db)
  for _ in $(seq 300); do [ "$(stat -c %y w.db)" != "$stamp" ] && break; sleep 0.05; done
done
kill -9 $writer
wait $writer 2> /dev/null
cp w.db w-copy.db
cp w.db-wal w-copy.db-wal 2> /dev/null
committed=$(sqlite3 w-copy.db "SELECT COUNT(*) FROM generations")
rm -f w.db-wal w.db-shm
after=$(sqlite3 w.db "SELECT COUNT(*) FROM generations")
[ "$after" -ge $((committed - 1)) ] && [ "$after" -ge 2 ] && pass || fail "kill -9 and a deleted WAL lost generations: $committed committed, $after left"
"$forage" verify --db w.db > "$work/out" 2>&1 && pass || fail "verify after kill -9 and a deleted WAL: $(grep problem "$work/out" | head -3)"
rm -f w-link.db w-hard.db

# ---- a store is created whole or not at all: kill -9 or SIGINT in evolve's first moments
# leaves either no store or one that evolve takes up again and verify passes ----
created_whole=0
for delay in 0 0.002 0.005 0.01 0.02 0.04 0.07 0.1 0.15 0.25; do
  for signal in KILL INT; do
    rm -f k.db k.db-wal k.db-shm k.db.lock
    "$forage" evolve --config tiny.toml --db k.db --threads 1 > /dev/null 2>&1 &
    victim=$!
    sleep $delay
    kill -$signal $victim 2> /dev/null
    wait $victim 2> /dev/null
    [ -e k.db ] || continue
    version=$(sqlite3 k.db 'PRAGMA user_version' 2> /dev/null)
    if [ "$version" != "$(sqlite3 s.db 'PRAGMA user_version')" ]; then
      fail "kill -$signal after ${delay}s of evolve left a store at schema version '$version'"
      continue
    fi
    if ! "$forage" evolve --config tiny.toml --db k.db --threads 1 > "$work/out" 2>&1; then
      fail "evolve after kill -$signal at ${delay}s: $(tail -2 "$work/out")"
      continue
    fi
    "$forage" verify --db k.db > "$work/out" 2>&1 && created_whole=$((created_whole + 1)) ||
      fail "verify after kill -$signal at ${delay}s: $(grep problem "$work/out" | head -2)"
  done
done
[ -e k.db.creating ] && fail "a .creating leftover stayed beside a made store" || pass
echo "  (stores that outlived a kill during creation and were taken up: $created_whole)"

# ---- signals: stop at a safe point, say how to resume, exit 128+N; resume = uninterrupted ----
stage_config signals 9 150 > sig.toml
"$forage" evolve --config sig.toml --db whole.db --threads 1 > /dev/null 2>&1 || fail "uninterrupted run"
dump() { sqlite3 "$1" "SELECT * FROM organisms; SELECT * FROM evaluations; SELECT * FROM simulations; SELECT * FROM seals; SELECT * FROM population; SELECT * FROM run_ends;" | sha256sum; }
for sig in INT TERM HUP; do
  rm -f "sig-$sig.db"
  "$forage" evolve --config sig.toml --db "sig-$sig.db" --threads 2 > /dev/null 2> "$work/sig.err" &
  pid=$!
  # (sqlite3 would create an empty file where none is yet: ask only once the store exists.)
  for _ in $(seq 500); do [ -s "sig-$sig.db" ] && [ "$(sqlite3 "sig-$sig.db" 'SELECT COUNT(*) FROM generations' 2>/dev/null || echo 0)" -ge 2 ] 2>/dev/null && break; sleep 0.02; done
  kill -$sig $pid
  wait $pid
  rc=$?
  expected=$((128 + $(kill -l $sig)))
  [ $rc -eq $expected ] && pass || fail "SIG$sig: exit $rc, expected $expected ($(tail -2 "$work/sig.err"))"
  grep -qF "forage resume --db sig-$sig.db" "$work/sig.err" && pass || fail "SIG$sig: no resume hint: $(tail -2 "$work/sig.err")"
  grep -q "^forage: kept: experiment 1: 0 of 1 run(s) finished" "$work/sig.err" && grep -q "^forage: kept:   run 1: generation" "$work/sig.err" \
    && pass || fail "SIG$sig: no word of what was kept: $(tail -3 "$work/sig.err")"
  "$forage" resume --db "sig-$sig.db" --threads 1 > /dev/null 2>&1 || fail "SIG$sig: resume failed"
  [ "$(dump "sig-$sig.db")" = "$(dump whole.db)" ] && pass || fail "SIG$sig: resumed store differs from an uninterrupted run"
done

# ---- a read-only store: another user, a folder and file without write permission ----
mkdir ro
cp s.db ro/s.db
cp "$forage" ro/forage
chmod 444 ro/s.db
chmod 555 ro
as_other=()
if [ "$(id -u)" = 0 ] && command -v setpriv > /dev/null; then
  as_other=(setpriv --reuid=65534 --regid=65534 --clear-groups)
  chmod 755 "$work" "$work/f"
fi
if [ "$(id -u)" != 0 ] || [ ${#as_other[@]} -gt 0 ]; then
  before=$(sha256sum ro/s.db)
  for cmd in "show $organism" "lineage $organism" "history --run 1" "sql SELECT_COUNT" "verify" "replay organism $organism"; do
    set -- ${cmd/SELECT_COUNT/}
    if [ "$1" = sql ]; then set -- sql "SELECT COUNT(*) FROM organisms"; fi
    if (cd ro && "${as_other[@]}" ./forage "$@" --db s.db > "$work/out" 2>&1); then pass; else fail "read-only store: $cmd: $(tail -2 "$work/out")"; fi
  done
  [ "$(sha256sum ro/s.db)" = "$before" ] && pass || fail "a reader changed a read-only store"
  [ -z "$(ls ro | grep -v -e '^s.db$' -e '^forage$')" ] && pass || fail "a reader left files in a read-only folder: $(ls ro)"
  if (cd ro && "${as_other[@]}" ./forage resume --db s.db > "$work/out" 2>&1); then fail "resume wrote into a read-only store"; else pass; fi
else
  echo "note: read-only cases skipped (root without setpriv)"
fi
chmod 755 ro

echo "$passed passed, $failed failed"
[ $failed -eq 0 ]
