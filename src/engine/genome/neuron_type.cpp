#include "engine/genome/neuron_type.h"

#include "engine/genome/genome_codec.h"
#include "engine/plugin/registry.h"

#include <algorithm>
#include <array>
#include <deque>
#include <mutex>

namespace forage {
namespace {

constexpr std::array<std::string_view, 0> kNoParams{};
constexpr std::array<std::string_view, 1> kThreshold{"threshold"};
constexpr std::array<std::string_view, 1> kRate{"rate"};
constexpr std::array<std::string_view, 2> kPeriodPhase{"period", "phase"};
constexpr std::array<std::string_view, 1> kValue{"value"};
constexpr std::array<std::string_view, 3> kTauBiasGain{"tau", "bias", "gain"};
constexpr std::array<std::string_view, 2> kBuiltinControllers{kSimsController, kCtrnnController};

// Plugins' controllers and their families: added while plugins load, before any evaluation,
// and read from any thread after.
struct PluginControllers {
  std::mutex mutex;
  std::deque<std::pair<std::string, std::string>> names;  // deque: entries never move
};

PluginControllers& Plugins() {
  static auto* plugins = new PluginControllers();  // never destroyed: plugins may outlive main
  return *plugins;
}

thread_local bool unknown_controllers_allowed = false;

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

std::vector<std::string> ControllerNames() {
  std::vector<std::string> names(kBuiltinControllers.begin(), kBuiltinControllers.end());
  PluginControllers& plugins = Plugins();
  std::lock_guard<std::mutex> lock(plugins.mutex);
  for (const auto& [name, family] : plugins.names) names.push_back(name);
  return names;
}

std::string_view NeuronFamily(std::string_view controller) {
  for (std::string_view known : kBuiltinControllers) {
    if (known == controller) return known;
  }
  PluginControllers& plugins = Plugins();
  std::lock_guard<std::mutex> lock(plugins.mutex);
  for (const auto& [name, family] : plugins.names) {
    if (name == controller) return family;
  }
  return {};
}

bool IsControllerName(std::string_view name) {
  return !NeuronFamily(name).empty();
}

Status CheckControllerName(std::string_view name, std::string_view family) {
  if (!IsComponentName(name) || name.size() > kMaxControllerNameBytes) {
    return Status::InvalidInput("controller name '" + std::string(name) +
                                "' is not 1-32 of a-z, 0-9, '_' and '-', starting with a letter");
  }
  for (std::string_view known : kBuiltinControllers) {
    if (known == name) {
      return Status::InvalidInput("controller '" + std::string(name) + "' is a built-in's name");
    }
  }
  if (std::find(kBuiltinControllers.begin(), kBuiltinControllers.end(), family) ==
      kBuiltinControllers.end()) {
    return Status::InvalidInput("controller '" + std::string(name) +
                                "' builds from the neurons of '" + std::string(family) +
                                "', which is no built-in controller (sims or ctrnn)");
  }
  const std::string_view known_family = NeuronFamily(name);
  if (!known_family.empty() && known_family != family) {
    return Status::InvalidInput("controller '" + std::string(name) + "' was added with the " +
                                std::string(known_family) + " neurons already");
  }
  return Status::Ok();
}

Status AddControllerName(std::string_view name, std::string_view family) {
  if (Status s = CheckControllerName(name, family); !s.ok()) return s;
  PluginControllers& plugins = Plugins();
  std::lock_guard<std::mutex> lock(plugins.mutex);
  for (const auto& [known, known_family] : plugins.names) {
    if (known == name) return Status::Ok();  // CheckControllerName found the same family
  }
  plugins.names.emplace_back(std::string(name), std::string(family));
  return Status::Ok();
}

bool MayNameController(std::string_view name) {
  return IsControllerName(name) || (UnknownControllersAllowed::active() && IsComponentName(name));
}

std::string ExpectedControllers() {
  std::string known;
  for (const std::string& name : ControllerNames()) known += name + ", ";
  return known + "or a loaded plugin's";
}

UnknownControllersAllowed::UnknownControllersAllowed() : before_(unknown_controllers_allowed) {
  unknown_controllers_allowed = true;
}

UnknownControllersAllowed::~UnknownControllersAllowed() {
  unknown_controllers_allowed = before_;
}

bool UnknownControllersAllowed::active() {
  return unknown_controllers_allowed;
}

std::optional<NeuronType> NeuronTypeFromName(std::string_view name) {
  for (const NeuronTypeInfo& info : kTypes) {
    if (info.name == name) return info.type;
  }
  return std::nullopt;
}

}  // namespace forage
