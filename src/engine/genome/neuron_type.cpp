#include "engine/genome/neuron_type.h"

#include <array>

namespace forage {
namespace {

constexpr std::array<std::string_view, 0> kNoParams{};
constexpr std::array<std::string_view, 1> kThreshold{"threshold"};
constexpr std::array<std::string_view, 1> kRate{"rate"};
constexpr std::array<std::string_view, 2> kPeriodPhase{"period", "phase"};
constexpr std::array<std::string_view, 1> kValue{"value"};

constexpr int kVariadic = -1;

const std::array<NeuronTypeInfo, kNeuronTypeCount> kTypes = {{
    {NeuronType::kSum, "Sum", 1, kVariadic, kNoParams},
    {NeuronType::kProduct, "Product", 1, kVariadic, kNoParams},
    {NeuronType::kDivide, "Divide", 2, 2, kNoParams},
    {NeuronType::kSumThreshold, "SumThreshold", 1, kVariadic, kThreshold},
    {NeuronType::kGreaterThan, "GreaterThan", 2, 2, kNoParams},
    {NeuronType::kSignOf, "SignOf", 1, 1, kNoParams},
    {NeuronType::kMin, "Min", 2, 2, kNoParams},
    {NeuronType::kMax, "Max", 2, 2, kNoParams},
    {NeuronType::kAbs, "Abs", 1, 1, kNoParams},
    {NeuronType::kIf, "If", 3, 3, kNoParams},
    {NeuronType::kInterpolate, "Interpolate", 3, 3, kNoParams},
    {NeuronType::kSin, "Sin", 1, 1, kNoParams},
    {NeuronType::kCos, "Cos", 1, 1, kNoParams},
    {NeuronType::kAtan, "Atan", 1, 1, kNoParams},
    {NeuronType::kLog, "Log", 1, 1, kNoParams},
    {NeuronType::kExp, "Exp", 1, 1, kNoParams},
    {NeuronType::kSigmoid, "Sigmoid", 1, 1, kNoParams},
    {NeuronType::kIntegrate, "Integrate", 1, 1, kNoParams},
    {NeuronType::kDifferentiate, "Differentiate", 1, 1, kNoParams},
    {NeuronType::kSmooth, "Smooth", 1, 1, kRate},
    {NeuronType::kMemory, "Memory", 2, 2, kNoParams},
    {NeuronType::kWave, "Wave", 1, 1, kPeriodPhase},
    {NeuronType::kSaw, "Saw", 1, 1, kPeriodPhase},
    {NeuronType::kConstant, "Constant", 0, 0, kValue},
}};

}  // namespace

const NeuronTypeInfo& Info(NeuronType type) {
  return kTypes[static_cast<size_t>(type)];
}

std::span<const NeuronTypeInfo> AllNeuronTypes() {
  return kTypes;
}

std::optional<NeuronType> NeuronTypeFromName(std::string_view name) {
  for (const NeuronTypeInfo& info : kTypes) {
    if (info.name == name) return info.type;
  }
  return std::nullopt;
}

}  // namespace forage
