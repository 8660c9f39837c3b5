#!/usr/bin/env bash
# docs/design.md stays true to the code: every path it names (src/..., tests/..., docs/..., and
# the other top folders) exists in the source tree. A renamed or moved file fails here, not in a
# reader's hands.
# Usage: design_paths_test.sh SOURCE_DIR
set -u
root=$1
source "$(dirname "${BASH_SOURCE[0]}")/../harness.sh"
count=0
while read -r path; do
  path=${path%.}
  path=${path%,}
  count=$((count + 1))
  [ -e "$root/$path" ] && pass || fail "docs/design.md names $path, which does not exist"
done < <(grep -oE '(src|tests|docs|bench|scripts|include|examples|migrations|schema|completions|man|cmake)/[A-Za-z0-9_./+-]*' "$root/docs/design.md" | sort -u)
[ "$count" -ge 10 ] && pass || fail "docs/design.md names only $count path(s): the pattern no longer finds them"
finish
