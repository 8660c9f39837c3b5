// Printing query results: aligned columns for people, JSON for programs.
#pragma once

#include "store/store_queries.h"

namespace forage::cli {

void PrintTable(const store::Table& table, bool json);

}  // namespace forage::cli
