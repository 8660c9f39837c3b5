#!/usr/bin/env bash
# Prints every row of every table and view of a lineage store, table by table, each table's
# rows sorted by every column, so that two stores can be compared row for row with cmp whatever
# order their rows were committed in: both what is stored (the compact layout's *_rows tables,
# genome frames included) and what the views show. The executions table (how a store was made:
# ranks, hosts, wall times) is left out. Usage: store_rows.sh FORAGE STORE
set -euo pipefail
forage=$1
db=$2
tables=$("$forage" sql "SELECT name FROM sqlite_master WHERE type IN ('table', 'view') AND name NOT IN ('executions', 'line_of_descent') ORDER BY name" --db "$db" | tail -n +2)
for t in $tables; do
  cols=$("$forage" sql "SELECT COUNT(*) FROM pragma_table_info('$t')" --db "$db" | tail -1)
  order=$(seq -s, 1 "$cols")
  echo "== $t"
  "$forage" sql "SELECT * FROM \"$t\" ORDER BY $order" --db "$db"
done
