// Hard limits that hold whatever a description or a file says. They bound memory and time
// for hostile input (a count of 10^9, a multi-gigabyte file) and are far above what the
// science needs; a description's own limits must stay within them.
#pragma once

#include <cstddef>
#include <cstdint>

namespace forage::limits {

inline constexpr uint32_t kMaxNodes = 64;
inline constexpr uint32_t kMaxConnectionsPerNode = 16;
inline constexpr uint32_t kMaxNeuronsPerNode = 64;
inline constexpr uint32_t kMaxGlobalNeurons = 64;
inline constexpr uint32_t kMaxInputsPerNeuron = 16;
inline constexpr uint32_t kMaxRecursion = 16;
inline constexpr uint32_t kMaxBlockCap = 1024;
inline constexpr size_t kMaxDescriptionBytes = size_t{1} << 20;  // 1 MiB
inline constexpr size_t kMaxGenomeFileBytes = size_t{64} << 20;  // 64 MiB

// Sensors every block carries: contact, then the angle of each degree of freedom of the
// joint to its parent (0 for the root, and for the second DOF of a hinge).
inline constexpr uint32_t kLocalSensorCount = 3;
// Sensors of the whole organism, carried by the root block: signed angle to the current
// food source, then the distance to it.
inline constexpr uint32_t kGlobalSensorCount = 2;
// Degrees of freedom a joint can have (universal); each has one effector.
inline constexpr uint32_t kMaxDofs = 2;

}  // namespace forage::limits
