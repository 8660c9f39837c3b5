#!/usr/bin/env bash
# forage serve: every page of a small store (with a world) answers, names what it shows and
# links onwards; pages load in headless Chromium with no console error; and attacks are
# refused cleanly with the store unchanged: path traversal, malformed and huge ids and query
# strings, SQL through every parameter and the SQL box, other methods, a foreign Host, a slow
# client, 200 concurrent requests, and the store replaced or removed while serving. SIGINT
# stops it.
# Usage: serve_test.sh FORAGE
set -u
forage=$1
work=$(mktemp -d)
server_pid=
cleanup() {
  [ -n "$server_pid" ] && kill "$server_pid" 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT
source "$(dirname "${BASH_SOURCE[0]}")/../harness.sh"
cd "$work" || exit 1

"$forage" evolve --db s.db --population 12 --generations 3 --repeats 2 --seed 3 >/dev/null 2>&1 || { echo "evolve failed"; exit 1; }
"$forage" world --db s.db --seconds 30 >/dev/null 2>&1 || { echo "world failed"; exit 1; }
printf '[world]\nseconds = 30.0\n[population]\nfounders = 5\n[rival]\nfounders = 5\ncontrol = "food-blind"\n' > rival.toml
"$forage" world --config rival.toml --db s.db >/dev/null 2>&1 || { echo "rival world failed"; exit 1; }
"$forage" evolve --db other.db --population 8 --generations 2 --seed 9 >/dev/null 2>&1 || { echo "evolve failed"; exit 1; }
before=$(sha256sum s.db | cut -d' ' -f1)

start_server() {  # start_server DB [OPTIONS...]
  "$forage" serve --db "$@" --port 0 > serve.log 2>&1 &
  server_pid=$!
  for _ in $(seq 100); do
    grep -q "^serving" serve.log 2>/dev/null && break
    sleep 0.1
  done
  port=$(sed -n 's#^serving .* at http://127.0.0.1:\([0-9]*\)/.*#\1#p' serve.log)
  base="http://127.0.0.1:$port"
}
start_server s.db
[ -n "$port" ] && pass || { fail "the server did not say where it listens: $(cat serve.log)"; exit 1; }

# get PATH [CURL_ARGS...]: the body in page.html, the status in $code.
get() {
  local path=$1
  shift
  code=$(curl -s -g -o page.html -w '%{http_code}' --max-time 20 "$@" "$base$path")
}
# page NAME PATH STATUS TEXT...: the page answers STATUS and holds every TEXT.
page() {
  local name=$1 path=$2 status=$3
  shift 3
  get "$path"
  if [ "$code" != "$status" ]; then
    fail "$name: $path answered $code, expected $status: $(head -c 300 page.html)"
    return
  fi
  for text in "$@"; do
    if ! grep -qF -- "$text" page.html; then
      fail "$name: $path lacks '$text'"
      return
    fi
  done
  pass
}

organism=$(sqlite3 s.db "SELECT organism_id FROM evaluations WHERE run_id = 1 ORDER BY fitness DESC LIMIT 1")
child=$(sqlite3 s.db "SELECT id FROM organisms WHERE parent1 IS NOT NULL AND run_id = 1 LIMIT 1")
world=$(sqlite3 s.db "SELECT run_id FROM worlds LIMIT 1")
page store / 200 "Lineage store" "href=\"/experiment/1\"" "Experiments" "Worlds" "href=\"/world/$world\"" "highest organism id" ">generations<"
page experiment /experiment/1 200 "Experiment 1" "stage 'built-in demo' (experiment 1): 2 repeats" "href=\"/run/1\"" "href=\"/run/2\"" "[evaluation]" "Build" "<svg"
page run /run/1 200 "run 1: stage 'built-in demo' (experiment 1), repeat 0" "Generation 2, best first" "href=\"/organism/" "<svg" ">median<"
page run-generation "/run/1?generation=0&offset=5" 200 "Generation 0, best first (rows 6 to 12)" "previous"
page organism "/organism/$organism" 200 "Organism $organism" "Birth" "Brain" "neurons (" "effectors (" "Line of descent" "Mutations" "Evaluations" "Genome text" "Stored measurements"
page organism-viewer "/organism/$organism" 200 "<iframe class=\"viewer\" src=\"/organism/$organism/watch\"" \
  "History" "its line of descent in run 1" "start it with --allow-compute"
# The viewer: the organism's latest evaluation simulated again and checked against the store.
page watch "/organism/$organism/watch" 200 "matches the store (generation" '"check_failed": false' "organism $organism, generation"
first=$(sqlite3 s.db "SELECT MIN(generation) FROM evaluations WHERE organism_id = $organism")
page watch-generation "/organism/$organism/watch?generation=$first" 200 "matches the store (generation $first of run 1)"
page watch-bad-generation "/organism/$organism/watch?generation=x" 400 "generation=x: expected a whole number"
page watch-absent-generation "/organism/$organism/watch?generation=999" 404 "999"
page watch-absent /organism/999999/watch 404 "no organism 999999"
page watch-text /organism/abc/watch 400 "'abc' is not an id"
headers=$(curl -s -D - -o /dev/null "$base/organism/$organism/watch")
grep -qi "content-security-policy: default-src 'none'; script-src 'unsafe-inline'" <<<"$headers" && pass || fail "the viewer's policy: $headers"
headers=$(curl -s -D - -o /dev/null "$base/organism/$organism")
grep -qi "content-security-policy: default-src 'none'; style-src" <<<"$headers" && ! grep -qi "script-src" <<<"$headers" && pass || fail "the organism page may run scripts: $headers"
# Measuring from the page is refused by a server that only reads.
get "/organism/$organism/measure" -X POST -d "kind=map"
[ "$code" = 403 ] && grep -q -- "--allow-compute" page.html && pass || fail "a read-only server's measure answered $code: $(head -c 300 page.html)"
parent=$(sqlite3 s.db "SELECT parent1 FROM organisms WHERE id = $child")
page child "/organism/$child" 200 "href=\"/organism/$parent\"" "Phylogeny around it" "<b>organism $child</b>"
page parent "/organism/$parent" 200 "Phylogeny around it" "<a href=\"/organism/$child\">organism $child</a>" \
  "$(sqlite3 s.db "SELECT COUNT(*) FROM organisms WHERE parent1 = $child") children"
page world "/world/$world" 200 "World $world" ">simulated time (s)<" "Census" "[food]"
rival_world=$(sqlite3 s.db "SELECT MAX(run_id) FROM worlds")
page rival-world "/world/$rival_world" 200 "World $rival_world" "<th>population_line</th>" "<th>rival_share</th>" "line (food-blind)"
page sql "/sql?q=SELECT%20COUNT(*)%20AS%20n%20FROM%20organisms" 200 "<th>n</th>" ">$(sqlite3 s.db "SELECT COUNT(*) FROM organisms")<"
page sql-form /sql 200 "<textarea" "one read-only statement"
page sql-cap "/sql?q=WITH%20RECURSIVE%20c(x)%20AS%20(SELECT%201%20UNION%20ALL%20SELECT%20x%2B1%20FROM%20c%20LIMIT%205000)%20SELECT%20x%20FROM%20c" 200 "the first 1000 rows; there are more"

# Malformed, huge and hostile ids and parameters: 400 or 404 with a message, never a crash.
page id-text /organism/abc 400 "'abc' is not an id"
page id-zero /organism/0 400 "is not an id"
page id-negative /run/-1 400 "is not a run id"
page id-huge /organism/99999999999999999999999999 400 "is not an id"
page id-float /experiment/1e3 400 "is not an experiment id"
page id-absent /organism/999999 404 "no organism 999999"
page id-run-absent /run/99999 404 "no run 99999"
page id-nul /organism/1%00 400 "is not an id"
page id-injection "/organism/1%20OR%201=1" 400 "is not an id"
page param-injection "/run/1?generation=1;DROP%20TABLE%20runs" 400 "generation=1;DROP TABLE runs: expected a whole number"
page param-negative "/run/1?offset=-5" 400 "offset=-5"
page param-huge "/run/1?offset=999999999999999999999" 400 "offset="
page param-far "/run/1?offset=9000000000000000000" 200 "Generation 2"
page html-injection "/organism/%3Cscript%3E" 400 "&lt;script&gt;"
grep -q "<script>" page.html && fail "a path's text reached the page unescaped" || pass
page sql-write "/sql?q=DELETE%20FROM%20runs" 400 "refused"
page sql-attach "/sql?q=ATTACH%20DATABASE%20%27x.db%27%20AS%20x" 400 "refused"
page sql-pragma "/sql?q=PRAGMA%20user_version%3D99" 400 "refused"
page sql-two "/sql?q=SELECT%201%3B%20DELETE%20FROM%20runs" 400 "one statement only"
page sql-slow "/sql?q=WITH%20RECURSIVE%20c(x)%20AS%20(SELECT%201%20UNION%20ALL%20SELECT%20x%2B1%20FROM%20c)%20SELECT%20COUNT(*)%20FROM%20c" 400 "time limit"
[ ! -e x.db ] && pass || fail "ATTACH made a file"

# Paths that reach nothing: no file is ever served.
for path in "/../../etc/passwd" "/%2e%2e/%2e%2e/etc/passwd" "//etc/passwd" "/organism/../../etc/passwd" "/s.db" "/static/../s.db"; do
  get "$path"
  if [ "$code" -ge 400 ] && ! grep -q "root:" page.html && ! grep -q "SQLite format" page.html; then pass; else fail "$path answered $code: $(head -c 200 page.html)"; fi
done
long=$(printf 'x%.0s' $(seq 9000))
get "/organism/$long"
[ "$code" = 414 ] || [ "$code" = 400 ] && pass || fail "a 9000-character path answered $code"
get "/run/1?generation=$(printf '9%.0s' $(seq 3000))"
[ "$code" = 400 ] && pass || fail "a 3000-digit parameter answered $code"

# Only GET, and only for this server's own address.
for method in POST PUT DELETE PATCH; do
  get / -X "$method" -d "q=1"
  [ "$code" = 405 ] && pass || fail "$method answered $code"
done
get / -H "Host: attacker.example"
[ "$code" = 400 ] && pass || fail "a foreign Host answered $code"
get / -H "Host: localhost:$port"
[ "$code" = 200 ] && pass || fail "localhost answered $code"

# A slow client holds a connection open without finishing its request; others are answered
# meanwhile, and 200 concurrent requests all are.
/usr/bin/python3 - "$port" "/organism/$organism/watch" <<'PY' && pass || fail "a slow client, or 200 concurrent requests, were not served"
import concurrent.futures, socket, sys, time, urllib.error, urllib.request
port = int(sys.argv[1])
slow = [socket.create_connection(("127.0.0.1", port)) for _ in range(4)]
for s in slow:
    s.sendall(b"GET / HTTP/1.1\r\nHost: 127.0.0.1:%d\r\n" % port)  # never finished
paths = ["/", "/experiment/1", "/run/1", "/run/2", "/sql?q=SELECT%201"] * 40
viewer = sys.argv[2]
def fetch(path):
    with urllib.request.urlopen("http://127.0.0.1:%d%s" % (port, path), timeout=60) as r:
        return path, r.status, r.read()
with concurrent.futures.ThreadPoolExecutor(max_workers=40) as pool:
    answers = list(pool.map(fetch, paths))
assert [a[1] for a in answers] == [200] * len(paths), [a[1] for a in answers]
# Viewer pages beyond the ones simulated at once are answered 503 at once, never queued; every
# page simulated is the same bytes.
def fetch_viewer(_):
    try:
        with urllib.request.urlopen("http://127.0.0.1:%d%s" % (port, viewer), timeout=60) as r:
            return r.status, r.read()
    except urllib.error.HTTPError as e:
        return e.code, b""
with concurrent.futures.ThreadPoolExecutor(max_workers=12) as pool:
    watched = list(pool.map(fetch_viewer, range(24)))
assert {w[0] for w in watched} <= {200, 503} and 200 in {w[0] for w in watched}, [w[0] for w in watched]
assert len({w[1] for w in watched if w[0] == 200}) == 1
# The same page is the same bytes, whichever of the server's threads built it.
bodies = {}
for path, _, body in answers:
    bodies.setdefault(path, set()).add(body)
assert all(len(b) == 1 for b in bodies.values()), {p: len(b) for p, b in bodies.items()}
for s in slow:
    s.close()
PY

# Headless Chromium (software WebGL): the pages load with no console error (the policy allows
# what they use); the served viewer draws the creature (a screenshot differs from one with the
# creature hidden); and the organism page shows the viewer drawn in its frame (its screenshot
# differs from one taken with WebGL off) beside its brain graph.
if command -v chromium >/dev/null; then
  browser() {  # browser ARGS... URL
    timeout 90 chromium --headless --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader \
      --hide-scrollbars --enable-logging=stderr --v=0 --user-data-dir="$work/chrome" \
      --virtual-time-budget=4000 "$@" 2>> console.log
  }
  for path in / /experiment/1 /run/1 "/organism/$organism" "/world/$world" "/sql?q=SELECT%201"; do
    : > console.log
    browser --dump-dom "$base$path" > dom.html
    if grep -q "CONSOLE" console.log; then
      fail "$path: console messages: $(grep CONSOLE console.log | head -3)"
    elif ! grep -q "</main>" dom.html; then
      fail "$path: the page did not load in Chromium"
    else
      pass
    fi
  done
  : > console.log
  browser --dump-dom "$base/organism/$organism/watch#paused" > dom.html
  grep -q 'data-ready="1"' dom.html && grep -q 'id="errors"></div>' dom.html && ! grep -q CONSOLE console.log && pass ||
    fail "the served viewer did not load cleanly: $(grep -o 'id="errors">[^<]*' dom.html) $(grep CONSOLE console.log | head -2)"
  browser --window-size=800,600 --screenshot="$work/shown.png" "$base/organism/$organism/watch#paused" >/dev/null
  browser --window-size=800,600 --screenshot="$work/hidden.png" "$base/organism/$organism/watch#paused-no-creature" >/dev/null
  [ -s shown.png ] && [ -s hidden.png ] && ! cmp -s shown.png hidden.png && pass ||
    fail "the served viewer does not show the creature (shown and hidden look the same)"
  browser --window-size=1400,1100 --screenshot="$work/organism.png" "$base/organism/$organism" >/dev/null
  browser --window-size=1400,1100 --disable-3d-apis --screenshot="$work/organism-no-webgl.png" "$base/organism/$organism" >/dev/null
  [ -s organism.png ] && [ -s organism-no-webgl.png ] && ! cmp -s organism.png organism-no-webgl.png && pass ||
    fail "the organism page's screenshot does not show the viewer drawn in its frame"
fi

# The store replaced while serving: the next page reads the new file; removed: 503, said.
cp s.db kept.db
mv other.db s.db
page replaced / 200 "Lineage store"
grep -q "href=\"/world/" page.html && fail "the replaced store still shows the old one's world" || pass
rm s.db
page removed / 503 "the store is gone"
page removed-organism "/organism/$organism" 503 "the store is gone"
mv kept.db s.db
page restored "/world/$world" 200 "World $world"
[ "$(sha256sum s.db | cut -d' ' -f1)" = "$before" ] && pass || fail "serving changed the store"

# SIGINT stops it, saying so.
kill -INT "$server_pid"
for _ in $(seq 50); do kill -0 "$server_pid" 2>/dev/null || break; sleep 0.1; done
wait "$server_pid"
rc=$?
server_pid=
[ "$rc" = 0 ] && grep -q "stopped; s.db is unchanged" serve.log && pass || fail "SIGINT: exit $rc, $(tail -2 serve.log)"
[ "$(sha256sum s.db | cut -d' ' -f1)" = "$before" ] && pass || fail "the store changed"

# --allow-compute: the organism's page measures its map and assay, stored as forage map and
# forage assay store them (each then finds the other's); only with the page's own token.
cp s.db c.db
start_server c.db --allow-compute
grep -q "measuring maps and assays from the page" serve.log && pass || fail "the server does not say it measures: $(cat serve.log)"
page compute-forms "/organism/$organism" 200 "Compute its foraging map" "Run its steering assay"
token=$(grep -o 'name="token" value="[0-9a-f]*"' page.html | head -1 | sed 's/.*value="//; s/"//')
[ ${#token} = 32 ] && pass || fail "no token in the page's forms: '$token'"
measure() {  # measure NAME ORGANISM FORM STATUS TEXT
  get "/organism/$2/measure" -X POST -d "$3"
  [ "$code" = "$4" ] && grep -qF -- "$5" page.html && pass || fail "$1: answered $code: $(grep -o 'class="error">[^<]*' page.html)$(grep -o '<p>[^<]*</p>' page.html | head -2)"
}
c_before=$(sha256sum c.db | cut -d' ' -f1)
measure no-token "$organism" "kind=map" 403 "token is missing or stale"
measure bad-token "$organism" "kind=map&token=0123" 403 "token is missing or stale"
measure bad-kind "$organism" "kind=profile;DROP&token=$token" 400 "the page measures a map or an assay"
measure absent "999999" "kind=map&token=$token" 404 "no organism 999999"
[ "$(sha256sum c.db | cut -d' ' -f1)" = "$c_before" ] && pass || fail "a refused measurement changed the store"
measure map "$organism" "kind=map&token=$token" 200 "computed and stored"
measure map-again "$organism" "kind=map&token=$token" 200 "found in the store; nothing was simulated"
expect cli-finds-map 0 "map: found in c.db" "$forage" map "$organism" --db c.db
measure assay "$organism" "kind=assay&token=$token" 200 "Steering assay of organism $organism: computed and stored"
expect cli-finds-assay 0 "assay: found in c.db" "$forage" assay "$organism" --db c.db
page measured "/organism/$organism" 200 "Stored measurements" ">map<" ">assay<"
expect verify-after 0 "" "$forage" verify --db c.db
kill -INT "$server_pid"; wait "$server_pid"; server_pid=

# A store whose recorded trajectory was changed: the viewer says it differs.
cp s.db t.db
for t in $(sqlite3 t.db "SELECT name FROM sqlite_master WHERE type = 'trigger'"); do sqlite3 t.db "DROP TRIGGER $t"; done
sqlite3 t.db "UPDATE evaluation_rows SET trajectory_hash = zeroblob(8) WHERE organism_id = $organism"
start_server t.db
page watch-tampered "/organism/$organism/watch" 200 "the trajectory differs from the store (stored 0000000000000000" '"check_failed": true'
kill -INT "$server_pid"; wait "$server_pid"; server_pid=

# Bad command lines.
expect not-a-store 1 "not-there.db" "$forage" serve --db not-there.db --port 0
echo "garbage" > notes.txt
expect garbage 1 "notes.txt" "$forage" serve --db notes.txt --port 0
expect bad-port 1 "--port" "$forage" serve --db s.db --port 70000
expect bad-bind 1 "--bind" "$forage" serve --db s.db --bind "a b" --port 0
expect bad-threads 1 "--threads" "$forage" serve --db s.db --threads 0 --port 0
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
