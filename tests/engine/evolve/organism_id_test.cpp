// An organism id is one type from the command line to the store.
#include "engine/evolve/organism_id.h"

#include <gtest/gtest.h>

#include <limits>

namespace forage {
namespace {

TEST(OrganismId, ParsesAPositiveWholeNumber) {
  Result<OrganismId> id = OrganismId::Parse("7513", "organism");
  ASSERT_TRUE(id.ok());
  EXPECT_EQ(id->value(), 7513u);
  EXPECT_EQ(id->stored(), 7513);
  EXPECT_EQ(id->text(), "7513");
  EXPECT_EQ(OrganismId::Parse("9223372036854775807", "x")->stored(),
            std::numeric_limits<int64_t>::max());
}

TEST(OrganismId, RefusesWhatIsNoIdNamingTheText) {
  for (const char* bad : {"", "0", "-3", "12x", " 5", "1e3", "9223372036854775808", "best"}) {
    Result<OrganismId> id = OrganismId::Parse(bad, "--organism");
    ASSERT_FALSE(id.ok()) << bad;
    EXPECT_EQ(id.status().message(),
              std::string("--organism: '") + bad + "' is not an id (a positive integer)");
    EXPECT_FALSE(OrganismId::IfId(bad).has_value()) << bad;
  }
}

TEST(OrganismId, TellsAnIdFromAFileName) {
  EXPECT_EQ(OrganismId::IfId("42"), OrganismId(42));
  EXPECT_FALSE(OrganismId::IfId("creature.genome").has_value());
}

TEST(OrganismId, AStoredValueComesBackAsItWas) {
  for (int64_t v : {int64_t{1}, int64_t{-5}, std::numeric_limits<int64_t>::min()})
    EXPECT_EQ(OrganismId::Stored(v).stored(), v);
  EXPECT_TRUE(OrganismId().none());
  EXPECT_LT(OrganismId(3), OrganismId(4));
}

}  // namespace
}  // namespace forage
