// An example plugin: the sensor set `bearing`, the paper's sensors with the food sensed as the
// sine and cosine of its bearing instead of the signed angle and the distance. The paper's
// angle jumps from +pi to -pi when the food passes behind the creature; the two numbers here
// vary smoothly all the way round, at the price of not sensing how far the food is. Whether an
// evolved forager needs the distance, or is helped by the smooth bearing, is then a question
// an experiment can ask. Both global sensors are food sensors: a food-blind knockout silences
// them. Build it with forage (part of the default build) or against the installed headers
// (docs/plugins.md), and load it with `--plugin bearing.so` or a config's [plugins] table.
#include <forage/plugin.h>

#include <cmath>

namespace {

constexpr uint32_t kContact = 0, kFirstAngle = 1;         // local slots, as the paper's set
constexpr uint32_t kBearingSine = 0, kBearingCosine = 1;  // global slots

class BearingSensors : public forage::SensorSet {
 public:
  forage::SensorLayout Layout(uint32_t blocks) const override {
    return forage::SensorLayout{blocks, 3, 2};
  }

  std::vector<uint32_t> FoodSlots(const forage::SensorLayout& layout) const override {
    return {layout.Global(kBearingSine), layout.Global(kBearingCosine)};
  }

  void ClearContacts(const forage::SensorLayout& layout, std::span<double> sensors) const override {
    for (uint32_t b = 0; b < layout.blocks; ++b) sensors[layout.Local(b, kContact)] = 0.0;
  }

  void MarkContact(const forage::SensorLayout& layout, uint32_t block,
                   std::span<double> sensors) const override {
    sensors[layout.Local(block, kContact)] = 1.0;
  }

  void Measure(const forage::Creature& creature, const forage::Vec2& food,
               const forage::ControllerModel& reader, std::span<double> sensors) const override {
    const forage::SensorLayout& layout = reader.sensors();
    for (uint32_t b = 1; b < layout.blocks; ++b) {
      for (uint32_t dof = 0; dof < 2; ++dof) {
        const uint32_t slot = layout.Local(b, kFirstAngle + dof);
        if (reader.ReadsSensor(slot)) sensors[slot] = creature.JointAngle(b, dof);
      }
    }
    const uint32_t sine = layout.Global(kBearingSine), cosine = layout.Global(kBearingCosine);
    if (!reader.ReadsSensor(sine) && !reader.ReadsSensor(cosine)) return;
    const forage::Vec2 root = creature.RootGroundPosition();
    const forage::Vec2 forward = creature.RootForward();
    const double tx = food[0] - root[0], ty = food[1] - root[1];
    // The bearing's sine and cosine from the cross and dot products of the forward direction
    // (the root's x axis projected on the ground, shorter when the root is tilted) with the
    // direction to the food: food on the left gives a positive sine, as the paper's angle is
    // positive there. With the food underfoot or the root upright, the bearing is taken as
    // straight ahead. sqrt is correctly rounded, so these are the same bits on every CPU.
    const double scale =
        std::sqrt(tx * tx + ty * ty) * std::sqrt(forward[0] * forward[0] + forward[1] * forward[1]);
    const double cross = forward[0] * ty - forward[1] * tx;
    const double dot = forward[0] * tx + forward[1] * ty;
    sensors[sine] = scale > 0 ? cross / scale : 0.0;
    sensors[cosine] = scale > 0 ? dot / scale : 1.0;
  }
};

}  // namespace

FORAGE_PLUGIN_ABI_DEFINITION

extern "C" const char* forage_plugin_name(void) {
  return "bearing";
}
extern "C" const char* forage_plugin_version(void) {
  return "1.0";
}

extern "C" void forage_plugin_register(forage::PluginRegistrar* registrar) {
  registrar->AddSensorSet(
      "bearing",
      "per block: contact, joint angles; per organism: sine and cosine of the food bearing",
      std::make_shared<BearingSensors>());
}
