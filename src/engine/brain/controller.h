// A controller turns sensor values into motor commands. It is split as MuJoCo splits a model
// from its data: the ControllerModel is built once per evaluation from the genome and the
// grown body and never changes; each simulation gets its own ControllerState, so simulations
// share nothing that changes and a model can be read from any thread.
//
// Controllers are registered by name (Controllers()); a genome names its own
// (Genome::controller): "sims", the paper's brain of 24 neuron types, or "ctrnn", Beer's
// continuous-time recurrent network. docs/neurons.md has both.
#pragma once

#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "engine/brain/neuron_eval.h"
#include "engine/brain/wiring.h"
#include "engine/plugin/registry.h"
#include "engine/util/status.h"

namespace forage {

class ControllerState {
 public:
  virtual ~ControllerState() = default;
};

class ControllerModel {
 public:
  explicit ControllerModel(Wiring wiring) : wiring_(std::move(wiring)) {}
  virtual ~ControllerModel() = default;

  virtual std::string_view controller() const = 0;
  // The state at the moment the brain is switched on.
  virtual std::unique_ptr<ControllerState> NewState() const = 0;
  // One synchronous update: every neuron reads the state before the update.
  virtual void Update(ControllerState& state, std::span<const double> sensors,
                      const BrainClock& clock) const = 0;
  // Effector e's command from the current state (the caller clamps it to [-1, 1]).
  virtual double Effector(const ControllerState& state, size_t e,
                          std::span<const double> sensors) const = 0;
  // The state as numbers, bit for bit, and back: what a world's epoch keeps of a brain.
  // LoadState fails, naming what, when the numbers do not fit this model's state.
  virtual void SaveState(const ControllerState& state, std::vector<double>& out) const = 0;
  virtual Status LoadState(ControllerState& state, std::span<const double> in) const = 0;

  const Wiring& wiring() const { return wiring_; }
  size_t effector_count() const { return wiring_.effectors.size(); }
  uint32_t EffectorBlock(size_t e) const { return wiring_.effector_block[e]; }
  uint32_t EffectorDof(size_t e) const { return wiring_.effector_dof[e]; }
  size_t neuron_count() const { return wiring_.neurons.size(); }
  NeuronType neuron_type(size_t i) const { return wiring_.neurons[i].type; }
  // The block a neuron instance lives in, or -1 for a global neuron.
  int32_t neuron_block(size_t i) const { return wiring_.neurons[i].block; }
  // Whether anything reads sensor `slot`: a sensor nothing reads need not be measured (a
  // joint angle costs ODE two atan2 calls), and its value cannot matter.
  bool ReadsSensor(uint32_t slot) const { return wiring_.reads_sensor[slot]; }
  bool HasSensorToEffectorPath() const { return wiring_.sensor_to_effector_path; }
  const SensorLayout& sensors() const { return wiring_.sensors; }

 protected:
  // A neuron's or effector's input whose source is not a neuron.
  static double ReadSource(const ResolvedInput& in, std::span<const double> sensors) {
    switch (in.kind) {
      case ResolvedInput::Kind::kConstant:
        return in.weight;
      case ResolvedInput::Kind::kSensor:
        return in.weight * sensors[in.slot];
      default:
        return 0.0;
    }
  }

 private:
  Wiring wiring_;
};

class ControllerFactory {
 public:
  virtual ~ControllerFactory() = default;
  virtual std::unique_ptr<const ControllerModel> Build(Wiring wiring) const = 0;
};

Registry<ControllerFactory>& Controllers();

// The model of `genome`'s controller for its grown body. `food_slots` are the sensor slots a
// food-sensor knockout silences. Fails only when no controller of the genome's name is
// registered.
Result<std::unique_ptr<const ControllerModel>> BuildController(
    const Genome& genome, const Phenotype& phenotype, const SensorLayout& layout,
    const Knockout& knockout = {}, const std::vector<uint32_t>& food_slots = {});

}  // namespace forage
