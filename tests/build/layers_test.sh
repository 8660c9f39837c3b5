#!/usr/bin/env bash
# Dependencies point down only: engine <- store <- run <- cli, engine <- figure <- cli, and
# store, figure <- serve <- cli (docs/design.md). The engine includes nothing above it; the
# store nothing of run, figure, serve or cli; run nothing of cli, figure or serve; figure
# nothing but the engine; serve nothing of run or cli; and only the store library itself (and the store's tests) reaches the raw database handle through
# store/store_access.h, so the schema has one home. Every violation is named with its line.
set -uo pipefail
src=$1/src
passed=0
failed=0
check() {  # check WHAT DIR PATTERN
  local what=$1 dir=$2 pattern=$3 hits
  hits=$(grep -rnE "$pattern" "$src/$dir" --include='*.cpp' --include='*.h' || true)
  if [ -z "$hits" ]; then
    passed=$((passed + 1))
  else
    echo "FAIL: $what:" >&2
    echo "$hits" | sed "s#^$src/#  src/#" >&2
    failed=$((failed + 1))
  fi
}
check "the engine includes a layer above it" engine '#include "(store|run|cli|figure|serve)/'
check "the store includes run, figure, serve or cli" store '#include "(run|cli|figure|serve)/'
check "run includes cli, figure or serve" run '#include "(cli|figure|serve)/'
check "figure includes the store, run or cli" figure '#include "(store|run|cli|serve)/'
check "serve includes run or cli" serve '#include "(run|cli)/'
check "serve reaches the database handle" serve '#include "store/(store_access|sqlite)\.h"|Prepare\(|StoreAccess'
check "run reaches the database handle" run '#include "store/(store_access|sqlite)\.h"|Prepare\(|StoreAccess'
check "cli reaches the database handle" cli '#include "store/(store_access|sqlite)\.h"|Prepare\(|StoreAccess'
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
