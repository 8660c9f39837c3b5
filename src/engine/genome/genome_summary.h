// What a genome amounts to once grown: the counts `forage genome show` reports.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "engine/genome/growth.h"
#include "engine/genome/neuron_type.h"

namespace forage {

struct GenomeSummary {
  std::string hash;
  uint32_t nodes = 0;
  uint32_t connections = 0;
  uint32_t global_neurons = 0;
  uint32_t blocks = 0;
  bool capped = false;
  uint32_t depth = 0;
  uint32_t mirrored_blocks = 0;
  uint32_t hinges = 0;
  uint32_t universals = 0;
  uint32_t dofs = 0;
  uint32_t contact_sensors = 0;
  uint32_t angle_sensors = 0;
  uint32_t root_sensors = 0;  // food angle and food distance
  uint32_t effectors = 0;
  uint32_t local_neurons = 0;                                // summed over grown blocks
  std::array<uint32_t, kNeuronTypeCount> neurons_by_type{};  // grown blocks and the global group

  uint32_t sensors() const { return contact_sensors + angle_sensors + root_sensors; }
  uint32_t neurons() const { return local_neurons + global_neurons; }
};

GenomeSummary Summarize(const Genome& genome, const Phenotype& phenotype);

}  // namespace forage
