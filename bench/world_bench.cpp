// The open world's cost as it grows: simulated seconds per wall second and the cost of one
// organism-step in worlds of 10, 100 and 1000 clones of the demo forager (the ground grown
// with them, so that each has the same room and food), against one step of the same
// organism's evaluation, all measured in the same run. Run:
//   build/bench/forage_bench_world [repeats]     (docs/performance.md, "Open worlds")
// Prints a table; the ratios are what the figures report (target: the organism-step at 1000
// within 1.5x of that at 10).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "engine/genome/description.h"
#include "engine/genome/genome_codec.h"
#include "engine/sim/evaluation.h"
#include "engine/world/world.h"

namespace forage {
namespace {

using Clock = std::chrono::steady_clock;

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

Genome DemoForager() {
  std::ifstream in(std::string(FORAGE_SOURCE_DIR) + "/tests/data/demo-forager.genome");
  std::stringstream text;
  text << in.rdbuf();
  Result<Genome> g = DecodeAny(text.str(), "demo-forager.genome");
  if (!g.ok()) {
    std::fprintf(stderr, "%s\n", g.status().message().c_str());
    std::exit(1);
  }
  return *g;
}

// Seconds per physics step of one evaluation of the organism (settle steps included).
double EvaluationStepSeconds(const Genome& genome) {
  EvaluationSpec spec;
  spec.directions = 1;
  spec.timer = 20;
  spec.foods_per_simulation = 1;
  PhysicsConfig physics;
  const GrowthOptions growth = GrowthOptions::FromDescription(DefaultDescription());
  const auto start = Clock::now();
  Result<EvaluationResult> r = Evaluate(genome, spec, physics, growth);
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  uint64_t steps = 0;
  for (const SimulationResult& s : r->simulations) steps += s.steps + SettleSteps(spec, physics);
  return seconds / static_cast<double>(steps);
}

struct WorldCost {
  double organism_step = 0;       // seconds
  double simulated_per_wall = 0;  // simulated seconds per wall second
};

WorldCost MeasureWorld(const Genome& genome, uint32_t organisms, uint32_t steps) {
  WorldSetup setup;
  setup.description = DefaultDescription();
  setup.growth = GrowthOptions::FromDescription(setup.description);
  WorldConfig& c = setup.config;
  c.size = 6.0 * std::sqrt(static_cast<double>(organisms));  // 36 m^2 each
  c.founders = organisms;
  c.cap = organisms;
  c.food_max = std::max<uint32_t>(1, organisms);
  c.food_rate = organisms * 0.1;
  c.basal_cost = 0;  // nobody dies or is born: the population stays at its size
  c.motor_cost = 0;
  c.reproduce_at = 1e12;
  c.max_age = 1e6;
  c.seconds = 1e5;
  c.epoch = 1e5;
  c.census = 10;
  c.seed_organism = "";
  c.genome = "demo";
  WorldEvents events;
  Result<WorldState> state =
      FoundWorld(setup, {std::make_shared<const Genome>(genome)}, {}, 1, events);
  if (!state.ok()) {
    std::fprintf(stderr, "%s\n", state.status().message().c_str());
    std::exit(1);
  }
  OdeThread thread;
  Result<std::unique_ptr<World>> world = World::Build(setup, *state);
  for (uint64_t k = 0; k < setup.config.settle_steps(); ++k) (void)(*world)->Step(events);
  const auto start = Clock::now();
  for (uint32_t k = 0; k < steps; ++k) (void)(*world)->Step(events);
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  WorldCost cost;
  cost.organism_step =
      seconds / (static_cast<double>(steps) * static_cast<double>((*world)->population()));
  cost.simulated_per_wall = static_cast<double>(steps) * setup.config.physics.dt / seconds;
  return cost;
}

}  // namespace
}  // namespace forage

int main(int argc, char** argv) {
  using namespace forage;
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  const Genome genome = DemoForager();
  const uint32_t sizes[] = {10, 100, 1000};
  std::vector<double> evaluation;
  std::vector<std::vector<double>> step(3), rate(3);
  for (int r = 0; r < repeats; ++r) {
    // Interleaved, so that a noisy moment of the machine spreads over every size.
    evaluation.push_back(EvaluationStepSeconds(genome));
    for (size_t i = 0; i < 3; ++i) {
      const WorldCost c = MeasureWorld(genome, sizes[i], sizes[i] >= 1000 ? 100 : 400);
      step[i].push_back(c.organism_step);
      rate[i].push_back(c.simulated_per_wall);
    }
  }
  const double base = Median(evaluation);
  const double at10 = Median(step[0]);
  std::printf("median of %d runs, demo forager\n", repeats);
  std::printf("%-22s %14s %14s %14s %16s\n", "", "us/org-step", "vs evaluation", "vs 10 orgs",
              "sim s / wall s");
  std::printf("%-22s %14.2f %14.2f %14s %16s\n", "evaluation (1 org)", base * 1e6, 1.0, "-", "-");
  for (size_t i = 0; i < 3; ++i) {
    const double s = Median(step[i]);
    std::printf("world of %-13u %14.2f %14.2f %14.2f %16.2f\n", sizes[i], s * 1e6, s / base,
                s / at10, Median(rate[i]));
  }
  return 0;
}
