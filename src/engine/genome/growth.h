// Growing a genome into its phenotype tree (Sims 1994): blocks, the joints to their
// parents and their placement, without physics. The body layer turns this into ODE bodies.
//
// Rules (docs/genome-format.md, "Growth"): breadth-first from the root in connection order;
// a connection is followed while its target node appears fewer times on the root path than
// its recursion limit; a terminal-only connection is followed only at the last instance of a
// recursive chain; sizes scale by the product of the connection scales along the path;
// reflection mirrors a subtree across the parent's xz plane; growth stops at the block cap.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "engine/genome/description.h"
#include "engine/genome/genome.h"

namespace forage {

struct GrowthOptions {
  uint32_t block_cap = 32;
  double min_extent = 0.01;  // grown extents are clamped to [min_extent, max_extent]
  double max_extent = 10.0;

  // The description's block cap and its node size range as the extent bounds.
  static GrowthOptions FromDescription(const Description& d);
};

struct GrownBlock {
  uint32_t node = 0;    // genome node it was grown from
  int32_t parent = -1;  // block index; -1 for the root
  int32_t via = -1;     // connection ordinal of the parent's node; -1 for the root
  uint32_t depth = 0;
  bool mirrored = false;                           // odd number of reflections on the root path
  double scale = 1.0;                              // product of connection scales on the root path
  Eigen::Vector3d size = Eigen::Vector3d::Ones();  // full extents after scaling, metres
  // Placement in the root's frame (root at the origin, unrotated; x forward, z up).
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  // The joint to the parent (unused for the root): anchor on the parent's face, and one axis
  // per degree of freedom, oriented so that the same angle means the mirror-image motion in a
  // mirrored subtree.
  JointType joint = JointType::kHinge;
  Eigen::Vector3d anchor = Eigen::Vector3d::Zero();
  std::array<Eigen::Vector3d, 2> axes{Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
  std::array<double, 2> dof_min{0, 0};
  std::array<double, 2> dof_max{0, 0};
  std::vector<int32_t> children;  // per connection of the node: block index, or -1 if not grown
};

struct Phenotype {
  std::vector<GrownBlock> blocks;  // blocks[0] is the root; parents precede children
  bool capped = false;             // growth stopped at the block cap

  uint32_t JointCount() const {
    return blocks.empty() ? 0 : static_cast<uint32_t>(blocks.size() - 1);
  }
  uint32_t DofCount() const;
  uint32_t MaxDepth() const;
};

Phenotype Grow(const Genome& genome, const GrowthOptions& options);

}  // namespace forage
