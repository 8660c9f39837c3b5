#include <algorithm>

#include "engine/genome/genome_draw.h"
#include "engine/genome/genome_edit.h"
#include "engine/genome/variation.h"
#include "engine/rng/distributions.h"

namespace forage {
namespace {

template <typename T>
std::vector<T> Splice(const std::vector<T>& first, const std::vector<T>& second, size_t cut) {
  std::vector<T> out(first.begin(), first.begin() + static_cast<long>(std::min(cut, first.size())));
  for (size_t i = cut; i < second.size(); ++i) out.push_back(second[i]);
  return out;
}

void Finish(Genome& child, const Description& d, RandomStream& stream,
            std::vector<MutationEvent>* events) {
  child.controller = d.controller;  // both parents satisfy the description, so evolve it
  RepairTargets(child, stream, events);
  EnforceNodeLimit(child, d, events);
  RepairReferences(child, d, stream, events);
}

}  // namespace

RecombinationResult Crossover(const Genome& first, const Genome& second, const Description& d,
                              RandomStream& stream) {
  RecombinationResult result;
  // The cut keeps at least the first parent's root; a cut at the shorter length takes
  // the whole tail of the second parent, if it has one.
  const size_t shorter = std::min(first.nodes.size(), second.nodes.size());
  const auto node_cut = static_cast<size_t>(UniformInt(stream, 1, static_cast<int64_t>(shorter)));
  const size_t shorter_globals =
      std::min(first.global_neurons.size(), second.global_neurons.size());
  const auto global_cut =
      static_cast<size_t>(UniformInt(stream, 0, static_cast<int64_t>(shorter_globals)));
  result.child.nodes = Splice(first.nodes, second.nodes, node_cut);
  result.child.global_neurons = Splice(first.global_neurons, second.global_neurons, global_cut);
  if (result.child.global_neurons.size() > d.global.limit) {
    result.child.global_neurons.resize(d.global.limit);
  }
  Finish(result.child, d, stream, &result.events);
  return result;
}

RecombinationResult Graft(const Genome& first, const Genome& second, const Description& d,
                          RandomStream& stream) {
  RecombinationResult result;
  Genome& child = result.child;
  child = first;
  const auto offset = static_cast<uint32_t>(first.nodes.size());
  for (BlockNode node : second.nodes) {
    for (Connection& c : node.connections) c.to += offset;
    child.nodes.push_back(std::move(node));
  }
  // The graft point: a random connection of the first parent, redirected to a random node
  // of the second. A first parent without connections grows one from its root.
  size_t total = 0;
  for (size_t n = 0; n < offset; ++n) total += child.nodes[n].connections.size();
  const auto target = offset + static_cast<uint32_t>(UniformInt(
                                   stream, 0, static_cast<int64_t>(second.nodes.size()) - 1));
  if (total > 0) {
    auto pick = static_cast<size_t>(UniformInt(stream, 0, static_cast<int64_t>(total) - 1));
    for (size_t n = 0; n < offset; ++n) {
      auto& connections = child.nodes[n].connections;
      if (pick < connections.size()) {
        const uint32_t old = connections[pick].to;
        connections[pick].to = target;
        result.events.push_back(
            {"node[" + std::to_string(n) + "].connection[" + std::to_string(pick) + "].to",
             EventKind::kResample, std::to_string(old), std::to_string(target)});
        break;
      }
      pick -= connections.size();
    }
  } else if (d.connection.limit > 0) {
    child.nodes[0].connections.push_back(DrawConnection(stream, d, target));
  }
  CollectUnreachable(child, &result.events);
  Finish(child, d, stream, &result.events);
  return result;
}

}  // namespace forage
