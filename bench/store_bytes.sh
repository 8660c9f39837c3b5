#!/usr/bin/env bash
# Bytes a lineage store takes per organism and per evaluation (page_count x page_size after a
# clean exit), and where they go (sqlite3's dbstat, bytes per organism by table), for the
# built-in demo (--seed 4 --generations 10 --population 100, a few seconds) and, with --paper,
# the paper's stage 1 config with 2 repeats (experiments/paper/stage1-3069.toml, several
# minutes on 2 cores). docs/performance.md has the figures of both layouts.
# Usage: bench/store_bytes.sh [BUILD_DIR] [--paper]
set -euo pipefail
build=${1:-build}
forage=$build/forage
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
measure() {  # measure NAME ARGS...: evolves into a fresh store and reports its bytes
  local name=$1
  shift
  "$forage" evolve "$@" --db "$work/s.db" >/dev/null 2>&1
  local organisms evaluations bytes
  organisms=$(sqlite3 "$work/s.db" "SELECT count(*) FROM organisms")
  evaluations=$(sqlite3 "$work/s.db" "SELECT count(*) FROM evaluations")
  bytes=$(sqlite3 "$work/s.db" "SELECT page_count * page_size FROM pragma_page_count, pragma_page_size")
  printf '%s: %d bytes, %d organisms, %d evaluations: %.0f bytes per organism, %.0f per evaluation\n' \
    "$name" "$bytes" "$organisms" "$evaluations" "$(echo "$bytes / $organisms" | bc -l)" \
    "$(echo "$bytes / $evaluations" | bc -l)"
  sqlite3 -separator '  ' "$work/s.db" \
    "SELECT printf('  %-24s %8.0f bytes per organism', name, sum(pgsize) * 1.0 / $organisms) FROM dbstat GROUP BY name ORDER BY sum(pgsize) DESC LIMIT 8"
  rm -f "$work/s.db"*
}
measure "built-in demo" --seed 4 --generations 10 --population 100
if [ "${2:-}" = "--paper" ]; then
  measure "paper stage 1, 2 repeats" --config experiments/paper/stage1-3069.toml --repeats 2
fi
