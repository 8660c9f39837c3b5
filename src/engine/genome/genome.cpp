#include "engine/genome/genome.h"

namespace forage {

std::string_view Name(JointType value) {
  return value == JointType::kHinge ? "hinge" : "universal";
}

std::string_view Name(Face value) {
  static constexpr std::string_view kNames[] = {"px", "nx", "py", "ny", "pz", "nz"};
  return kNames[static_cast<size_t>(value)];
}

std::string_view Name(SourceKind value) {
  static constexpr std::string_view kNames[] = {"constant", "sensor", "neuron"};
  return kNames[static_cast<size_t>(value)];
}

std::string_view Name(Scope value) {
  static constexpr std::string_view kNames[] = {"self", "parent", "child", "global"};
  return kNames[static_cast<size_t>(value)];
}

}  // namespace forage
