// The paper's sensors (docs/protocol.md section 2).
#include <cmath>

#include "engine/math/det_math.h"
#include "engine/sim/sensor_set.h"

namespace forage {
namespace {

constexpr uint32_t kContact = 0, kFirstAngle = 1;      // local slots
constexpr uint32_t kFoodAngle = 0, kFoodDistance = 1;  // global slots

class PaperSensors : public SensorSet {
 public:
  SensorLayout Layout(uint32_t blocks) const override { return SensorLayout{blocks, 3, 2}; }

  std::vector<uint32_t> FoodSlots(const SensorLayout& layout) const override {
    return {layout.Global(kFoodAngle), layout.Global(kFoodDistance)};
  }

  void ClearContacts(const SensorLayout& layout, std::span<double> sensors) const override {
    for (uint32_t b = 0; b < layout.blocks; ++b) sensors[layout.Local(b, kContact)] = 0.0;
  }

  void MarkContact(const SensorLayout& layout, uint32_t block,
                   std::span<double> sensors) const override {
    sensors[layout.Local(block, kContact)] = 1.0;
  }

  void Measure(const Creature& creature, const Vec2& food, const ControllerModel& reader,
               std::span<double> sensors) const override {
    const SensorLayout& layout = reader.sensors();
    for (uint32_t b = 1; b < layout.blocks; ++b) {
      for (uint32_t dof = 0; dof < 2; ++dof) {
        const uint32_t slot = layout.Local(b, kFirstAngle + dof);
        if (reader.ReadsSensor(slot)) sensors[slot] = creature.JointAngle(b, dof);
      }
    }
    const uint32_t angle_slot = layout.Global(kFoodAngle);
    const uint32_t distance_slot = layout.Global(kFoodDistance);
    const bool angle = reader.ReadsSensor(angle_slot);
    const bool distance = reader.ReadsSensor(distance_slot);
    if (!angle && !distance) return;
    const Vec2 root = creature.RootGroundPosition();
    const Vec2 forward = creature.RootForward();
    const double tx = food[0] - root[0], ty = food[1] - root[1];
    // Signed angle from forward to the food, counter-clockwise positive (food on the left).
    if (angle) {
      sensors[angle_slot] =
          det::Atan2(forward[0] * ty - forward[1] * tx, forward[0] * tx + forward[1] * ty);
    }
    if (distance) sensors[distance_slot] = std::sqrt(tx * tx + ty * ty);
  }
};

}  // namespace

Registry<SensorSet>& SensorSets() {
  static Registry<SensorSet>* registry = [] {
    auto* r = new Registry<SensorSet>();  // never destroyed: plugins may outlive main
    r->RegisterBuiltin("paper",
                       "per block: contact, joint angles; per organism: food angle and distance",
                       std::make_shared<PaperSensors>());
    return r;
  }();
  return *registry;
}

const SensorSet* FindSensorSet(std::string_view name) {
  return SensorSets().FindComponent(name);
}

}  // namespace forage
