#!/usr/bin/env bash
# Results do not depend on the libm variant glibc picks for the CPU. Under every variant
# glibc 2.36 can select on this machine (GLIBC_TUNABLES masks CPU features the way an older
# CPU lacks them), 40 random genomes are evaluated and must give byte-identical JSON
# (trajectory hashes, fitness, every score), and a short evolution must write identical rows.
# The probe first shows that glibc's own results really differ between the variants, so an
# identical forage result is evidence, not an accident of one variant being selected.
set -uo pipefail
forage=$1
probe=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
source "$(dirname "${BASH_SOURCE[0]}")/../../harness.sh"

variants=(
  ""
  "glibc.cpu.hwcaps=-FMA"
  "glibc.cpu.hwcaps=-AVX2"
  "glibc.cpu.hwcaps=-AVX2,-FMA,-FMA4"
  "glibc.cpu.hwcaps=-AVX2,-FMA,-FMA4,-AVX"
  "glibc.cpu.hwcaps=-AVX2,-FMA,-FMA4,-AVX,-SSE4_1,-SSE4_2"
)

genomes=40
for s in $(seq 1 $genomes); do "$forage" genome random --seed "$s" >"$work/g$s.genome"; done

declare -A glibc_hash_of_variant
for i in "${!variants[@]}"; do
  v=${variants[$i]}
  read -r _ variant _ glibc _ det < <(GLIBC_TUNABLES=$v "$probe")
  echo "variant ${v:-(none)}: glibc picks $variant; glibc hash $glibc; forage hash $det"
  glibc_hash_of_variant[$variant]=$glibc
  echo "$det" >"$work/det.$i"
  for s in $(seq 1 $genomes); do
    GLIBC_TUNABLES=$v "$forage" eval --json --seed 5 "$work/g$s.genome" >"$work/eval.$i.$s" ||
      fail "eval of genome $s under '${v}' failed"
  done
  GLIBC_TUNABLES=$v "$forage" evolve --db "$work/store.$i.db" --seed 3 --generations 2 \
    --population 12 --threads 2 >/dev/null 2>&1 || fail "evolve under '${v}' failed"
  "$forage" sql --db "$work/store.$i.db" \
    "SELECT organism_id, sim, trajectory_hash, checkpoints, w FROM simulations ORDER BY 1, 2" \
    >"$work/rows.$i" || fail "sql on the store written under '${v}' failed"
done

# The variants are real here: glibc's own results differ between the FMA and SSE2 code.
if [ -n "${glibc_hash_of_variant[fma]:-}" ] && [ -n "${glibc_hash_of_variant[sse2]:-}" ]; then
  [ "${glibc_hash_of_variant[fma]}" != "${glibc_hash_of_variant[sse2]}" ] && pass ||
    fail "glibc's fma and sse2 variants gave the same results: the variants were not exercised"
else
  echo "note: this CPU offers glibc no FMA variant; only the variants it has were compared"
fi

for i in "${!variants[@]}"; do
  [ "$i" -eq 0 ] && continue
  v=${variants[$i]}
  cmp -s "$work/det.0" "$work/det.$i" && pass || fail "det:: results differ under '$v'"
  differ=0
  for s in $(seq 1 $genomes); do
    cmp -s "$work/eval.0.$s" "$work/eval.$i.$s" || differ=$((differ + 1))
  done
  [ "$differ" -eq 0 ] && pass || fail "$differ of $genomes genomes evaluate differently under '$v'"
  cmp -s "$work/rows.0" "$work/rows.$i" && pass || fail "the store written under '$v' differs"
done
# A store written unpinned replays identically pinned, and one written pinned replays
# unpinned; replay says the machine's libm variant differs and that this must not matter.
last=$((${#variants[@]} - 1))
pinned=${variants[$last]}
for pair in "0:$pinned" "$last:"; do
  store=${pair%%:*}
  v=${pair#*:}
  out=$(GLIBC_TUNABLES=$v "$forage" replay run 1 --db "$work/store.$store.db" 2>&1)
  rc=$?
  [ "$rc" -eq 0 ] && [ "$(echo "$out" | tail -1)" = "identical" ] && pass ||
    fail "the store written under '${variants[$store]}' does not replay identically under '$v': $(echo "$out" | tail -3)"
  grep -q "differs in: glibc); comparing anyway. None of these may change results" <<<"$out" &&
    pass || fail "replay across libm variants does not say what differs: $(echo "$out" | head -2)"
done

# verify keeps the note, and re-simulates clean.
out=$(GLIBC_TUNABLES=$pinned "$forage" verify --db "$work/store.0.db" --replay 2 2>&1)
[ $? -eq 0 ] && grep -q "differs in: glibc); comparing anyway" <<<"$out" &&
  grep -q "verified: no problem found" <<<"$out" && pass ||
  fail "verify under '$pinned' of a store written unpinned: $(echo "$out" | head -3)"

# The evaluations were real (not 24 copies of an invalid genome's empty result).
valid=$(grep -l '"valid": true' "$work"/eval.0.* | wc -l)
[ "$valid" -ge 10 ] && pass || fail "only $valid of $genomes random genomes were valid: too few compared"

finish
