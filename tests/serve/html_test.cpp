// The server's HTML: what reaches a page from the store or the request is escaped, and only
// positive integer ids become links.
#include "serve/html.h"

#include <gtest/gtest.h>

#include "serve/brain_graph.h"

namespace forage::serve {
namespace {

TEST(Html, EscapeLeavesNoMarkupAndNoControlCharacters) {
  EXPECT_EQ(Escape("<script>alert('x') & \"y\"</script>"),
            "&lt;script&gt;alert('x') &amp; &quot;y&quot;&lt;/script&gt;");
  EXPECT_EQ(Escape(std::string("a\0b\x1b[31mc\x7f", 10)), "ab[31mc");
  EXPECT_EQ(Escape("line\nnext\ttab"), "line\nnext\ttab");
}

TEST(Html, UrlComponentEncodesEverythingButTheUnreserved) {
  EXPECT_EQ(UrlComponent("SELECT * FROM x;"), "SELECT%20%2A%20FROM%20x%3B");
  EXPECT_EQ(UrlComponent("a-b_c.d~"), "a-b_c.d~");
}

TEST(Html, TablesLinkPositiveIdsOnly) {
  store::Table t{{"id", "run_id", "parent1", "fitness", "name"}, {}};
  t.rows.push_back({int64_t{7}, int64_t{2}, std::monostate{}, 1.5, std::string("<b>")});
  t.rows.push_back({int64_t{0}, int64_t{-1}, int64_t{7}, 0.0, std::string("x")});
  const std::string html = TableHtml(t, "organism");
  EXPECT_NE(html.find("<a href=\"/organism/7\">7</a>"), std::string::npos);
  EXPECT_NE(html.find("<a href=\"/run/2\">2</a>"), std::string::npos);
  EXPECT_EQ(html.find("/organism/0"), std::string::npos);
  EXPECT_EQ(html.find("/run/-1"), std::string::npos);
  EXPECT_NE(html.find("&lt;b&gt;"), std::string::npos);
  EXPECT_EQ(html.find("<b>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"n\">1.5</td>"), std::string::npos);
}

TEST(Html, PagesCarryTheirTitleEscaped) {
  const std::string page = PageHtml("organism <7>", "<p>body</p>");
  EXPECT_NE(page.find("<title>organism &lt;7&gt; - forage</title>"), std::string::npos);
  EXPECT_NE(page.find("<p>body</p>"), std::string::npos);
}

// A hand-made wiring: one food sensor into one neuron into one effector, and a negative
// connection from the neuron to itself.
TEST(BrainGraph, DrawsEveryReadSensorNeuronEffectorAndConnection) {
  Wiring w;
  w.sensors.blocks = 2;
  w.sensors.local_count = 3;
  w.sensors.global_count = 2;
  w.reads_sensor.assign(w.sensors.size(), false);
  w.reads_sensor[6] = true;  // global 0: food
  w.reads_sensor[1] = true;  // block 0, sensor 1
  NeuronInstance n;
  n.type = NeuronType::kSum;
  n.block = 1;
  n.inputs = {{ResolvedInput::Kind::kSensor, 6, 0.5},
              {ResolvedInput::Kind::kSensor, 1, 1.0},
              {ResolvedInput::Kind::kNeuron, 0, -2.0}};
  w.neurons = {n};
  w.effectors = {{ResolvedInput::Kind::kNeuron, 0, 1.0}};
  w.effector_block = {1};
  w.effector_dof = {0};
  const figure::Figure f = BrainGraph(w, {6, 7});
  const std::vector<std::string> texts = f.Texts();
  for (const char* label : {"food 1", "block 0 s1", "0 Sum (b1)", "joint 1 dof 0",
                            "sensors read (2)", "neurons (1)", "effectors (1)"})
    EXPECT_NE(std::find(texts.begin(), texts.end(), label), texts.end()) << label;
  size_t lines = 0, dashed = 0;
  for (const figure::Mark& m : f.marks) {
    if (const auto* l = std::get_if<figure::LineMark>(&m)) {
      ++lines;
      dashed += l->dashed;
      if (l->dashed) {
        EXPECT_EQ(l->colour, (figure::Colour{213, 94, 0}));  // negative: orange
      }
    }
  }
  EXPECT_EQ(lines, 4u);  // two sensors in, the loop, the effector
  EXPECT_EQ(dashed, 1u);
}

}  // namespace
}  // namespace forage::serve
