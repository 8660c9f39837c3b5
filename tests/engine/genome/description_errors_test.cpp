// Broken description files, one case a row: each must give a message naming the file, the
// line (and column where there is one) and what was expected; never a crash or a hang.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "engine/genome/description.h"

namespace forage {
namespace {

struct Case {
  const char* name;
  std::string text;
  std::string expected_location;  // "bad.desc:LINE" or "bad.desc:LINE:COL"
  std::string expected_message;   // a fragment of the explanation
};

std::string Default() {
  return std::string(default_description_text());
}

// The default text with its first `from` replaced by `to`.
std::string Edit(const std::string& from, const std::string& to) {
  std::string text = Default();
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// 1-based line of the first occurrence of `needle` in the default text.
int LineOf(const std::string& needle) {
  const std::string text = Default();
  const size_t at = text.find(needle);
  int line = 1;
  for (size_t i = 0; i < at; ++i) line += text[i] == '\n';
  return line;
}

std::string At(const std::string& needle) {
  return "bad.desc:" + std::to_string(LineOf(needle));
}

std::vector<Case> Cases() {
  const std::string size_x = "  real size_x 0.1..1.0 init uniform mutate gauss 0.1";
  return {
      {"Empty", "", "bad.desc:1:1", "empty description"},
      {"OnlyComments", "# nothing here\n\n", "bad.desc:3:1", "empty description"},
      {"BinaryGarbage",
       std::string("\x7f"
                   "ELF\x02\x01\x01\0\0",
                   9),
       "bad.desc:1:1", "unexpected byte 0x7F"},
      {"NulByte", std::string("description \"x\" version 1\n\0", 27), "bad.desc:2:1", "NUL byte"},
      {"InvalidUtf8InComment", Edit("# The genome", "# The \xC3\x28 genome"), "bad.desc:1:7",
       "invalid UTF-8"},
      {"NonAsciiOutsideComment", Edit("count 2..4", "count 2..4 \xC3\xA9"), At("count 2..4"),
       "unexpected byte 0xC3"},
      {"NewerLanguageVersion", Edit("version 1", "version 2"), At("version 1"),
       "newer than this forage reads"},
      {"MissingHeader", "part node {\n}\n", "bad.desc:1:1",
       "expected 'description \"NAME\" version N' first"},
      {"UnknownTopKeyword", Edit("rate 0.01 ", "rat 0.01 "), At("rate 0.01 ") + ":1",
       "expected 'rate', 'limit', 'part', 'neuron' or 'controller'"},
      {"UnknownPartKeyword", Edit("  limit 8\n", "  maximum 8\n"), At("  limit 8\n") + ":3",
       "unknown keyword 'maximum'"},
      {"UnknownPart", Edit("part node {", "part nodes {"), At("part node {") + ":6",
       "unknown part 'nodes'"},
      {"UnknownField", Edit("real size_x", "real size_w"), At("real size_x") + ":8",
       "unknown field 'size_w'"},
      {"FieldOfWrongKind", Edit("int recursion", "real recursion"), At("int recursion") + ":3",
       "is a int field"},
      {"UnknownOption", Edit("joint hinge:1", "joint hing:1"), At("joint hinge:1") + ":16",
       "unknown option 'hing'"},
      {"UnknownNeuronType", Edit("neuron Sum 1", "neuron Summ 1"), At("neuron Sum 1") + ":8",
       "unknown neuron type 'Summ'"},
      {"CtrnnTypeInASimsDescription", Edit("neuron Sum 1\n", "neuron Ctrnn 1\n"),
       At("neuron Sum 1") + ":8", "'Ctrnn' belongs to the ctrnn controller"},
      {"SimsTypeInACtrnnDescription", Edit("rate 0.01 ", "controller ctrnn\nrate 0.01 "),
       "bad.desc:" + std::to_string(LineOf("neuron Sum 1") + 1) + ":8",
       "'Sum' belongs to the sims controller, but this description's controller is ctrnn"},
      {"UnknownController", Edit("rate 0.01 ", "controller brainy\nrate 0.01 "),
       At("rate 0.01 ") + ":12",
       "unknown controller 'brainy' (expected one of: sims, ctrnn, or a loaded plugin's)"},
      {"ControllerAfterTheNeurons",
       Edit("neuron Constant 1 {", "controller sims\nneuron Constant 1 {"),
       At("neuron Constant 1 {") + ":1", "'controller' comes before the 'neuron' lines"},
      {"ControllerTwice", Edit("rate 0.01 ", "controller sims\ncontroller sims\nrate 0.01 "),
       "bad.desc:" + std::to_string(LineOf("rate 0.01 ") + 1) + ":1", "'controller' appears again"},
      {"MissingNeuronParam",
       Edit("neuron Constant 1 {\n  real value -1..1 init uniform mutate gauss 0.2\n}",
            "neuron Constant 1"),
       At("neuron Constant 1") + ":8", "needs its parameter 'value'"},
      {"NaN",
       Edit("0.1..1.0 init uniform mutate gauss 0.1", "nan..1.0 init uniform mutate gauss 0.1"),
       At(size_x) + ":15", "expected the low end of the range (a number), found 'nan'"},
      {"Infinity", Edit("mutate gauss 0.1\n", "mutate gauss inf\n"), At(size_x) + ":50",
       "found 'inf'"},
      {"Overflow",
       Edit("0.1..1.0 init uniform mutate gauss 0.1", "0.1..1e400 init uniform mutate gauss 0.1"),
       At(size_x) + ":20", "'1e400' is not a finite double"},
      {"LocaleComma", Edit("mutate gauss 0.1\n", "mutate gauss 0,1\n"), At(size_x) + ":50",
       "'0,1' is not a number"},
      {"RateAboveOne", Edit("rate 0.01 ", "rate 1.5 "), At("rate 0.01 ") + ":6",
       "mutation rate 1.5 is outside [0, 1]"},
      {"SizeNotPositive", Edit("real size_x 0.1..1.0", "real size_x -0.1..1.0"), At(size_x) + ":3",
       "must be positive"},
      {"EmptyRange", Edit("real size_x 0.1..1.0", "real size_x 1.0..0.1"), At(size_x) + ":15",
       "is empty"},
      {"JointMinAboveMax", Edit("real dof0_min -1.5..-0.1", "real dof0_min -1.5..0.5"),
       At("real dof0_min"), "minimum must never exceed its maximum"},
      {"JointBeyondPi", Edit("real dof0_max 0.1..1.5", "real dof0_max 0.1..4"),
       At("real dof0_max") + ":3", "leaves the engine's bounds"},
      {"RecursionBeyondLimit", Edit("int recursion 1..3", "int recursion 1..100"),
       At("int recursion") + ":3", "leaves the engine's bounds 1..16"},
      {"HugeCount", Edit("count 2..4", "count 2..1000000000"), At("count 2..4") + ":12",
       "exceeds the hard limit of 64"},
      {"CountBeyond64Bits", Edit("count 2..4", "count 2..99999999999999999999"),
       At("count 2..4") + ":12", "not an integer within 64 bits"},
      {"CountAboveLimit", Edit("count 2..4", "count 2..9"), At("part node {"),
       "exceeds its limit 8"},
      {"NodeCountZero", Edit("count 2..4", "count 0..4"), At("count 2..4") + ":9",
       "below its minimum 1"},
      {"HugeBlockCap", Edit("limit blocks 24", "limit blocks 1000000000"),
       At("limit blocks 24") + ":14", "outside [2, 1024]"},
      {"DuplicatePart", Edit("part connection {", "part node {"), At("part connection {") + ":6",
       "declared twice"},
      {"DuplicateField", Edit("real size_y 0.1..1.0", "real size_x 0.1..1.0"),
       At("real size_y") + ":8", "declared twice"},
      {"DuplicateOption", Edit("joint hinge:1 universal:1", "joint hinge:1 hinge:1"),
       At("joint hinge:1") + ":24", "given twice"},
      {"MissingField", Edit("  real size_z 0.1..1.0 init uniform mutate gauss 0.1\n", ""),
       At("part node {"), "does not declare field 'size_z'"},
      {"MissingPart", Edit("part effector {", "part effector_gone {"), At("part effector {") + ":6",
       "unknown part"},
      {"UnclosedPart", "description \"x\" version 1\npart node {\n  count 2..4\n", "bad.desc:4:1",
       "part 'node' opened at line 2 is not closed"},
      {"NestedPart", Edit("  count 2..4 ", "  part connection {\n"), At("count 2..4"),
       "parts cannot nest"},
      {"DeepNesting",
       "description \"x\" version 1\n" +
           [] {
             std::string s;
             for (int i = 0; i < 50000; ++i) s += "part node {\n";
             return s;
           }(),
       "bad.desc:3:1", "parts cannot nest"},
      {"TrailingGarbage", Edit("limit blocks 24", "limit blocks 24 extra"),
       At("limit blocks 24") + ":17", "expected the end of the line"},
      {"GaussOnChoice",
       Edit("hinge:1 universal:1 mutate resample", "hinge:1 universal:1 mutate gauss 1"),
       At("joint hinge:1"), "does not apply to choice field"},
      {"StepTooLarge", Edit("mutate step 1", "mutate step 1000000000"), At("mutate step 1"),
       "outside [1, 1000000]"},
      {"NegativeWeight", Edit("neuron Sum 1", "neuron Sum -1"), At("neuron Sum 1") + ":12",
       "negative"},
      {"EffectorHasNoCount", Edit("part effector {", "part effector {\n  count 1..2"),
       "bad.desc:" + std::to_string(LineOf("part effector {") + 1) + ":3", "has no count"},
      {"UnterminatedString", Edit("\"sims-walker\"", "\"sims-walker"),
       At("\"sims-walker\"") + ":13", "unterminated string"},
      {"ScopeHasItsOwnRule",
       Edit("scope self:4 parent:1 child:1 global:2",
            "scope self:4 parent:1 child:1 global:2 rate 0.5"),
       At("scope self:4 parent:1 child:1 global:2") + ":49", "mutates as one site"},
      {"InitValueOutOfRange",
       Edit("real size_x 0.1..1.0 init uniform", "real size_x 0.1..1.0 init value 7"),
       At(size_x) + ":35", "outside the field's range"},
  };
}

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.name;
}

class DescriptionErrors : public ::testing::TestWithParam<Case> {};

TEST_P(DescriptionErrors, NamesWhereAndWhat) {
  const Case& c = GetParam();
  Result<Description> d = ParseDescription(c.text, "bad.desc");
  ASSERT_FALSE(d.ok()) << c.name << " parsed";
  const std::string& message = d.status().message();
  EXPECT_EQ(message.rfind(c.expected_location, 0), 0u) << message;
  EXPECT_NE(message.find(c.expected_message), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(Catalogue, DescriptionErrors, ::testing::ValuesIn(Cases()),
                         [](const ::testing::TestParamInfo<Case>& param) {
                           return param.param.name;
                         });

TEST(DescriptionErrors, OversizedTextIsRefusedBeforeParsing) {
  const std::string huge(2 << 20, '#');
  Result<Description> d = ParseDescription(huge, "huge.desc");
  ASSERT_FALSE(d.ok());
  EXPECT_NE(d.status().message().find("exceeds the description size limit"), std::string::npos);
}

}  // namespace
}  // namespace forage
