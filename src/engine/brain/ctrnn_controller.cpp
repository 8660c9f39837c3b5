#include "engine/brain/ctrnn_controller.h"

#include "engine/brain/ctrnn_math.h"

namespace forage {

CtrnnModel::CtrnnModel(Wiring wiring) : ControllerModel(std::move(wiring)) {
  // Flat arrays: the update walks memory in order instead of chasing one vector per neuron.
  for (const NeuronInstance& n : this->wiring().neurons) {
    tau_.push_back(n.params[0]);
    bias_.push_back(n.params[1]);
    gain_.push_back(n.params[2]);
    first_input_.push_back(static_cast<uint32_t>(inputs_.size()));
    inputs_.insert(inputs_.end(), n.inputs.begin(), n.inputs.end());
  }
  first_input_.push_back(static_cast<uint32_t>(inputs_.size()));
}

void CtrnnModel::RefreshOutputs(CtrnnState& state) const {
  const std::vector<bool>& silenced = wiring().silenced;
  for (size_t i = 0; i < state.y.size(); ++i) {
    state.outputs[i] = silenced[i] ? 0.0 : ctrnn::Output(state.y[i], bias_[i], gain_[i]);
  }
}

std::unique_ptr<ControllerState> CtrnnModel::NewState() const {
  auto state = std::make_unique<CtrnnState>();
  state->y.assign(neuron_count(), 0.0);
  state->outputs.assign(neuron_count(), 0.0);
  state->next.assign(neuron_count(), 0.0);
  RefreshOutputs(*state);
  return state;
}

void CtrnnModel::Update(ControllerState& base, std::span<const double> sensors,
                        const BrainClock& clock) const {
  auto& state = static_cast<CtrnnState&>(base);
  for (size_t i = 0; i < state.y.size(); ++i) {
    double input = 0.0;
    for (uint32_t k = first_input_[i]; k < first_input_[i + 1]; ++k) {
      const ResolvedInput& in = inputs_[k];
      input += Sanitize(in.kind == ResolvedInput::Kind::kNeuron ? in.weight * state.outputs[in.slot]
                                                                : ReadSource(in, sensors));
    }
    state.next[i] = Sanitize(ctrnn::EulerStep(state.y[i], tau_[i], Sanitize(input), clock.dt));
  }
  state.y.swap(state.next);
  RefreshOutputs(state);
}

double CtrnnModel::Effector(const ControllerState& base, size_t e,
                            std::span<const double> sensors) const {
  const auto& state = static_cast<const CtrnnState&>(base);
  const ResolvedInput& in = wiring().effectors[e];
  if (in.kind != ResolvedInput::Kind::kNeuron) return Sanitize(ReadSource(in, sensors));
  if (wiring().silenced[in.slot]) return 0.0;
  return Sanitize(in.weight * (2.0 * state.outputs[in.slot] - 1.0));
}

void CtrnnModel::SaveState(const ControllerState& base, std::vector<double>& out) const {
  const auto& state = static_cast<const CtrnnState&>(base);
  out.insert(out.end(), state.y.begin(), state.y.end());
}

// The outputs are a function of y, recomputed as Update computes them.
Status CtrnnModel::LoadState(ControllerState& base, std::span<const double> in) const {
  auto& state = static_cast<CtrnnState&>(base);
  if (in.size() != state.y.size()) {
    return Status::InvalidInput("the brain state has " + std::to_string(in.size()) +
                                " numbers for " + std::to_string(state.y.size()) + " neurons");
  }
  state.y.assign(in.begin(), in.end());
  RefreshOutputs(state);
  return Status::Ok();
}

}  // namespace forage
