#include "engine/genome/neuron_type.h"

#include <array>

namespace forage {
namespace {

constexpr std::array<std::string_view, 0> kNoParams{};
constexpr std::array<std::string_view, 1> kThreshold{"threshold"};
constexpr std::array<std::string_view, 1> kRate{"rate"};
constexpr std::array<std::string_view, 2> kPeriodPhase{"period", "phase"};
constexpr std::array<std::string_view, 1> kValue{"value"};
constexpr std::array<std::string_view, 3> kTauBiasGain{"tau", "bias", "gain"};
constexpr std::array<std::string_view, 2> kControllers{kSimsController, kCtrnnController};

constexpr int kVariadic = -1;

const std::array<NeuronTypeInfo, kNeuronTypeCount> kTypes = {{
    {NeuronType::kSum, "Sum", 1, kVariadic, kNoParams, kSimsController},
    {NeuronType::kProduct, "Product", 1, kVariadic, kNoParams, kSimsController},
    {NeuronType::kDivide, "Divide", 2, 2, kNoParams, kSimsController},
    {NeuronType::kSumThreshold, "SumThreshold", 1, kVariadic, kThreshold, kSimsController},
    {NeuronType::kGreaterThan, "GreaterThan", 2, 2, kNoParams, kSimsController},
    {NeuronType::kSignOf, "SignOf", 1, 1, kNoParams, kSimsController},
    {NeuronType::kMin, "Min", 2, 2, kNoParams, kSimsController},
    {NeuronType::kMax, "Max", 2, 2, kNoParams, kSimsController},
    {NeuronType::kAbs, "Abs", 1, 1, kNoParams, kSimsController},
    {NeuronType::kIf, "If", 3, 3, kNoParams, kSimsController},
    {NeuronType::kInterpolate, "Interpolate", 3, 3, kNoParams, kSimsController},
    {NeuronType::kSin, "Sin", 1, 1, kNoParams, kSimsController},
    {NeuronType::kCos, "Cos", 1, 1, kNoParams, kSimsController},
    {NeuronType::kAtan, "Atan", 1, 1, kNoParams, kSimsController},
    {NeuronType::kLog, "Log", 1, 1, kNoParams, kSimsController},
    {NeuronType::kExp, "Exp", 1, 1, kNoParams, kSimsController},
    {NeuronType::kSigmoid, "Sigmoid", 1, 1, kNoParams, kSimsController},
    {NeuronType::kIntegrate, "Integrate", 1, 1, kNoParams, kSimsController},
    {NeuronType::kDifferentiate, "Differentiate", 1, 1, kNoParams, kSimsController},
    {NeuronType::kSmooth, "Smooth", 1, 1, kRate, kSimsController},
    {NeuronType::kMemory, "Memory", 2, 2, kNoParams, kSimsController},
    {NeuronType::kWave, "Wave", 1, 1, kPeriodPhase, kSimsController},
    {NeuronType::kSaw, "Saw", 1, 1, kPeriodPhase, kSimsController},
    {NeuronType::kConstant, "Constant", 0, 0, kValue, kSimsController},
    {NeuronType::kCtrnn, "Ctrnn", 1, kVariadic, kTauBiasGain, kCtrnnController},
}};

}  // namespace

const NeuronTypeInfo& Info(NeuronType type) {
  return kTypes[static_cast<size_t>(type)];
}

std::span<const NeuronTypeInfo> AllNeuronTypes() {
  return kTypes;
}

std::span<const std::string_view> ControllerNames() {
  return kControllers;
}

bool IsControllerName(std::string_view name) {
  for (std::string_view known : kControllers) {
    if (known == name) return true;
  }
  return false;
}

std::optional<NeuronType> NeuronTypeFromName(std::string_view name) {
  for (const NeuronTypeInfo& info : kTypes) {
    if (info.name == name) return info.type;
  }
  return std::nullopt;
}

}  // namespace forage
