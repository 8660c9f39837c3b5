// Control characters: found wherever they hide, and escaped so that nothing printed can
// drive a terminal.
#include <gtest/gtest.h>

#include "engine/util/text_checks.h"

namespace forage {
namespace {

TEST(ControlCharacters, FoundInEveryForm) {
  EXPECT_EQ(FirstControlCharacter("plain name"), std::string_view::npos);
  EXPECT_EQ(FirstControlCharacter("caf\xC3\xA9"), std::string_view::npos);  // é is fine
  EXPECT_EQ(FirstControlCharacter("a\nb"), 1u);
  EXPECT_EQ(FirstControlCharacter("ab\r"), 2u);
  EXPECT_EQ(FirstControlCharacter(std::string_view("a\0b", 3)), 1u);
  EXPECT_EQ(FirstControlCharacter("\x1b[2J"), 0u);
  EXPECT_EQ(FirstControlCharacter("del\x7f"), 3u);
  EXPECT_EQ(FirstControlCharacter("c1 \xC2\x85"), 3u);  // NEL, U+0085
}

TEST(ControlCharacters, EscapedForPrinting) {
  EXPECT_EQ(EscapeControl("a\nb\tc\r"), "a\\nb\\tc\\r");
  EXPECT_EQ(EscapeControl("\x1b[2J"), "\\x1b[2J");
  EXPECT_EQ(EscapeControl(std::string_view("x\0y", 3)), "x\\x00y");
  EXPECT_EQ(EscapeControl("\xC2\x9b"
                          "31m"),
            "\\u009b31m");
  EXPECT_EQ(EscapeControl("two\nlines", true), "two\nlines");
  EXPECT_EQ(EscapeControl("caf\xC3\xA9"), "caf\xC3\xA9");
}

TEST(ControlCharacters, ProblemNamesThePlace) {
  EXPECT_EQ(ControlCharacterProblem("fine", "experiment.name"), "");
  const std::string p = ControlCharacterProblem(
      "a\x1b"
      "b",
      "stage.toml: experiment.name");
  EXPECT_NE(p.find("stage.toml: experiment.name: a control character (\\x1b) at byte 1"),
            std::string::npos)
      << p;
}

}  // namespace
}  // namespace forage
