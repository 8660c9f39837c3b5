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
    const std::vector<Birth> births = *InitialPopulation(config, d, id, 1, nullptr, 0, nullptr);
    if (with_store) {
      s = std::move(store::LineageStore::Open(path, store::LineageStore::Mode::kCreate)).value();
      const int64_t experiment = *s->CreateExperiment("bench", CanonicalConfigText(config),
                                                      std::string(default_description_text()));
      run = *s->CreateRun(*s->NextRunId(), experiment, 0, config.seed, std::nullopt,
                          config.generations, births, {}, FoodSeed(id, 0), config.evaluation);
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
// Rank 0's own work per generation of the paper's stage 1 (200 organisms, 4 simulations each),
// what it does while the ranks evaluate: selection and breeding (160 births, each mutated),
// then the generation's one transaction. The evaluations are copies of one real result, so
// only bookkeeping is timed. Argument 0: breeding only; 1: breeding and the commit.
void BM_RankZeroPerGeneration(benchmark::State& state) {
  Result<ExperimentConfig> config =
      ParseExperimentConfig("[experiment]\ngenerations = 40\n[population]\nsize = 200\n", "bench");
  const Description& d = DefaultDescription();
  const RunIdentity id{config->seed, 0};
  const std::vector<Birth> births = *InitialPopulation(*config, d, id, 1, nullptr, 0, nullptr);
  std::vector<Member> population;
  for (const Birth& b : births) population.push_back({b.organism, b.genome});
  EvaluationSpec spec = config->evaluation;
  spec.food_seed = FoodSeed(id, 0);
  Result<EvaluationResult> one =
      Evaluate(*births[0].genome, spec, config->physics, GrowthOptions::FromDescription(d));
  const std::string path = "/tmp/forage_rank0_bench_" + std::to_string(::getpid()) + ".db";
  std::remove(path.c_str());
  auto s = std::move(store::LineageStore::Open(path, store::LineageStore::Mode::kCreate)).value();
  const int64_t experiment = *s->CreateExperiment("bench", CanonicalConfigText(*config),
                                                  std::string(default_description_text()));
  int64_t run = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const uint64_t first = s->NextOrganismId()->value();
    const std::vector<Birth> born = *InitialPopulation(*config, d, id, first, nullptr, 0, nullptr);
    population.clear();
    for (const Birth& b : born) population.push_back({b.organism, b.genome});
    run = *s->CreateRun(*s->NextRunId(), experiment, static_cast<uint32_t>(run), config->seed,
                        std::nullopt, config->generations, born, {}, FoodSeed(id, 0),
                        config->evaluation);
    GenerationJobs jobs = PrepareGeneration(*config, id, 0, population);
    std::vector<EvaluationResult> results(jobs.jobs.size(), *one);
    for (size_t i = 0; i < results.size(); ++i) results[i].fitness = static_cast<double>(i);
    const uint64_t next = first + born.size();
    state.ResumeTiming();
    Result<GenerationOutcome> out =
        FinishGeneration(*config, d, id, population, std::move(jobs), std::move(results), next);
    if (state.range(0) == 1 &&
        !s->AppendGeneration(run, *out, false, FoodSeed(id, 1), config->evaluation).ok()) {
      state.SkipWithError("append failed");
      return;
    }
  }
  s.reset();
  for (const char* suffix : {"", "-wal", "-shm", ".lock"}) std::remove((path + suffix).c_str());
}
BENCHMARK(BM_RankZeroPerGeneration)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(20);

BENCHMARK(BM_EvolutionWritingNothing)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_EvolutionIntoTheStore)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace forage

BENCHMARK_MAIN();
