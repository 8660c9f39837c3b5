#include "engine/genome/genome_edit.h"

#include <functional>

#include "engine/genome/genome_check.h"
#include "engine/genome/genome_codec.h"
#include "engine/genome/genome_draw.h"
#include "engine/rng/distributions.h"

namespace forage {
namespace {

// Visits the references read in the context of `node`: its neurons' inputs and effectors,
// and, for the root, the global group's inputs (globals read relative to the root).
void ForEachReferenceOf(Genome& genome, size_t node, const std::function<void(Input&)>& fn) {
  for (Neuron& n : genome.nodes[node].neurons) {
    for (Input& in : n.inputs) fn(in);
  }
  for (Input& in : genome.nodes[node].effectors) fn(in);
  if (node == 0) {
    for (Neuron& n : genome.global_neurons) {
      for (Input& in : n.inputs) fn(in);
    }
  }
}

void ForEachReference(Genome& genome, const std::function<void(Input&)>& fn) {
  for (size_t n = 0; n < genome.nodes.size(); ++n) {
    for (Neuron& neuron : genome.nodes[n].neurons) {
      for (Input& in : neuron.inputs) fn(in);
    }
    for (Input& in : genome.nodes[n].effectors) fn(in);
  }
  for (Neuron& neuron : genome.global_neurons) {
    for (Input& in : neuron.inputs) fn(in);
  }
}

// After removing element `removed` from a list that references address through `field`.
void Renumber(uint32_t& field, size_t removed) {
  if (field == kDangling) return;
  if (field == removed) {
    field = kDangling;
  } else if (field > removed) {
    --field;
  }
}

}  // namespace

void RemoveNeuron(Genome& genome, size_t node, size_t neuron) {
  auto& neurons = genome.nodes[node].neurons;
  neurons.erase(neurons.begin() + static_cast<long>(neuron));
  ForEachReferenceOf(genome, node, [&](Input& in) {
    if (in.kind == SourceKind::kNeuron && in.scope == Scope::kSelf) Renumber(in.index, neuron);
  });
}

void RemoveGlobalNeuron(Genome& genome, size_t neuron) {
  genome.global_neurons.erase(genome.global_neurons.begin() + static_cast<long>(neuron));
  ForEachReference(genome, [&](Input& in) {
    if (in.kind == SourceKind::kNeuron && in.scope == Scope::kGlobal) Renumber(in.index, neuron);
  });
}

void RemoveConnection(Genome& genome, size_t node, size_t connection) {
  auto& connections = genome.nodes[node].connections;
  connections.erase(connections.begin() + static_cast<long>(connection));
  ForEachReferenceOf(genome, node, [&](Input& in) {
    if (in.kind != SourceKind::kConstant && in.scope == Scope::kChild)
      Renumber(in.branch, connection);
  });
}

void RemoveNode(Genome& genome, size_t node) {
  for (size_t m = 0; m < genome.nodes.size(); ++m) {
    if (m == node) continue;
    auto& connections = genome.nodes[m].connections;
    for (size_t c = connections.size(); c-- > 0;) {
      if (connections[c].to == node) RemoveConnection(genome, m, c);
    }
  }
  genome.nodes.erase(genome.nodes.begin() + static_cast<long>(node));
  for (BlockNode& n : genome.nodes) {
    for (Connection& c : n.connections) {
      if (c.to > node) --c.to;
    }
  }
}

void CollectUnreachable(Genome& genome, std::vector<MutationEvent>* events) {
  std::vector<bool> reached(genome.nodes.size(), false);
  std::vector<size_t> frontier{0};
  reached[0] = true;
  while (!frontier.empty()) {
    const size_t n = frontier.back();
    frontier.pop_back();
    for (const Connection& c : genome.nodes[n].connections) {
      if (c.to < reached.size() && !reached[c.to]) {
        reached[c.to] = true;
        frontier.push_back(c.to);
      }
    }
  }
  for (size_t n = genome.nodes.size(); n-- > 1;) {
    if (reached[n]) continue;
    if (events != nullptr) {
      events->push_back({"node[" + std::to_string(n) + "]", EventKind::kCollect,
                         FormatNodeLine(genome.nodes[n], n), ""});
    }
    RemoveNode(genome, n);
  }
}

void RepairReferences(Genome& genome, const Description& d, RandomStream& stream,
                      std::vector<MutationEvent>* events) {
  auto repair = [&](Input& in, const ReferenceContext& context, const PartSpec& part,
                    const std::string& path) {
    if (IsValidReference(in, context, nullptr)) return;
    const std::string old_value =
        in.index == kDangling || in.branch == kDangling ? "removed" : FormatReference(in);
    const double weight = in.weight;
    in = DrawReference(stream, d, part, context);
    in.weight = weight;
    if (events != nullptr) {
      events->push_back({path + ".source", EventKind::kRepair, old_value, FormatReference(in)});
    }
  };
  const size_t globals = genome.global_neurons.size();
  for (size_t n = 0; n < genome.nodes.size(); ++n) {
    BlockNode& node = genome.nodes[n];
    const ReferenceContext context{&node, globals};
    const std::string path = "node[" + std::to_string(n) + "]";
    for (size_t k = 0; k < node.neurons.size(); ++k) {
      for (size_t i = 0; i < node.neurons[k].inputs.size(); ++i) {
        repair(node.neurons[k].inputs[i], context, d.input,
               path + ".neuron[" + std::to_string(k) + "].input[" + std::to_string(i) + "]");
      }
    }
    for (size_t e = 0; e < node.effectors.size(); ++e) {
      repair(node.effectors[e], context, d.effector, path + ".effector[" + std::to_string(e) + "]");
    }
  }
  const ReferenceContext root{&genome.nodes[0], globals};
  for (size_t g = 0; g < genome.global_neurons.size(); ++g) {
    for (size_t i = 0; i < genome.global_neurons[g].inputs.size(); ++i) {
      repair(genome.global_neurons[g].inputs[i], root, d.input,
             "global[" + std::to_string(g) + "].input[" + std::to_string(i) + "]");
    }
  }
}

void RepairTargets(Genome& genome, RandomStream& stream, std::vector<MutationEvent>* events) {
  const size_t count = genome.nodes.size();
  for (size_t n = 0; n < count; ++n) {
    auto& connections = genome.nodes[n].connections;
    for (size_t c = 0; c < connections.size(); ++c) {
      if (connections[c].to < count) continue;
      const uint32_t old = connections[c].to;
      connections[c].to =
          static_cast<uint32_t>(UniformInt(stream, 0, static_cast<int64_t>(count) - 1));
      if (events != nullptr) {
        events->push_back(
            {"node[" + std::to_string(n) + "].connection[" + std::to_string(c) + "].to",
             EventKind::kRepair, std::to_string(old), std::to_string(connections[c].to)});
      }
    }
  }
}

void EnforceNodeLimit(Genome& genome, const Description& d, std::vector<MutationEvent>* events) {
  while (genome.nodes.size() > d.node.limit) {
    const size_t last = genome.nodes.size() - 1;
    if (events != nullptr) {
      events->push_back({"node[" + std::to_string(last) + "]", EventKind::kRemove,
                         FormatNodeLine(genome.nodes[last], last), ""});
    }
    RemoveNode(genome, last);
  }
  CollectUnreachable(genome, events);
}

}  // namespace forage
