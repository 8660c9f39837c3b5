// A sensor set as a component: what a creature senses, and where each value sits in the
// vector its controller reads (SensorLayout). The paper's set, `paper`, is the built-in,
// registered the same way any other is: per block a contact sensor and the angle of each
// joint degree of freedom; per organism the signed angle and the distance to the food.
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include "engine/brain/controller.h"
#include "engine/plugin/registry.h"
#include "engine/sim/creature.h"
#include "engine/sim/evaluation_spec.h"

namespace forage {

class SensorSet {
 public:
  virtual ~SensorSet() = default;
  // The slots of a body of `blocks` blocks. Counts beyond the genome's limits
  // (limits::kLocalSensorCount, kGlobalSensorCount) could never be addressed.
  virtual SensorLayout Layout(uint32_t blocks) const = 0;
  // The slots a food-sensor knockout silences.
  virtual std::vector<uint32_t> FoodSlots(const SensorLayout& layout) const = 0;
  // Before each collision pass: forget the previous step's contacts.
  virtual void ClearContacts(const SensorLayout& layout, std::span<double> sensors) const = 0;
  // Block `block` touches something in this collision pass.
  virtual void MarkContact(const SensorLayout& layout, uint32_t block,
                           std::span<double> sensors) const = 0;
  // After the collision pass, before the brain updates: every other sensor. Slots the
  // controller does not read may be left as they are.
  virtual void Measure(const Creature& creature, const Vec2& food, const ControllerModel& reader,
                       std::span<double> sensors) const = 0;
};

// The process's sensor sets, the built-in registered on first use.
Registry<SensorSet>& SensorSets();
const SensorSet* FindSensorSet(std::string_view name);

}  // namespace forage
