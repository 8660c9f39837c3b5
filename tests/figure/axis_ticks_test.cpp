// Axis ticks against hand-computed cases: round numbers, one label style per log axis, and
// time in the unit a reader expects.
#include "figure/axis_ticks.h"

#include <gtest/gtest.h>

namespace forage::figure {
namespace {

std::vector<std::string> Labels(const std::vector<Tick>& ticks) {
  std::vector<std::string> out;
  for (const Tick& t : ticks)
    out.push_back(t.superscript.empty() ? t.label : t.label + "^" + t.superscript);
  return out;
}

// Every label of an axis has the same decimals, those its step needs.
TEST(LinearTicks, FallOnOneTwoOrFiveTimesAPowerOfTen) {
  // 0..13.2 in about 6 parts: steps of 1, 2 and 5 give 13.2, 6.6 and 2.64 parts; 2 is nearest.
  EXPECT_EQ(Labels(LinearTicks(0, 13.2)),
            (std::vector<std::string>{"0", "2", "4", "6", "8", "10", "12"}));
  EXPECT_EQ(Labels(LinearTicks(0, 12)),
            (std::vector<std::string>{"0", "2", "4", "6", "8", "10", "12"}));
  EXPECT_EQ(Labels(LinearTicks(0, 1)),
            (std::vector<std::string>{"0.0", "0.2", "0.4", "0.6", "0.8", "1.0"}));
  EXPECT_EQ(Labels(LinearTicks(-1, 1, 4)),
            (std::vector<std::string>{"-1.0", "-0.5", "0.0", "0.5", "1.0"}));
  EXPECT_EQ(Labels(LinearTicks(0, 600)),
            (std::vector<std::string>{"0", "100", "200", "300", "400", "500", "600"}));
  EXPECT_EQ(Labels(LinearTicks(0.013, 0.041, 3)),
            (std::vector<std::string>{"0.02", "0.03", "0.04"}));
}

TEST(LinearTicks, NeverWriteTheCensusTicksOfOld) {
  // A census axis that once read 4.4 / 8.8 / 13.2.
  for (const Tick& t : LinearTicks(0, 22)) {
    EXPECT_EQ(t.label.find('.'), std::string::npos) << t.label;
  }
}

TEST(RoundedRange, EndsOnTicks) {
  EXPECT_EQ(RoundedRange(0, 13.2), (std::pair<double, double>{0, 14}));
  EXPECT_EQ(RoundedRange(3, 57), (std::pair<double, double>{0, 60}));
}

TEST(LogTicks, PlainNumbersWhenEveryDecadeIsShort) {
  EXPECT_EQ(Labels(LogTicks(0.5, 300)),
            (std::vector<std::string>{"0.1", "1", "10", "100", "1000"}));
  EXPECT_EQ(Labels(LogTicks(1, 10)), (std::vector<std::string>{"1", "10"}));
  EXPECT_EQ(Labels(LogTicks(0.002, 0.002)), (std::vector<std::string>{"0.001", "0.01"}));
}

TEST(LogTicks, PowersForTheWholeAxisWhenOneDecadeIsLong) {
  // 10000 and 1e6 on one axis once: now every label is a power.
  EXPECT_EQ(Labels(LogTicks(5000, 2e6)),
            (std::vector<std::string>{"10^3", "10^4", "10^5", "10^6", "10^7"}));
  EXPECT_EQ(Labels(LogTicks(1e-6, 1e-4)), (std::vector<std::string>{"10^-6", "10^-5", "10^-4"}));
}

TEST(LogTicks, ThinManyDecades) {
  const std::vector<Tick> t = LogTicks(1e-10, 1e10);
  ASSERT_EQ(t.size(), 11u);  // 21 decades, every second
  EXPECT_EQ(t.front().superscript, "-10");
  EXPECT_EQ(t[1].superscript, "-8");
}

TEST(TimeAxis, SecondsMinutesOrHours) {
  TimeTicks s = TimeAxis(120);
  EXPECT_EQ(s.unit, "s");
  EXPECT_EQ(Labels(s.ticks), (std::vector<std::string>{"0", "20", "40", "60", "80", "100", "120"}));
  TimeTicks m = TimeAxis(600);
  EXPECT_EQ(m.unit, "min");
  EXPECT_EQ(Labels(m.ticks), (std::vector<std::string>{"0", "2", "4", "6", "8", "10"}));
  EXPECT_EQ(m.ticks[1].value, 120);
  TimeTicks h = TimeAxis(36000);
  EXPECT_EQ(h.unit, "h");
  EXPECT_EQ(Labels(h.ticks), (std::vector<std::string>{"0", "2", "4", "6", "8", "10"}));
  TimeTicks half = TimeAxis(0.5);
  EXPECT_EQ(half.unit, "s");
  EXPECT_EQ(Labels(half.ticks),
            (std::vector<std::string>{"0.0", "0.1", "0.2", "0.3", "0.4", "0.5"}));
}

}  // namespace
}  // namespace forage::figure
