// The open world's cost as it grows: organism-steps per second and simulated seconds per wall
// second in worlds of 10, 100 and 1000 clones of the demo forager (the ground grown with them,
// so that each has the same room and food), in one shared ODE world (organisms collide) and
// on islands (world.islands: an ODE world each) stepped by 1 and 2 threads, against one step
// of the same organism's evaluation, all measured in the same run. Run:
//   build/bench/forage_bench_world [repeats]     (docs/performance.md, "Open worlds")
// Prints a table; the ratios are what the figures report (targets: the organism-step at 1000
// within 1.5x of that at 10; a world of 1000 at least 1.0x real time on 2 threads).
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

WorldCost MeasureWorld(const Genome& genome, uint32_t organisms, uint32_t steps, bool islands,
                       unsigned threads) {
  WorldSetup setup;
  setup.description = DefaultDescription();
  setup.growth = GrowthOptions::FromDescription(setup.description);
  WorldConfig& c = setup.config;
  c.size = 6.0 * std::sqrt(static_cast<double>(organisms));  // 36 m^2 each
  c.islands = islands;
  c.collisions = !islands;
  setup.threads = threads;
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
  struct Mode {
    const char* name;
    bool islands;
    unsigned threads;
  };
  const Mode modes[] = {
      {"shared world", false, 1}, {"islands, 1 thread", true, 1}, {"islands, 2 threads", true, 2}};
  std::vector<double> evaluation;
  std::vector<double> step[3][3], rate[3][3];
  for (int r = 0; r < repeats; ++r) {
    // Interleaved, so that a noisy moment of the machine spreads over every case.
    evaluation.push_back(EvaluationStepSeconds(genome));
    for (size_t m = 0; m < 3; ++m) {
      for (size_t i = 0; i < 3; ++i) {
        const WorldCost c = MeasureWorld(genome, sizes[i], sizes[i] >= 1000 ? 100 : 400,
                                         modes[m].islands, modes[m].threads);
        step[m][i].push_back(c.organism_step);
        rate[m][i].push_back(c.simulated_per_wall);
      }
    }
  }
  const double base = Median(evaluation);
  std::printf("median of %d runs, demo forager; ratios against the shared world of the same size\n",
              repeats);
  std::printf("%-20s %6s %12s %14s %12s %12s %14s\n", "", "orgs", "us/org-step", "org-steps/s",
              "vs shared", "vs eval", "sim s/wall s");
  std::printf("%-20s %6u %12.2f %14.0f %12s %12.2f %14s\n", "evaluation", 1u, base * 1e6, 1 / base,
              "-", 1.0, "-");
  for (size_t m = 0; m < 3; ++m) {
    for (size_t i = 0; i < 3; ++i) {
      const double s = Median(step[m][i]);
      std::printf("%-20s %6u %12.2f %14.0f %12.2f %12.2f %14.2f\n", modes[m].name, sizes[i],
                  s * 1e6, 1 / s, Median(step[0][i]) / s, s / base, Median(rate[m][i]));
    }
  }
  return 0;
}
