// The CTRNN's genome part (descriptions/ctrnn-walker.desc): its genomes name their controller,
// hold only CTRNN neurons, vary within the description and survive both encodings.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <tuple>

#include "engine/genome/description.h"
#include "engine/genome/genome_check.h"
#include "engine/genome/genome_codec.h"
#include "engine/genome/test_genomes.h"
#include "engine/genome/variation.h"
#include "engine/rng/philox_stream.h"

namespace forage {
namespace {

Genome Random(uint64_t seed) {
  RandomStream s(seed, Purpose::kRandomGenome);
  return RandomGenome(test::ShippedDescription("ctrnn-walker.desc"), s);
}

void ExpectOnlyCtrnnNeurons(const Genome& g) {
  for (const BlockNode& node : g.nodes)
    for (const Neuron& n : node.neurons) EXPECT_EQ(n.type, NeuronType::kCtrnn);
  for (const Neuron& n : g.global_neurons) EXPECT_EQ(n.type, NeuronType::kCtrnn);
}

TEST(CtrnnGenome, TheShippedDescriptionDeclaresTheCtrnnController) {
  const Description& d = test::ShippedDescription("ctrnn-walker.desc");
  EXPECT_EQ(d.name, "ctrnn-walker");
  EXPECT_EQ(d.controller, "ctrnn");
  ASSERT_EQ(d.neuron_types.size(), 1u);
  const NeuronTypeSpec& spec = d.neuron_types[0];
  EXPECT_EQ(spec.type, NeuronType::kCtrnn);
  ASSERT_EQ(spec.params.size(), 3u);
  EXPECT_EQ(spec.params[0].name, "tau");
  EXPECT_EQ(spec.params[1].name, "bias");
  EXPECT_EQ(spec.params[2].name, "gain");
  // The body parts are the Sims walker's, field for field.
  const Description& sims = DefaultDescription();
  for (const auto& [a, b] : {std::pair{&d.node, &sims.node}, {&d.connection, &sims.connection}}) {
    ASSERT_EQ(a->fields.size(), b->fields.size());
    for (size_t f = 0; f < a->fields.size(); ++f) {
      EXPECT_EQ(a->fields[f].lo, b->fields[f].lo) << a->fields[f].name;
      EXPECT_EQ(a->fields[f].hi, b->fields[f].hi) << a->fields[f].name;
      EXPECT_EQ(a->fields[f].mutate_arg, b->fields[f].mutate_arg) << a->fields[f].name;
    }
    EXPECT_EQ(a->count_lo, b->count_lo);
    EXPECT_EQ(a->limit, b->limit);
  }
}

TEST(CtrnnGenome, RandomGenomesAndTheirOffspringStayCtrnnGenomes) {
  RandomStream stream(7, Purpose::kTest);
  for (uint64_t seed = 0; seed < 200; ++seed) {
    Genome g = Random(seed);
    EXPECT_EQ(g.controller, "ctrnn");
    ExpectOnlyCtrnnNeurons(g);
    ASSERT_TRUE(CheckGenomeAgainst(g, test::ShippedDescription("ctrnn-walker.desc")).ok())
        << CheckGenomeAgainst(g, test::ShippedDescription("ctrnn-walker.desc")).message();
    for (int k = 0; k < 5; ++k)
      (void)Mutate(g, test::ShippedDescription("ctrnn-walker.desc"), stream);
    ASSERT_TRUE(CheckGenomeAgainst(g, test::ShippedDescription("ctrnn-walker.desc")).ok())
        << CheckGenomeAgainst(g, test::ShippedDescription("ctrnn-walker.desc")).message();
    const Genome other = Random(seed + 1000);
    for (const RecombinationResult& r :
         {Crossover(g, other, test::ShippedDescription("ctrnn-walker.desc"), stream),
          Graft(g, other, test::ShippedDescription("ctrnn-walker.desc"), stream)}) {
      EXPECT_EQ(r.child.controller, "ctrnn");
      ExpectOnlyCtrnnNeurons(r.child);
      EXPECT_TRUE(CheckGenomeAgainst(r.child, test::ShippedDescription("ctrnn-walker.desc")).ok())
          << CheckGenomeAgainst(r.child, test::ShippedDescription("ctrnn-walker.desc")).message();
    }
  }
}

TEST(CtrnnGenome, BothEncodingsRoundTripAndNameTheController) {
  for (uint64_t seed = 0; seed < 100; ++seed) {
    const Genome g = Random(seed);
    const std::vector<uint8_t> bytes = EncodeBinary(g);
    // "FGNM", version 2, then the controller's name with its length.
    ASSERT_GT(bytes.size(), 11u);
    EXPECT_EQ(bytes[4], 2);
    EXPECT_EQ(bytes[5], 5);
    EXPECT_EQ(std::string(bytes.begin() + 6, bytes.begin() + 11), "ctrnn");
    const std::string_view view(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    Result<Genome> back = DecodeBinary(view, "g.bin");
    ASSERT_TRUE(back.ok()) << back.status().message();
    EXPECT_EQ(*back, g);
    const std::string text = EncodeText(g);
    EXPECT_EQ(text.rfind("forage-genome 2\ncontroller ctrnn\nnode 0 ", 0), 0u) << text;
    Result<Genome> parsed = DecodeText(text, "g.genome");
    ASSERT_TRUE(parsed.ok()) << parsed.status().message();
    EXPECT_EQ(*parsed, g);
    EXPECT_EQ(EncodeText(*parsed), text);
  }
}

TEST(CtrnnGenome, SimsGenomesKeepFormatVersionOne) {
  RandomStream s(3, Purpose::kRandomGenome);
  const Genome g = RandomGenome(DefaultDescription(), s);
  EXPECT_EQ(EncodeBinary(g)[4], 1);
  EXPECT_EQ(EncodeText(g).rfind("forage-genome 1\nnode 0 ", 0), 0u);
}

TEST(CtrnnGenome, MalformedControllerNamesAreRefused) {
  const Genome g = Random(1);
  const std::string text = EncodeText(g);
  struct Case {
    std::string from, to, message;
  } cases[] = {
      {"controller ctrnn\n", "controller brainy\n", "g.genome:2:12: unknown controller 'brainy'"},
      {"controller ctrnn\n", "", "name their controller first"},
      {"controller ctrnn\n", "controller sims\n", "a sims genome is written as format version 1"},
      {"forage-genome 2\n", "forage-genome 1\n", "needs format version 2"},
      {"forage-genome 2\ncontroller ctrnn\n", "forage-genome 1\n",
       "Ctrnn is a neuron of the ctrnn controller, but the genome's controller is sims"},
  };
  for (const Case& c : cases) {
    std::string edited = text;
    edited.replace(edited.find(c.from), c.from.size(), c.to);
    edited = edited.substr(0, edited.find("hash "));  // the content changed
    Result<Genome> r = DecodeText(edited, "g.genome");
    ASSERT_FALSE(r.ok()) << c.to;
    EXPECT_NE(r.status().message().find(c.message), std::string::npos) << r.status().message();
  }
  std::vector<uint8_t> bytes = EncodeBinary(g);
  bytes[5] = 0;  // a controller name of length 0
  Result<Genome> r = DecodeBinary(
      std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), "g.bin");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("g.bin: byte 5: controller name length 0"), std::string::npos)
      << r.status().message();
  bytes = EncodeBinary(g);
  bytes[6] = '\n';  // a control character in the name is refused, never echoed
  r = DecodeBinary(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()),
                   "g.bin");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("g.bin: byte 6: a controller name holds only"),
            std::string::npos)
      << r.status().message();
  bytes = EncodeBinary(g);
  bytes[6] = 'x';  // "xtrnn": well formed, but no such controller
  r = DecodeBinary(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()),
                   "g.bin");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("unknown controller 'xtrnn'"), std::string::npos)
      << r.status().message();
  // A ctrnn genome checked against the Sims description names both controllers.
  const Status s = CheckGenomeAgainst(g, DefaultDescription());
  EXPECT_NE(s.message().find("the genome's controller is ctrnn, but description \"sims-walker\" "
                             "evolves sims"),
            std::string::npos)
      << s.message();
}

}  // namespace
}  // namespace forage

namespace forage {
namespace {

// A ctrnn genome's text with its controller line naming `controller` instead, unhashed.
std::string Renamed(const std::string& controller) {
  std::string text = EncodeText(Random(4));
  const std::string line = "controller ctrnn\n";
  text.replace(text.find(line), line.size(), "controller " + controller + "\n");
  return text.substr(0, text.find("hash "));
}

TEST(ControllerNames, APluginsControllerBuildsFromABuiltinsNeurons) {
  ASSERT_TRUE(AddControllerName("test-tanh", "ctrnn").ok());
  EXPECT_TRUE(AddControllerName("test-tanh", "ctrnn").ok());  // again: a no-op
  EXPECT_EQ(NeuronFamily("test-tanh"), "ctrnn");
  EXPECT_EQ(NeuronFamily("sims"), "sims");
  EXPECT_EQ(NeuronFamily("nobody-added-it"), "");
  EXPECT_TRUE(IsControllerName("test-tanh"));
  const std::vector<std::string> names = ControllerNames();
  EXPECT_NE(std::find(names.begin(), names.end(), "test-tanh"), names.end());
  for (const auto& [name, family, why] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"test-tanh", "sims", "was added with the ctrnn neurons already"},
           {"sims", "ctrnn", "is a built-in's name"},
           {"test-other", "nope", "which is no built-in controller"},
           {"Bad-Name", "ctrnn", "is not 1-32 of a-z"},
           {std::string(33, 'a'), "ctrnn", "is not 1-32 of a-z"}}) {
    const Status s = AddControllerName(name, family);
    EXPECT_FALSE(s.ok()) << name;
    EXPECT_NE(s.message().find(why), std::string::npos) << s.message();
  }
  // Its genomes carry the ctrnn's neurons and are checked as the ctrnn's are.
  Result<Genome> g = DecodeText(Renamed("test-tanh"), "g.genome");
  ASSERT_TRUE(g.ok()) << g.status().message();
  EXPECT_EQ(g->controller, "test-tanh");
  ASSERT_TRUE(AddControllerName("test-sims-family", "sims").ok());
  Result<Genome> wrong = DecodeText(Renamed("test-sims-family"), "g.genome");
  ASSERT_FALSE(wrong.ok());
  EXPECT_NE(wrong.status().message().find("Ctrnn is a neuron of the ctrnn controller"),
            std::string::npos)
      << wrong.status().message();
}

TEST(ControllerNames, AStoredGenomeMayNameAControllerNoOneAdded) {
  const std::string text = Renamed("not-loaded");
  EXPECT_FALSE(DecodeText(text, "g.genome").ok());
  {
    UnknownControllersAllowed reading;
    Result<Genome> g = DecodeText(text, "g.genome");
    ASSERT_TRUE(g.ok()) << g.status().message();
    EXPECT_EQ(g->controller, "not-loaded");
    EXPECT_FALSE(DecodeText(Renamed("Not A Name"), "g.genome").ok());  // still a name
  }
  EXPECT_FALSE(DecodeText(text, "g.genome").ok());
}

}  // namespace
}  // namespace forage
