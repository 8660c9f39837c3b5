// A continuous-time recurrent neural network (Beer 1995) on the same body, sensors and
// effectors as the Sims brain. Every neuron is a leaky integrator with its own time constant,
// bias and gain (ctrnn_math.h), connected sparsely through the genome's weighted inputs
// (neurons, sensors, the constant 1), and integrated by forward Euler at the brain's dt.
//
// Neurons read each other's logistic outputs o in (0, 1), as in Beer's model. An effector
// reads a neuron as 2o - 1, centred on 0, so that one motor neuron can drive its joint both
// ways; effectors read sensors and constants as the Sims brain's do.
#pragma once

#include <vector>

#include "engine/brain/controller.h"

namespace forage {

class CtrnnState : public ControllerState {
 public:
  std::vector<double> y;        // each neuron's state
  std::vector<double> outputs;  // sigma(gain (y + bias)); 0 for a knocked-out neuron
  std::vector<double> next;
};

class CtrnnModel : public ControllerModel {
 public:
  explicit CtrnnModel(Wiring wiring);

  std::string_view controller() const override { return kCtrnnController; }
  std::unique_ptr<ControllerState> NewState() const override;
  void Update(ControllerState& state, std::span<const double> sensors,
              const BrainClock& clock) const override;
  double Effector(const ControllerState& state, size_t e,
                  std::span<const double> sensors) const override;
  void SaveState(const ControllerState& state, std::vector<double>& out) const override;
  Status LoadState(ControllerState& state, std::span<const double> in) const override;

 private:
  void RefreshOutputs(CtrnnState& state) const;

  // Per neuron, contiguous: its parameters and the range of its inputs in `inputs_`.
  std::vector<double> tau_, bias_, gain_;
  std::vector<uint32_t> first_input_;  // neuron i's inputs: [first_input_[i], first_input_[i+1])
  std::vector<ResolvedInput> inputs_;
};

}  // namespace forage
