#include "engine/brain/brain.h"

namespace forage {
namespace {

struct Layout {
  std::vector<uint32_t> first_neuron;  // per block: index of its first neuron instance
  uint32_t first_global = 0;
};

ResolvedInput Resolve(const Input& in, int32_t block, const Genome& genome,
                      const Phenotype& phenotype, const Layout& layout) {
  ResolvedInput r;
  r.weight = in.weight;
  if (in.kind == SourceKind::kConstant) {
    r.kind = ResolvedInput::Kind::kConstant;
    return r;
  }
  if (in.scope == Scope::kGlobal) {
    if (in.kind == SourceKind::kSensor) {
      r.kind = ResolvedInput::Kind::kSensor;
      r.slot = 3 * static_cast<uint32_t>(phenotype.blocks.size()) + in.index;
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
    r.kind = ResolvedInput::Kind::kSensor;
    r.slot = 3 * static_cast<uint32_t>(target) + in.index;
    return r;
  }
  const BlockNode& node = genome.nodes[phenotype.blocks[target].node];
  if (in.index < node.neurons.size()) {
    r.kind = ResolvedInput::Kind::kNeuron;
    r.slot = layout.first_neuron[target] + in.index;
  }
  return r;
}

NeuronInstance Instantiate(const Neuron& n, int32_t block, const Genome& genome,
                           const Phenotype& phenotype, const Layout& layout) {
  NeuronInstance instance;
  instance.type = n.type;
  instance.params = n.params;
  for (const Input& in : n.inputs)
    instance.inputs.push_back(Resolve(in, block, genome, phenotype, layout));
  return instance;
}

}  // namespace

Brain Brain::Build(const Genome& genome, const Phenotype& phenotype) {
  Brain brain;
  brain.block_count_ = static_cast<uint32_t>(phenotype.blocks.size());
  Layout layout;
  uint32_t count = 0;
  for (const GrownBlock& block : phenotype.blocks) {
    layout.first_neuron.push_back(count);
    count += static_cast<uint32_t>(genome.nodes[block.node].neurons.size());
  }
  layout.first_global = count;
  for (size_t b = 0; b < phenotype.blocks.size(); ++b) {
    for (const Neuron& n : genome.nodes[phenotype.blocks[b].node].neurons) {
      brain.neurons_.push_back(Instantiate(n, static_cast<int32_t>(b), genome, phenotype, layout));
      brain.neuron_block_.push_back(static_cast<int32_t>(b));
    }
  }
  for (const Neuron& n : genome.global_neurons) {
    brain.neurons_.push_back(Instantiate(n, 0, genome, phenotype, layout));
    brain.neuron_block_.push_back(-1);
  }
  brain.silenced_.assign(brain.neurons_.size(), false);
  for (size_t b = 1; b < phenotype.blocks.size(); ++b) {
    const GrownBlock& block = phenotype.blocks[b];
    const BlockNode& node = genome.nodes[block.node];
    for (uint32_t dof = 0; dof < DofCount(block.joint); ++dof) {
      brain.effectors_.push_back(
          Resolve(node.effectors[dof], static_cast<int32_t>(b), genome, phenotype, layout));
      brain.effector_block_.push_back(static_cast<uint32_t>(b));
      brain.effector_dof_.push_back(dof);
    }
  }
  brain.states_.assign(brain.neurons_.size(), NeuronState{});
  brain.outputs_.assign(brain.neurons_.size(), 0.0);
  brain.next_.assign(brain.neurons_.size(), 0.0);
  brain.reads_sensor_.assign(brain.sensor_count(), false);
  const auto note = [&](const ResolvedInput& in) {
    if (in.kind == ResolvedInput::Kind::kSensor) brain.reads_sensor_[in.slot] = true;
  };
  for (const NeuronInstance& n : brain.neurons_)
    for (const ResolvedInput& in : n.inputs) note(in);
  for (const ResolvedInput& e : brain.effectors_) note(e);
  return brain;
}

double Brain::Read(const ResolvedInput& in, const std::vector<double>& sensors) const {
  switch (in.kind) {
    case ResolvedInput::Kind::kNothing:
      return 0.0;
    case ResolvedInput::Kind::kConstant:
      return in.weight;
    case ResolvedInput::Kind::kSensor:
      if (food_sensors_off_ && in.slot >= FoodAngleSlot()) return 0.0;
      return in.weight * sensors[in.slot];
    case ResolvedInput::Kind::kNeuron:
      return in.weight * outputs_[in.slot];
  }
  return 0.0;
}

void Brain::Update(const std::vector<double>& sensors, const BrainClock& clock) {
  for (size_t i = 0; i < neurons_.size(); ++i) {
    const NeuronInstance& n = neurons_[i];
    scratch_.clear();
    for (const ResolvedInput& in : n.inputs) scratch_.push_back(Sanitize(Read(in, sensors)));
    next_[i] = EvaluateNeuron(n.type, n.params, scratch_, states_[i], clock);
    if (silenced_[i]) next_[i] = 0.0;
  }
  outputs_.swap(next_);
}

double Brain::Effector(size_t e, const std::vector<double>& sensors) const {
  return Sanitize(Read(effectors_[e], sensors));
}

void Brain::Apply(const Knockout& knockout) {
  for (uint32_t i : knockout.neurons) {
    if (i < silenced_.size()) silenced_[i] = true;
  }
  food_sensors_off_ = knockout.food_sensors;
}

bool Brain::HasSensorToEffectorPath() const {
  std::vector<bool> fed(neurons_.size(), false);
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t i = 0; i < neurons_.size(); ++i) {
      if (fed[i]) continue;
      for (const ResolvedInput& in : neurons_[i].inputs) {
        if (in.kind == ResolvedInput::Kind::kSensor ||
            (in.kind == ResolvedInput::Kind::kNeuron && fed[in.slot])) {
          fed[i] = true;
          changed = true;
          break;
        }
      }
    }
  }
  for (const ResolvedInput& e : effectors_) {
    if (e.kind == ResolvedInput::Kind::kSensor) return true;
    if (e.kind == ResolvedInput::Kind::kNeuron && fed[e.slot]) return true;
  }
  return false;
}

}  // namespace forage
