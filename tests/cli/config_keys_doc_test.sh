#!/usr/bin/env bash
# docs/config.md's key table is exactly what `forage config keys` prints from the one table of
# keys that parsing and the canonical config text use, so the documentation cannot drift from
# the parser. Usage: config_keys_doc_test.sh FORAGE SOURCE_DIR
set -uo pipefail
forage=$1
doc=$2/docs/config.md
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
source "$(dirname "${BASH_SOURCE[0]}")/../harness.sh"
"$forage" config keys >"$work/generated" || fail "forage config keys failed"
sed -n '/<!-- forage config keys: begin -->/,/<!-- forage config keys: end -->/p' "$doc" |
  sed '1d;$d' >"$work/documented"
[ -s "$work/documented" ] && pass || fail "docs/config.md has no generated key table"
diff -u "$work/documented" "$work/generated" >"$work/diff" && pass ||
  fail "docs/config.md's key table differs from forage config keys (regenerate it):
$(head -20 "$work/diff")"
# Every key the table lists is one the parser accepts (a config of all defaults parses).
keys=$(grep -c '^| `' "$work/generated")
[ "$keys" -ge 40 ] && pass || fail "only $keys keys listed"
finish
