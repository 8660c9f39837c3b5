#!/usr/bin/env bash
# Reading genomes from a compact store of a million organisms (bench/store_read_bench.cpp), as
# medians of 5 repetitions and as ratios to reading the organism's row alone, measured in the
# same run. The store is made on first use (a few minutes) and kept at $FORAGE_BENCH_STORE.
# Usage: bench/store_read.sh [BUILD_DIR]
set -euo pipefail
build=${1:-build}
json=$(mktemp)
trap 'rm -f "$json"' EXIT
"$build/bench/forage_bench_store_read" --benchmark_repetitions=5 \
  --benchmark_report_aggregates_only=true --benchmark_format=json >"$json"
/usr/bin/python3 - "$json" <<'PY'
import json, sys
runs = {b["run_name"]: b for b in json.load(open(sys.argv[1]))["benchmarks"]
        if b.get("aggregate_name") == "median"}
def us(name):
    b = runs[name]
    scale = {"us": 1.0, "ms": 1000.0, "ns": 0.001}[b["time_unit"]]
    return b["real_time"] * scale, b
row, _ = us("BM_ReadOrganismRow")
genome, g = us("BM_ReadGenomeByOrganism")
stream, s = us("BM_StreamGeneration")
per = stream / s["genomes"]
print(f"organism row (baseline):      {row:8.1f} us")
print(f"one genome, nothing cached:   {genome:8.1f} us  ({genome / row:.1f}x the row; "
      f"genomes read {g['mean_reads']:.1f} on average over the store)")
print(f"a generation's genomes:       {stream / 1000:8.2f} ms for {s['genomes']:.0f}, "
      f"{per:.1f} us each ({per / row:.1f}x the row)")
PY
