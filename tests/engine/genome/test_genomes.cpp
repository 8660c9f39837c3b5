#include "engine/genome/test_genomes.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "engine/genome/genome_codec.h"

namespace forage::test {

Connection Attach(uint32_t to, Face face) {
  Connection c;
  c.to = to;
  c.face = face;
  return c;
}

Genome TwoBlocks() {
  Genome g;
  BlockNode root;
  root.size = {2.0, 1.0, 0.5};
  root.joint = JointType::kHinge;
  root.dof_min = {-0.5, -0.5};
  root.dof_max = {0.5, 0.5};
  root.recursion_limit = 1;
  root.connections.push_back(Attach(1, Face::kPosX));
  Neuron wave;
  wave.type = NeuronType::kWave;
  wave.params = {1.5, 0.25};
  wave.inputs.push_back({SourceKind::kSensor, Scope::kGlobal, 0, 1, 0.5});
  root.neurons.push_back(wave);
  root.effectors[0] = {SourceKind::kNeuron, Scope::kSelf, 0, 0, 1.0};
  root.effectors[1] = {SourceKind::kConstant, Scope::kSelf, 0, 0, 0.0};

  BlockNode leg;
  leg.size = {1.0, 0.5, 0.5};
  leg.joint = JointType::kHinge;
  leg.dof_min = {-1.0, -0.25};
  leg.dof_max = {1.0, 0.25};
  leg.recursion_limit = 1;
  leg.effectors[0] = {SourceKind::kNeuron, Scope::kParent, 0, 0, -2.0};
  leg.effectors[1] = {SourceKind::kSensor, Scope::kSelf, 0, 0, 0.125};
  g.nodes = {root, leg};
  return g;
}

std::string TwoBlocksText() {
  return R"(# written by hand
forage-genome 1
node 0 size 2 1 0.5 joint hinge dof0 -0.5 0.5 dof1 -0.5 0.5 recursion 1
  connection 0 to 1 face px u 0 v 0 orientation 0 scale 1 reflect no terminal no
  neuron 0 type Wave period 1.5 phase 0.25   # a pacemaker
    input 0 kind sensor scope global branch 0 index 1 weight 0.5
  effector 0 kind neuron scope self branch 0 index 0 weight 1
  effector 1 kind constant scope self branch 0 index 0 weight 0
node 1 size 1 0.5 0.5 joint hinge dof0 -1 1 dof1 -0.25 0.25 recursion 1
  effector 0 kind neuron scope parent branch 0 index 0 weight -2
  effector 1 kind sensor scope self branch 0 index 0 weight 0.125
global
)";
}

namespace {

std::string SourceFile(const std::string& path) {
  std::ifstream in(std::string(FORAGE_SOURCE_DIR) + "/" + path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

Genome DataGenome(const std::string& file) {
  Result<Genome> g = DecodeText(SourceFile("tests/data/" + file), file);
  EXPECT_TRUE(g.ok()) << g.status().message();
  return g.ok() ? *g : Genome{};
}

}  // namespace

Genome ReferenceWalker() {
  return DataGenome("reference-walker.genome");
}

Genome Stage1Steerer() {
  return DataGenome("stage1-steerer.genome");
}

Genome DemoForager() {
  return DataGenome("demo-forager.genome");
}

const Description& ShippedDescription(const std::string& file) {
  static std::map<std::string, Description> parsed;
  auto found = parsed.find(file);
  if (found == parsed.end()) {
    Result<Description> d = ParseDescription(SourceFile("descriptions/" + file), file);
    EXPECT_TRUE(d.ok()) << d.status().message();
    found = parsed.emplace(file, d.ok() ? *d : Description{}).first;
  }
  return found->second;
}

}  // namespace forage::test
