// Cost of the genome operations that every offspring goes through, against a plain copy of
// the same genome as the baseline measured in the same run. Run:
//   build/bench/forage_bench_genome --benchmark_repetitions=5 --benchmark_report_aggregates_only
#include <benchmark/benchmark.h>

#include "engine/genome/description.h"
#include "engine/genome/genome_codec.h"
#include "engine/genome/growth.h"
#include "engine/genome/variation.h"

namespace forage {
namespace {

Genome Reference() {
  RandomStream stream(7, Purpose::kRandomGenome);
  return RandomGenome(DefaultDescription(), stream);
}

void BM_CopyBaseline(benchmark::State& state) {
  const Genome g = Reference();
  for (auto _ : state) {
    Genome copy = g;
    benchmark::DoNotOptimize(copy);
  }
}
BENCHMARK(BM_CopyBaseline);

void BM_Mutate(benchmark::State& state) {
  const Genome g = Reference();
  uint64_t slot = 0;
  for (auto _ : state) {
    Genome child = g;
    RandomStream stream(1, Purpose::kMutation, 0, 0, slot++);
    MutationResult r = Mutate(child, DefaultDescription(), stream);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_Mutate);

void BM_Crossover(benchmark::State& state) {
  const Genome a = Reference();
  RandomStream other(8, Purpose::kRandomGenome);
  const Genome b = RandomGenome(DefaultDescription(), other);
  uint64_t slot = 0;
  for (auto _ : state) {
    RandomStream stream(1, Purpose::kCrossover, 0, 0, slot++);
    RecombinationResult r = Crossover(a, b, DefaultDescription(), stream);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_Crossover);

void BM_EncodeBinary(benchmark::State& state) {
  const Genome g = Reference();
  for (auto _ : state) benchmark::DoNotOptimize(EncodeBinary(g));
}
BENCHMARK(BM_EncodeBinary);

void BM_ContentHash(benchmark::State& state) {
  const Genome g = Reference();
  for (auto _ : state) benchmark::DoNotOptimize(ContentHash(g));
}
BENCHMARK(BM_ContentHash);

void BM_DecodeText(benchmark::State& state) {
  const std::string text = EncodeText(Reference());
  for (auto _ : state) benchmark::DoNotOptimize(DecodeText(text, "bench"));
}
BENCHMARK(BM_DecodeText);

void BM_Grow(benchmark::State& state) {
  const Genome g = Reference();
  const GrowthOptions options = GrowthOptions::FromDescription(DefaultDescription());
  for (auto _ : state) benchmark::DoNotOptimize(Grow(g, options));
}
BENCHMARK(BM_Grow);

}  // namespace
}  // namespace forage

BENCHMARK_MAIN();
