#include "engine/genome/genome_draw.h"

#include <algorithm>
#include <array>

#include "engine/rng/distributions.h"

namespace forage {

double DrawValue(RandomStream& stream, const FieldSpec& spec) {
  double value = spec.lo;
  switch (spec.init) {
    case InitKind::kUniform:
      value = spec.kind == FieldKind::kInt
                  ? static_cast<double>(UniformInt(stream, static_cast<int64_t>(spec.lo),
                                                   static_cast<int64_t>(spec.hi)))
                  : UniformReal(stream, spec.lo, spec.hi);
      break;
    case InitKind::kNormal:
      value = Normal(stream, spec.init_a, spec.init_b);
      break;
    case InitKind::kValue:
      value = spec.init_a;
      break;
  }
  return std::clamp(value, spec.lo, spec.hi);
}

size_t DrawOption(RandomStream& stream, const FieldSpec& spec, std::optional<size_t> other_than) {
  std::vector<double> weights = spec.weights;
  if (other_than) {
    weights[*other_than] = 0;
    double total = 0;
    for (double w : weights) total += w;
    if (total <= 0) return *other_than;
  }
  return WeightedIndex(stream, weights);
}

BlockNode DrawNodeFields(RandomStream& stream, const Description& d) {
  const PartSpec& p = d.node;
  BlockNode node;
  node.size = {DrawValue(stream, p.field("size_x")), DrawValue(stream, p.field("size_y")),
               DrawValue(stream, p.field("size_z"))};
  node.joint = static_cast<JointType>(DrawOption(stream, p.field("joint")));
  node.dof_min[0] = DrawValue(stream, p.field("dof0_min"));
  node.dof_max[0] = DrawValue(stream, p.field("dof0_max"));
  node.dof_min[1] = DrawValue(stream, p.field("dof1_min"));
  node.dof_max[1] = DrawValue(stream, p.field("dof1_max"));
  node.recursion_limit = static_cast<uint32_t>(DrawValue(stream, p.field("recursion")));
  return node;
}

Connection DrawConnection(RandomStream& stream, const Description& d, uint32_t to) {
  const PartSpec& p = d.connection;
  Connection c;
  c.to = to;
  c.face = static_cast<Face>(DrawOption(stream, p.field("face")));
  c.u = DrawValue(stream, p.field("u"));
  c.v = DrawValue(stream, p.field("v"));
  c.orientation = DrawValue(stream, p.field("orientation"));
  c.scale = DrawValue(stream, p.field("scale"));
  c.reflect = DrawOption(stream, p.field("reflect")) == 1;
  c.terminal_only = DrawOption(stream, p.field("terminal")) == 1;
  return c;
}

NeuronType DrawNeuronType(RandomStream& stream, const Description& d,
                          std::optional<NeuronType> other_than) {
  std::vector<double> weights;
  weights.reserve(d.neuron_types.size());
  double total = 0;
  for (const NeuronTypeSpec& spec : d.neuron_types) {
    const double w = other_than && spec.type == *other_than ? 0.0 : spec.weight;
    weights.push_back(w);
    total += w;
  }
  if (total <= 0) return *other_than;  // the only declared type
  return d.neuron_types[WeightedIndex(stream, weights)].type;
}

std::vector<double> DrawParams(RandomStream& stream, const Description& d, NeuronType type) {
  std::vector<double> params;
  const NeuronTypeSpec* spec = d.TypeSpec(type);
  for (const FieldSpec& param : spec->params) params.push_back(DrawValue(stream, param));
  return params;
}

Neuron DrawNeuronShape(RandomStream& stream, const Description& d) {
  Neuron n;
  n.type = DrawNeuronType(stream, d);
  n.params = DrawParams(stream, d, n.type);
  return n;
}

Input DrawReference(RandomStream& stream, const Description& d, const PartSpec& part,
                    const ReferenceContext& context) {
  const FieldSpec& kind = part.field("kind");
  const FieldSpec& scope = part.field("scope");
  const size_t children = context.node->connections.size();
  const size_t self_neurons = context.node->neurons.size();
  const uint32_t remote_neurons = d.neuron.count_hi;  // typical count in a parent or child

  // The nine (kind, scope) combinations, each weighted kind x scope, zero where there is
  // nothing to refer to; the constant stands alone.
  struct Option {
    SourceKind kind;
    Scope scope;
    double weight;
  };
  std::array<Option, 9> options{};
  size_t count = 0;
  options[count++] = {SourceKind::kConstant, Scope::kSelf, kind.weights[0]};
  for (int s = 0; s < kScopeCount; ++s) {
    const Scope sc = static_cast<Scope>(s);
    const bool has_block = sc != Scope::kChild || children > 0;
    options[count++] = {SourceKind::kSensor, sc,
                        has_block ? kind.weights[1] * scope.weights[s] : 0};
    bool has_neuron = false;
    switch (sc) {
      case Scope::kSelf:
        has_neuron = self_neurons > 0;
        break;
      case Scope::kParent:
        has_neuron = remote_neurons > 0;
        break;
      case Scope::kChild:
        has_neuron = children > 0 && remote_neurons > 0;
        break;
      case Scope::kGlobal:
        has_neuron = context.global_count > 0;
        break;
    }
    options[count++] = {SourceKind::kNeuron, sc,
                        has_neuron ? kind.weights[2] * scope.weights[s] : 0};
  }
  std::array<double, 9> weights{};
  double total = 0;
  for (size_t i = 0; i < count; ++i) {
    weights[i] = options[i].weight;
    total += weights[i];
  }
  Input in;
  if (total <= 0) return in;  // only the constant is possible
  const Option& chosen = options[WeightedIndex(stream, weights)];
  in.kind = chosen.kind;
  in.scope = chosen.scope;
  if (in.kind == SourceKind::kConstant) return in;
  if (in.scope == Scope::kChild) {
    in.branch = static_cast<uint32_t>(UniformInt(stream, 0, static_cast<int64_t>(children) - 1));
  }
  int64_t bound = 0;
  if (in.kind == SourceKind::kSensor) {
    bound = SensorCount(in.scope);
  } else if (in.scope == Scope::kSelf) {
    bound = static_cast<int64_t>(self_neurons);
  } else if (in.scope == Scope::kGlobal) {
    bound = static_cast<int64_t>(context.global_count);
  } else {
    bound = remote_neurons;
  }
  in.index = static_cast<uint32_t>(UniformInt(stream, 0, bound - 1));
  return in;
}

Input DrawInput(RandomStream& stream, const Description& d, const PartSpec& part,
                const ReferenceContext& context) {
  Input in = DrawReference(stream, d, part, context);
  in.weight = DrawValue(stream, part.field("weight"));
  return in;
}

void FillInputs(RandomStream& stream, const Description& d, Neuron& neuron,
                const ReferenceContext& context, bool fresh) {
  const NeuronTypeInfo& info = Info(neuron.type);
  size_t target = neuron.inputs.size();
  if (info.max_inputs >= 0) {
    target = static_cast<size_t>(info.max_inputs);
  } else if (fresh) {
    target = static_cast<size_t>(UniformInt(stream, d.input.count_lo, d.input.count_hi));
  } else {
    target = std::clamp<size_t>(target, static_cast<size_t>(info.min_inputs), d.input.limit);
  }
  target = std::max(target, static_cast<size_t>(info.min_inputs));
  if (neuron.inputs.size() > target) neuron.inputs.resize(target);
  while (neuron.inputs.size() < target) {
    neuron.inputs.push_back(DrawInput(stream, d, d.input, context));
  }
}

}  // namespace forage
