// The neuron types of docs/protocol.md section 2 (and the CTRNN's one, docs/neurons.md), with how
// many inputs each takes and the names of its evolvable parameters. The formulas themselves belong
// to the brain (docs/neurons.md); the genome only needs the shape of each type.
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
  kCtrnn,
};

inline constexpr int kNeuronTypeCount = 25;

// The controllers a genome may name (Genome::controller). Each neuron type belongs to exactly
// one: the Sims brain's 24 types to "sims", the leaky integrator of Beer's continuous-time
// recurrent network to "ctrnn". A genome's neurons are all of its controller's types.
inline constexpr std::string_view kSimsController = "sims";
inline constexpr std::string_view kCtrnnController = "ctrnn";
std::span<const std::string_view> ControllerNames();
bool IsControllerName(std::string_view name);

struct NeuronTypeInfo {
  NeuronType type;
  std::string_view name;
  int min_inputs;
  // -1: variadic, bounded by the description's input limit.
  int max_inputs;
  std::span<const std::string_view> params;
  std::string_view controller;  // the controller whose networks this type builds
};

const NeuronTypeInfo& Info(NeuronType type);
std::span<const NeuronTypeInfo> AllNeuronTypes();
std::optional<NeuronType> NeuronTypeFromName(std::string_view name);
inline bool IsValidNeuronType(uint8_t raw) {
  return raw < kNeuronTypeCount;
}

}  // namespace forage
