// The one way forage's TOML configs are described, read and written (stage configs and world
// configs alike): a config type's schema is a list of typed keys, each with its range, its
// meaning and its canonical text. Parsing refuses unknown sections and keys, wrong types and
// values out of range, naming the file, line and key; the canonical text is every key in
// schema order, and parses back to the same values.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "engine/util/named_enum.h"
#include "engine/util/number_format.h"
#include "engine/util/status.h"
#include "engine/util/text_checks.h"
#include "engine/util/toml_text.h"

namespace forage {

template <typename C>
struct ConfigKey {
  std::string name;  // "section.key"
  std::function<Status(const toml::node&, C&, const std::string& where)> read;
  std::string type{};   // what a value is: "integer", "number", "string", ...
  std::string range{};  // what values it may take
  std::string doc{};    // one line: what it means
  // The value's canonical TOML text, or nothing when the key is not written (absent, or not
  // part of what the config describes).
  std::function<std::optional<std::string>(const C&)> write{};
  // The default as docs show it, for keys not written at their default.
  std::string shown_default{};
  // Sets this key's value in `to` to its value in `from` (keys that hold one field).
  std::function<void(const C& from, C& to)> copy{};
};

template <typename C>
using ConfigSchema = std::vector<ConfigKey<C>>;

// A field inside a field, as a key's accessor: Nested<&Config::physics, &PhysicsConfig::dt>.
template <auto Outer, auto Inner>
struct Nested {
  template <typename C>
  auto& operator()(C& c) const {
    return (c.*Outer).*Inner;
  }
};

namespace config_keys {

template <typename C, typename F>
using FieldType = std::remove_cvref_t<std::invoke_result_t<F, C&>>;

template <typename C, typename F>
void AddFieldAccess(ConfigKey<C>& key, F field) {
  key.copy = [field](const C& from, C& to) { std::invoke(field, to) = std::invoke(field, from); };
}

// A number in [lo, hi] (an integer is read as a number too); `positive` excludes 0.
template <typename C, typename F>
ConfigKey<C> Number(std::string name, double lo, double hi, F field, bool positive = false) {
  ConfigKey<C> key{name, [=](const toml::node& n, C& c, const std::string& where) -> Status {
                     std::optional<double> v;
                     if (auto f = n.value_exact<double>()) v = *f;
                     if (auto i = n.value_exact<int64_t>()) v = static_cast<double>(*i);
                     if (!v) return toml_text::TypeError(where, "a number", n);
                     if (!std::isfinite(*v) || *v < lo || *v > hi || (positive && !(*v > 0))) {
                       return Status::InvalidInput(where + ": " + FormatDouble(*v) +
                                                   " is outside " + (positive ? "(" : "[") +
                                                   FormatDouble(lo) + ", " + FormatDouble(hi) +
                                                   "]");
                     }
                     std::invoke(field, c) = *v;
                     return Status::Ok();
                   }};
  key.type = "number";
  key.range = (positive ? "(" : "[") + FormatDouble(lo) + ", " + FormatDouble(hi) + "]";
  key.write = [field](const C& c) -> std::optional<std::string> {
    return toml_text::RealText(std::invoke(field, c));
  };
  AddFieldAccess(key, field);
  return key;
}

// An integer in [lo, hi], stored in the field's own integer type.
template <typename C, typename F>
ConfigKey<C> Integer(std::string name, int64_t lo, int64_t hi, F field) {
  using T = FieldType<C, F>;
  ConfigKey<C> key{name, [=](const toml::node& n, C& c, const std::string& where) -> Status {
                     const auto v = n.value_exact<int64_t>();
                     if (!v) return toml_text::TypeError(where, "an integer", n);
                     if (*v < lo || *v > hi) {
                       return Status::InvalidInput(where + ": " + std::to_string(*v) +
                                                   " is outside [" + std::to_string(lo) + ", " +
                                                   std::to_string(hi) + "]");
                     }
                     std::invoke(field, c) = static_cast<T>(*v);
                     return Status::Ok();
                   }};
  key.type = "integer";
  key.range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  key.write = [field](const C& c) -> std::optional<std::string> {
    return std::to_string(std::invoke(field, c));
  };
  AddFieldAccess(key, field);
  return key;
}

// A string of at most `max_size` bytes (at least `min_size`), without control characters: a
// name is printed and stored, and must not drive a terminal.
template <typename C, typename F>
ConfigKey<C> Text(std::string name, F field, size_t max_size = 4096, size_t min_size = 0) {
  ConfigKey<C> key{
      name, [=](const toml::node& n, C& c, const std::string& where) -> Status {
        const auto v = n.value_exact<std::string>();
        if (!v) return toml_text::TypeError(where, "a string", n);
        if (v->size() < min_size || v->size() > max_size) {
          return Status::InvalidInput(
              where + (min_size == 0 ? ": longer than " + std::to_string(max_size) + " characters"
                                     : ": must be " + std::to_string(min_size) + " to " +
                                           std::to_string(max_size) + " characters"));
        }
        if (std::string problem = ControlCharacterProblem(*v, where); !problem.empty())
          return Status::InvalidInput(problem);
        std::invoke(field, c) = *v;
        return Status::Ok();
      }};
  key.type = "string";
  key.range = std::to_string(min_size) + " to " + std::to_string(max_size) +
              " characters, no control characters";
  key.write = [field](const C& c) -> std::optional<std::string> {
    return toml_text::Quoted(std::invoke(field, c));
  };
  AddFieldAccess(key, field);
  return key;
}

template <typename C, typename F>
ConfigKey<C> Boolean(std::string name, F field) {
  ConfigKey<C> key{name, [=](const toml::node& n, C& c, const std::string& where) -> Status {
                     const auto v = n.value_exact<bool>();
                     if (!v) return toml_text::TypeError(where, "true or false", n);
                     std::invoke(field, c) = *v;
                     return Status::Ok();
                   }};
  key.type = "boolean";
  key.range = "true or false";
  key.write = [field](const C& c) -> std::optional<std::string> {
    return std::string(std::invoke(field, c) ? "true" : "false");
  };
  AddFieldAccess(key, field);
  return key;
}

// A string naming one value of a named enum (engine/util/named_enum.h).
template <typename C, typename F>
ConfigKey<C> Enumerated(std::string name, std::string noun, F field) {
  using E = FieldType<C, F>;
  ConfigKey<C> key{name, [=](const toml::node& n, C& c, const std::string& where) -> Status {
                     const auto v = n.value_exact<std::string>();
                     if (!v) return toml_text::TypeError(where, "a string", n);
                     const std::optional<E> value = EnumFromName<E>(*v);
                     if (!value) {
                       return Status::InvalidInput(where + ": unknown " + noun + " '" + *v +
                                                   "' (expected " + EnumAlternatives<E>() + ")");
                     }
                     std::invoke(field, c) = *value;
                     return Status::Ok();
                   }};
  key.type = "string";
  const auto values = NamesOf(E{});
  for (size_t i = 0; i < values.size(); ++i) {
    key.range += (i == 0                   ? ""
                  : i + 1 == values.size() ? " or "
                                           : ", ") +
                 toml_text::Quoted(std::string(values[i].name));
  }
  key.write = [field](const C& c) -> std::optional<std::string> {
    const E value = std::invoke(field, c);
    if (!IsEnumValue<E>(static_cast<size_t>(value))) return std::nullopt;
    return toml_text::Quoted(std::string(EnumName(value)));
  };
  AddFieldAccess(key, field);
  return key;
}

// The key with its one-line meaning (every key of a schema has one).
template <typename C>
ConfigKey<C> With(ConfigKey<C> key, std::string doc) {
  key.doc = std::move(doc);
  return key;
}

// A key added after stores existed: written into the canonical text only when it differs from
// its default, so that every earlier config's canonical text (and hash) stays as it was.
template <typename C>
ConfigKey<C> UnlessDefault(ConfigKey<C> key) {
  const auto write = key.write;
  const std::optional<std::string> default_text = write(C{});
  key.write = [write, default_text](const C& c) -> std::optional<std::string> {
    std::optional<std::string> text = write(c);
    return text == default_text ? std::nullopt : text;
  };
  key.shown_default = default_text.value_or("");
  return key;
}

// A part's keys as keys of the whole that holds it in `member` (physics in a stage or a world).
template <typename C, typename Part>
ConfigSchema<C> Lift(const ConfigSchema<Part>& keys, Part C::*member) {
  ConfigSchema<C> lifted;
  for (const ConfigKey<Part>& k : keys) {
    ConfigKey<C> key{k.name, nullptr, k.type, k.range, k.doc, nullptr, k.shown_default, nullptr};
    key.read = [read = k.read, member](const toml::node& n, C& c, const std::string& where) {
      return read(n, c.*member, where);
    };
    key.write = [write = k.write, member](const C& c) { return write(c.*member); };
    if (k.copy) {
      key.copy = [copy = k.copy, member](const C& from, C& to) { copy(from.*member, to.*member); };
    }
    lifted.push_back(std::move(key));
  }
  return lifted;
}

}  // namespace config_keys

// The sections of a schema, in order of first appearance.
template <typename C>
std::vector<std::string> SectionsOf(const ConfigSchema<C>& schema) {
  std::vector<std::string> sections;
  for (const ConfigKey<C>& k : schema) {
    std::string s = k.name.substr(0, k.name.find('.'));
    if (sections.empty() || sections.back() != s) sections.push_back(std::move(s));
  }
  return sections;
}

// "a, b or c"
std::string AlternativesText(const std::vector<std::string>& names);

// How ReadConfig reads: keys read after the rest (because their meaning depends on others),
// and, when given, where to list the keys the text set.
struct ConfigReading {
  std::vector<std::string> read_last;
  std::set<std::string>* keys_set = nullptr;
};

// Reads `text` into `config` (which holds the defaults): every section and key must be in
// the schema, every value must have its key's type and range. Keys are read in schema order.
template <typename C>
Status ReadConfig(const ConfigSchema<C>& schema, std::string_view text, std::string_view source,
                  C& config, const ConfigReading& reading = {}) {
  if (text.size() > (1u << 20))
    return Status::LimitExceeded(std::string(source) + ": larger than the 1 MiB limit for configs");
  if (text.find('\0') != std::string_view::npos) {
    return Status::InvalidInput(std::string(source) +
                                ": holds a NUL byte: not a TOML text (a binary file?)");
  }
  Result<toml::table> parsed = toml_text::Parse(text, source);
  if (!parsed.ok()) return parsed.status();
  const toml::table& root = *parsed;
  const std::vector<std::string> sections = SectionsOf(schema);
  std::map<std::string, const ConfigKey<C>*> by_name;
  for (const ConfigKey<C>& k : schema) by_name[k.name] = &k;
  // Unknown sections and keys are errors: a typo must never fall back to a default.
  for (const auto& [section_key, section_node] : root) {
    const std::string section(section_key.str());
    if (std::find(sections.begin(), sections.end(), section) == sections.end()) {
      return Status::InvalidInput(toml_text::Where(source, section_node, section) +
                                  ": unknown section (expected " + AlternativesText(sections) +
                                  ")");
    }
    const toml::table* table = section_node.as_table();
    if (table == nullptr) {
      return toml_text::TypeError(toml_text::Where(source, section_node, section),
                                  "a [section] table", section_node);
    }
    for (const auto& [key, node] : *table) {
      const std::string name = section + "." + std::string(key.str());
      if (by_name.count(name) != 0) continue;
      std::string expected;
      for (const ConfigKey<C>& k : schema) {
        if (k.name.rfind(section + ".", 0) == 0)
          expected += (expected.empty() ? "" : ", ") + k.name.substr(section.size() + 1);
      }
      return Status::InvalidInput(toml_text::Where(source, node, name) +
                                  ": unknown key (expected one of: " + expected + ")");
    }
  }
  const auto read = [&](const ConfigKey<C>& k) -> Status {
    const toml::node_view<const toml::node> node = root.at_path(k.name);
    if (!node) return Status::Ok();
    if (reading.keys_set != nullptr) reading.keys_set->insert(k.name);
    return k.read(*node.node(), config, toml_text::Where(source, *node.node(), k.name));
  };
  const auto last = [&](const std::string& name) {
    return std::find(reading.read_last.begin(), reading.read_last.end(), name) !=
           reading.read_last.end();
  };
  for (const ConfigKey<C>& k : schema) {
    if (last(k.name)) continue;
    if (Status s = read(k); !s.ok()) return s;
  }
  for (const std::string& name : reading.read_last) {
    if (Status s = read(*by_name.at(name)); !s.ok()) return s;
  }
  return Status::Ok();
}

// Every key the config's value writes, in schema order, a blank line between sections.
template <typename C>
std::string CanonicalText(const ConfigSchema<C>& schema, const C& config) {
  std::string t, section;
  for (const ConfigKey<C>& k : schema) {
    const std::optional<std::string> value = k.write(config);
    if (!value) continue;
    const std::string s = k.name.substr(0, k.name.find('.'));
    if (s != section) {
      t += (t.empty() ? "[" : "\n[") + s + "]\n";
      section = s;
    }
    t += k.name.substr(k.name.find('.') + 1) + " = " + *value + "\n";
  }
  return t;
}

// A key as documentation shows it.
struct ConfigKeyInfo {
  std::string name, type, default_value, range, doc;
};

template <typename C>
std::vector<ConfigKeyInfo> KeyInfos(const ConfigSchema<C>& schema) {
  std::vector<ConfigKeyInfo> keys;
  const C defaults{};
  for (const ConfigKey<C>& k : schema) {
    const std::optional<std::string> value = k.write(defaults);
    std::string shown = value                      ? *value
                        : !k.shown_default.empty() ? k.shown_default
                        : k.type == "boolean"      ? "false"
                                                   : "[]";
    keys.push_back({k.name, k.type, shown, k.range, k.doc});
  }
  return keys;
}

// The keys as a Markdown table: key, type, default, range, meaning.
std::string KeysMarkdown(const std::vector<ConfigKeyInfo>& keys);

}  // namespace forage
