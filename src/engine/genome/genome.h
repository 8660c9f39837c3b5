// The genome: a Sims (1994) directed graph of block nodes with their connections, and a
// neural network of neurons local to nodes (replicated with every block grown from the node)
// plus one global group. Plain data: every field is a gene, including those a particular
// phenotype leaves unused (the second DOF of a hinge, the scope of a constant input), so
// that variation can switch them on and off.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "engine/genome/limits.h"
#include "engine/genome/neuron_type.h"
#include "engine/util/named_enum.h"

namespace forage {

#define FORAGE_JOINT_TYPES(X) X(kHinge, "hinge") X(kUniversal, "universal")
FORAGE_NAMED_ENUM(JointType, uint8_t, FORAGE_JOINT_TYPES)
// The parent face a connection attaches to, in the parent block's frame.
#define FORAGE_FACES(X) \
  X(kPosX, "px") X(kNegX, "nx") X(kPosY, "py") X(kNegY, "ny") X(kPosZ, "pz") X(kNegZ, "nz")
FORAGE_NAMED_ENUM(Face, uint8_t, FORAGE_FACES)
#define FORAGE_SOURCE_KINDS(X) X(kConstant, "constant") X(kSensor, "sensor") X(kNeuron, "neuron")
FORAGE_NAMED_ENUM(SourceKind, uint8_t, FORAGE_SOURCE_KINDS)
// Which block a reference reads from, relative to the block that holds the reader.
#define FORAGE_SCOPES(X) \
  X(kSelf, "self") X(kParent, "parent") X(kChild, "child") X(kGlobal, "global")
FORAGE_NAMED_ENUM(Scope, uint8_t, FORAGE_SCOPES)

inline constexpr int kJointTypeCount = static_cast<int>(EnumCount<JointType>());
inline constexpr int kFaceCount = static_cast<int>(EnumCount<Face>());
inline constexpr int kSourceKindCount = static_cast<int>(EnumCount<SourceKind>());
inline constexpr int kScopeCount = static_cast<int>(EnumCount<Scope>());

inline std::string_view Name(JointType value) {
  return EnumName(value);
}
inline std::string_view Name(Face value) {
  return EnumName(value);
}
inline std::string_view Name(SourceKind value) {
  return EnumName(value);
}
inline std::string_view Name(Scope value) {
  return EnumName(value);
}

// A weighted reference to a sensor, a neuron or the constant 1. `branch` picks the child
// (by the ordinal of the parent node's connection) when scope is kChild, and is 0
// otherwise; `index` is the sensor or neuron number in the referenced block or group.
// A constant reference is canonically (self, 0, 0).
struct Input {
  SourceKind kind = SourceKind::kConstant;
  Scope scope = Scope::kSelf;
  uint32_t branch = 0;
  uint32_t index = 0;
  double weight = 0.0;

  bool operator==(const Input&) const = default;
};

struct Neuron {
  NeuronType type = NeuronType::kSum;
  std::vector<double> params;  // exactly Info(type).params.size() values
  std::vector<Input> inputs;

  bool operator==(const Neuron&) const = default;
};

struct Connection {
  uint32_t to = 0;  // child node index
  Face face = Face::kPosX;
  double u = 0.0;  // attachment point on the face, each in [-1, 1] of the half extents
  double v = 0.0;
  double orientation = 0.0;    // rotation of the child about the face normal, radians
  double scale = 1.0;          // child size factor, cumulative along a path
  bool reflect = false;        // mirror the child's subtree across the parent's xz plane
  bool terminal_only = false;  // apply only at the parent's last recursive instance

  bool operator==(const Connection&) const = default;
};

struct BlockNode {
  std::array<double, 3> size{1.0, 1.0, 1.0};  // full extents in metres
  JointType joint = JointType::kHinge;        // joint to the parent block
  std::array<double, 2> dof_min{0.0, 0.0};    // radians, per degree of freedom
  std::array<double, 2> dof_max{0.0, 0.0};
  uint32_t recursion_limit = 1;  // instances of this node allowed on one root path
  std::vector<Connection> connections;
  std::vector<Neuron> neurons;
  std::array<Input, 2> effectors{};  // one per degree of freedom of the parent joint

  bool operator==(const BlockNode&) const = default;
};

struct Genome {
  std::vector<BlockNode> nodes;  // node 0 is the root
  std::vector<Neuron> global_neurons;
  // Which controller builds the brain from the neurons: "sims" (the paper's) or "ctrnn". The
  // body genome is the same for both; only the neuron types and their meaning differ.
  std::string controller{kSimsController};

  bool operator==(const Genome&) const = default;
};

inline uint32_t DofCount(JointType joint) {
  return joint == JointType::kHinge ? 1 : 2;
}

// How many sensors a reference with this scope can address.
inline uint32_t SensorCount(Scope scope) {
  return scope == Scope::kGlobal ? limits::kGlobalSensorCount : limits::kLocalSensorCount;
}

}  // namespace forage
