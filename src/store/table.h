// Rows as plain values: what queries return, what the writer inserts, and what replay
// compares, so that all three agree on every column's exact content.
#pragma once

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace forage::store {

using Value = std::variant<std::monostate, int64_t, double, std::string>;
using Row = std::vector<Value>;

struct Table {
  std::vector<std::string> columns;
  std::vector<Row> rows;
};

// "NULL", the integer, the double's shortest exact text, or the quoted string.
std::string Show(const Value& v);

}  // namespace forage::store
