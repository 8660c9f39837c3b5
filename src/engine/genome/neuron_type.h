// The neuron types of docs/protocol.md section 2 (and the CTRNN's one, docs/neurons.md), with how
// many inputs each takes and the names of its evolvable parameters. The formulas themselves belong
// to the brain (docs/neurons.md); the genome only needs the shape of each type.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/util/named_enum.h"
#include "engine/util/status.h"

namespace forage {

// Every neuron type, once: (enumerator, name, fewest inputs, most inputs (kVariadic: bounded
// by the description's input limit), evolvable parameters, controller). Stored in genomes as
// its position in this list: never reorder, add new types at the end.
#define FORAGE_NEURON_TYPES(X)                                                \
  X(kSum, "Sum", 1, kVariadic, kNoParams, kSimsController)                    \
  X(kProduct, "Product", 1, kVariadic, kNoParams, kSimsController)            \
  X(kDivide, "Divide", 2, 2, kNoParams, kSimsController)                      \
  X(kSumThreshold, "SumThreshold", 1, kVariadic, kThreshold, kSimsController) \
  X(kGreaterThan, "GreaterThan", 2, 2, kNoParams, kSimsController)            \
  X(kSignOf, "SignOf", 1, 1, kNoParams, kSimsController)                      \
  X(kMin, "Min", 2, 2, kNoParams, kSimsController)                            \
  X(kMax, "Max", 2, 2, kNoParams, kSimsController)                            \
  X(kAbs, "Abs", 1, 1, kNoParams, kSimsController)                            \
  X(kIf, "If", 3, 3, kNoParams, kSimsController)                              \
  X(kInterpolate, "Interpolate", 3, 3, kNoParams, kSimsController)            \
  X(kSin, "Sin", 1, 1, kNoParams, kSimsController)                            \
  X(kCos, "Cos", 1, 1, kNoParams, kSimsController)                            \
  X(kAtan, "Atan", 1, 1, kNoParams, kSimsController)                          \
  X(kLog, "Log", 1, 1, kNoParams, kSimsController)                            \
  X(kExp, "Exp", 1, 1, kNoParams, kSimsController)                            \
  X(kSigmoid, "Sigmoid", 1, 1, kNoParams, kSimsController)                    \
  X(kIntegrate, "Integrate", 1, 1, kNoParams, kSimsController)                \
  X(kDifferentiate, "Differentiate", 1, 1, kNoParams, kSimsController)        \
  X(kSmooth, "Smooth", 1, 1, kRate, kSimsController)                          \
  X(kMemory, "Memory", 2, 2, kNoParams, kSimsController)                      \
  X(kWave, "Wave", 1, 1, kPeriodPhase, kSimsController)                       \
  X(kSaw, "Saw", 1, 1, kPeriodPhase, kSimsController)                         \
  X(kConstant, "Constant", 0, 0, kValue, kSimsController)                     \
  X(kCtrnn, "Ctrnn", 1, kVariadic, kTauBiasGain, kCtrnnController)
FORAGE_NAMED_ENUM(NeuronType, uint8_t, FORAGE_NEURON_TYPES)

inline constexpr int kNeuronTypeCount = static_cast<int>(EnumCount<NeuronType>());

// The controllers a genome may name (Genome::controller). Each neuron type belongs to exactly
// one: the Sims brain's 24 types to "sims", the leaky integrator of Beer's continuous-time
// recurrent network to "ctrnn". A genome's neurons are all of its controller's types.
inline constexpr std::string_view kSimsController = "sims";
inline constexpr std::string_view kCtrnnController = "ctrnn";
// A plugin's controller builds its network from the neuron types of one built-in controller,
// its family: its genomes carry those types and are checked as that controller's are.
// Every controller a genome may name: the built-ins, then the plugins' in the order they
// were added.
std::vector<std::string> ControllerNames();
bool IsControllerName(std::string_view name);
// The built-in controller whose neuron types `controller`'s genomes carry: itself for a
// built-in, the family a plugin gave; "" for a name no one added.
std::string_view NeuronFamily(std::string_view controller);
// Whether a plugin's controller could be added: refused when the name is not a component name
// of at most 32 characters or is a built-in's, the family is not a built-in controller, or
// the name was added with another family.
Status CheckControllerName(std::string_view name, std::string_view family);
// Adds a plugin's controller (before any genome names it), as CheckControllerName allows.
// Adding the same name with the same family again is a no-op.
Status AddControllerName(std::string_view name, std::string_view family);
// Whether a genome or description may name `controller`: a known one, or, while
// UnknownControllersAllowed is alive, any component name.
bool MayNameController(std::string_view controller);
// What a message says was expected: "sims, ctrnn, or a loaded plugin's".
std::string ExpectedControllers();
// While one is alive on this thread, a controller name no one added is accepted where a
// stored genome or description names it (a reading command needs no plugin); its neurons are
// then not checked against a family.
class UnknownControllersAllowed {
 public:
  UnknownControllersAllowed();
  ~UnknownControllersAllowed();
  UnknownControllersAllowed(const UnknownControllersAllowed&) = delete;
  UnknownControllersAllowed& operator=(const UnknownControllersAllowed&) = delete;
  static bool active();

 private:
  bool before_;
};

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
