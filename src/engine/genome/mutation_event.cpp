#include "engine/genome/mutation_event.h"

namespace forage {

std::string_view Name(EventKind kind) {
  switch (kind) {
    case EventKind::kGauss:
      return "gauss";
    case EventKind::kResample:
      return "resample";
    case EventKind::kStep:
      return "step";
    case EventKind::kAdd:
      return "add";
    case EventKind::kRemove:
      return "remove";
    case EventKind::kCollect:
      return "collect";
    case EventKind::kRepair:
      return "repair";
  }
  return "?";
}

}  // namespace forage
