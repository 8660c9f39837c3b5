// Growth checked against placements computed by hand (docs/genome-format.md, "Growth").
#include "engine/genome/growth.h"

#include <gtest/gtest.h>

#include <numbers>

#include <Eigen/LU>

#include "engine/genome/description.h"
#include "engine/genome/test_genomes.h"
#include "engine/genome/variation.h"

namespace forage {
namespace {

constexpr double kTol = 1e-12;

void ExpectVec(const Eigen::Vector3d& actual, double x, double y, double z) {
  EXPECT_NEAR(actual.x(), x, kTol);
  EXPECT_NEAR(actual.y(), y, kTol);
  EXPECT_NEAR(actual.z(), z, kTol);
}

GrowthOptions Options(uint32_t cap = 64) {
  GrowthOptions o;
  o.block_cap = cap;
  o.min_extent = 0.01;
  o.max_extent = 10;
  return o;
}

TEST(Growth, ChildOnTheCentreOfTheFrontFace) {
  const Phenotype p = Grow(test::TwoBlocks(), Options());
  ASSERT_EQ(p.blocks.size(), 2u);
  const GrownBlock& root = p.blocks[0];
  ExpectVec(root.position, 0, 0, 0);
  ExpectVec(root.size, 2, 1, 0.5);
  const GrownBlock& leg = p.blocks[1];
  EXPECT_EQ(leg.parent, 0);
  EXPECT_EQ(leg.via, 0);
  EXPECT_EQ(leg.depth, 1u);
  // Root half length 1, leg half length 0.5: centre at x = 1.5; anchor on the face at x = 1.
  ExpectVec(leg.position, 1.5, 0, 0);
  ExpectVec(leg.anchor, 1, 0, 0);
  EXPECT_TRUE(leg.rotation.isApprox(Eigen::Matrix3d::Identity(), kTol));
  ExpectVec(leg.axes[0], 0, 1, 0);
  ExpectVec(leg.axes[1], 0, 0, 1);
  EXPECT_EQ(leg.dof_min[0], -1.0);
  EXPECT_EQ(leg.dof_max[0], 1.0);
  EXPECT_EQ(p.blocks[0].children, (std::vector<int32_t>{1}));
  EXPECT_EQ(p.DofCount(), 1u);
}

TEST(Growth, AttachmentPointAndOrientation) {
  Genome g = test::TwoBlocks();
  Connection& c = g.nodes[0].connections[0];
  c.u = 0.5;   // along the face's first tangent (y for +x): 0.5 of the half width 0.5
  c.v = -1.0;  // along the second tangent (z): the bottom edge, half height 0.25
  c.orientation = std::numbers::pi / 2;
  const GrownBlock leg = Grow(g, Options()).blocks[1];  // a copy: the phenotype is a temporary
  ExpectVec(leg.anchor, 1, 0.25, -0.25);
  ExpectVec(leg.position, 1.5, 0.25, -0.25);
  // A quarter turn about the face normal (+x) takes the child's y axis to +z.
  ExpectVec(leg.axes[0], 0, 0, 1);
  ExpectVec(leg.axes[1], 0, -1, 0);
}

TEST(Growth, LegUnderTheBottomFace) {
  Genome g = test::TwoBlocks();
  g.nodes[0].connections[0].face = Face::kNegZ;
  const GrownBlock leg = Grow(g, Options()).blocks[1];  // a copy: the phenotype is a temporary
  // Out of the bottom (half height 0.25) by the leg's half length 0.5.
  ExpectVec(leg.position, 0, 0, -0.75);
  ExpectVec(leg.rotation.col(0), 0, 0, -1);  // the leg's x axis points down
  EXPECT_NEAR(leg.rotation.determinant(), 1.0, kTol);
}

// Root with the same limb on its +y face twice, the second reflected; the limb has a foot.
Genome MirroredPair() {
  Genome g = test::TwoBlocks();
  Connection side = test::Attach(1, Face::kPosY);
  side.u = 0.5;
  side.v = 0.2;
  side.orientation = 0.3;
  Connection mirrored = side;
  mirrored.reflect = true;
  g.nodes[0].connections = {side, mirrored};
  BlockNode foot = g.nodes[1];
  foot.size = {0.3, 0.2, 0.1};
  Connection to_foot = test::Attach(2, Face::kPosX);
  to_foot.u = 0.3;
  to_foot.v = -0.4;
  to_foot.orientation = 0.7;
  g.nodes[1].connections = {to_foot};
  g.nodes.push_back(foot);
  return g;
}

TEST(Growth, ReflectionMirrorsTheWholeSubtree) {
  const Phenotype p = Grow(MirroredPair(), Options());
  ASSERT_EQ(p.blocks.size(), 5u);  // root, two limbs, two feet (breadth first)
  const GrownBlock &limb = p.blocks[1], &mirror_limb = p.blocks[2];
  const GrownBlock &foot = p.blocks[3], &mirror_foot = p.blocks[4];
  EXPECT_FALSE(limb.mirrored);
  EXPECT_TRUE(mirror_limb.mirrored);
  EXPECT_TRUE(mirror_foot.mirrored);
  EXPECT_EQ(foot.parent, 1);
  EXPECT_EQ(mirror_foot.parent, 2);
  // +y face: normal y, tangents z then x. Root half extents (1, 0.5, 0.25):
  // anchor = (0.2 * 1, 0.5, 0.5 * 0.25); the limb's half length 0.5 along +y.
  ExpectVec(limb.anchor, 0.2, 0.5, 0.125);
  ExpectVec(limb.position, 0.2, 1.0, 0.125);
  ExpectVec(mirror_limb.anchor, 0.2, -0.5, 0.125);
  ExpectVec(mirror_limb.position, 0.2, -1.0, 0.125);
  const Eigen::Matrix3d m = Eigen::Vector3d(1, -1, 1).asDiagonal();
  for (auto [a, b] : {std::pair{&limb, &mirror_limb}, std::pair{&foot, &mirror_foot}}) {
    EXPECT_TRUE(b->position.isApprox(m * a->position, kTol));
    EXPECT_TRUE(b->anchor.isApprox(m * a->anchor, kTol));
    EXPECT_TRUE(b->rotation.isApprox(m * a->rotation * m, kTol));
    EXPECT_NEAR(b->rotation.determinant(), 1.0, kTol);  // still a proper rotation
    // The same joint angle makes the mirror-image motion: axes map to minus their mirror.
    EXPECT_TRUE(b->axes[0].isApprox(-(m * a->axes[0]), kTol));
    EXPECT_TRUE(b->axes[1].isApprox(-(m * a->axes[1]), kTol));
  }
}

TEST(Growth, TwoReflectionsCancel) {
  Genome g = MirroredPair();
  g.nodes[1].connections[0].reflect = true;  // the foot reflects again
  const Phenotype p = Grow(g, Options());
  EXPECT_TRUE(p.blocks[3].mirrored);   // foot of the plain limb: one reflection
  EXPECT_FALSE(p.blocks[4].mirrored);  // foot of the mirrored limb: two
}

// Node 1 recurs on itself: a chain of limb segments, like Sims' repeated body segments.
Genome Segments(uint32_t recursion, bool with_tail) {
  Genome g = test::TwoBlocks();
  Connection self = test::Attach(1, Face::kPosX);
  self.scale = 0.5;
  g.nodes[1].connections = {self};
  g.nodes[1].recursion_limit = recursion;
  if (with_tail) {
    Connection tail = test::Attach(2, Face::kPosX);
    tail.terminal_only = true;
    g.nodes[1].connections.push_back(tail);
    BlockNode end = g.nodes[1];
    end.connections.clear();
    end.recursion_limit = 1;
    g.nodes.push_back(end);
  }
  return g;
}

TEST(Growth, RecursionLimitBoundsInstancesOnAPath) {
  for (uint32_t limit : {1u, 2u, 3u, 5u}) {
    const Phenotype p = Grow(Segments(limit, false), Options());
    ASSERT_EQ(p.blocks.size(), 1 + limit) << limit;
    EXPECT_EQ(p.MaxDepth(), limit);
    for (size_t b = 1; b < p.blocks.size(); ++b) EXPECT_EQ(p.blocks[b].node, 1u);
  }
}

TEST(Growth, ScaleIsCumulativeAlongThePath) {
  const Phenotype p = Grow(Segments(3, false), Options());
  // Leg 1 x 0.5 x 0.5 at scale 1 (root connection), then 0.5, then 0.25.
  ExpectVec(p.blocks[1].size, 1, 0.5, 0.5);
  ExpectVec(p.blocks[2].size, 0.5, 0.25, 0.25);
  ExpectVec(p.blocks[3].size, 0.25, 0.125, 0.125);
  // Each segment sits in front of the previous one: 1 + 0.5, + 0.5 + 0.25, + 0.25 + 0.125.
  EXPECT_NEAR(p.blocks[1].position.x(), 1.5, kTol);
  EXPECT_NEAR(p.blocks[2].position.x(), 2.25, kTol);
  EXPECT_NEAR(p.blocks[3].position.x(), 2.625, kTol);
  GrowthOptions clamp = Options();
  clamp.min_extent = 0.2;
  const Phenotype clamped = Grow(Segments(3, false), clamp);
  ExpectVec(clamped.blocks[3].size, 0.25, 0.2, 0.2);
}

TEST(Growth, TerminalOnlyConnectionAppliesAtTheEndOfTheChain) {
  const Phenotype p = Grow(Segments(3, true), Options());
  ASSERT_EQ(p.blocks.size(), 5u);  // root, three segments, one tail
  const GrownBlock& tail = p.blocks[4];
  EXPECT_EQ(tail.node, 2u);
  EXPECT_EQ(tail.parent, 3);  // the last segment, not the first or second
  EXPECT_EQ(p.blocks[3].children, (std::vector<int32_t>{-1, 4}));
  EXPECT_EQ(p.blocks[1].children, (std::vector<int32_t>{2, -1}));
}

TEST(Growth, TerminalOnlyOnANodeThatDoesNotRecurApplies) {
  Genome g = test::TwoBlocks();
  g.nodes[0].connections[0].terminal_only = true;
  EXPECT_EQ(Grow(g, Options()).blocks.size(), 2u);
}

TEST(Growth, BlockCapStopsGrowth) {
  Genome g = Segments(16, false);
  g.nodes[1].connections.push_back(test::Attach(1, Face::kNegX));  // a binary tree, 2^16 deep
  for (uint32_t cap : {2u, 5u, 1024u}) {
    const Phenotype p = Grow(g, Options(cap));
    EXPECT_EQ(p.blocks.size(), cap);
    EXPECT_TRUE(p.capped);
  }
  const Phenotype whole = Grow(test::TwoBlocks(), Options(2));
  EXPECT_EQ(whole.blocks.size(), 2u);
  EXPECT_FALSE(whole.capped);
}

TEST(Growth, BreadthFirstParentsPrecedeChildren) {
  const Description& d = DefaultDescription();
  for (uint64_t seed = 0; seed < 500; ++seed) {
    RandomStream s(seed, Purpose::kRandomGenome);
    const Genome g = RandomGenome(d, s);
    const Phenotype p = Grow(g, GrowthOptions::FromDescription(d));
    ASSERT_LE(p.blocks.size(), d.block_cap);
    for (size_t b = 1; b < p.blocks.size(); ++b) {
      const GrownBlock& block = p.blocks[b];
      ASSERT_LT(block.parent, static_cast<int32_t>(b));
      ASSERT_GE(block.depth, p.blocks[block.parent].depth);
      ASSERT_EQ(p.blocks[block.parent].children[block.via], static_cast<int32_t>(b));
      ASSERT_NEAR(block.rotation.determinant(), 1.0, 1e-9);
    }
  }
}

}  // namespace
}  // namespace forage
