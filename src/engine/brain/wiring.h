// A grown organism's network, resolved: every neuron instance (local neurons replicated per
// block, then the global group) with each input turned into a sensor slot, a neuron
// instance, the constant 1 or nothing, and one effector per joint degree of freedom. The
// wiring is what any controller starts from; what a neuron computes is the controller's.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "engine/brain/sensor_layout.h"
#include "engine/genome/genome.h"
#include "engine/genome/growth.h"
#include "engine/util/named_enum.h"

namespace forage {

struct ResolvedInput {
  enum class Kind : uint8_t { kNothing, kConstant, kSensor, kNeuron };
  Kind kind = Kind::kNothing;
  uint32_t slot = 0;  // sensor slot or neuron instance
  double weight = 0.0;
};

struct NeuronInstance {
  NeuronType type = NeuronType::kSum;
  std::vector<double> params;
  std::vector<ResolvedInput> inputs;
  int32_t block = -1;  // the block it lives in, or -1 for a global neuron
};

// How ablated food sensors (the sensor set's food slots: angle and distance to the food) read
// (docs/foraging.md, "Ablating the food sensors").
// zero: 0, "food right here, straight ahead" to the angle and distance sensors; frozen: each
// holds the value it read when the brain took control; decoy: they track a decoy food, as far
// away as the real one in a random direction.
#define FORAGE_FOOD_ABLATIONS(X) X(kZero, "zero") X(kFrozen, "frozen") X(kDecoy, "decoy")
FORAGE_NAMED_ENUM(FoodAblation, uint8_t, FORAGE_FOOD_ABLATIONS)
// What knockout, assay and eval's food-blind control use unless told otherwise: decoy sensors
// keep the statistics of their readings and lose only where the food is (docs/decisions.md).
inline constexpr FoodAblation kDefaultFoodAblation = FoodAblation::kDecoy;
inline std::string_view Name(FoodAblation ablation) {
  return EnumName(ablation);
}
// "zero", "frozen" or "decoy"; nullopt otherwise.
inline std::optional<FoodAblation> ParseFoodAblation(std::string_view name) {
  return EnumFromName<FoodAblation>(name);
}

// The paper's knockout analysis: neurons whose output is held at 0, and the food sensors
// ablated. The wiring itself carries only the zero ablation (its inputs read nothing); frozen and
// decoy sensors are the simulation's to feed.
struct Knockout {
  std::vector<uint32_t> neurons;  // neuron instances, as Wiring numbers them
  bool food_sensors = false;
  FoodAblation food_ablation = FoodAblation::kZero;
};

struct Wiring {
  SensorLayout sensors;
  std::vector<NeuronInstance> neurons;
  std::vector<ResolvedInput> effectors;  // in joint order: block 1's DOFs, block 2's, ...
  std::vector<uint32_t> effector_block, effector_dof;
  std::vector<bool> silenced;      // knocked out: output held at 0
  std::vector<bool> reads_sensor;  // per slot: some neuron or effector reads it

  // `food_slots` are the slots a food-sensor knockout silences.
  static Wiring Build(const Genome& genome, const Phenotype& phenotype, const SensorLayout& layout,
                      const Knockout& knockout, const std::vector<uint32_t>& food_slots);

  // docs/protocol.md section 2: some effector is reached from some sensor through the intact
  // network (measured before any knockout: knocking a neuron out never invalidates an organism).
  bool sensor_to_effector_path = false;

 private:
  bool FindSensorToEffectorPath() const;
};

}  // namespace forage
