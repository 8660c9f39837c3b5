// The lineage store's cost: the same evolution with every generation appended to a store
// against writing nothing, measured in the same run (target: at most 1.05). Run:
//   build/bench/forage_bench_store --benchmark_repetitions=3 --benchmark_report_aggregates_only
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <cstdio>
#include <string>

#include "engine/evolve/evolution.h"
#include "engine/genome/description.h"
#include "engine/sim/evaluator.h"
#include "store/lineage_store.h"

namespace forage {
namespace {

// Short: one 4 s simulation per organism, so the store's share is as large as it gets.
// Paper: the stage 1 protocol (4 directions, 10 s timers).
ExperimentConfig Config(bool paper_protocol) {
  Result<ExperimentConfig> c = ParseExperimentConfig(
      paper_protocol ? "[experiment]\ngenerations = 6\n[population]\nsize = 60\n[selection]\nelite "
                       "= 3\nroulette = 9\n"
                     : "[experiment]\ngenerations = 6\n[population]\nsize = 60\n[selection]\nelite "
                       "= 3\nroulette = 9\n"
                       "[evaluation]\ndirections = 1\ntimer = 4.0\nsettle_time = 1.0\n",
      "bench");
  return *c;
}

void Evolve(benchmark::State& state, bool with_store) {
  const ExperimentConfig config = Config(state.range(0) == 1);
  const Description& d = DefaultDescription();
  const RunIdentity id{config.seed, 0};
  const std::string path = "/tmp/forage_store_bench_" + std::to_string(::getpid()) + ".db";
  for (auto _ : state) {
    state.PauseTiming();
    std::remove(path.c_str());
    std::remove((path + "-wal").c_str());
    std::unique_ptr<store::LineageStore> s;
    int64_t run = 0;
    const std::vector<Birth> births = InitialPopulation(config, d, id, 1, nullptr, 0);
    if (with_store) {
      s = std::move(store::LineageStore::Open(path, store::LineageStore::Mode::kCreate)).value();
      const int64_t experiment = *s->CreateExperiment("bench", CanonicalConfigText(config),
                                                      std::string(default_description_text()));
      run = *s->CreateRun(*s->NextRunId(), experiment, 0, config.seed, std::nullopt,
                          config.generations, births, FoodSeed(id, 0), config.evaluation);
    }
    state.ResumeTiming();
    std::vector<Member> population;
    for (const Birth& b : births) population.push_back({b.organism, b.genome});
    uint64_t next = births.size() + 1;
    for (uint32_t g = 0; g < config.generations; ++g) {
      GenerationOutcome out = *RunGeneration(config, d, id, g, population, next, LocalEvaluator(0));
      if (with_store) {
        const bool last = g + 1 >= config.generations;
        if (!s->AppendGeneration(run, out, last, FoodSeed(id, g + 1), config.evaluation).ok()) {
          state.SkipWithError("append failed");
          return;
        }
      }
      next += out.births.size();
      population = std::move(out.next_population);
    }
  }
  std::remove(path.c_str());
  std::remove((path + "-wal").c_str());
  std::remove((path + "-shm").c_str());
  std::remove((path + ".lock").c_str());
}

void BM_EvolutionWritingNothing(benchmark::State& state) {
  Evolve(state, false);
}
void BM_EvolutionIntoTheStore(benchmark::State& state) {
  Evolve(state, true);
}
// Argument: 0 short protocol, 1 paper protocol.
BENCHMARK(BM_EvolutionWritingNothing)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_EvolutionIntoTheStore)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace forage

BENCHMARK_MAIN();
