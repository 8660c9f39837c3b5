// Evaluates each genome file given on the command line with the default spec, physics and
// growth, and prints one line per genome: its content hash, trajectory hash, fitness bits and
// the bits of every simulation's W. native_flags_test.sh builds this with -march=native and
// compares its output with the ordinary build's.
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "engine/genome/description.h"
#include "engine/genome/genome_codec.h"
#include "engine/sim/build_fingerprint.h"
#include "engine/sim/evaluation.h"

namespace {

uint64_t Bits(double x) {
  uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace forage;
  for (int i = 1; i < argc; ++i) {
    std::ifstream in(argv[i], std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    Result<Genome> g = DecodeAny(bytes.str(), argv[i]);
    if (!g.ok()) {
      std::fprintf(stderr, "golden_probe: %s\n", g.status().message().c_str());
      return 1;
    }
    Result<EvaluationResult> r = Evaluate(*g, EvaluationSpec{}, PhysicsConfig{},
                                          GrowthOptions::FromDescription(DefaultDescription()));
    if (!r.ok()) {
      std::fprintf(stderr, "golden_probe: %s\n", r.status().message().c_str());
      return 1;
    }
    std::printf("%s valid %d trajectory %016" PRIx64 " fitness %016" PRIx64,
                ContentHash(*g).c_str(), r->valid ? 1 : 0, r->trajectory_hash, Bits(r->fitness));
    for (const SimulationResult& s : r->simulations) std::printf(" w %016" PRIx64, Bits(s.score.w));
    std::printf("\n");
  }
  for (const FingerprintField& f : ThisBuild()) {
    if (f.name == "flags" || f.name == "target")
      std::fprintf(stderr, "%s: %s\n", f.name.c_str(), f.value.c_str());
  }
  return 0;
}
