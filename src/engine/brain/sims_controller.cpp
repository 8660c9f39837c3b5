#include "engine/brain/sims_controller.h"

#include <bit>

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

// Per neuron: its output, held value, inputs seen, history length and history.
void SimsModel::SaveState(const ControllerState& base, std::vector<double>& out) const {
  const auto& state = static_cast<const SimsState&>(base);
  for (size_t i = 0; i < state.neurons.size(); ++i) {
    const NeuronState& n = state.neurons[i];
    out.push_back(state.outputs[i]);
    out.push_back(n.value);
    out.push_back(std::bit_cast<double>(n.seen));
    out.push_back(static_cast<double>(n.history.size()));
    out.insert(out.end(), n.history.begin(), n.history.end());
  }
}

Status SimsModel::LoadState(ControllerState& base, std::span<const double> in) const {
  auto& state = static_cast<SimsState&>(base);
  size_t at = 0;
  for (size_t i = 0; i < state.neurons.size(); ++i) {
    if (in.size() - at < 4)
      return Status::InvalidInput("the brain state ends within neuron " + std::to_string(i));
    NeuronState& n = state.neurons[i];
    state.outputs[i] = in[at];
    n.value = in[at + 1];
    n.seen = std::bit_cast<uint64_t>(in[at + 2]);
    const double count = in[at + 3];
    at += 4;
    if (!(count >= 0 && count <= static_cast<double>(in.size() - at)))
      return Status::InvalidInput("neuron " + std::to_string(i) +
                                  "'s history does not fit the brain state");
    n.history.assign(in.begin() + static_cast<std::ptrdiff_t>(at),
                     in.begin() + static_cast<std::ptrdiff_t>(at + static_cast<size_t>(count)));
    at += static_cast<size_t>(count);
  }
  if (at != in.size())
    return Status::InvalidInput("the brain state has " + std::to_string(in.size() - at) +
                                " numbers more than its neurons");
  return Status::Ok();
}

}  // namespace forage
