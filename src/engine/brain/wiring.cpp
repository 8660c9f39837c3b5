#include "engine/brain/wiring.h"

#include <algorithm>

namespace forage {
namespace {

struct Layout {
  std::vector<uint32_t> first_neuron;  // per block: index of its first neuron instance
  uint32_t first_global = 0;
};

ResolvedInput Resolve(const Input& in, int32_t block, const Genome& genome,
                      const Phenotype& phenotype, const SensorLayout& sensors,
                      const Layout& layout) {
  ResolvedInput r;
  r.weight = in.weight;
  if (in.kind == SourceKind::kConstant) {
    r.kind = ResolvedInput::Kind::kConstant;
    return r;
  }
  if (in.scope == Scope::kGlobal) {
    if (in.kind == SourceKind::kSensor) {
      if (in.index < sensors.global_count) {
        r.kind = ResolvedInput::Kind::kSensor;
        r.slot = sensors.Global(in.index);
      }
    } else if (in.index < genome.global_neurons.size()) {
      r.kind = ResolvedInput::Kind::kNeuron;
      r.slot = layout.first_global + in.index;
    }
    return r;
  }
  int32_t target = block;
  if (in.scope == Scope::kParent) target = phenotype.blocks[block].parent;
  if (in.scope == Scope::kChild) {
    const auto& children = phenotype.blocks[block].children;
    target = in.branch < children.size() ? children[in.branch] : -1;
  }
  if (target < 0) return r;  // no such block in this body: reads 0
  if (in.kind == SourceKind::kSensor) {
    if (in.index < sensors.local_count) {
      r.kind = ResolvedInput::Kind::kSensor;
      r.slot = sensors.Local(static_cast<uint32_t>(target), in.index);
    }
    return r;
  }
  const BlockNode& node = genome.nodes[phenotype.blocks[target].node];
  if (in.index < node.neurons.size()) {
    r.kind = ResolvedInput::Kind::kNeuron;
    r.slot = layout.first_neuron[target] + in.index;
  }
  return r;
}

}  // namespace

Wiring Wiring::Build(const Genome& genome, const Phenotype& phenotype, const SensorLayout& layout,
                     const Knockout& knockout, const std::vector<uint32_t>& food_slots) {
  Wiring w;
  w.sensors = layout;
  w.sensors.blocks = static_cast<uint32_t>(phenotype.blocks.size());
  Layout at;
  uint32_t count = 0;
  for (const GrownBlock& block : phenotype.blocks) {
    at.first_neuron.push_back(count);
    count += static_cast<uint32_t>(genome.nodes[block.node].neurons.size());
  }
  at.first_global = count;
  const auto instantiate = [&](const Neuron& n, int32_t block, int32_t home) {
    NeuronInstance instance;
    instance.type = n.type;
    instance.params = n.params;
    instance.block = home;
    for (const Input& in : n.inputs)
      instance.inputs.push_back(Resolve(in, block, genome, phenotype, w.sensors, at));
    w.neurons.push_back(std::move(instance));
  };
  for (size_t b = 0; b < phenotype.blocks.size(); ++b) {
    for (const Neuron& n : genome.nodes[phenotype.blocks[b].node].neurons)
      instantiate(n, static_cast<int32_t>(b), static_cast<int32_t>(b));
  }
  for (const Neuron& n : genome.global_neurons) instantiate(n, 0, -1);
  for (size_t b = 1; b < phenotype.blocks.size(); ++b) {
    const GrownBlock& block = phenotype.blocks[b];
    const BlockNode& node = genome.nodes[block.node];
    for (uint32_t dof = 0; dof < DofCount(block.joint); ++dof) {
      w.effectors.push_back(
          Resolve(node.effectors[dof], static_cast<int32_t>(b), genome, phenotype, w.sensors, at));
      w.effector_block.push_back(static_cast<uint32_t>(b));
      w.effector_dof.push_back(dof);
    }
  }

  w.sensor_to_effector_path = w.FindSensorToEffectorPath();
  w.silenced.assign(w.neurons.size(), false);
  for (uint32_t i : knockout.neurons) {
    if (i < w.silenced.size()) w.silenced[i] = true;
  }
  // A knocked-out food sensor reads exactly 0, whatever its weight: the input reads nothing.
  if (knockout.food_sensors && knockout.food_ablation == FoodAblation::kZero) {
    const auto blind = [&](ResolvedInput& in) {
      if (in.kind == ResolvedInput::Kind::kSensor &&
          std::find(food_slots.begin(), food_slots.end(), in.slot) != food_slots.end()) {
        in.kind = ResolvedInput::Kind::kNothing;
      }
    };
    for (NeuronInstance& n : w.neurons) std::for_each(n.inputs.begin(), n.inputs.end(), blind);
    std::for_each(w.effectors.begin(), w.effectors.end(), blind);
  }
  w.reads_sensor.assign(w.sensors.size(), false);
  const auto note = [&](const ResolvedInput& in) {
    if (in.kind == ResolvedInput::Kind::kSensor) w.reads_sensor[in.slot] = true;
  };
  for (const NeuronInstance& n : w.neurons) std::for_each(n.inputs.begin(), n.inputs.end(), note);
  std::for_each(w.effectors.begin(), w.effectors.end(), note);
  return w;
}

bool Wiring::FindSensorToEffectorPath() const {
  std::vector<bool> fed(neurons.size(), false);
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t i = 0; i < neurons.size(); ++i) {
      if (fed[i]) continue;
      for (const ResolvedInput& in : neurons[i].inputs) {
        if (in.kind == ResolvedInput::Kind::kSensor ||
            (in.kind == ResolvedInput::Kind::kNeuron && fed[in.slot])) {
          fed[i] = true;
          changed = true;
          break;
        }
      }
    }
  }
  for (const ResolvedInput& e : effectors) {
    if (e.kind == ResolvedInput::Kind::kSensor) return true;
    if (e.kind == ResolvedInput::Kind::kNeuron && fed[e.slot]) return true;
  }
  return false;
}

}  // namespace forage
