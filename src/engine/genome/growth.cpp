#include "engine/genome/growth.h"

#include <algorithm>
#include <cmath>

#include "engine/math/det_math.h"

namespace forage {
namespace {

// The face's outward normal and two tangents in the parent's frame, chosen so that
// (normal, t1, t2) is right-handed: the child's x axis points out of the face.
struct FaceFrame {
  Eigen::Vector3d normal, t1, t2;
  int normal_axis, t1_axis, t2_axis;
};

FaceFrame FrameOf(Face face) {
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(),
                        z = Eigen::Vector3d::UnitZ();
  switch (face) {
    case Face::kPosX:
      return {x, y, z, 0, 1, 2};
    case Face::kNegX:
      return {-x, z, y, 0, 2, 1};
    case Face::kPosY:
      return {y, z, x, 1, 2, 0};
    case Face::kNegY:
      return {-y, x, z, 1, 0, 2};
    case Face::kPosZ:
      return {z, x, y, 2, 0, 1};
    case Face::kNegZ:
      return {-z, y, x, 2, 1, 0};
  }
  return {x, y, z, 0, 1, 2};
}

Eigen::Matrix3d RotationAboutX(double angle) {
  Eigen::Matrix3d r;
  const double c = det::Cos(angle), s = det::Sin(angle);
  r << 1, 0, 0, 0, c, -s, 0, s, c;
  return r;
}

// Which nodes lie on a cycle of the connection graph (can recur).
std::vector<bool> NodesOnCycles(const Genome& genome) {
  const size_t n = genome.nodes.size();
  std::vector<bool> on_cycle(n, false);
  for (size_t start = 0; start < n; ++start) {
    std::vector<bool> seen(n, false);
    std::vector<size_t> frontier;
    for (const Connection& c : genome.nodes[start].connections) {
      if (!seen[c.to]) {
        seen[c.to] = true;
        frontier.push_back(c.to);
      }
    }
    while (!frontier.empty() && !seen[start]) {
      const size_t m = frontier.back();
      frontier.pop_back();
      for (const Connection& c : genome.nodes[m].connections) {
        if (!seen[c.to]) {
          seen[c.to] = true;
          frontier.push_back(c.to);
        }
      }
    }
    on_cycle[start] = seen[start];
  }
  return on_cycle;
}

}  // namespace

GrowthOptions GrowthOptions::FromDescription(const Description& d) {
  GrowthOptions options;
  options.block_cap = d.block_cap;
  const FieldSpec* size_fields[] = {&d.node.field("size_x"), &d.node.field("size_y"),
                                    &d.node.field("size_z")};
  options.min_extent = size_fields[0]->lo;
  options.max_extent = size_fields[0]->hi;
  for (const FieldSpec* f : size_fields) {
    options.min_extent = std::min(options.min_extent, f->lo);
    options.max_extent = std::max(options.max_extent, f->hi);
  }
  return options;
}

uint32_t Phenotype::DofCount() const {
  uint32_t dofs = 0;
  for (size_t b = 1; b < blocks.size(); ++b) dofs += forage::DofCount(blocks[b].joint);
  return dofs;
}

uint32_t Phenotype::MaxDepth() const {
  uint32_t depth = 0;
  for (const GrownBlock& b : blocks) depth = std::max(depth, b.depth);
  return depth;
}

Phenotype Grow(const Genome& genome, const GrowthOptions& options) {
  Phenotype phenotype;
  if (genome.nodes.empty() || options.block_cap == 0) return phenotype;
  const std::vector<bool> on_cycle = NodesOnCycles(genome);
  // Reflection across the parent's xz plane: y -> -y.
  const Eigen::Matrix3d mirror = Eigen::Vector3d(1, -1, 1).asDiagonal();

  auto clamp_size = [&](const std::array<double, 3>& size, double scale) {
    Eigen::Vector3d s;
    for (int a = 0; a < 3; ++a)
      s[a] = std::clamp(size[a] * scale, options.min_extent, options.max_extent);
    return s;
  };
  auto instances_on_path = [&](int32_t block, uint32_t node) {
    uint32_t count = 0;
    for (int32_t b = block; b >= 0; b = phenotype.blocks[b].parent) {
      if (phenotype.blocks[b].node == node) ++count;
    }
    return count;
  };

  GrownBlock root;
  root.node = 0;
  root.size = clamp_size(genome.nodes[0].size, 1.0);
  root.children.assign(genome.nodes[0].connections.size(), -1);
  phenotype.blocks.push_back(root);

  for (size_t next = 0; next < phenotype.blocks.size(); ++next) {
    const auto parent_index = static_cast<int32_t>(next);
    const uint32_t parent_node = phenotype.blocks[next].node;
    const BlockNode& node = genome.nodes[parent_node];
    const uint32_t own_count = instances_on_path(parent_index, parent_node);
    const bool last_of_chain = own_count >= node.recursion_limit || !on_cycle[parent_node];
    for (size_t c = 0; c < node.connections.size(); ++c) {
      const Connection& conn = node.connections[c];
      if (conn.terminal_only && !last_of_chain) continue;
      const BlockNode& target = genome.nodes[conn.to];
      if (instances_on_path(parent_index, conn.to) >= target.recursion_limit) continue;
      if (phenotype.blocks.size() >= options.block_cap) {
        phenotype.capped = true;
        return phenotype;
      }
      const GrownBlock& parent = phenotype.blocks[next];
      GrownBlock child;
      child.node = conn.to;
      child.parent = parent_index;
      child.via = static_cast<int32_t>(c);
      child.depth = parent.depth + 1;
      child.mirrored = parent.mirrored != conn.reflect;
      child.scale = parent.scale * conn.scale;
      child.size = clamp_size(target.size, child.scale);

      // The child's frame relative to the parent: x out of the face, turned about the face
      // normal by `orientation`; its -x face touches the attachment point.
      const FaceFrame f = FrameOf(conn.face);
      const Eigen::Vector3d half = parent.size / 2;
      Eigen::Vector3d attach = f.normal * half[f.normal_axis] + f.t1 * (conn.u * half[f.t1_axis]) +
                               f.t2 * (conn.v * half[f.t2_axis]);
      Eigen::Matrix3d basis;
      basis.col(0) = f.normal;
      basis.col(1) = f.t1;
      basis.col(2) = f.t2;
      Eigen::Matrix3d local_rotation = basis * RotationAboutX(conn.orientation);
      Eigen::Vector3d local_offset = attach + f.normal * (child.size[0] / 2);
      if (child.mirrored) {
        // A mirrored subtree is the unmirrored one with every local transform conjugated by
        // the reflection; a proper rotation stands in for each mirrored frame (boxes are
        // symmetric), and two reflections cancel.
        attach = mirror * attach;
        local_offset = mirror * local_offset;
        local_rotation = mirror * local_rotation * mirror;
      }
      child.rotation = parent.rotation * local_rotation;
      child.position = parent.position + parent.rotation * local_offset;
      child.anchor = parent.position + parent.rotation * attach;
      child.joint = target.joint;
      child.axes[0] = child.rotation.col(1);
      child.axes[1] = child.mirrored ? Eigen::Vector3d(-child.rotation.col(2))
                                     : Eigen::Vector3d(child.rotation.col(2));
      child.dof_min = target.dof_min;
      child.dof_max = target.dof_max;
      child.children.assign(target.connections.size(), -1);
      phenotype.blocks[next].children[c] = static_cast<int32_t>(phenotype.blocks.size());
      phenotype.blocks.push_back(std::move(child));
    }
  }
  return phenotype;
}

}  // namespace forage
