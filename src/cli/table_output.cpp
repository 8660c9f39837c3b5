#include "cli/table_output.h"

#include "engine/util/text_checks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/util/number_format.h"

namespace forage::cli {
namespace {

std::string Text(const store::Value& v) {
  if (std::holds_alternative<std::monostate>(v)) return "";
  if (const auto* i = std::get_if<int64_t>(&v)) return std::to_string(*i);
  if (const auto* d = std::get_if<double>(&v)) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", *d);
    return buffer;
  }
  return EscapeControl(std::get<std::string>(v));
}

std::string Json(const store::Value& v) {
  if (std::holds_alternative<std::monostate>(v)) return "null";
  if (const auto* i = std::get_if<int64_t>(&v)) return std::to_string(*i);
  if (const auto* d = std::get_if<double>(&v)) return std::isfinite(*d) ? FormatDouble(*d) : "null";
  return JsonString(std::get<std::string>(v));
}

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string Csv(const store::Value& v) {
  if (std::holds_alternative<std::monostate>(v)) return "";
  if (const auto* i = std::get_if<int64_t>(&v)) return std::to_string(*i);
  if (const auto* d = std::get_if<double>(&v)) return FormatDouble(*d);
  return CsvField(std::get<std::string>(v));
}

}  // namespace

std::string CsvText(const store::Table& table) {
  std::string out;
  for (size_t c = 0; c < table.columns.size(); ++c)
    out += (c ? "," : "") + CsvField(table.columns[c]);
  out += "\r\n";
  for (const auto& row : table.rows) {
    for (size_t c = 0; c < row.size(); ++c) out += (c ? "," : "") + Csv(row[c]);
    out += "\r\n";
  }
  return out;
}

void PrintTable(const store::Table& table, bool json) {
  if (json) {
    std::printf("[");
    for (size_t r = 0; r < table.rows.size(); ++r) {
      std::printf("%s{", r ? ", " : "");
      for (size_t c = 0; c < table.columns.size(); ++c) {
        std::printf("%s%s: %s", c ? ", " : "", JsonString(table.columns[c]).c_str(),
                    Json(table.rows[r][c]).c_str());
      }
      std::printf("}");
    }
    std::printf("]\n");
    return;
  }
  std::vector<size_t> width;
  for (const std::string& c : table.columns) width.push_back(c.size());
  for (const auto& row : table.rows) {
    for (size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], Text(row[c]).size());
  }
  // The last column is not padded, so that lines carry no trailing blanks.
  const size_t last = table.columns.empty() ? 0 : table.columns.size() - 1;
  for (size_t c = 0; c < table.columns.size(); ++c) {
    std::printf("%s%-*s", c ? "  " : "", c == last ? 0 : static_cast<int>(width[c]),
                table.columns[c].c_str());
  }
  std::printf("\n");
  for (const auto& row : table.rows) {
    for (size_t c = 0; c < row.size(); ++c) {
      std::printf("%s%-*s", c ? "  " : "", c == last ? 0 : static_cast<int>(width[c]),
                  Text(row[c]).c_str());
    }
    std::printf("\n");
  }
}

}  // namespace forage::cli
