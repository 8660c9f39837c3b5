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

#define FORAGE_NEURON_TYPE_INFO(id, text, min_inputs, max_inputs, params, controller) \
  NeuronTypeInfo{NeuronType::id, text, min_inputs, max_inputs, params, controller},
const std::array<NeuronTypeInfo, kNeuronTypeCount> kTypes = {
    {FORAGE_NEURON_TYPES(FORAGE_NEURON_TYPE_INFO)}};
#undef FORAGE_NEURON_TYPE_INFO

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
