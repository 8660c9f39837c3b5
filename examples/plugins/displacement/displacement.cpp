// An example plugin: the fitness function `displacement`, the arithmetic mean over an
// organism's simulations of how far its root moved in the ground plane (|p_f - p_0|, metres,
// the quantity `forage eval --json` reports per simulation as "displacement"). A diverged or
// implausible simulation counts 0. Build it with forage (it is part of the default build)
// and load it with `forage --plugin build/examples/plugins/displacement/displacement.so`.
#include <forage/plugin.h>

#include <cmath>
#include <limits>

#include "engine/math/det_math.h"

namespace {

double Displacement(const forage::SimulationRecord& r) {
  if (r.diverged) return 0;
  const double dx = r.last_position[0] - r.first_position[0];
  const double dy = r.last_position[1] - r.first_position[1];
  return std::sqrt(dx * dx + dy * dy);
}

class DisplacementFitness : public forage::FitnessFunction {
 public:
  void ScoreSimulation(const forage::SimulationRecord& r,
                       forage::SimulationScore& s) const override {
    s.w = Displacement(r);
    s.log_w = s.w > 0 ? forage::det::Log(s.w) : -std::numeric_limits<double>::infinity();
  }
  double Combine(const std::vector<forage::SimulationScore>& scores,
                 const std::vector<forage::SimulationRecord>&) const override {
    if (scores.empty()) return 0;
    double sum = 0;
    for (const forage::SimulationScore& s : scores) sum += s.w;
    return sum / static_cast<double>(scores.size());
  }
};

}  // namespace

FORAGE_PLUGIN_ABI_DEFINITION

extern "C" const char* forage_plugin_name(void) {
  return "displacement";
}
extern "C" const char* forage_plugin_version(void) {
  return "1.0";
}

extern "C" void forage_plugin_register(forage::PluginRegistrar* registrar) {
  registrar->AddFitnessFunction(
      "displacement",
      "mean over simulations of the root's ground-plane displacement |p_f - p_0|, in metres",
      std::make_shared<DisplacementFitness>());
}
