// The organism's history figure, checked by the text it contains: a title naming the
// organism and run, the three legend entries, and round decade ticks on its log fitness axis.
#include "figure/plots.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace forage::figure {
namespace {

bool Has(const std::vector<std::string>& texts, const std::string& text) {
  return std::find(texts.begin(), texts.end(), text) != texts.end();
}

TEST(DescentFigure, NamesTheOrganismAndItsRunAndTicksAtDecades) {
  // An ancestor line from 3 to 80 over a run whose best reaches 95 and median starts at 0.5.
  const FitnessPoints descent{{0, 3}, {2, 20}, {5, 80}};
  const FitnessPoints best{{0, 5}, {1, 20}, {2, 30}, {3, 60}, {4, 70}, {5, 95}};
  const FitnessPoints median{{0, 0.5}, {1, 2}, {2, 4}, {3, 9}, {4, 12}, {5, 15}};
  const Figure f = DescentFigure("organism 7: its line of descent in run 2 (stage 'one')", descent,
                                 best, median, FigureSize{900, 400, 96});
  const std::vector<std::string> texts = f.Texts();
  EXPECT_TRUE(Has(texts, "organism 7: its line of descent in run 2 (stage 'one')"));
  for (const char* legend : {"its line of descent", "run best", "run median"})
    EXPECT_TRUE(Has(texts, legend)) << legend;
  // 0.5 to 95 on a log axis: ticks at 1, 10 and 100, no others between.
  for (const char* tick : {"1", "10", "100"}) EXPECT_TRUE(Has(texts, tick)) << tick;
  EXPECT_FALSE(Has(texts, "50"));
  EXPECT_TRUE(Has(texts, "generation"));
}

}  // namespace
}  // namespace forage::figure
