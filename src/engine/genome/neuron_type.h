// The neuron types of docs/protocol.md section 2, with how many inputs each takes and the names of
// its evolvable parameters. The formulas themselves belong to the brain (docs/neurons.md);
// the genome only needs the shape of each type.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace forage {

// Stored in genomes: never renumber, add new types at the end.
enum class NeuronType : uint8_t {
  kSum = 0,
  kProduct,
  kDivide,
  kSumThreshold,
  kGreaterThan,
  kSignOf,
  kMin,
  kMax,
  kAbs,
  kIf,
  kInterpolate,
  kSin,
  kCos,
  kAtan,
  kLog,
  kExp,
  kSigmoid,
  kIntegrate,
  kDifferentiate,
  kSmooth,
  kMemory,
  kWave,
  kSaw,
  kConstant,
};

inline constexpr int kNeuronTypeCount = 24;

struct NeuronTypeInfo {
  NeuronType type;
  std::string_view name;
  int min_inputs;
  // -1: variadic, bounded by the description's input limit.
  int max_inputs;
  std::span<const std::string_view> params;
};

const NeuronTypeInfo& Info(NeuronType type);
std::span<const NeuronTypeInfo> AllNeuronTypes();
std::optional<NeuronType> NeuronTypeFromName(std::string_view name);
inline bool IsValidNeuronType(uint8_t raw) {
  return raw < kNeuronTypeCount;
}

}  // namespace forage
