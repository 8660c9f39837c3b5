#include "engine/brain/sims_controller.h"

namespace forage {

std::unique_ptr<ControllerState> SimsModel::NewState() const {
  auto state = std::make_unique<SimsState>();
  state->neurons.assign(neuron_count(), NeuronState{});
  state->outputs.assign(neuron_count(), 0.0);
  state->next.assign(neuron_count(), 0.0);
  return state;
}

void SimsModel::Update(ControllerState& base, std::span<const double> sensors,
                       const BrainClock& clock) const {
  auto& state = static_cast<SimsState&>(base);
  const Wiring& w = wiring();
  for (size_t i = 0; i < w.neurons.size(); ++i) {
    const NeuronInstance& n = w.neurons[i];
    state.scratch.clear();
    for (const ResolvedInput& in : n.inputs)
      state.scratch.push_back(Sanitize(Read(in, sensors, state.outputs)));
    state.next[i] = EvaluateNeuron(n.type, n.params, state.scratch, state.neurons[i], clock);
    if (w.silenced[i]) state.next[i] = 0.0;
  }
  state.outputs.swap(state.next);
}

double SimsModel::Effector(const ControllerState& base, size_t e,
                           std::span<const double> sensors) const {
  const auto& state = static_cast<const SimsState&>(base);
  return Sanitize(Read(wiring().effectors[e], sensors, state.outputs));
}

}  // namespace forage
