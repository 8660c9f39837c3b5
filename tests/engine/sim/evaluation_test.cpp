// Episodes in ODE: validity, absorption and timers, traces, and determinism (the same bits
// alone, twice, on many threads, beside other simulations), plus the golden trajectory.
#include "engine/sim/evaluation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <sstream>
#include <thread>

#include "engine/genome/description.h"
#include "engine/genome/genome_codec.h"
#include "engine/genome/test_genomes.h"
#include "engine/genome/variation.h"
#include "engine/sim/evaluator.h"
#include "engine/sim/ode_runtime.h"

namespace forage {
namespace {

uint64_t Bits(double x) {
  uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

const GrowthOptions& Growth() {
  static const GrowthOptions growth = GrowthOptions::FromDescription(DefaultDescription());
  return growth;
}

EvaluationResult EvaluateOk(const Genome& g, const EvaluationSpec& spec,
                            const TraceSink* trace = nullptr) {
  Result<EvaluationResult> r = Evaluate(g, spec, PhysicsConfig{}, Growth(), trace);
  EXPECT_TRUE(r.ok()) << r.status().message();
  return r.ok() ? *r : EvaluationResult{};
}

// A result's every bit, as one comparable string.
std::string Fingerprint(const EvaluationResult& r) {
  std::ostringstream out;
  out << r.valid << r.invalid_reason << ':' << Bits(r.fitness) << ':' << r.trajectory_hash;
  for (const SimulationResult& s : r.simulations) {
    out << '|' << s.trajectory_hash << ',' << s.steps << ',' << s.foods_absorbed << ','
        << Bits(s.score.w) << ',' << Bits(s.score.w_l) << ',' << Bits(s.score.w_r);
    for (double w : s.score.w_s) out << ',' << Bits(w);
  }
  return out.str();
}

Genome Random(uint64_t seed) {
  RandomStream s(seed, Purpose::kRandomGenome);
  return RandomGenome(DefaultDescription(), s);
}

TEST(OdeRuntime, ShuffleOverrideIsLive) {
  EXPECT_TRUE(OdeSelfCheck().ok()) << OdeSelfCheck().message();
  EXPECT_NE(OdeConfiguration().find("ODE_double_precision"), std::string::npos);
}

TEST(Validity, OneBlockIsInvalid) {
  Genome g = test::TwoBlocks();
  g.nodes[0].connections.clear();
  g.nodes.pop_back();
  g.nodes[0].effectors[0] = {SourceKind::kConstant, Scope::kSelf, 0, 0, 1};
  const EvaluationResult r = EvaluateOk(g, EvaluationSpec{});
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.fitness, 0.0);
  EXPECT_TRUE(r.simulations.empty());
  EXPECT_NE(r.invalid_reason.find("one block"), std::string::npos);
}

TEST(Validity, NoSensorToEffectorPathIsInvalid) {
  Genome g = test::TwoBlocks();
  g.nodes[0].neurons[0].inputs[0] = {SourceKind::kConstant, Scope::kSelf, 0, 0, 1};
  const EvaluationResult r = EvaluateOk(g, EvaluationSpec{});
  EXPECT_FALSE(r.valid);
  EXPECT_NE(r.invalid_reason.find("no path"), std::string::npos);
}

TEST(Validity, InterpenetrationAtBirthIsInvalid) {
  Genome g = test::TwoBlocks();
  // A second leg on the same spot as the first: the two legs overlap completely.
  g.nodes[0].connections.push_back(g.nodes[0].connections[0]);
  const EvaluationResult r = EvaluateOk(g, EvaluationSpec{});
  EXPECT_FALSE(r.valid);
  EXPECT_NE(r.invalid_reason.find("blocks 1 and 2 interpenetrate at birth"), std::string::npos)
      << r.invalid_reason;
}

TEST(Episode, TimerEndsASimulationWithoutFood) {
  EvaluationSpec spec;
  spec.directions = 1;
  spec.timer = 1.0;  // 50 steps at 50 Hz
  const EvaluationResult r = EvaluateOk(test::TwoBlocks(), spec);
  ASSERT_TRUE(r.valid) << r.invalid_reason;
  ASSERT_EQ(r.simulations.size(), 1u);
  const SimulationResult& s = r.simulations[0];
  EXPECT_EQ(s.steps, 50u);
  EXPECT_EQ(s.foods_absorbed, 0u);
  EXPECT_EQ(s.foods.size(), 1u);
  EXPECT_EQ(s.score.w_r, 0.0);
  EXPECT_EQ(s.score.w_s.size(), 1u);
}

TEST(Episode, AbsorptionBringsTheNextFoodAndResetsTheTimer) {
  EvaluationSpec spec;
  spec.directions = 1;
  spec.food_distance = 1.0;  // inside the 2 m radius: each food is absorbed on its first step
  spec.noise = 0;
  spec.timer = 1.0;
  spec.foods_per_simulation = 3;
  std::vector<TraceRow> rows;
  const TraceSink sink = [&](const TraceRow& row) { rows.push_back(row); };
  const EvaluationResult r = EvaluateOk(test::TwoBlocks(), spec, &sink);
  ASSERT_TRUE(r.valid) << r.invalid_reason;
  const SimulationResult& s = r.simulations[0];
  EXPECT_EQ(s.foods_absorbed, 3u);
  ASSERT_EQ(s.foods.size(), 3u);
  // Three absorbing steps, then the last food stays and a fresh timer of 50 steps runs out.
  EXPECT_EQ(s.steps, 3u + 50u);
  const double w_r = 3 * std::pow(1 + 30.0 / 53, 53);
  EXPECT_NEAR(s.score.w_r, w_r, w_r * 1e-12);
  // Each food sits 1 m ahead (+x) of where the root was when the previous one was absorbed.
  const size_t settle = 100;  // 2 s at 50 Hz
  ASSERT_EQ(rows.size(), settle + 53);
  EXPECT_FALSE(rows[settle - 1].active);
  EXPECT_TRUE(rows[settle].active);
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(rows[settle + k].absorbed) << k;
  EXPECT_FALSE(rows[settle + 3].absorbed);
  EXPECT_NEAR(s.foods[1][0], rows[settle].root_x + 1.0, 1e-12);
  EXPECT_NEAR(s.foods[1][1], rows[settle].root_y, 1e-12);
  EXPECT_EQ(rows.back().foods_absorbed, 3u);
}

// Maps and profiles end a simulation at the step its last food is absorbed: three absorbing
// steps and no 50-step timer after them; every episode is what the full simulation records.
TEST(Episode, EndWhenDecidedStopsAtTheLastAbsorption) {
  EvaluationSpec spec;
  spec.directions = 1;
  spec.food_distance = 1.0;
  spec.noise = 0;
  spec.timer = 1.0;
  spec.foods_per_simulation = 3;
  const EvaluationResult full = EvaluateOk(test::TwoBlocks(), spec);
  spec.end_when_decided = true;
  const EvaluationResult decided = EvaluateOk(test::TwoBlocks(), spec);
  const SimulationResult& f = full.simulations[0];
  const SimulationResult& d = decided.simulations[0];
  EXPECT_EQ(f.steps, 53u);
  EXPECT_EQ(d.steps, 3u);
  EXPECT_EQ(d.foods_absorbed, 3u);
  EXPECT_EQ(d.foods, f.foods);
  ASSERT_EQ(d.episodes.size(), f.episodes.size());
  for (size_t k = 0; k < f.episodes.size(); ++k) {
    EXPECT_EQ(Bits(d.episodes[k].start_distance), Bits(f.episodes[k].start_distance)) << k;
    EXPECT_EQ(Bits(d.episodes[k].end_distance), Bits(f.episodes[k].end_distance)) << k;
    EXPECT_EQ(Bits(d.episodes[k].seconds), Bits(f.episodes[k].seconds)) << k;
    EXPECT_TRUE(d.episodes[k].absorbed) << k;
  }
  EXPECT_NE(d.trajectory_hash, f.trajectory_hash);  // it covers 103 steps, not 153
  // A food never reached: nothing is decided before the timer, so nothing changes.
  spec.food_distance = 10.0;
  spec.end_when_decided = false;
  const EvaluationResult missed_full = EvaluateOk(test::TwoBlocks(), spec);
  spec.end_when_decided = true;
  const EvaluationResult missed = EvaluateOk(test::TwoBlocks(), spec);
  EXPECT_EQ(missed.simulations[0].steps, 50u);
  EXPECT_EQ(missed.trajectory_hash, missed_full.trajectory_hash);
}

TEST(Episode, EveryComponentIsKept) {
  const EvaluationResult r = EvaluateOk(test::ReferenceWalker(), EvaluationSpec{});
  ASSERT_TRUE(r.valid) << r.invalid_reason;
  ASSERT_EQ(r.simulations.size(), 4u);
  for (const SimulationResult& s : r.simulations) {
    EXPECT_EQ(s.score.w_s.size(), s.foods.size());
    EXPECT_GE(s.score.w_l, 0.0);
    EXPECT_LE(s.score.w_l, 100.0);
    const double product = [&] {
      double p = 1;
      for (double w : s.score.w_s) p *= w;
      return p;
    }();
    EXPECT_NEAR(s.score.w, s.score.w_l * product + s.score.w_r, 1e-9 * s.score.w);
  }
  double log_sum = 0;
  for (const SimulationResult& s : r.simulations) log_sum += std::log(s.score.w);
  EXPECT_NEAR(r.fitness, std::exp(log_sum / 4), 1e-9 * r.fitness);
}

// The plausibility monitor: a simulation that breaks a limit ends at that step as
// `implausible`, with its reason, scores 0, and does so the same way every time.
TEST(Plausibility, ALimitBrokenEndsTheSimulationAsImplausible) {
  struct Case {
    const char* name;
    std::function<void(PhysicsConfig&)> limit;
    const char* reason;
  };
  const std::vector<Case> cases = {
      // The reference walker falls its spawn gap at birth: faster than 0.05 m/s at once.
      {"root speed", [](PhysicsConfig& p) { p.max_root_speed = 0.05; }, "root speed "},
      // Its blocks rest on soft contacts, a little below the plane.
      {"ground", [](PhysicsConfig& p) { p.max_ground_penetration = 0.0; }, "below the ground"},
  };
  for (const Case& c : cases) {
    PhysicsConfig physics;
    c.limit(physics);
    EvaluationSpec spec;
    spec.directions = 1;
    Result<EvaluationResult> a = Evaluate(test::ReferenceWalker(), spec, physics, Growth());
    Result<EvaluationResult> b = Evaluate(test::ReferenceWalker(), spec, physics, Growth());
    ASSERT_TRUE(a.ok() && b.ok()) << c.name;
    ASSERT_TRUE(a->valid) << c.name;
    ASSERT_EQ(a->simulations.size(), 1u);
    const SimulationResult& s = a->simulations[0];
    EXPECT_EQ(s.outcome, Outcome::kImplausible) << c.name;
    EXPECT_NE(s.end_reason.find(c.reason), std::string::npos) << c.name << ": " << s.end_reason;
    EXPECT_GT(s.diverged_at_step, 0u) << c.name;
    EXPECT_EQ(s.score.w, 0.0) << c.name;
    EXPECT_EQ(a->fitness, 0.0) << c.name;
    EXPECT_EQ(a->trajectory_hash, b->trajectory_hash) << c.name;
  }
  // Under the defaults the reference walker is a normal run.
  const EvaluationResult normal = EvaluateOk(test::ReferenceWalker(), EvaluationSpec{});
  for (const SimulationResult& s : normal.simulations) EXPECT_EQ(s.outcome, Outcome::kCompleted);
}

// A motor may accelerate the lighter body it joins by at most max_motor_acceleration: with a
// tiny bound the leg cannot follow its pacemaker, so the body moves differently.
TEST(Plausibility, MotorTorqueIsBoundedByTheDrivenInertia) {
  PhysicsConfig weak;
  weak.max_motor_acceleration = 1.0;
  EvaluationSpec spec;
  spec.directions = 1;
  Result<EvaluationResult> bounded = Evaluate(test::ReferenceWalker(), spec, weak, Growth());
  ASSERT_TRUE(bounded.ok());
  const EvaluationResult free = EvaluateOk(test::ReferenceWalker(), spec);
  EXPECT_NE(bounded->trajectory_hash, free.trajectory_hash);
}

TEST(Episode, DivergenceIsARecordedOutcome) {
  PhysicsConfig wild;
  wild.motor_strength = 1e15;
  wild.max_joint_speed = 1e9;
  wild.solver_iterations = 1;
  wild.erp = 1.0;
  wild.cfm = 0;
  // Without the bounds and the monitor, which would otherwise end these first.
  wild.max_motor_acceleration = 0;
  wild.contact_max_correcting_vel = 1e6;
  wild.max_root_speed = 1e9;
  wild.max_ground_penetration = 1e9;
  wild.max_settle_energy_gain = 1e9;
  EvaluationSpec spec;
  spec.directions = 1;
  int diverged = 0;
  for (uint64_t seed = 0; seed < 40 && diverged == 0; ++seed) {
    const Genome g = Random(seed);
    Result<EvaluationResult> a = Evaluate(g, spec, wild, Growth());
    Result<EvaluationResult> b = Evaluate(g, spec, wild, Growth());
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_EQ(Fingerprint(*a), Fingerprint(*b));
    for (const SimulationResult& s : a->simulations) {
      if (s.outcome != Outcome::kDiverged) continue;
      ++diverged;
      EXPECT_EQ(s.score.w, 0.0);
      EXPECT_GT(s.diverged_at_step, 0u);
      EXPECT_EQ(a->fitness, 0.0);
    }
  }
  EXPECT_GT(diverged, 0) << "no genome diverged under absurd motor settings";
}

std::vector<Genome> ValidGenomes(size_t count) {
  std::vector<Genome> genomes;
  EvaluationSpec quick;
  quick.directions = 1;
  quick.timer = 0.2;
  quick.settle_time = 0;
  for (uint64_t seed = 0; genomes.size() < count && seed < 1000; ++seed) {
    Genome g = Random(seed);
    if (EvaluateOk(g, quick).valid) genomes.push_back(std::move(g));
  }
  return genomes;
}

EvaluationSpec ShortSpec() {
  EvaluationSpec spec;
  spec.directions = 2;
  spec.timer = 2.0;
  spec.settle_time = 1.0;
  spec.noise = 0.05;
  spec.food_seed = 11;
  return spec;
}

TEST(Determinism, SameBitsTwiceAndOnManyThreads) {
  const std::vector<Genome> genomes = ValidGenomes(24);
  ASSERT_EQ(genomes.size(), 24u);
  std::vector<EvaluationJob> jobs;
  for (const Genome& g : genomes) jobs.push_back({&g, ShortSpec()});
  std::vector<std::string> serial;
  for (const EvaluationJob& job : jobs)
    serial.push_back(Fingerprint(EvaluateOk(*job.genome, job.spec)));
  for (size_t i = 0; i < jobs.size(); ++i) {
    EXPECT_EQ(Fingerprint(EvaluateOk(*jobs[i].genome, jobs[i].spec)), serial[i])
        << "twice, genome " << i;
  }
  for (unsigned threads : {2u, 4u}) {
    Result<std::vector<EvaluationResult>> parallel =
        LocalEvaluator(threads).EvaluateAll(jobs, PhysicsConfig{}, Growth());
    ASSERT_TRUE(parallel.ok()) << parallel.status().message();
    for (size_t i = 0; i < jobs.size(); ++i) {
      EXPECT_EQ(Fingerprint((*parallel)[i]), serial[i]) << threads << " threads, genome " << i;
    }
  }
}

// The CTRNN controller under the same contract: the same bits twice and on several threads.
TEST(Determinism, CtrnnSameBitsTwiceAndOnManyThreads) {
  const Description& d = test::ShippedDescription("ctrnn-walker.desc");
  std::vector<Genome> genomes;
  for (uint64_t seed = 0; genomes.size() < 12 && seed < 1000; ++seed) {
    RandomStream stream(seed, Purpose::kRandomGenome);
    Genome g = RandomGenome(d, stream);
    if (EvaluateOk(g, ShortSpec()).valid) genomes.push_back(std::move(g));
  }
  ASSERT_EQ(genomes.size(), 12u);
  std::vector<EvaluationJob> jobs;
  for (const Genome& g : genomes) jobs.push_back({&g, ShortSpec()});
  std::vector<std::string> serial;
  for (const Genome& g : genomes) serial.push_back(Fingerprint(EvaluateOk(g, ShortSpec())));
  for (size_t i = 0; i < genomes.size(); ++i)
    EXPECT_EQ(Fingerprint(EvaluateOk(genomes[i], ShortSpec())), serial[i]) << "twice, " << i;
  Result<std::vector<EvaluationResult>> parallel =
      LocalEvaluator(2).EvaluateAll(jobs, PhysicsConfig{}, Growth());
  ASSERT_TRUE(parallel.ok()) << parallel.status().message();
  for (size_t i = 0; i < jobs.size(); ++i)
    EXPECT_EQ(Fingerprint((*parallel)[i]), serial[i]) << "2 threads, genome " << i;
}

TEST(Determinism, SameBitsBesideOtherSimulations) {
  const Genome reference = test::ReferenceWalker();
  const std::string alone = Fingerprint(EvaluateOk(reference, ShortSpec()));
  // Other simulations step on other threads while the reference runs, several times over.
  std::atomic<bool> stop{false};
  std::thread noise([&] {
    OdeThread ode;
    for (uint64_t seed = 0; !stop; ++seed) {
      EvaluationSpec other = ShortSpec();
      other.food_seed = seed;
      (void)Evaluate(Random(seed), other, PhysicsConfig{}, Growth());
    }
  });
  for (int i = 0; i < 5; ++i)
    EXPECT_EQ(Fingerprint(EvaluateOk(reference, ShortSpec())), alone) << i;
  stop = true;
  noise.join();
}

TEST(Determinism, SeedAndSpecChangeTheTrajectory) {
  const Genome reference = test::ReferenceWalker();
  EvaluationSpec a = ShortSpec(), b = ShortSpec();
  b.food_seed = 12;
  EXPECT_NE(EvaluateOk(reference, a).trajectory_hash, EvaluateOk(reference, b).trajectory_hash);
}

// The golden trajectory: any change to growth, bodies, brain, physics or fitness changes these
// bits. Update them only in a commit that says why, and bump kEngineVersion with it.
TEST(Golden, ReferenceGenomeTrajectoryAndFitness) {
  const Genome g = test::ReferenceWalker();
  EXPECT_EQ(ContentHash(g), "a9bff89858a6054185d71520a44bc950");
  const EvaluationResult r = EvaluateOk(g, EvaluationSpec{});
  ASSERT_TRUE(r.valid) << r.invalid_reason;
  // 2: Differentiate and Smooth; the walker has neither. 3: SLEEF's CPU-independent math,
  // in forage and behind ODE's libm imports; the walker's open-loop brain moves exactly as
  // before (the same fitness bits), but the joint angles its state records changed.
  // 4: map cells end when decided; evolution's evaluations, this one included, are unchanged.
  // 5: the first food is placed when the brain takes control, and the four simulations share
  // one solver shuffle seed: the walker's open-loop gait now walks the same path in each.
  EXPECT_EQ(r.engine_version, 5);
  EXPECT_EQ(r.trajectory_hash, 0x973316259a573350ULL);
  EXPECT_EQ(Bits(r.fitness), 0x40566af7b90b1341ULL);  // 89.671369801345...
}

}  // namespace
}  // namespace forage

namespace forage {
namespace {

// The defect that engine version 2 fixed: an effector that reads Differentiate(a joint angle)
// moved exactly like one that reads the constant 0, because the derivative was 0 whenever an
// effector read it (after the step's second brain update). Here a pacemaker swings one leg,
// and a second leg's motor reads the derivative of the first leg's angle, directly.
TEST(BrainInTheBody, DifferentiateOfAJointAngleReachesTheMotor) {
  auto walker = [](double derivative_weight) {
    Genome g = test::TwoBlocks();
    Neuron rate;
    rate.type = NeuronType::kDifferentiate;
    rate.inputs = {{SourceKind::kSensor, Scope::kChild, 0, 1, 1.0}};  // the first leg's angle
    g.nodes[0].neurons.push_back(rate);
    g.nodes[0].connections.push_back(test::Attach(2, Face::kNegX));
    BlockNode second = g.nodes[1];
    second.effectors[0] = {SourceKind::kNeuron, Scope::kParent, 0, 1, derivative_weight};
    second.effectors[1] = {SourceKind::kConstant, Scope::kSelf, 0, 0, 0.0};
    g.nodes.push_back(second);
    return g;
  };
  EvaluationSpec spec;
  spec.directions = 1;
  spec.timer = 2.0;
  const EvaluationResult still = EvaluateOk(walker(0.0), spec);
  const EvaluationResult driven = EvaluateOk(walker(1.0), spec);
  ASSERT_TRUE(still.valid) << still.invalid_reason;
  ASSERT_TRUE(driven.valid) << driven.invalid_reason;
  EXPECT_NE(still.trajectory_hash, driven.trajectory_hash);
}

}  // namespace
}  // namespace forage
