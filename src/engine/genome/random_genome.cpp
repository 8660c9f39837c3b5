#include "engine/genome/genome_draw.h"
#include "engine/genome/genome_edit.h"
#include "engine/genome/variation.h"
#include "engine/rng/distributions.h"

namespace forage {

Genome RandomGenome(const Description& d, RandomStream& stream) {
  Genome g;
  g.controller = d.controller;
  const auto node_count =
      static_cast<uint32_t>(UniformInt(stream, d.node.count_lo, d.node.count_hi));
  // Shapes first (fields, connections, neuron types), so that every reference drawn later
  // can see the counts it may refer to.
  for (uint32_t n = 0; n < node_count; ++n) {
    BlockNode node = DrawNodeFields(stream, d);
    const auto connections = UniformInt(stream, d.connection.count_lo, d.connection.count_hi);
    for (int64_t c = 0; c < connections; ++c) {
      const auto to = static_cast<uint32_t>(UniformInt(stream, 0, node_count - 1));
      node.connections.push_back(DrawConnection(stream, d, to));
    }
    const auto neurons = UniformInt(stream, d.neuron.count_lo, d.neuron.count_hi);
    for (int64_t k = 0; k < neurons; ++k) node.neurons.push_back(DrawNeuronShape(stream, d));
    g.nodes.push_back(std::move(node));
  }
  const auto globals = UniformInt(stream, d.global.count_lo, d.global.count_hi);
  for (int64_t k = 0; k < globals; ++k) g.global_neurons.push_back(DrawNeuronShape(stream, d));

  // Every node reachable from the root: a node nothing reaches gets a connection from a
  // reachable node that has room, so random genomes are whole creatures, not fragments.
  std::vector<bool> reached(node_count, false);
  auto flood = [&] {
    std::vector<size_t> frontier;
    for (size_t n = 0; n < node_count; ++n) {
      if (reached[n]) frontier.push_back(n);
    }
    while (!frontier.empty()) {
      const size_t n = frontier.back();
      frontier.pop_back();
      for (const Connection& c : g.nodes[n].connections) {
        if (!reached[c.to]) {
          reached[c.to] = true;
          frontier.push_back(c.to);
        }
      }
    }
  };
  reached[0] = true;
  flood();
  for (uint32_t n = 1; n < node_count; ++n) {
    if (reached[n]) continue;
    std::vector<uint32_t> hosts;
    for (uint32_t m = 0; m < node_count; ++m) {
      if (reached[m] && g.nodes[m].connections.size() < d.connection.limit) hosts.push_back(m);
    }
    if (hosts.empty()) break;  // left for collection below
    const uint32_t host =
        hosts[static_cast<size_t>(UniformInt(stream, 0, static_cast<int64_t>(hosts.size()) - 1))];
    g.nodes[host].connections.push_back(DrawConnection(stream, d, n));
    reached[n] = true;
    flood();
  }
  CollectUnreachable(g, nullptr);

  const size_t global_count = g.global_neurons.size();
  for (BlockNode& node : g.nodes) {
    const ReferenceContext context{&node, global_count};
    for (Neuron& neuron : node.neurons) FillInputs(stream, d, neuron, context, /*fresh=*/true);
    for (Input& effector : node.effectors) effector = DrawInput(stream, d, d.effector, context);
  }
  const ReferenceContext root{&g.nodes[0], global_count};
  for (Neuron& neuron : g.global_neurons) FillInputs(stream, d, neuron, root, /*fresh=*/true);
  return g;
}

}  // namespace forage
