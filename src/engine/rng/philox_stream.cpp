#include "engine/rng/philox_stream.h"

#include <Random123/philox.h>

namespace forage {

std::array<uint64_t, 4> Philox4x64Block(const std::array<uint64_t, 4>& counter,
                                        const std::array<uint64_t, 2>& key) {
  r123::Philox4x64 generator;
  r123::Philox4x64::ctr_type c = {{counter[0], counter[1], counter[2], counter[3]}};
  r123::Philox4x64::key_type k = {{key[0], key[1]}};
  r123::Philox4x64::ctr_type out = generator(c, k);
  return {out[0], out[1], out[2], out[3]};
}

RandomStream::RandomStream(const StreamKey& key) : key_(key) {}

void RandomStream::Refill() {
  // The three ids and the block number form the 256-bit counter; the seed and purpose form
  // the 128-bit key. Every stream name therefore maps to a disjoint counter space.
  buffer_ = Philox4x64Block({key_.id0, key_.id1, key_.id2, block_},
                            {key_.root_seed, static_cast<uint64_t>(key_.purpose)});
  ++block_;
  index_ = 0;
}

uint64_t RandomStream::NextU64() {
  if (index_ == 4) Refill();
  return buffer_[index_++];
}

}  // namespace forage
