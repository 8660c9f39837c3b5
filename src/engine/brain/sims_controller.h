// The paper's brain (Sims 1994): 24 neuron types (docs/neurons.md), each instance reading
// the previous update's outputs, its sensors and constants through weighted inputs.
#pragma once

#include <vector>

#include "engine/brain/controller.h"

namespace forage {

class SimsState : public ControllerState {
 public:
  std::vector<NeuronState> neurons;
  std::vector<double> outputs, next;
  std::vector<double> scratch;  // one neuron's weighted inputs
};

class SimsModel : public ControllerModel {
 public:
  explicit SimsModel(Wiring wiring) : ControllerModel(std::move(wiring)) {}

  std::string_view controller() const override { return kSimsController; }
  std::unique_ptr<ControllerState> NewState() const override;
  void Update(ControllerState& state, std::span<const double> sensors,
              const BrainClock& clock) const override;
  double Effector(const ControllerState& state, size_t e,
                  std::span<const double> sensors) const override;
  void SaveState(const ControllerState& state, std::vector<double>& out) const override;
  Status LoadState(ControllerState& state, std::span<const double> in) const override;

 private:
  static double Read(const ResolvedInput& in, std::span<const double> sensors,
                     const std::vector<double>& outputs) {
    return in.kind == ResolvedInput::Kind::kNeuron ? in.weight * outputs[in.slot]
                                                   : ReadSource(in, sensors);
  }
};

}  // namespace forage
