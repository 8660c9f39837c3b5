// A grown organism's neural network: every neuron instance (local neurons replicated per
// block, then the global group), every input resolved to a sensor slot, a neuron instance,
// the constant 1 or nothing, and one effector per joint degree of freedom.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/brain/neuron_eval.h"
#include "engine/genome/genome.h"
#include "engine/genome/growth.h"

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
};

// The paper's knockout analysis: neurons whose output is held at 0, and the food sensors
// (angle and distance to the food) read as 0.
struct Knockout {
  std::vector<uint32_t> neurons;  // neuron instances, as Brain numbers them
  bool food_sensors = false;
};

class Brain {
 public:
  // Sensor slots: per block (contact, angle of DOF 0, angle of DOF 1), then the organism's
  // (signed angle to the food, distance to it).
  static uint32_t ContactSlot(uint32_t block) { return 3 * block; }
  static uint32_t AngleSlot(uint32_t block, uint32_t dof) { return 3 * block + 1 + dof; }
  uint32_t FoodAngleSlot() const { return 3 * block_count_; }
  uint32_t FoodDistanceSlot() const { return 3 * block_count_ + 1; }
  uint32_t sensor_count() const { return 3 * block_count_ + 2; }

  static Brain Build(const Genome& genome, const Phenotype& phenotype);

  // One synchronous update: every neuron reads the outputs of the previous update.
  void Update(const std::vector<double>& sensors, const BrainClock& clock);

  // Effector e (in joint order: block 1's DOFs, block 2's, ...) from the current outputs.
  double Effector(size_t e, const std::vector<double>& sensors) const;
  size_t effector_count() const { return effectors_.size(); }
  // The block and DOF effector e drives.
  uint32_t EffectorBlock(size_t e) const { return effector_block_[e]; }
  uint32_t EffectorDof(size_t e) const { return effector_dof_[e]; }

  // Whether any neuron or effector reads sensor `slot`: a sensor nothing reads need not be
  // measured (a joint angle costs ODE two atan2 calls), and its value cannot matter.
  bool ReadsSensor(uint32_t slot) const { return reads_sensor_[slot]; }

  // docs/protocol.md section 2: some effector is reached from some sensor through the network.
  bool HasSensorToEffectorPath() const;

  size_t neuron_count() const { return neurons_.size(); }
  NeuronType neuron_type(size_t i) const { return neurons_[i].type; }
  // The block a neuron instance lives in, or -1 for a global neuron.
  int32_t neuron_block(size_t i) const { return neuron_block_[i]; }

  void Apply(const Knockout& knockout);
  const std::vector<double>& outputs() const { return outputs_; }

 private:
  double Read(const ResolvedInput& in, const std::vector<double>& sensors) const;

  uint32_t block_count_ = 0;
  std::vector<NeuronInstance> neurons_;
  std::vector<int32_t> neuron_block_;
  std::vector<bool> silenced_;  // knocked out: output held at 0
  bool food_sensors_off_ = false;
  std::vector<NeuronState> states_;
  std::vector<double> outputs_, next_;
  std::vector<double> scratch_;
  std::vector<ResolvedInput> effectors_;
  std::vector<uint32_t> effector_block_, effector_dof_;
  std::vector<bool> reads_sensor_;
};

}  // namespace forage
