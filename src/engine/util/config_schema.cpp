#include "engine/util/config_schema.h"

namespace forage {

std::string AlternativesText(const std::vector<std::string>& names) {
  std::string text;
  for (size_t i = 0; i < names.size(); ++i)
    text += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  return text;
}

std::string KeysMarkdown(const std::vector<ConfigKeyInfo>& keys) {
  std::string t = "| key | type | default | range | meaning |\n|---|---|---|---|---|\n";
  const auto cell = [](const std::string& text) {
    std::string out;
    for (char ch : text) out += ch == '|' ? std::string("\\|") : std::string(1, ch);
    return out;
  };
  for (const ConfigKeyInfo& k : keys) {
    t += "| `" + k.name + "` | " + cell(k.type) + " | `" + cell(k.default_value) + "` | " +
         cell(k.range) + " | " + cell(k.doc) + " |\n";
  }
  return t;
}

}  // namespace forage
