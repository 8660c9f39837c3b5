// Printing query results: aligned columns for people, JSON for programs.
#pragma once

#include <string>

#include "store/store_queries.h"

namespace forage::cli {

void PrintTable(const store::Table& table, bool json);

// RFC 4180: a header line, CRLF line ends, a field quoted when it holds a comma, quote or line
// break (quotes doubled); NULL as an empty field, numbers as their shortest exact text.
std::string CsvText(const store::Table& table);

}  // namespace forage::cli
