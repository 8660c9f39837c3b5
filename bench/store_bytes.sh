#!/usr/bin/env bash
# Bytes a lineage store takes per organism and per evaluation (page_count x page_size after a
# clean exit), and where they go (sqlite3's dbstat, bytes per organism by table), for the
# built-in demo and, with --paper, the paper's stage 1 config with 2 repeats
# (experiments/paper/stage1-3069.toml, several minutes on 2 cores).
#
# A small store is dominated by its fixed cost (one page or more per table and index, the
# schema), so the demo's figure that counts is the marginal one: the slope between the demo
# evolved for 10 and for 20 generations (--seed 4 --population 100), bytes added per organism
# added. With --baseline OTHER_BUILD the same stores are written by that build's forage too, in
# the same run, and each figure is given as a ratio against it.
# docs/performance.md has the figures.
# Usage: bench/store_bytes.sh [BUILD_DIR] [--paper] [--baseline OTHER_BUILD_DIR]
set -euo pipefail
build=${1:-build}
shift || true
paper=0 baseline=
while [ $# -gt 0 ]; do
  case $1 in
    --paper) paper=1 ;;
    --baseline) baseline=$2; shift ;;
    *) echo "store_bytes.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
  shift
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# measure FORAGE NAME ARGS...: evolves into a fresh store; prints its breakdown to stderr and
# "bytes organisms" to stdout.
measure() {
  local forage=$1 name=$2
  shift 2
  rm -f "$work/s.db"*
  "$forage" evolve "$@" --db "$work/s.db" > /dev/null 2>&1
  local organisms evaluations bytes
  organisms=$(sqlite3 "$work/s.db" "SELECT count(*) FROM organisms")
  evaluations=$(sqlite3 "$work/s.db" "SELECT count(*) FROM evaluations")
  bytes=$(sqlite3 "$work/s.db" "SELECT page_count * page_size FROM pragma_page_count, pragma_page_size")
  printf '%s (%s): %d bytes, %d organisms, %d evaluations: %.0f bytes per organism, %.0f per evaluation\n' \
    "$name" "$forage" "$bytes" "$organisms" "$evaluations" "$(echo "$bytes / $organisms" | bc -l)" \
    "$(echo "$bytes / $evaluations" | bc -l)" >&2
  sqlite3 -separator '  ' "$work/s.db" \
    "SELECT printf('  %-24s %8.0f bytes per organism', name, sum(pgsize) * 1.0 / $organisms) FROM dbstat GROUP BY name ORDER BY sum(pgsize) DESC LIMIT 8" >&2
  echo "$bytes $organisms"
}

# figures FORAGE: "demo_marginal paper_per_organism" (paper: 0 without --paper)
figures() {
  local forage=$1 b10 o10 b20 o20 bp op marginal per=0
  read -r b10 o10 < <(measure "$forage" "built-in demo, 10 generations" --seed 4 --generations 10 --population 100)
  read -r b20 o20 < <(measure "$forage" "built-in demo, 20 generations" --seed 4 --generations 20 --population 100)
  marginal=$(echo "($b20 - $b10) / ($o20 - $o10)" | bc -l)
  printf 'built-in demo (%s): marginal %.0f bytes per organism (%d bytes more for %d organisms more)\n' \
    "$forage" "$marginal" $((b20 - b10)) $((o20 - o10)) >&2
  if [ "$paper" = 1 ]; then
    read -r bp op < <(measure "$forage" "paper stage 1, 2 repeats" --config experiments/paper/stage1-3069.toml --repeats 2)
    per=$(echo "$bp / $op" | bc -l)
  fi
  echo "$marginal $per"
}

read -r marginal per < <(figures "$build/forage")
printf '\nthis build: demo marginal %.0f B/organism' "$marginal"
[ "$paper" = 1 ] && printf ', paper stage 1 %.0f B/organism' "$per"
echo
if [ -n "$baseline" ]; then
  read -r base_marginal base_per < <(figures "$baseline/forage")
  printf 'baseline %s: demo marginal %.0f B/organism' "$baseline" "$base_marginal"
  [ "$paper" = 1 ] && printf ', paper stage 1 %.0f B/organism' "$base_per"
  echo
  printf 'ratio (this build / baseline): demo marginal %.3f' "$(echo "$marginal / $base_marginal" | bc -l)"
  [ "$paper" = 1 ] && printf ', paper stage 1 %.3f' "$(echo "$per / $base_per" | bc -l)"
  echo
fi
