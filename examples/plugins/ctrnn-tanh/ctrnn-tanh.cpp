// An example plugin: the controller `ctrnn-tanh`, Beer's continuous-time recurrent network
// (the built-in `ctrnn`) with a neuron's output tanh(gain (y + bias)) in (-1, 1) instead of the
// logistic sigma in (0, 1). Neurons then excite and inhibit through one output, as the motor
// neurons' centred 2 sigma - 1 already does; whether that helps a forager evolve is a question
// an experiment can ask, against `ctrnn` as its control. It builds from the ctrnn's neurons, so
// a description says `controller ctrnn-tanh` and declares `neuron Ctrnn` as the ctrnn
// description does. Build it with forage (part of the default build) or against the installed
// headers (docs/plugins.md).
#include <forage/plugin.h>

#include <algorithm>

#include "engine/brain/ctrnn_math.h"
#include "engine/math/det_math.h"

namespace {

// tanh(x) = 1 - 2 / (e^(2x) + 1), through forage's correctly rounded exp, so that it gives the
// same bits on every CPU (libm's tanh may not).
double Tanh(double x) {
  return 1.0 - 2.0 / (forage::det::Exp(2.0 * x) + 1.0);
}

class TanhState : public forage::ControllerState {
 public:
  std::vector<double> y, outputs, next;
};

class TanhModel : public forage::ControllerModel {
 public:
  explicit TanhModel(forage::Wiring wiring) : ControllerModel(std::move(wiring)) {}

  std::string_view controller() const override { return "ctrnn-tanh"; }

  std::unique_ptr<forage::ControllerState> NewState() const override {
    auto state = std::make_unique<TanhState>();
    state->y.assign(neuron_count(), 0.0);
    state->outputs.assign(neuron_count(), 0.0);
    state->next.assign(neuron_count(), 0.0);
    Refresh(*state);
    return state;
  }

  // A synchronous Euler step of every neuron from the outputs before it, as the ctrnn does.
  void Update(forage::ControllerState& base, std::span<const double> sensors,
              const forage::BrainClock& clock) const override {
    auto& state = static_cast<TanhState&>(base);
    const std::vector<forage::NeuronInstance>& neurons = wiring().neurons;
    for (size_t i = 0; i < neurons.size(); ++i) {
      double input = 0.0;
      for (const forage::ResolvedInput& in : neurons[i].inputs) {
        input += forage::Sanitize(in.kind == forage::ResolvedInput::Kind::kNeuron
                                      ? in.weight * state.outputs[in.slot]
                                      : ReadSource(in, sensors));
      }
      state.next[i] = forage::Sanitize(forage::ctrnn::EulerStep(state.y[i], neurons[i].params[0],
                                                                forage::Sanitize(input), clock.dt));
    }
    state.y.swap(state.next);
    Refresh(state);
  }

  // An effector reads a neuron's output as it is: already centred on 0.
  double Effector(const forage::ControllerState& base, size_t e,
                  std::span<const double> sensors) const override {
    const auto& state = static_cast<const TanhState&>(base);
    const forage::ResolvedInput& in = wiring().effectors[e];
    if (in.kind != forage::ResolvedInput::Kind::kNeuron)
      return forage::Sanitize(ReadSource(in, sensors));
    if (wiring().silenced[in.slot]) return 0.0;
    return forage::Sanitize(in.weight * state.outputs[in.slot]);
  }

  void SaveState(const forage::ControllerState& base, std::vector<double>& out) const override {
    const auto& state = static_cast<const TanhState&>(base);
    out.insert(out.end(), state.y.begin(), state.y.end());
  }

  forage::Status LoadState(forage::ControllerState& base,
                           std::span<const double> in) const override {
    auto& state = static_cast<TanhState&>(base);
    if (in.size() != state.y.size()) {
      return forage::Status::InvalidInput("the brain state has " + std::to_string(in.size()) +
                                          " numbers for " + std::to_string(state.y.size()) +
                                          " neurons");
    }
    state.y.assign(in.begin(), in.end());
    Refresh(state);
    return forage::Status::Ok();
  }

 private:
  // Each neuron's output from its state; 0 for a knocked-out neuron. A Ctrnn neuron's
  // parameters are tau, bias and gain.
  void Refresh(TanhState& state) const {
    const std::vector<forage::NeuronInstance>& neurons = wiring().neurons;
    for (size_t i = 0; i < neurons.size(); ++i) {
      state.outputs[i] = wiring().silenced[i]
                             ? 0.0
                             : Tanh(neurons[i].params[2] * (state.y[i] + neurons[i].params[1]));
    }
  }
};

class TanhFactory : public forage::ControllerFactory {
 public:
  std::unique_ptr<const forage::ControllerModel> Build(forage::Wiring wiring) const override {
    return std::make_unique<TanhModel>(std::move(wiring));
  }
};

}  // namespace

FORAGE_PLUGIN_ABI_DEFINITION

extern "C" const char* forage_plugin_name(void) {
  return "ctrnn-tanh";
}
extern "C" const char* forage_plugin_version(void) {
  return "1.0";
}

extern "C" void forage_plugin_register(forage::PluginRegistrar* registrar) {
  registrar->AddController("ctrnn-tanh",
                           "continuous-time recurrent network with tanh outputs in (-1, 1)",
                           "ctrnn", std::make_shared<TanhFactory>());
}
