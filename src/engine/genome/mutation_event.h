// What a variation operator changed, as data: the lineage store records every event.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include "engine/util/named_enum.h"

namespace forage {

// gauss: a real value moved by a Gaussian step; resample: a value, choice, reference or
// neuron type drawn anew; step: an integer moved by a bounded step; add: an element added
// (new_value is its text line); remove: an element removed (old_value is its text line);
// collect: a node removed because nothing reaches it from the root any more; repair: a
// reference redrawn because what it referred to is gone.
#define FORAGE_EVENT_KINDS(X)                                                   \
  X(kGauss, "gauss")                                                            \
  X(kResample, "resample") X(kStep, "step") X(kAdd, "add") X(kRemove, "remove") \
      X(kCollect, "collect") X(kRepair, "repair")
FORAGE_NAMED_ENUM(EventKind, uint8_t, FORAGE_EVENT_KINDS)

inline std::string_view Name(EventKind kind) {
  return EnumName(kind);
}

struct MutationEvent {
  // The site in the genome as it was just before this event ("node[1].connection[0].scale").
  // Events apply in order, so a later event's path already reflects earlier ones.
  std::string site;
  EventKind kind = EventKind::kResample;
  std::string old_value;  // exact round-trip text
  std::string new_value;

  bool operator==(const MutationEvent&) const = default;
};

}  // namespace forage
