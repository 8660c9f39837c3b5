// A genome description: the structure of a genome, its value ranges, initial distributions
// and mutation rules, as read from a description file (docs/genome-language.md). The parts
// and fields are fixed by the engine (it must know what a block size is to build a body);
// everything about their values is the description's to say.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/genome/neuron_type.h"
#include "engine/util/named_enum.h"
#include "engine/util/status.h"

namespace forage {

// The language version this build reads; a newer file is refused.
inline constexpr int kDescriptionLanguageVersion = 1;

enum class FieldKind : uint8_t { kReal, kInt, kChoice };
enum class InitKind : uint8_t { kUniform, kNormal, kValue };
#define FORAGE_MUTATE_KINDS(X) \
  X(kResample, "resample") X(kGauss, "gauss") X(kStep, "step") X(kFixed, "fixed")
FORAGE_NAMED_ENUM(MutateKind, uint8_t, FORAGE_MUTATE_KINDS)

inline std::string_view Name(MutateKind kind) {
  return EnumName(kind);
}

struct FieldSpec {
  std::string name;
  FieldKind kind = FieldKind::kReal;
  double lo = 0, hi = 0;  // real and int fields: the inclusive range
  InitKind init = InitKind::kUniform;
  double init_a = 0, init_b = 0;  // normal: mean, sd; value: the value
  MutateKind mutate = MutateKind::kResample;
  double mutate_arg = 0;             // gauss: sd; step: the largest step
  std::vector<std::string> options;  // choice fields: option names, in engine order
  std::vector<double> weights;       // choice fields: initial weight of each option
  std::optional<double> rate;        // per-site mutation rate, overriding the part's
  int line = 0;                      // where it was declared (0: not declared)

  // What the engine accepts for this field whatever the description says.
  double bound_lo = -1e300, bound_hi = 1e300;
  bool positive = false;  // the range must lie above 0
};

struct PartSpec {
  std::string name;
  uint32_t count_lo = 0, count_hi = 0;  // initial count of elements in one container
  uint32_t limit = 0;                   // most elements one container may hold
  double add_rate = 0;            // chance, per container and mutation pass, to add one element
  double remove_rate = 0;         // chance, per element and mutation pass, to remove it
  std::optional<double> rate;     // per-site rate for this part's fields
  std::vector<FieldSpec> fields;  // in engine order
  int line = 0;

  const FieldSpec& field(std::string_view field_name) const;
};

struct NeuronTypeSpec {
  NeuronType type = NeuronType::kSum;
  double weight = 0;              // initial and retyping weight
  std::vector<FieldSpec> params;  // in Info(type).params order
};

struct Description {
  std::string name;
  std::string source;                       // file name, or "<built-in>"
  std::string controller{kSimsController};  // the brain its genomes build ('controller' line)
  double rate = 0.01;  // per-site mutation rate unless a part or field says otherwise
  uint32_t block_cap = 32;
  PartSpec node, connection, neuron, global, input, effector;
  std::vector<NeuronTypeSpec> neuron_types;  // declared types only, in engine order

  // The spec of a declared type, or nullptr when the description leaves it out.
  const NeuronTypeSpec* TypeSpec(NeuronType type) const;
  double SiteRate(const PartSpec& part, const FieldSpec& field) const {
    return field.rate ? *field.rate : part.rate ? *part.rate : rate;
  }
  double PartRate(const PartSpec& part) const { return part.rate ? *part.rate : rate; }
};

// Parses description text. `source_name` names the text in every message
// ("walker.desc:12:7: expected ...").
Result<Description> ParseDescription(std::string_view text, std::string_view source_name);

// The Sims walker description that ships with forage (descriptions/sims-walker.desc,
// compiled in).
std::string_view default_description_text();
const Description& DefaultDescription();

}  // namespace forage
