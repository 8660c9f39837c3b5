#!/usr/bin/env bash
# How fast forage serve answers on a large store: the median of 5 fetches of each page, and
# its ratio to a page that reads nothing of the store (a 404), measured in the same run. The
# viewer page (/organism/N/watch) simulates the organism's evaluation again on every fetch.
# Usage: bench/serve_pages.sh [BUILD_DIR] [STORE]
#   STORE defaults to the million-organism store bench/store_read.sh makes
#   ($FORAGE_BENCH_STORE, /tmp/forage_bench_million.db).
set -euo pipefail
build=${1:-build}
store=${2:-${FORAGE_BENCH_STORE:-/tmp/forage_bench_million.db}}
[ -f "$store" ] || { echo "no store at $store: run bench/store_read.sh first" >&2; exit 1; }
log=$(mktemp)
"$build/forage" serve --db "$store" --port 0 >"$log" 2>&1 &
pid=$!
trap 'kill $pid 2>/dev/null; rm -f "$log"' EXIT
for _ in $(seq 100); do grep -q "^serving" "$log" && break; sleep 0.1; done
port=$(sed -n 's#^serving .* at http://127.0.0.1:\([0-9]*\)/.*#\1#p' "$log")
organisms=$(sqlite3 "$store" "SELECT COUNT(*) FROM organism_rows")
last_run=$(sqlite3 "$store" "SELECT MAX(id) FROM runs")
newest=$(sqlite3 "$store" "SELECT MAX(id) FROM organism_rows")
evaluated=$(sqlite3 "$store" "SELECT organism_id FROM evaluations WHERE run_id = $last_run AND valid = 1 LIMIT 1")
median() {  # median PATH: seconds
  for _ in 1 2 3 4 5; do curl -s -o /dev/null -w '%{time_total}\n' "http://127.0.0.1:$port$1"; done | sort -n | sed -n 3p
}
baseline=$(median /no-such-page)
echo "forage serve on $store ($organisms organisms), median of 5 fetches"
printf '%-34s %9s %8s\n' page ms ratio
for path in /no-such-page / /experiment/1 "/run/$last_run" "/run/$last_run?generation=0&offset=100" \
  "/organism/$newest" "/organism/1" "/organism/$evaluated/watch" \
  "/sql?q=SELECT%20COUNT(*)%20FROM%20organisms"; do
  t=$(median "$path")
  /usr/bin/python3 -c "import sys; t, b = float(sys.argv[2]), float(sys.argv[3]); print('%-34s %9.1f %8.1f' % (sys.argv[1], t * 1000, t / b))" "$path" "$t" "$baseline"
done
