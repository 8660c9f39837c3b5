#include "engine/genome/genome_check.h"

#include <cmath>
#include <numbers>

#include "engine/genome/limits.h"
#include "engine/util/number_format.h"

namespace forage {
namespace {

constexpr double kPi = std::numbers::pi;

std::string At(const std::string& path, const std::string& message) {
  return path + ": " + message;
}

bool InRange(double value, double lo, double hi) {
  return std::isfinite(value) && value >= lo && value <= hi;
}

Status CheckInput(const Input& input, const ReferenceContext& context, const std::string& path) {
  if (!std::isfinite(input.weight)) return Status::InvalidInput(At(path, "weight is not finite"));
  std::string why;
  if (!IsValidReference(input, context, &why)) return Status::InvalidInput(At(path, why));
  return Status::Ok();
}

Status CheckNeuron(const Neuron& neuron, const ReferenceContext& context,
                   std::string_view controller, const std::string& path) {
  if (!IsValidNeuronType(static_cast<uint8_t>(neuron.type))) {
    return Status::InvalidInput(At(path, "unknown neuron type"));
  }
  const NeuronTypeInfo& info = Info(neuron.type);
  // A controller no one added (a stored genome read without its plugin) is not checked.
  const std::string_view family = NeuronFamily(controller);
  if (!family.empty() && info.controller != family) {
    return Status::InvalidInput(
        At(path, std::string(info.name) + " is a neuron of the " + std::string(info.controller) +
                     " controller, but the genome's controller is " + std::string(controller)));
  }
  if (neuron.params.size() != info.params.size()) {
    return Status::InvalidInput(
        At(path, std::string(info.name) + " takes " + std::to_string(info.params.size()) +
                     " parameters, has " + std::to_string(neuron.params.size())));
  }
  for (size_t p = 0; p < neuron.params.size(); ++p) {
    if (!std::isfinite(neuron.params[p]) || std::fabs(neuron.params[p]) > 1e6) {
      return Status::InvalidInput(
          At(path + "." + std::string(info.params[p]), "value is not finite or beyond 1e6"));
    }
    if ((info.params[p] == "period" || info.params[p] == "tau") && !(neuron.params[p] > 0)) {
      return Status::InvalidInput(At(path + "." + std::string(info.params[p]), "must be positive"));
    }
  }
  const size_t max_inputs =
      info.max_inputs < 0 ? limits::kMaxInputsPerNeuron : static_cast<size_t>(info.max_inputs);
  if (neuron.inputs.size() < static_cast<size_t>(info.min_inputs) ||
      neuron.inputs.size() > max_inputs) {
    return Status::InvalidInput(At(path, std::string(info.name) + " takes " +
                                             std::to_string(info.min_inputs) + ".." +
                                             std::to_string(max_inputs) + " inputs, has " +
                                             std::to_string(neuron.inputs.size())));
  }
  for (size_t i = 0; i < neuron.inputs.size(); ++i) {
    Status s = CheckInput(neuron.inputs[i], context, path + ".input[" + std::to_string(i) + "]");
    if (!s.ok()) return s;
  }
  return Status::Ok();
}

}  // namespace

bool IsValidReference(const Input& input, const ReferenceContext& context, std::string* why) {
  auto fail = [&](std::string message) {
    if (why != nullptr) *why = std::move(message);
    return false;
  };
  if (static_cast<uint8_t>(input.kind) >= kSourceKindCount) return fail("unknown source kind");
  if (static_cast<uint8_t>(input.scope) >= kScopeCount) return fail("unknown scope");
  if (input.kind == SourceKind::kConstant) {
    if (input.scope != Scope::kSelf || input.branch != 0 || input.index != 0) {
      return fail("a constant input is written as scope self, branch 0, index 0");
    }
    return true;
  }
  if (input.scope == Scope::kChild) {
    const size_t children = context.node->connections.size();
    if (input.branch >= children) {
      return fail("dangling reference: branch " + std::to_string(input.branch) +
                  ", but the block has " + std::to_string(children) + " connection(s)");
    }
  } else if (input.branch != 0) {
    return fail("branch must be 0 unless scope is child");
  }
  if (input.kind == SourceKind::kSensor) {
    if (input.index >= SensorCount(input.scope)) {
      return fail("dangling reference: sensor " + std::to_string(input.index) + ", scope " +
                  std::string(Name(input.scope)) + " has " +
                  std::to_string(SensorCount(input.scope)) + " sensors");
    }
    return true;
  }
  size_t bound = limits::kMaxNeuronsPerNode;
  if (input.scope == Scope::kSelf) bound = context.node->neurons.size();
  if (input.scope == Scope::kGlobal) bound = context.global_count;
  if (input.index >= bound) {
    return fail("dangling reference: neuron " + std::to_string(input.index) + " in scope " +
                std::string(Name(input.scope)) + ", which has " + std::to_string(bound) +
                " neuron(s)");
  }
  return true;
}

Status CheckGenome(const Genome& genome) {
  if (!MayNameController(genome.controller)) {
    return Status::InvalidInput("unknown controller '" + genome.controller +
                                "' (expected one of: " + ExpectedControllers() + ")");
  }
  if (genome.nodes.empty()) return Status::InvalidInput("genome has no nodes (node 0 is the root)");
  if (genome.nodes.size() > limits::kMaxNodes) {
    return Status::LimitExceeded(std::to_string(genome.nodes.size()) +
                                 " nodes exceed the hard limit of " +
                                 std::to_string(limits::kMaxNodes));
  }
  if (genome.global_neurons.size() > limits::kMaxGlobalNeurons) {
    return Status::LimitExceeded(std::to_string(genome.global_neurons.size()) +
                                 " global neurons exceed the hard limit of " +
                                 std::to_string(limits::kMaxGlobalNeurons));
  }
  const size_t global_count = genome.global_neurons.size();
  for (size_t n = 0; n < genome.nodes.size(); ++n) {
    const BlockNode& node = genome.nodes[n];
    const std::string path = "node[" + std::to_string(n) + "]";
    for (int axis = 0; axis < 3; ++axis) {
      if (!InRange(node.size[axis], 1e-9, 100) || !(node.size[axis] > 0)) {
        return Status::InvalidInput(At(path + ".size",
                                       "every extent must be finite, > 0 and "
                                       "<= 100 m, found " +
                                           FormatDouble(node.size[axis])));
      }
    }
    if (static_cast<uint8_t>(node.joint) >= kJointTypeCount) {
      return Status::InvalidInput(At(path + ".joint", "unknown joint type"));
    }
    for (int dof = 0; dof < 2; ++dof) {
      const std::string dof_path = path + ".dof" + std::to_string(dof);
      if (!InRange(node.dof_min[dof], -kPi, kPi) || !InRange(node.dof_max[dof], -kPi, kPi)) {
        return Status::InvalidInput(
            At(dof_path, "joint limits must be finite and within [-pi, pi]"));
      }
      if (node.dof_min[dof] > node.dof_max[dof]) {
        return Status::InvalidInput(
            At(dof_path, "joint minimum " + FormatDouble(node.dof_min[dof]) + " exceeds maximum " +
                             FormatDouble(node.dof_max[dof])));
      }
    }
    if (node.recursion_limit < 1 || node.recursion_limit > limits::kMaxRecursion) {
      return Status::InvalidInput(
          At(path + ".recursion", "recursion limit " + std::to_string(node.recursion_limit) +
                                      " is outside [1, " + std::to_string(limits::kMaxRecursion) +
                                      "]"));
    }
    if (node.connections.size() > limits::kMaxConnectionsPerNode) {
      return Status::LimitExceeded(At(path, std::to_string(node.connections.size()) +
                                                " connections exceed the hard limit of " +
                                                std::to_string(limits::kMaxConnectionsPerNode)));
    }
    if (node.neurons.size() > limits::kMaxNeuronsPerNode) {
      return Status::LimitExceeded(At(path, std::to_string(node.neurons.size()) +
                                                " neurons exceed the hard limit of " +
                                                std::to_string(limits::kMaxNeuronsPerNode)));
    }
    for (size_t c = 0; c < node.connections.size(); ++c) {
      const Connection& conn = node.connections[c];
      const std::string cpath = path + ".connection[" + std::to_string(c) + "]";
      if (conn.to >= genome.nodes.size()) {
        return Status::InvalidInput(At(cpath + ".to", "dangling reference to node " +
                                                          std::to_string(conn.to) + " of " +
                                                          std::to_string(genome.nodes.size())));
      }
      if (static_cast<uint8_t>(conn.face) >= kFaceCount) {
        return Status::InvalidInput(At(cpath + ".face", "unknown face"));
      }
      if (!InRange(conn.u, -1, 1) || !InRange(conn.v, -1, 1)) {
        return Status::InvalidInput(At(cpath, "u and v must lie in [-1, 1]"));
      }
      if (!InRange(conn.orientation, -kPi, kPi)) {
        return Status::InvalidInput(At(cpath + ".orientation", "must lie in [-pi, pi]"));
      }
      if (!InRange(conn.scale, 1e-9, 10) || !(conn.scale > 0)) {
        return Status::InvalidInput(At(cpath + ".scale", "must be finite, > 0 and <= 10"));
      }
    }
    const ReferenceContext context{&node, global_count};
    for (size_t k = 0; k < node.neurons.size(); ++k) {
      Status s = CheckNeuron(node.neurons[k], context, genome.controller,
                             path + ".neuron[" + std::to_string(k) + "]");
      if (!s.ok()) return s;
    }
    for (size_t d = 0; d < 2; ++d) {
      Status s =
          CheckInput(node.effectors[d], context, path + ".effector[" + std::to_string(d) + "]");
      if (!s.ok()) return s;
    }
  }
  const ReferenceContext root_context{&genome.nodes[0], global_count};
  for (size_t g = 0; g < genome.global_neurons.size(); ++g) {
    Status s = CheckNeuron(genome.global_neurons[g], root_context, genome.controller,
                           "global[" + std::to_string(g) + "]");
    if (!s.ok()) return s;
  }
  return Status::Ok();
}

namespace {

Status CheckValue(double value, const FieldSpec& spec, const std::string& path) {
  if (value < spec.lo || value > spec.hi) {
    return Status::InvalidInput(At(path, FormatDouble(value) + " is outside the declared range " +
                                             FormatDouble(spec.lo) + ".." + FormatDouble(spec.hi)));
  }
  return Status::Ok();
}

Status CheckCount(size_t count, const PartSpec& part, const std::string& path) {
  if (count > part.limit) {
    return Status::InvalidInput(At(path, std::to_string(count) + " " + part.name +
                                             " elements exceed the description's limit " +
                                             std::to_string(part.limit)));
  }
  return Status::Ok();
}

Status CheckNeuronAgainst(const Neuron& neuron, const Description& d, const std::string& path) {
  const NeuronTypeSpec* spec = d.TypeSpec(neuron.type);
  if (spec == nullptr) {
    return Status::InvalidInput(At(path, "type " + std::string(Info(neuron.type).name) +
                                             " is not declared by the description"));
  }
  for (size_t p = 0; p < neuron.params.size(); ++p) {
    Status s = CheckValue(neuron.params[p], spec->params[p], path + "." + spec->params[p].name);
    if (!s.ok()) return s;
  }
  if (Info(neuron.type).max_inputs < 0) {
    if (Status s = CheckCount(neuron.inputs.size(), d.input, path); !s.ok()) return s;
  }
  for (size_t i = 0; i < neuron.inputs.size(); ++i) {
    Status s = CheckValue(neuron.inputs[i].weight, d.input.field("weight"),
                          path + ".input[" + std::to_string(i) + "].weight");
    if (!s.ok()) return s;
  }
  return Status::Ok();
}

}  // namespace

Status CheckGenomeAgainst(const Genome& genome, const Description& d) {
  if (Status s = CheckGenome(genome); !s.ok()) return s;
  if (genome.controller != d.controller) {
    return Status::InvalidInput("the genome's controller is " + genome.controller +
                                ", but description \"" + d.name + "\" evolves " + d.controller);
  }
  if (Status s = CheckCount(genome.nodes.size(), d.node, "genome"); !s.ok()) return s;
  if (Status s = CheckCount(genome.global_neurons.size(), d.global, "genome"); !s.ok()) return s;
  for (size_t n = 0; n < genome.nodes.size(); ++n) {
    const BlockNode& node = genome.nodes[n];
    const std::string path = "node[" + std::to_string(n) + "]";
    const char* size_names[] = {"size_x", "size_y", "size_z"};
    for (int axis = 0; axis < 3; ++axis) {
      Status s = CheckValue(node.size[axis], d.node.field(size_names[axis]),
                            path + "." + size_names[axis]);
      if (!s.ok()) return s;
    }
    for (int dof = 0; dof < 2; ++dof) {
      const std::string name = "dof" + std::to_string(dof);
      Status s =
          CheckValue(node.dof_min[dof], d.node.field(name + "_min"), path + "." + name + "_min");
      if (!s.ok()) return s;
      s = CheckValue(node.dof_max[dof], d.node.field(name + "_max"), path + "." + name + "_max");
      if (!s.ok()) return s;
    }
    Status s = CheckValue(node.recursion_limit, d.node.field("recursion"), path + ".recursion");
    if (!s.ok()) return s;
    if (s = CheckCount(node.connections.size(), d.connection, path); !s.ok()) return s;
    if (s = CheckCount(node.neurons.size(), d.neuron, path); !s.ok()) return s;
    for (size_t c = 0; c < node.connections.size(); ++c) {
      const Connection& conn = node.connections[c];
      const std::string cpath = path + ".connection[" + std::to_string(c) + "]";
      for (auto [value, name] :
           {std::pair{conn.u, "u"}, std::pair{conn.v, "v"},
            std::pair{conn.orientation, "orientation"}, std::pair{conn.scale, "scale"}}) {
        if (s = CheckValue(value, d.connection.field(name), cpath + "." + name); !s.ok()) return s;
      }
    }
    for (size_t k = 0; k < node.neurons.size(); ++k) {
      s = CheckNeuronAgainst(node.neurons[k], d, path + ".neuron[" + std::to_string(k) + "]");
      if (!s.ok()) return s;
    }
    for (size_t e = 0; e < 2; ++e) {
      s = CheckValue(node.effectors[e].weight, d.effector.field("weight"),
                     path + ".effector[" + std::to_string(e) + "].weight");
      if (!s.ok()) return s;
    }
  }
  for (size_t g = 0; g < genome.global_neurons.size(); ++g) {
    Status s = CheckNeuronAgainst(genome.global_neurons[g], d, "global[" + std::to_string(g) + "]");
    if (!s.ok()) return s;
  }
  return Status::Ok();
}

}  // namespace forage
