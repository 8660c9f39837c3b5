#!/usr/bin/env bash
# The foragers shipped under examples/foragers/ are what their provenance says. For each file:
# the genome reads and matches its own `hash` line; its line of descent ends on that hash; the
# ancestors of the first generations are re-derived by running the file's command for those
# generations only and compared, id and genome hash, with the store that makes; a forager of a
# later stage, seeded from another, descends through that one's whole line. With FORAGE_SLOW_TESTS=1 the whole
# command runs and must give the genome and the store content hash the file names.
# Usage: foragers_test.sh FORAGE_BINARY SOURCE_DIR
set -u
forage=$1
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
source "$source_dir/tests/harness.sh"
cd "$source_dir" || exit 1

# Generations re-derived by default: two (400 evaluations of the stage-1 protocol).
quick_generations=2
field() { sed -n "s/^#   $1 *//p" "$2" | head -1; }
sql() { "$forage" sql "$1" --db "$2" --csv | tail -n +2 | tr -d '\r'; }
content_hash() { "$forage" verify --db "$1" | sed -n 's/^content hash of the evolution .*: \([0-9a-f]\{32\}\)$/\1/p'; }

files=(examples/foragers/*.genome)
[ ${#files[@]} -ge 1 ] && [ -e "${files[0]}" ] && pass || fail "no forager under examples/foragers"
for file in "${files[@]}"; do
  name=$(basename "$file" .genome)
  "$forage" genome show "$file" > "$work/show" 2>&1 && pass || fail "$name: does not read: $(head -2 "$work/show")"
  hash=$(sed -n 's/^hash \([0-9a-f]\{32\}\)$/\1/p' "$file")
  [ -n "$hash" ] && pass || fail "$name: no hash line"
  grep -q "^genome *$hash" "$work/show" && pass || fail "$name: genome show gives another content hash than $hash"
  last=$(grep '^#   ancestor ' "$file" | tail -1)
  [ "${last##* genome }" = "$hash" ] && pass || fail "$name: its line of descent ends on ${last##* genome }, not on $hash"
  command=$(field command "$file")
  [ -n "$command" ] && pass || fail "$name: no command"
  store_hash=$(field store "$file" | grep -o '[0-9a-f]\{32\}')
  [ -n "$store_hash" ] && pass || fail "$name: no store content hash"

  seed_file=$(field seeded "$file" | awk '{print $1}')
  if [ -n "$seed_file" ]; then
    # A later stage: its line of descent runs through the seed organism, shipped as its own
    # forager, and up to it is exactly that forager's line (re-derived there).
    grep '^#   ancestor ' "examples/foragers/$seed_file" > "$work/seed.chain"
    grep '^#   ancestor ' "$file" | head -n "$(wc -l < "$work/seed.chain")" > "$work/own.chain"
    [ -s "$work/seed.chain" ] && cmp -s "$work/seed.chain" "$work/own.chain" && pass \
      || fail "$name: its line of descent does not start with $seed_file's: $(diff "$work/seed.chain" "$work/own.chain" | head -3)"
    continue
  fi

  # Re-derive the first generations: the command itself, for fewer generations.
  read -r -a words <<< "${command#forage }"
  for i in "${!words[@]}"; do
    [ "${words[$i]}" = "--db" ] && words[$((i + 1))]=$work/$name.db
    [ "${words[$i]}" = "--generations" ] && full_generations=${words[$((i + 1))]} &&
      words[$((i + 1))]=$quick_generations
  done
  "$forage" "${words[@]}" --threads 2 > "$work/evolve" 2>&1 && pass || fail "$name: $(tail -2 "$work/evolve")"
  checked=0
  # Organism ids are blocks per run sized by the generations, so the slot names an ancestor.
  while read -r _ _ id _ run _ generation _ slot _ _ genome; do
    [ "$generation" -lt "$quick_generations" ] || continue
    got=$(sql "SELECT genome_hash FROM organisms WHERE run_id = $run AND birth_generation = $generation AND birth_slot = $slot" "$work/$name.db")
    [ "$got" = "$genome" ] && pass || fail "$name: ancestor $id re-derived as '${got:-nothing}', provenance says $genome"
    checked=$((checked + 1))
  done < <(grep '^#   ancestor ' "$file")
  [ "$checked" -ge 2 ] && pass || fail "$name: only $checked ancestor(s) in the first $quick_generations generations"

  if [ "${FORAGE_SLOW_TESTS:-0}" = 1 ]; then
    rm -f "$work/$name.db"
    for i in "${!words[@]}"; do
      [ "${words[$i]}" = "--generations" ] && words[$((i + 1))]=$full_generations
    done
    "$forage" "${words[@]}" > "$work/evolve" 2>&1 && pass || fail "$name (slow): $(tail -2 "$work/evolve")"
    organism=$(field organism "$file" | awk '{print $1}')
    got=$(sql "SELECT genome_hash FROM organisms WHERE id = $organism" "$work/$name.db")
    [ "$got" = "$hash" ] && pass || fail "$name (slow): organism $organism is $got, not $hash"
    [ "$(content_hash "$work/$name.db")" = "$store_hash" ] && pass || fail "$name (slow): another store content hash"
  fi
done
finish
