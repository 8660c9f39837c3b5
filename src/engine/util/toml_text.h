// What every TOML config of forage says the same way (stage configs, world configs): where a
// key stands in its file, what was found where something else was expected, and how values
// are written back as canonical TOML.
#pragma once

#define TOML_EXCEPTIONS 0
#define TOML_ENABLE_FORMATTERS 0
#include <toml++/toml.h>

#include <string>
#include <string_view>

#include "engine/util/status.h"

namespace forage::toml_text {

// The TOML text parsed, or its syntax error as "stage.toml:12:5: <what>".
Result<toml::table> Parse(std::string_view text, std::string_view source);

// "stage.toml:12: key 'selection.elite'" (without a line when the node has none).
std::string Where(std::string_view source, const toml::node& node, const std::string& key);
// "<where>: expected <expected>, found a string" (or an integer, a float, ...).
Status TypeError(const std::string& where, const std::string& expected, const toml::node& node);
// A float as TOML reads it back as a float: a fraction or an exponent is always written.
std::string RealText(double v);
// A TOML basic string: quotes and backslashes escaped.
std::string Quoted(const std::string& s);

}  // namespace forage::toml_text
