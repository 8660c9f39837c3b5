#include "engine/util/toml_text.h"

#include "engine/util/number_format.h"

namespace forage::toml_text {

Result<toml::table> Parse(std::string_view text, std::string_view source) {
  toml::parse_result parsed = toml::parse(text, source);
  if (!parsed) {
    const toml::parse_error& e = parsed.error();
    return Status::InvalidInput(std::string(source) + ":" + std::to_string(e.source().begin.line) +
                                ":" + std::to_string(e.source().begin.column) + ": " +
                                std::string(e.description()));
  }
  return std::move(parsed).table();
}

std::string Where(std::string_view source, const toml::node& node, const std::string& key) {
  const auto line = node.source().begin.line;
  return std::string(source) + (line > 0 ? ":" + std::to_string(line) : "") + ": key '" + key + "'";
}

Status TypeError(const std::string& where, const std::string& expected, const toml::node& node) {
  std::string found = "something else";
  switch (node.type()) {
    case toml::node_type::string:
      found = "a string";
      break;
    case toml::node_type::integer:
      found = "an integer";
      break;
    case toml::node_type::floating_point:
      found = "a float";
      break;
    case toml::node_type::boolean:
      found = "a boolean";
      break;
    case toml::node_type::array:
      found = "an array";
      break;
    case toml::node_type::table:
      found = "a table";
      break;
    default:
      break;
  }
  return Status::InvalidInput(where + ": expected " + expected + ", found " + found);
}

std::string RealText(double v) {
  std::string s = FormatDouble(v);
  if (s.find_first_of(".eE") == std::string::npos && s.find("inf") == std::string::npos) s += ".0";
  return s;
}

std::string Quoted(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}

}  // namespace forage::toml_text
