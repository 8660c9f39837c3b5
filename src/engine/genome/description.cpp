#include "engine/genome/description.h"

#include <cassert>
#include <cstdio>
#include <cstdlib>

namespace forage {

const FieldSpec& PartSpec::field(std::string_view field_name) const {
  for (const FieldSpec& f : fields) {
    if (f.name == field_name) return f;
  }
  assert(false && "unknown field");
  std::abort();
}

const NeuronTypeSpec* Description::TypeSpec(NeuronType type) const {
  for (const NeuronTypeSpec& spec : neuron_types) {
    if (spec.type == type) return &spec;
  }
  return nullptr;
}

const Description& DefaultDescription() {
  static const Description description = [] {
    Result<Description> parsed = ParseDescription(default_description_text(), "<built-in>");
    if (!parsed.ok()) {
      // The built-in text is checked by a unit test; reaching this is a build defect.
      std::fprintf(stderr, "forage: built-in description is invalid: %s\n",
                   parsed.status().message().c_str());
      std::abort();
    }
    return std::move(parsed).value();
  }();
  return description;
}

}  // namespace forage
