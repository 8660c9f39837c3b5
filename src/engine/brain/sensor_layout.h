// Where each sensor's value sits in the vector a controller reads: every block's local
// sensors, block by block, then the organism's global ones. A sensor set (engine/sim) fills
// the slots; a genome addresses them by scope and index.
#pragma once

#include <cstdint>

#include "engine/genome/limits.h"

namespace forage {

struct SensorLayout {
  uint32_t blocks = 0;
  uint32_t local_count = limits::kLocalSensorCount;    // per block
  uint32_t global_count = limits::kGlobalSensorCount;  // per organism

  uint32_t Local(uint32_t block, uint32_t index) const { return local_count * block + index; }
  uint32_t Global(uint32_t index) const { return local_count * blocks + index; }
  uint32_t size() const { return local_count * blocks + global_count; }
};

}  // namespace forage
