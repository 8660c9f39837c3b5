// Named enums: each list is the enum's every value, in stored order, with distinct names that
// parse back; the values stored in genomes and stores never move.
#include "engine/util/named_enum.h"

#include <gtest/gtest.h>

#include <set>

#include "engine/brain/wiring.h"
#include "engine/evolve/evolution.h"
#include "engine/evolve/experiment_config.h"
#include "engine/genome/description.h"
#include "engine/genome/genome.h"
#include "engine/genome/mutation_event.h"
#include "engine/genome/neuron_type.h"
#include "engine/sim/evaluation.h"
#include "engine/sim/evaluation_spec.h"

namespace forage {
namespace {

template <typename E>
void ExpectWhole(size_t count) {
  ASSERT_EQ(EnumCount<E>(), count);
  std::set<std::string_view> names;
  for (size_t i = 0; i < count; ++i) {
    const E value = static_cast<E>(i);
    EXPECT_EQ(static_cast<size_t>(NamesOf(E{})[i].value), i) << "values run 0, 1, 2, ...";
    const std::string_view name = EnumName(value);
    EXPECT_TRUE(names.insert(name).second) << name << " twice";
    EXPECT_EQ(EnumFromName<E>(name), std::optional<E>(value));
  }
  EXPECT_FALSE(EnumFromName<E>("no such name").has_value());
  EXPECT_EQ(EnumName(static_cast<E>(count)), "?");
  EXPECT_FALSE(IsEnumValue<E>(count));
}

TEST(NamedEnum, EveryListIsWholeAndParsesBack) {
  ExpectWhole<JointType>(2);
  ExpectWhole<Face>(6);
  ExpectWhole<SourceKind>(3);
  ExpectWhole<Scope>(4);
  ExpectWhole<Outcome>(3);
  ExpectWhole<Operator>(5);
  ExpectWhole<SelectionMethod>(3);
  ExpectWhole<InvalidPolicy>(2);
  ExpectWhole<FoodAnchor>(2);
  ExpectWhole<ShuffleScope>(2);
  ExpectWhole<MutateKind>(4);
  ExpectWhole<EventKind>(7);
  ExpectWhole<FoodAblation>(3);
  ExpectWhole<NeuronType>(25);
}

TEST(NamedEnum, StoredValuesNeverMove) {
  // Genomes store these as numbers (docs/genome-format.md), stores the operator and outcome.
  EXPECT_EQ(static_cast<int>(NeuronType::kSum), 0);
  EXPECT_EQ(static_cast<int>(NeuronType::kConstant), 23);
  EXPECT_EQ(static_cast<int>(NeuronType::kCtrnn), 24);
  EXPECT_EQ(EnumName(NeuronType::kSumThreshold), "SumThreshold");
  EXPECT_EQ(static_cast<int>(Face::kNegZ), 5);
  EXPECT_EQ(EnumName(Face::kPosY), "py");
  EXPECT_EQ(static_cast<int>(Operator::kSeeded), 4);
  EXPECT_EQ(static_cast<int>(Outcome::kImplausible), 2);
  EXPECT_EQ(kNeuronTypeCount, 25);
}

TEST(NamedEnum, TheNeuronTableFollowsTheList) {
  ASSERT_EQ(AllNeuronTypes().size(), EnumCount<NeuronType>());
  for (size_t i = 0; i < AllNeuronTypes().size(); ++i) {
    const NeuronTypeInfo& info = AllNeuronTypes()[i];
    EXPECT_EQ(static_cast<size_t>(info.type), i);
    EXPECT_EQ(info.name, EnumName(info.type));
    EXPECT_EQ(NeuronTypeFromName(info.name), std::optional<NeuronType>(info.type));
  }
  EXPECT_EQ(Info(NeuronType::kWave).params.size(), 2u);
  EXPECT_EQ(Info(NeuronType::kCtrnn).controller, kCtrnnController);
}

TEST(NamedEnum, AlternativesReadAsAMessageSaysThem) {
  EXPECT_EQ(EnumAlternatives<SelectionMethod>(), "elite, roulette or tournament");
  EXPECT_EQ(EnumAlternatives<JointType>(), "hinge or universal");
  EXPECT_EQ(EnumNames<Scope>(), (std::vector<std::string>{"self", "parent", "child", "global"}));
}

}  // namespace
}  // namespace forage
