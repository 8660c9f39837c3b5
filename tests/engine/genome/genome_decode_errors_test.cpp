// Broken genome files, one case a row: each gives a message naming the file and the line
// (text) or byte (binary) and what is wrong; never a crash, a hang or a huge allocation.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "engine/genome/genome_codec.h"
#include "engine/genome/test_genomes.h"

namespace forage {
namespace {

struct TextCase {
  const char* name;
  std::string text;
  std::string expected_location;
  std::string expected_message;
};

std::string Edit(const std::string& from, const std::string& to) {
  std::string text = test::TwoBlocksText();
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::vector<TextCase> TextCases() {
  const std::string good = test::TwoBlocksText();
  return {
      {"Empty", "", "g.genome:1:1", "empty file"},
      {"OnlyHeader", "forage-genome 1\n", "g.genome:2", "truncated: the genome has no node"},
      {"TruncatedMidRecord", good.substr(0, good.find("dof1 -0.5")), "g.genome:3",
       "missing key 'dof1'"},
      {"TruncatedMidValue", good.substr(0, good.find(" 1 0.5 joint")), "g.genome:3",
       "truncated: key 'size' needs 3"},
      {"TruncatedBeforeEffectors",
       good.substr(0, good.find("  effector 0 kind neuron scope parent")), "g.genome:10",
       "has 0 effector line(s), expected 2"},
      {"BinaryGarbage", std::string("\x89PNG\r\n\x1a\n\0\0", 10), "g.genome:1", "invalid UTF-8"},
      {"NulInText", std::string("forage-genome 1\n\0", 17), "g.genome:1", "NUL byte"},
      {"NewerVersion", Edit("forage-genome 1", "forage-genome 7"), "g.genome:2:15",
       "format version 7 is newer"},
      {"NotAGenome", "hello world\n", "g.genome:1:1",
       "expected 'forage-genome 1' on the first line"},
      {"UnknownKeyword", Edit("global\n", "globals\n"), "g.genome:12:1",
       "unknown keyword 'globals'"},
      {"UnknownKey", Edit("recursion 1\n  connection", "recursions 1\n  connection"),
       "g.genome:3:61", "unknown key 'recursions'"},
      {"DuplicateKey", Edit("joint hinge dof0 -0.5", "joint hinge joint hinge dof0 -0.5"),
       "g.genome:3:33", "duplicate key 'joint'"},
      {"NaN", Edit("size 2 1 0.5", "size nan 1 0.5"), "g.genome:3:13",
       "'nan' is not a finite number"},
      {"Infinity", Edit("weight 0.5", "weight inf"), "g.genome:6:62",
       "'inf' is not a finite number"},
      {"Overflow", Edit("size 2 1 0.5", "size 1e400 1 0.5"), "g.genome:3:13",
       "'1e400' is not a finite number"},
      {"LocaleComma", Edit("period 1.5", "period 1,5"), "g.genome:5:29",
       "'1,5' is not a finite number"},
      {"SizeNotPositive", Edit("size 2 1 0.5", "size 2 -1 0.5"), "g.genome:3",
       "node[0].size: every extent must be finite, > 0"},
      {"UOutOfRange", Edit("u 0 v 0", "u 2 v 0"), "g.genome:4", "u and v must lie in [-1, 1]"},
      {"JointMinAboveMax", Edit("dof0 -1 1", "dof0 1 -1"), "g.genome:9",
       "joint minimum 1 exceeds maximum -1"},
      {"DanglingConnection", Edit("to 1 face", "to 7 face"), "g.genome:4",
       "dangling reference to node 7"},
      {"DanglingNeuron",
       Edit("scope self branch 0 index 0 weight 1", "scope self branch 0 index 3 weight 1"),
       "g.genome:7", "dangling reference: neuron 3"},
      {"DanglingBranch",
       Edit("kind neuron scope parent branch 0", "kind neuron scope child branch 2"), "g.genome:10",
       "dangling reference: branch 2"},
      {"RecursionBeyondLimit", Edit("0.25 0.25 recursion 1", "0.25 0.25 recursion 100"),
       "g.genome:9", "recursion limit 100 is outside [1, 16]"},
      {"HugeRecursion", Edit("0.25 0.25 recursion 1", "0.25 0.25 recursion 1000000000"),
       "g.genome:9", "recursion limit 1000000000"},
      {"DuplicateNodeId", Edit("node 1 size", "node 0 size"), "g.genome:9:6",
       "duplicate id: node 0 already exists"},
      {"GapInIds", Edit("node 1 size", "node 5 size"), "g.genome:9:6", "node 5 out of order"},
      {"HugeId", Edit("node 1 size", "node 1000000000 size"), "g.genome:9:6", "out of order"},
      {"WrongParamCount", Edit("period 1.5 phase 0.25", "period 1.5"), "g.genome:5",
       "missing key 'phase'"},
      {"UnknownNeuronType", Edit("type Wave", "type Wavelet"), "g.genome:5:17",
       "unknown neuron type 'Wavelet'"},
      {"MissingInputOfFixedArity",
       Edit("    input 0 kind sensor scope global branch 0 index 1 weight 0.5\n", ""), "g.genome:5",
       "Wave takes 1..1 inputs, has 0"},
      {"HashMismatch", good + "hash 00000000000000000000000000000000\n", "g.genome:13",
       "hash mismatch"},
      {"AfterHash", good + "hash 00000000000000000000000000000000\nnode 2\n", "g.genome:14:1",
       "nothing may follow the hash line"},
      {"TooManyNodes",
       [] {
         std::string s = "forage-genome 1\n";
         for (int i = 0; i < 70; ++i) {
           s += "node " + std::to_string(i) +
                " size 1 1 1 joint hinge dof0 0 0 dof1 0 0 recursion 1\n";
           s += "effector 0 kind constant scope self branch 0 index 0 weight 0\n";
           s += "effector 1 kind constant scope self branch 0 index 0 weight 0\n";
         }
         return s;
       }(),
       "g.genome:194:1", "more than 64 nodes"},
  };
}

void PrintTo(const TextCase& c, std::ostream* os) {
  *os << c.name;
}

class GenomeTextErrors : public ::testing::TestWithParam<TextCase> {};

TEST_P(GenomeTextErrors, NamesWhereAndWhat) {
  const TextCase& c = GetParam();
  Result<Genome> g = DecodeText(c.text, "g.genome");
  ASSERT_FALSE(g.ok()) << c.name << " decoded";
  const std::string& message = g.status().message();
  EXPECT_EQ(message.rfind(c.expected_location, 0), 0u) << message;
  EXPECT_NE(message.find(c.expected_message), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(Catalogue, GenomeTextErrors, ::testing::ValuesIn(TextCases()),
                         [](const ::testing::TestParamInfo<TextCase>& param) {
                           return param.param.name;
                         });

std::string GoodBinary() {
  const std::vector<uint8_t> b = EncodeBinary(test::TwoBlocks());
  return std::string(b.begin(), b.end());
}

struct BinaryCase {
  const char* name;
  std::string bytes;
  std::string expected_message;
};

std::string WithU32At(std::string bytes, size_t offset, uint32_t value) {
  for (int i = 0; i < 4; ++i) bytes[offset + i] = static_cast<char>(value >> (8 * i));
  return bytes;
}

std::vector<BinaryCase> BinaryCases() {
  const std::string good = GoodBinary();
  std::string nan_size = good;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::memcpy(&nan_size[9], &nan, 8);
  std::string bad_joint = good;
  bad_joint[9 + 24] = 9;
  return {
      {"Empty", "", "g.bin: not a forage genome"},
      {"WrongMagic", "FGNX\x01", "g.bin: not a forage genome"},
      {"NewerVersion", std::string("FGNM\x05", 5), "g.bin: genome format version 5 is newer"},
      {"TruncatedHeader", good.substr(0, 7),
       "g.bin: byte 5: truncated: expected 4 byte(s) of node count"},
      {"TruncatedMidNode", good.substr(0, 40),
       "g.bin: byte 34: truncated: expected 8 byte(s) of joint limit, 6 left"},
      {"TruncatedAtEnd", good.substr(0, good.size() - 1),
       "truncated: expected 4 byte(s) of global neuron count"},
      {"TrailingBytes", good + "xyz", "3 trailing byte(s)"},
      {"BillionNodes", WithU32At(good, 5, 1000000000),
       "g.bin: byte 5: node count 1000000000 exceeds the hard limit of 64"},
      {"NaNSize", nan_size, "g.bin: node[0].size: every extent must be finite"},
      {"UnknownJoint", bad_joint, "g.bin: byte 33: unknown joint type 9"},
  };
}

void PrintTo(const BinaryCase& c, std::ostream* os) {
  *os << c.name;
}

class GenomeBinaryErrors : public ::testing::TestWithParam<BinaryCase> {};

TEST_P(GenomeBinaryErrors, NamesWhereAndWhat) {
  const BinaryCase& c = GetParam();
  Result<Genome> g = DecodeBinary(c.bytes, "g.bin");
  ASSERT_FALSE(g.ok()) << c.name << " decoded";
  EXPECT_NE(g.status().message().find(c.expected_message), std::string::npos)
      << g.status().message();
}

INSTANTIATE_TEST_SUITE_P(Catalogue, GenomeBinaryErrors, ::testing::ValuesIn(BinaryCases()),
                         [](const ::testing::TestParamInfo<BinaryCase>& param) {
                           return param.param.name;
                         });

// Every single-byte corruption and every truncation of a valid binary genome either
// decodes to a structurally valid genome or is refused with a message; none crashes.
TEST(GenomeBinaryErrors, EveryTruncationAndByteFlipIsHandled) {
  const std::string good = GoodBinary();
  for (size_t n = 0; n < good.size(); ++n) {
    Result<Genome> g = DecodeBinary(good.substr(0, n), "g.bin");
    EXPECT_FALSE(g.ok()) << n;
  }
  for (size_t i = 0; i < good.size(); ++i) {
    for (int bit = 0; bit < 8; ++bit) {
      std::string bytes = good;
      bytes[i] = static_cast<char>(bytes[i] ^ (1 << bit));
      Result<Genome> g = DecodeBinary(bytes, "g.bin");
      if (g.ok()) {
        EXPECT_NE(ContentHash(*g), ContentHash(test::TwoBlocks()));
      } else {
        EXPECT_FALSE(g.status().message().empty());
      }
    }
  }
}

}  // namespace
}  // namespace forage
