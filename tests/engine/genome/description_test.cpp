#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "engine/genome/description.h"
#include "engine/genome/genome_codec.h"
#include "engine/genome/limits.h"
#include "engine/genome/variation.h"

namespace forage {
namespace {

std::string ReadSourceFile(const std::string& relative) {
  std::ifstream in(std::string(FORAGE_SOURCE_DIR) + "/" + relative);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(DefaultDescription, IsTheShippedFileCompiledIn) {
  EXPECT_EQ(default_description_text(), ReadSourceFile("descriptions/sims-walker.desc"));
}

TEST(DefaultDescription, ParsesWithTheDocumentedValues) {
  const Description& d = DefaultDescription();
  EXPECT_EQ(d.name, "sims-walker");
  EXPECT_EQ(d.rate, 0.01);  // docs/protocol.md section 6: 1 % per-site mutation
  EXPECT_EQ(d.block_cap, 24u);
  EXPECT_EQ(d.node.count_lo, 2u);
  EXPECT_EQ(d.node.count_hi, 4u);
  EXPECT_EQ(d.node.limit, 8u);
  EXPECT_EQ(d.node.field("size_x").lo, 0.1);
  EXPECT_EQ(d.node.field("size_x").hi, 1.0);
  EXPECT_EQ(d.node.field("size_x").mutate, MutateKind::kGauss);
  EXPECT_EQ(d.node.field("size_x").mutate_arg, 0.1);
  EXPECT_EQ(d.node.field("recursion").kind, FieldKind::kInt);
  EXPECT_EQ(d.node.field("recursion").mutate, MutateKind::kStep);
  EXPECT_EQ(d.connection.field("reflect").weights, (std::vector<double>{3, 1}));
  EXPECT_EQ(d.input.field("weight").init, InitKind::kNormal);
  EXPECT_EQ(d.input.field("weight").init_b, 1.0);
  // Every neuron type of docs/protocol.md section 2 is available to evolution: all 24 of the
  // sims controller's, and not the CTRNN's.
  EXPECT_EQ(d.controller, "sims");
  EXPECT_EQ(d.neuron_types.size(), 24u);
  EXPECT_EQ(d.TypeSpec(NeuronType::kCtrnn), nullptr);
  const NeuronTypeSpec* wave = d.TypeSpec(NeuronType::kWave);
  ASSERT_NE(wave, nullptr);
  EXPECT_EQ(wave->weight, 2.0);
  ASSERT_EQ(wave->params.size(), 2u);
  EXPECT_EQ(wave->params[0].name, "period");
  EXPECT_EQ(wave->params[0].lo, 0.3);
}

TEST(Description, RatesResolveFieldThenPartThenGlobal) {
  std::string text(default_description_text());
  text.replace(text.find("part connection {\n"), 18, "part connection {\n  rate 0.5\n");
  text.replace(text.find("real u -1..1 init uniform mutate gauss 0.2"), 42,
               "real u -1..1 init uniform mutate gauss 0.2 rate 0.25");
  Result<Description> d = ParseDescription(text, "edited.desc");
  ASSERT_TRUE(d.ok()) << d.status().message();
  EXPECT_EQ(d->SiteRate(d->connection, d->connection.field("u")), 0.25);
  EXPECT_EQ(d->SiteRate(d->connection, d->connection.field("v")), 0.5);
  EXPECT_EQ(d->SiteRate(d->node, d->node.field("size_x")), 0.01);
}

// Changing a range, a rate, a count or a distribution needs no recompilation: an edited
// description text changes what is generated.
TEST(Description, EditedTextChangesGeneratedGenomes) {
  std::string text(default_description_text());
  text.replace(text.find("count 2..4"), 10, "count 5..5");
  text.replace(text.find("real size_x 0.1..1.0"), 20, "real size_x 0.5..0.5");
  Result<Description> d = ParseDescription(text, "edited.desc");
  ASSERT_TRUE(d.ok()) << d.status().message();
  for (uint64_t seed = 0; seed < 20; ++seed) {
    RandomStream stream(seed, Purpose::kRandomGenome);
    const Genome g = RandomGenome(*d, stream);
    // Five nodes drawn; random genomes connect every node, so none is collected.
    EXPECT_EQ(g.nodes.size(), 5u);
    for (const BlockNode& node : g.nodes) EXPECT_EQ(node.size[0], 0.5);
  }
}

TEST(Description, FileOrderOfNeuronTypesDoesNotMatter) {
  std::string text(default_description_text());
  const std::string sum = "neuron Sum 1\n";
  text.erase(text.find(sum), sum.size());
  text += sum;
  Result<Description> d = ParseDescription(text, "reordered.desc");
  ASSERT_TRUE(d.ok()) << d.status().message();
  RandomStream a(3, Purpose::kRandomGenome), b(3, Purpose::kRandomGenome);
  EXPECT_EQ(EncodeBinary(RandomGenome(*d, a)), EncodeBinary(RandomGenome(DefaultDescription(), b)));
}

}  // namespace
}  // namespace forage
