#include "engine/genome/genome_summary.h"

#include "engine/genome/genome_codec.h"
#include "engine/genome/limits.h"

namespace forage {

GenomeSummary Summarize(const Genome& genome, const Phenotype& phenotype) {
  GenomeSummary s;
  s.hash = ContentHash(genome);
  s.nodes = static_cast<uint32_t>(genome.nodes.size());
  for (const BlockNode& node : genome.nodes)
    s.connections += static_cast<uint32_t>(node.connections.size());
  s.global_neurons = static_cast<uint32_t>(genome.global_neurons.size());
  s.blocks = static_cast<uint32_t>(phenotype.blocks.size());
  s.capped = phenotype.capped;
  s.depth = phenotype.MaxDepth();
  for (size_t b = 0; b < phenotype.blocks.size(); ++b) {
    const GrownBlock& block = phenotype.blocks[b];
    if (block.mirrored) ++s.mirrored_blocks;
    if (b > 0) {
      (block.joint == JointType::kHinge ? s.hinges : s.universals) += 1;
      s.dofs += DofCount(block.joint);
    }
    for (const Neuron& n : genome.nodes[block.node].neurons) {
      ++s.local_neurons;
      ++s.neurons_by_type[static_cast<size_t>(n.type)];
    }
  }
  for (const Neuron& n : genome.global_neurons) ++s.neurons_by_type[static_cast<size_t>(n.type)];
  s.contact_sensors = s.blocks;
  s.angle_sensors = s.dofs;
  s.root_sensors = s.blocks > 0 ? limits::kGlobalSensorCount : 0;
  s.effectors = s.dofs;
  return s;
}

}  // namespace forage
