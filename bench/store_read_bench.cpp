// Reading a compact store of a million organisms: one genome by organism id (unpacked through
// its references by a new reader, which has nothing cached or prepared, as a command that reads
// one organism), and every genome of a generation (one reader, so relatives unpack once),
// against the baseline of reading the organism's row alone (one prepared statement).
// The store is made once by real breeding (the paper's stage 1 population: 200, 160 births a
// generation, 40 generations a run) with one evaluation copied to every organism, and kept:
//   FORAGE_BENCH_STORE (default /tmp/forage_bench_million.db)
//   FORAGE_BENCH_ORGANISMS (default 1000000; making it takes a few minutes)
// bench/store_read.sh runs this and prints the ratios.
#include <benchmark/benchmark.h>

#include <sys/stat.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "engine/evolve/evolution.h"
#include "engine/evolve/experiment_config.h"
#include "engine/genome/description.h"
#include "engine/rng/philox_stream.h"
#include "engine/sim/evaluator.h"
#include "store/genome_rows.h"
#include "store/lineage_store.h"
#include "store/store_access.h"

namespace forage {
namespace {

std::string StorePath() {
  const char* p = std::getenv("FORAGE_BENCH_STORE");
  return p ? p : "/tmp/forage_bench_million.db";
}

int64_t Wanted() {
  const char* n = std::getenv("FORAGE_BENCH_ORGANISMS");
  return n ? std::atoll(n) : 1000000;
}

Status Make(const std::string& path, int64_t organisms) {
  Result<ExperimentConfig> config =
      ParseExperimentConfig("[experiment]\ngenerations = 40\n[population]\nsize = 200\n", "bench");
  if (!config.ok()) return config.status();
  const Description& d = DefaultDescription();
  Result<std::unique_ptr<store::LineageStore>> s =
      store::LineageStore::Open(path, store::LineageStore::Mode::kCreate);
  if (!s.ok()) return s.status();
  Result<int64_t> experiment = (*s)->CreateExperiment("bench", CanonicalConfigText(*config),
                                                      std::string(default_description_text()));
  if (!experiment.ok()) return experiment.status();
  EvaluationSpec spec = config->evaluation;
  std::optional<EvaluationResult> one;
  for (uint32_t repeat = 0; (*s)->NextOrganismId()->value() <= static_cast<uint64_t>(organisms); ++repeat) {
    const RunIdentity id{config->seed, repeat};
    uint64_t next = (*s)->NextOrganismId()->value();
    const std::vector<Birth> born = *InitialPopulation(*config, d, id, next, nullptr, 0, nullptr);
    next += born.size();
    if (!one) {
      spec.food_seed = FoodSeed(id, 0);
      Result<EvaluationResult> r =
          Evaluate(*born[0].genome, spec, config->physics, GrowthOptions::FromDescription(d));
      if (!r.ok()) return r.status();
      one = *r;
    }
    Result<int64_t> run =
        (*s)->CreateRun(*(*s)->NextRunId(), *experiment, repeat, config->seed, std::nullopt,
                        config->generations, born, {}, FoodSeed(id, 0), config->evaluation);
    if (!run.ok()) return run.status();
    std::vector<Member> population;
    for (const Birth& b : born) population.push_back({b.organism, b.genome});
    for (uint32_t g = 0; g < config->generations; ++g) {
      GenerationJobs jobs = PrepareGeneration(*config, id, g, population);
      // Fitness drawn per organism, so that selection picks varied lineages.
      std::vector<EvaluationResult> results(jobs.jobs.size(), *one);
      for (size_t i = 0; i < results.size(); ++i) {
        RandomStream draw(jobs.evaluated[i], Purpose::kTest);
        results[i].fitness = static_cast<double>(draw.NextU64() % 1000);
      }
      Result<GenerationOutcome> out =
          FinishGeneration(*config, d, id, population, std::move(jobs), std::move(results), next);
      if (!out.ok()) return out.status();
      const bool last = g + 1 == config->generations;
      if (Status st =
              (*s)->AppendGeneration(*run, *out, last, FoodSeed(id, g + 1), config->evaluation);
          !st.ok())
        return st;
      next += out->births.size();
      population = std::move(out->next_population);
    }
    std::fprintf(stderr, "bench store: %llu organisms\n",
                 static_cast<unsigned long long>((*s)->NextOrganismId()->value() - 1));
  }
  return Status::Ok();
}

store::LineageStore& Store() {
  static std::unique_ptr<store::LineageStore> store = [] {
    const std::string path = StorePath();
    struct stat info {};
    if (::stat(path.c_str(), &info) != 0) {
      if (Status s = Make(path, Wanted()); !s.ok()) {
        std::fprintf(stderr, "bench store: %s\n", s.message().c_str());
        std::exit(1);
      }
    }
    return std::move(store::LineageStore::Open(path, store::LineageStore::Mode::kRead)).value();
  }();
  return *store;
}

int64_t Organisms() {
  static const int64_t n =
      *store::StoreAccess::Db(Store()).QueryInt("SELECT MAX(id) FROM organism_rows");
  return n;
}

void BM_ReadOrganismRow(benchmark::State& state) {
  store::Database& db = store::StoreAccess::Db(Store());
  RandomStream pick(1, Purpose::kTest);
  Result<store::Statement> s = db.Prepare("SELECT * FROM organisms WHERE id = ?");
  for (auto _ : state) {
    s->Bind(1, static_cast<int64_t>(1 + pick.NextU64() % Organisms()));
    benchmark::DoNotOptimize(*s->Step());
    s->Reset();
  }
}

void BM_ReadGenomeByOrganism(benchmark::State& state) {
  store::Database& db = store::StoreAccess::Db(Store());
  RandomStream pick(1, Purpose::kTest);
  int64_t bytes = 0;
  for (auto _ : state) {
    store::GenomeRows cold(db);  // nothing cached: the whole closure is read
    Result<std::string> g = store::OrganismGenomeBytes(
        db, cold, static_cast<int64_t>(1 + pick.NextU64() % Organisms()), true);
    if (!g.ok()) {
      state.SkipWithError(g.status().message().c_str());
      return;
    }
    bytes += static_cast<int64_t>(g->size());
  }
  state.counters["genome_bytes"] =
      benchmark::Counter(static_cast<double>(bytes), benchmark::Counter::kAvgIterations);
  state.counters["mean_reads"] =
      static_cast<double>(
          *db.QueryInt("SELECT CAST(AVG(reads) * 1000 AS INTEGER) FROM genome_rows")) /
      1000.0;
}

void BM_StreamGeneration(benchmark::State& state) {
  store::Database& db = store::StoreAccess::Db(Store());
  const int64_t runs = *db.QueryInt("SELECT COUNT(*) FROM runs");
  RandomStream pick(2, Purpose::kTest);
  int64_t genomes = 0;
  for (auto _ : state) {
    store::GenomeRows reader(db);
    Result<store::Statement> s = db.Prepare(
        "SELECT organism_id FROM population WHERE run_id = ? AND generation = ? ORDER BY slot");
    s->Bind(1, static_cast<int64_t>(1 + pick.NextU64() % runs))
        .Bind(2, static_cast<int64_t>(pick.NextU64() % 40));
    while (*s->Step()) {
      Result<std::string> g = store::OrganismGenomeBytes(db, reader, s->Int(0), true);
      if (!g.ok()) {
        state.SkipWithError(g.status().message().c_str());
        return;
      }
      ++genomes;
    }
  }
  state.counters["genomes"] =
      benchmark::Counter(static_cast<double>(genomes), benchmark::Counter::kAvgIterations);
}

BENCHMARK(BM_ReadOrganismRow)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ReadGenomeByOrganism)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_StreamGeneration)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace forage

BENCHMARK_MAIN();
