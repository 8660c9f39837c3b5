#!/usr/bin/env bash
# Dependencies point down only: engine <- store <- run <- cli; engine <- figure, viewer; and
# run, figure, viewer <- serve <- cli; run <- python (the Python module; docs/design.md). The engine includes nothing above it;
# the store nothing of run, figure, viewer, serve or cli; run nothing of cli, figure, viewer or
# serve; figure and viewer nothing but the engine; serve nothing of cli; and only the store
# library itself (and the store's tests) reaches the raw database handle through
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
check "the engine includes a layer above it" engine '#include "(store|run|cli|figure|viewer|serve)/'
check "the store includes run, figure, viewer, serve or cli" store '#include "(run|cli|figure|viewer|serve)/'
check "run includes cli, figure, viewer or serve" run '#include "(cli|figure|viewer|serve)/'
check "figure includes the store, run, viewer, serve or cli" figure '#include "(store|run|cli|viewer|serve)/'
check "the viewer includes the store, run, figure, serve or cli" viewer '#include "(store|run|cli|figure|serve)/'
check "serve includes cli" serve '#include "cli/'
check "python includes cli, serve, figure or viewer" python '#include "(cli|serve|figure|viewer)/'
check "python reaches the database handle" python '#include "store/(store_access|sqlite)\.h"|Prepare\(|StoreAccess'
check "serve reaches the database handle" serve '#include "store/(store_access|sqlite)\.h"|Prepare\(|StoreAccess'
check "run reaches the database handle" run '#include "store/(store_access|sqlite)\.h"|Prepare\(|StoreAccess'
check "cli reaches the database handle" cli '#include "store/(store_access|sqlite)\.h"|Prepare\(|StoreAccess'
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
