#!/usr/bin/env bash
# Replay and verify end to end: a fresh store replays identical (organisms, a generation, a
# whole run) and verifies clean; a store altered behind forage's back (a fitness bit, a genome
# byte, a mutation row, a deleted generation, made with sqlite3 after dropping the triggers)
# is caught, with a message naming the altered row; unknown ids are clear errors; a store of
# engine version 3 replays identical.
# Usage: replay_cli_test.sh FORAGE_BINARY
set -u
forage=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
data=$(cd "$(dirname "${BASH_SOURCE[0]}")/../data" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0
failed=0
fail() { echo "FAIL: $*"; failed=$((failed + 1)); }
pass() { passed=$((passed + 1)); }
cd "$work"
cat > stage.toml <<'TOML'
[experiment]
seed = 5
generations = 5
[population]
size = 20
[selection]
elite = 2
roulette = 3
tournament = 1
[evaluation]
directions = 2
timer = 2.0
settle_time = 0.5
TOML
"$forage" evolve --config stage.toml --db s.db > /dev/null 2>&1 || fail "evolve"

expect() {  # expect NAME RC FRAGMENT COMMAND...
  local name=$1 rc_expected=$2 fragment=$3; shift 3
  "$@" > out 2>&1
  local rc=$?
  if [ "$rc_expected" = 0 ] && [ $rc -ne 0 ]; then fail "$name: exit $rc: $(tail -3 out)"; return; fi
  if [ "$rc_expected" != 0 ] && [ $rc -eq 0 ]; then fail "$name: exit 0, expected failure: $(tail -3 out)"; return; fi
  grep -qF -- "$fragment" out || { fail "$name: output lacks '$fragment': $(head -c 400 out)"; return; }
  pass
}

organism=$(sqlite3 s.db "SELECT organism_id FROM evaluations WHERE valid = 1 AND generation = 2 ORDER BY fitness DESC LIMIT 1")
expect replay-organism 0 "identical" "$forage" replay organism "$organism" --db s.db
expect replay-organism-one 0 "organism $organism, generation 2: simulations: 2 row(s) identical" "$forage" replay organism "$organism" --generation 2 --db s.db
expect replay-generation 0 "generation 3 of run 1: mutations:" "$forage" replay generation --run 1 --gen 3 --db s.db
expect replay-generation-0 0 "generation 0 of run 1: organisms: 20 row(s) identical" "$forage" replay generation --run 1 --gen 0 --db s.db
expect replay-run 0 "generation 4 of run 1: evaluations:" "$forage" replay run 1 --db s.db --threads 2
grep -q "^identical$" out && pass || fail "replay run: last line"
expect verify 0 "verified: no problem found" "$forage" verify --db s.db --replay 2

expect unknown-generation 1 "run 1 has no generation 99 (it has generations 0..4)" "$forage" replay generation --run 1 --gen 99 --db s.db
expect unknown-organism 1 "no organism 424242 in s.db" "$forage" replay organism 424242 --db s.db
expect unknown-run 1 "no run 9 in s.db" "$forage" replay run 9 --db s.db
expect bad-run-id 1 "run: 'x' is not an id" "$forage" replay run x --db s.db

untrigger() { for t in $(sqlite3 "$1" "SELECT name FROM sqlite_master WHERE type = 'trigger'"); do sqlite3 "$1" "DROP TRIGGER $t"; done; }

# A fitness bit.
cp s.db fit.db; untrigger fit.db
sqlite3 fit.db "UPDATE evaluation_rows SET fitness_bits = fitness_bits + 1 WHERE organism_id = $organism AND generation = 2"
expect fitness-replay 1 "differs at (run_id 1, generation 2, organism_id $organism): fitness_bits stored" "$forage" replay organism "$organism" --db fit.db
expect fitness-verify 1 "run 1, commit 3 (evaluation of generation 2, births of generation 3): the stored rows of evaluations differ" "$forage" verify --db fit.db

# A genome_id repointed to another organism's genome: every reader of that organism checks
# its birth's seal first, so show, map and eval --organism refuse it by name, and verify names
# the commit.
cp s.db repointed.db; untrigger repointed.db
other=$(sqlite3 repointed.db "SELECT genome_id FROM organism_rows WHERE genome_id <> (SELECT genome_id FROM organism_rows WHERE id = $organism) LIMIT 1")
sqlite3 repointed.db "UPDATE organism_rows SET genome_id = $other WHERE id = $organism"
born=$(sqlite3 repointed.db "SELECT birth_generation FROM organism_rows WHERE id = $organism")
for cmd in "show $organism" "show $organism --genome" "map $organism --resolution 3" "eval --organism $organism"; do
  # shellcheck disable=SC2086
  expect "repointed: $cmd" 1 "organism $organism: run 1, commit $born (where it was born) holds other rows than were sealed" "$forage" $cmd --db repointed.db
done
expect repointed-verify 1 "run 1, commit $born" "$forage" verify --db repointed.db
expect untouched-show 0 "evaluations (" "$forage" show "$organism" --db s.db

# A simulation's trajectory: located between checkpoints.
cp s.db traj.db; untrigger traj.db
sqlite3 traj.db "UPDATE simulation_rows SET trajectory_hash = zeroblob(8), checkpoints = CAST(substr(checkpoints, 1, 2) || CASE WHEN substr(checkpoints, 3, 2) = zeroblob(2) THEN x'ffff' ELSE zeroblob(2) END || substr(checkpoints, 5) AS BLOB) WHERE organism_id = $organism AND generation = 2 AND sim = 1"
expect trajectory-replay 1 "simulation 1 diverged between steps 50 and 100" "$forage" replay organism "$organism" --generation 2 --db traj.db
# The same when the first column to differ is another (W_l comes before the hash).
cp s.db wl.db; untrigger wl.db
sqlite3 wl.db "UPDATE simulation_rows SET w_l = w_l + 1, trajectory_hash = zeroblob(8), checkpoints = CAST(CASE WHEN substr(checkpoints, 1, 2) = zeroblob(2) THEN x'ffff' ELSE zeroblob(2) END || substr(checkpoints, 3) AS BLOB) WHERE organism_id = $organism AND generation = 2 AND sim = 0"
expect wl-replay 1 "w_l stored" "$forage" replay organism "$organism" --generation 2 --db wl.db
grep -qF "simulation 0 diverged between steps 0 and 50" out && pass || fail "wl-replay: no window: $(cat out)"
# Only the last, partial window differs: it ends where the simulation did (settle_time 0.5 s
# is 25 steps of 0.02 s before the counted ones), not at the next multiple of 50.
cp s.db tail.db; untrigger tail.db
sqlite3 tail.db "UPDATE simulation_rows SET trajectory_hash = zeroblob(8) WHERE organism_id = $organism AND generation = 2 AND sim = 0"
last=$(sqlite3 tail.db "SELECT 50 * json_array_length(checkpoints) FROM simulations WHERE organism_id = $organism AND generation = 2 AND sim = 0")
end=$(sqlite3 tail.db "SELECT CASE outcome WHEN 'completed' THEN 25 + steps ELSE diverged_at_step END FROM simulations WHERE organism_id = $organism AND generation = 2 AND sim = 0")
if [ "$end" -gt "$last" ]; then
  expect tail-replay 1 "simulation 0 diverged between steps $last and $end" "$forage" replay organism "$organism" --generation 2 --db tail.db
else
  expect tail-replay 1 "simulation 0's checkpoints agree through its end at step $end" "$forage" replay organism "$organism" --generation 2 --db tail.db
fi
# A food source moved: reported as an input, not as a diverged trajectory.
cp s.db food.db; untrigger food.db
sqlite3 food.db "UPDATE simulation_rows SET foods = json_set(foods, '\$[0][0]', 1.5) WHERE organism_id = $organism AND generation = 2 AND sim = 1"
expect food-replay 1 "the inputs of simulation 1 differ: food source 0 is at (1.5," "$forage" replay organism "$organism" --generation 2 --db food.db

# A byte of a packed genome: the frame no longer unpacks to the bytes its hash names.
cp s.db genome.db; untrigger genome.db
read -r gid hash < <(sqlite3 -separator ' ' genome.db "SELECT g.id, g.hash FROM organism_rows o JOIN genomes g ON g.id = o.genome_id WHERE o.id = $organism")
sqlite3 genome.db "UPDATE genome_rows SET data = CAST(substr(data, 1, length(data) - 3) || x'3f' || substr(data, length(data) - 1) AS BLOB) WHERE id = $gid"
expect genome-verify 1 "genome $gid (hash $hash): genome $gid: " "$forage" verify --db genome.db
expect genome-replay 1 "organism $organism" "$forage" replay organism "$organism" --db genome.db
# A reference pointed at another genome: unpacked against the wrong bytes, caught by the hash.
cp s.db reference.db; untrigger reference.db
read -r rid rref < <(sqlite3 -separator ' ' reference.db "SELECT id, reference1 FROM genome_rows WHERE reference1 IS NOT NULL ORDER BY id DESC LIMIT 1")
other=$(sqlite3 reference.db "SELECT id FROM genome_rows WHERE id < $rid AND id <> $rref ORDER BY id LIMIT 1")
sqlite3 reference.db "UPDATE genome_rows SET reference1 = $other WHERE id = $rid"
expect reference-verify 1 "genome $rid (hash" "$forage" verify --db reference.db

# A mutation row.
cp s.db mutation.db; untrigger mutation.db
read -r m_org m_ord < <(sqlite3 -separator ' ' mutation.db "SELECT organism_id, ordinal FROM mutations m JOIN organisms o ON o.id = m.organism_id WHERE o.birth_generation = 3 AND m.phase = 'mutation' ORDER BY organism_id, ordinal LIMIT 1")
sqlite3 mutation.db "UPDATE mutation_rows SET new_value = 'tampered' WHERE organism_id = $m_org AND ordinal = $m_ord"
expect mutation-replay 1 "mutations: differs at (organism_id $m_org, ordinal $m_ord): new_value stored 'tampered'" "$forage" replay generation --run 1 --gen 3 --db mutation.db
expect mutation-verify 1 "the stored rows of mutations differ from what was sealed" "$forage" verify --db mutation.db

# A deleted generation.
cp s.db deleted.db; untrigger deleted.db
sqlite3 deleted.db "PRAGMA foreign_keys = OFF; DELETE FROM simulation_rows WHERE generation = 2; DELETE FROM evaluation_rows WHERE generation = 2; DELETE FROM selections WHERE generation = 2; DELETE FROM population WHERE generation = 2; DELETE FROM generations WHERE generation = 2;"
expect deleted-verify 1 "run 1: generation 2 is missing" "$forage" verify --db deleted.db

# A newer forage's store; an older store is migrated on request only, after a backup.
current=$(sqlite3 s.db 'PRAGMA user_version')
cp s.db newer.db; sqlite3 newer.db "PRAGMA user_version = 99"
expect newer 1 "schema version 99 is newer than this forage supports" "$forage" verify --db newer.db
sqlite3 old.db < "$data/engine3-store.sql"
sqlite3 old.db "DROP TABLE executions; DROP TABLE experiment_plugins; DROP TABLE seals; DROP TABLE record_seals; DROP TABLE knockout_results; DROP TABLE knockouts; ALTER TABLE maps DROP COLUMN context_hash; ALTER TABLE profiles DROP COLUMN context_hash; DROP TABLE key_candidates; DROP TABLE key_organisms; DROP TABLE map_cells; DROP TABLE maps; DROP TABLE profile_trials; DROP TABLE profile_rates; DROP TABLE profiles; ALTER TABLE simulations DROP COLUMN end_reason; ALTER TABLE simulations DROP COLUMN checkpoints; PRAGMA user_version = 1;"
before=$(sha256sum old.db)
expect older-refused 1 "store schema version 1 is older than this forage's ($current); run 'forage migrate --db old.db'" "$forage" verify --db old.db
[ "$(sha256sum old.db)" = "$before" ] && pass || fail "refusing an older store changed it"
expect migrate 0 "old.db: schema version $current" "$forage" migrate --db old.db
[ -s old.db.v1.bak ] && [ "$(sqlite3 old.db.v1.bak 'PRAGMA user_version')" = 1 ] && pass || fail "migrate: no backup of version 1"
expect migrated-verify 0 "verified: no problem found" "$forage" verify --db old.db --replay 1
expect migrated-replay 0 "identical" "$forage" replay run 1 --db old.db

# A store written by engine version 3: engine 4 changed only how maps end, so it replays as
# identical, with the version difference said once, not counted as a difference.
sqlite3 engine3.db < "$data/engine3-store.sql"
expect engine3-replay 0 "stored by engine version 3, replayed by engine version 5 under the stored engine's protocol (first food placed at birth, a solver shuffle seed per simulation, invalid births kept): every other column compared bit for bit" "$forage" replay run 1 --db engine3.db
grep -q "^identical$" out && pass || fail "engine3-replay: not identical: $(tail -3 out)"
expect engine3-verify 0 "verified: no problem found" "$forage" verify --db engine3.db --replay 2
# watch re-simulates an engine-3 organism under its own protocol too, and matches the store.
best3=$(sqlite3 engine3.db "SELECT organism_id FROM evaluations WHERE valid = 1 ORDER BY fitness DESC, organism_id LIMIT 1")
expect engine3-watch 0 "matches the store" "$forage" watch "$best3" --db engine3.db --out engine3.html
# The previous layout is read as it is, and written again only once migrated.
before=$(sha256sum engine3.db)
expect engine3-resume 1 "store schema version 9 is older than this forage's ($current); run 'forage migrate --db engine3.db'" "$forage" resume --db engine3.db
[ "$(sha256sum engine3.db)" = "$before" ] && pass || fail "refusing to write the previous layout changed it"
expect engine3-migrate 0 "engine3.db: schema version $current" "$forage" migrate --db engine3.db
[ "$(sqlite3 engine3.db.v9.bak 'PRAGMA user_version')" = 9 ] && pass || fail "migrate: no backup of version 9"
expect engine3-migrated-verify 0 "verified: no problem found" "$forage" verify --db engine3.db --replay 2
expect engine3-migrated-replay 0 "identical" "$forage" replay run 1 --db engine3.db
# A store of schema 13, the last with 8-byte checkpoints: read as it is, then migrated, it
# verifies, keeps its content hash and every checkpoint's 8 bytes, and replays as identical.
sqlite3 s13.db < "$data/schema13-store.sql"
expect schema13-verify 0 "verified: no problem found" "$forage" verify --db s13.db
hash13=$(grep -o "content hash of the evolution.*" out)
expect schema13-migrate 0 "s13.db: schema version $current" "$forage" migrate --db s13.db
expect schema13-migrated-verify 0 "verified: no problem found" "$forage" verify --db s13.db --replay 3
grep -qF "$hash13" out && pass || fail "migrating schema 13 changed the content hash: $hash13 / $(grep -o 'content hash.*' out)"
expect schema13-replay 0 "identical" "$forage" replay run 1 --db s13.db
[ "$(sqlite3 s13.db "SELECT group_concat(DISTINCT checkpoint_bytes) FROM simulation_rows")" = 8 ] && pass || fail "schema 13's checkpoints lost their width"
# Rows stored before schema 14 keep their 8-byte checkpoints; a new store keeps 2 bytes of each.
widths=$(sqlite3 engine3.db "SELECT group_concat(DISTINCT checkpoint_bytes) FROM simulation_rows")
[ "$widths" = 8 ] && pass || fail "migrated checkpoints: widths '$widths', expected 8"
widths=$(sqlite3 s.db "SELECT group_concat(DISTINCT checkpoint_bytes) || ' ' || min(length(r.checkpoints) = 2 * json_array_length(v.checkpoints)) FROM simulation_rows r JOIN simulations v USING (run_id, generation, organism_id, sim)")
[ "$widths" = "2 1" ] && pass || fail "new checkpoints: '$widths', expected 2 bytes each"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
