// What a variation operator changed, as data: the lineage store records every event.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace forage {

enum class EventKind : uint8_t {
  kGauss = 0,  // a real value moved by a Gaussian step
  kResample,   // a value, choice, reference or neuron type drawn anew
  kStep,       // an integer moved by a bounded step
  kAdd,        // an element added (new_value is its text line)
  kRemove,     // an element removed (old_value is its text line)
  kCollect,    // a node removed because nothing reaches it from the root any more
  kRepair,     // a reference redrawn because what it referred to is gone
};

std::string_view Name(EventKind kind);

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
