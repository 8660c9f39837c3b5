// Counter-based random streams (Philox4x64-10 from Random123).
//
// A stream is named by (root seed, purpose, id0, id1, id2): the ids place the draw in the
// experiment (run, generation, slot, ...). The n-th number of a stream is a pure function of
// that name and n, so no draw ever depends on what other objects drew before it, on thread
// scheduling, or on call order across objects. Two streams with different names are
// statistically independent.
#pragma once

#include <array>
#include <cstdint>

namespace forage {

// Why a stream exists. The numbers are part of the stored format: a stream's output is a
// function of them, so never renumber one; add new purposes at the end.
enum class Purpose : uint64_t {
  kTest = 0,
  kRandomGenome = 1,
  kMutation = 2,
  kCrossover = 3,
  kGraft = 4,
  kReproduction = 5,
  kSelection = 6,
  kFoodPlacement = 7,
  kEvaluation = 8,
  kValidation = 9,
  kWorldFood = 10,     // an open world's food items: id0 = the item's number
  kWorldBirth = 11,    // an open world's births: id0 = the birth's number (placement, mutation)
  kWorldFounder = 12,  // an open world's founders: id0 = the founder's number (placement)
  kDecoyFood = 13,     // a decoy food of ablated sensors: id0 = simulation, id1 = food
  kWorldPatch = 14,    // an open world's food patches: id0 = the patch's number (its centre)
  kWorldDecoy = 15,    // a food-blind world organism's decoys: id0 = organism, id1 = food item
  kWorldIsland = 16,   // an island's constraint-shuffle seed: id0 = its organism
};

// Where a stream sits in an experiment. Unused ids stay 0.
struct StreamKey {
  uint64_t root_seed = 0;
  Purpose purpose = Purpose::kTest;
  uint64_t id0 = 0;
  uint64_t id1 = 0;
  uint64_t id2 = 0;
};

class RandomStream {
 public:
  explicit RandomStream(const StreamKey& key);
  RandomStream(uint64_t root_seed, Purpose purpose, uint64_t id0 = 0, uint64_t id1 = 0,
               uint64_t id2 = 0)
      : RandomStream(StreamKey{root_seed, purpose, id0, id1, id2}) {}

  // The next 64 uniformly distributed bits.
  uint64_t NextU64();

  // How many 64-bit words this stream has produced so far.
  uint64_t words_drawn() const { return block_ * 4 + index_ - 4; }

  const StreamKey& key() const { return key_; }

 private:
  void Refill();

  StreamKey key_;
  uint64_t block_ = 0;  // next Philox counter block to compute
  std::array<uint64_t, 4> buffer_{};
  unsigned index_ = 4;  // next unread word of buffer_; 4 means empty
};

// One Philox4x64-10 block: exposed for the known-answer test against Random123's vectors.
std::array<uint64_t, 4> Philox4x64Block(const std::array<uint64_t, 4>& counter,
                                        const std::array<uint64_t, 2>& key);

}  // namespace forage
