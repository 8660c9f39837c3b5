// Cost of one simulated step against the bare ODE step of the same bodies (collide + quickstep,
// no brain, sensors, recording or hashing), measured in the same run; and the throughput of
// the worker pool on 1 and 2 threads. Run:
//   build/bench/forage_bench_sim --benchmark_repetitions=5 --benchmark_report_aggregates_only
// The ratio Evaluate/BareOde per creature size is the overhead docs/performance.md reports;
// ValidityTest/Evaluate what a redrawn birth costs.
#include <benchmark/benchmark.h>

#include <thread>

#include "engine/genome/description.h"
#include "engine/rng/philox_stream.h"
#include "engine/sim/creature.h"
#include "engine/sim/evaluation.h"
#include "engine/sim/evaluator.h"
#include "engine/sim/ode_runtime.h"

namespace forage {
namespace {

Input Neuron0(Scope scope, double weight) {
  return {SourceKind::kNeuron, scope, 0, 0, weight};
}

// Root 1 x 0.6 x 0.3 m with `legs` legs of `segments` segments under it, and a tail of
// `tail` segments behind; every leg segment carries a Wave driving its joint. A `still`
// walker's effectors read a sensor with weight 0: the brain runs, the motors only hold, so
// its bodies move exactly as the bare ODE loop's do and the two costs compare like for like.
Genome Walker(int legs, uint32_t segments, uint32_t tail, bool still) {
  Genome g;
  BlockNode root;
  root.size = {1.0, 0.6, 0.3};
  root.dof_min = {-0.5, -0.5};
  root.dof_max = {0.5, 0.5};
  Neuron sense;
  sense.type = NeuronType::kSum;
  sense.inputs = {{SourceKind::kSensor, Scope::kGlobal, 0, 0, 1.0}};
  root.neurons = {sense};
  const double u[] = {0.7, 0.7, -0.7, -0.7}, v[] = {0.7, -0.7, 0.7, -0.7};
  for (int l = 0; l < legs; ++l) {
    Connection c;
    c.to = 1;
    c.face = Face::kNegZ;
    c.u = u[l];
    c.v = v[l];
    root.connections.push_back(c);
  }
  BlockNode leg;
  leg.size = {0.3, 0.12, 0.12};
  leg.joint = JointType::kHinge;
  leg.dof_min = {-0.8, -0.3};
  leg.dof_max = {0.8, 0.3};
  leg.recursion_limit = segments;
  Connection next;
  next.to = 1;
  next.face = Face::kPosX;
  leg.connections = {next};
  Neuron wave;
  wave.type = NeuronType::kWave;
  wave.params = {1.0, 0.0};
  wave.inputs = {{SourceKind::kNeuron, Scope::kGlobal, 0, 0, 0.1}};
  leg.neurons = {wave};
  leg.effectors[0] =
      still ? Input{SourceKind::kSensor, Scope::kSelf, 0, 0, 0.0} : Neuron0(Scope::kSelf, 1.0);
  g.nodes = {root, leg};
  Neuron global;
  global.type = NeuronType::kSum;
  global.inputs = {{SourceKind::kSensor, Scope::kGlobal, 0, 1, 0.05}};
  g.global_neurons = {global};
  if (tail > 0) {
    BlockNode t = leg;
    t.size = {0.25, 0.2, 0.1};
    t.recursion_limit = tail;
    t.connections[0].to = 2;
    g.nodes.push_back(t);
    Connection to_tail;
    to_tail.to = 2;
    to_tail.face = Face::kNegX;
    g.nodes[0].connections.push_back(to_tail);
  }
  return g;
}

Genome ForBlocks(int blocks, bool still = true) {
  return blocks == 4 ? Walker(3, 1, 0, still) : Walker(4, 2, 3, still);
}

EvaluationSpec BenchSpec() {
  EvaluationSpec spec;
  spec.directions = 1;
  spec.timer = 10.0;  // 500 active steps + 100 settle steps
  return spec;
}

void BM_BareOde(benchmark::State& state) {
  const Genome g = ForBlocks(static_cast<int>(state.range(0)));
  const PhysicsConfig physics;
  GrowthOptions growth;
  const Phenotype p = Grow(g, growth);
  OdeThread thread;
  const int steps = 600;
  for (auto _ : state) {
    RandomStream seed_stream(BenchSpec().food_seed, Purpose::kEvaluation, 0);
    OdeWorld world(static_cast<uint32_t>(seed_stream.NextU64() >> 32));  // Evaluate's seed
    dWorldSetGravity(world.world(), 0, 0, physics.gravity);
    dWorldSetERP(world.world(), physics.erp);
    dWorldSetCFM(world.world(), physics.cfm);
    dWorldSetQuickStepNumIterations(world.world(), static_cast<int>(physics.solver_iterations));
    dGeomID ground = dCreatePlane(world.space(), 0, 0, 1, 0);
    {
      Creature creature(world, p, physics);
      struct Ctx {
        OdeWorld* w;
        const PhysicsConfig* physics;
      } ctx{&world, &physics};
      for (int s = 0; s < steps; ++s) {
        dSpaceCollide(world.space(), &ctx, [](void* data, dGeomID a, dGeomID b) {
          auto* c = static_cast<Ctx*>(data);
          dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
          if (ba && bb && dAreConnectedExcluding(ba, bb, dJointTypeContact)) return;
          dContact contact[16];
          const int n = dCollide(a, b, static_cast<int>(c->physics->max_contacts), &contact[0].geom,
                                 sizeof(dContact));
          for (int i = 0; i < n; ++i) {
            contact[i].surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
            contact[i].surface.mu = c->physics->friction;
            contact[i].surface.soft_erp = c->physics->contact_erp;
            contact[i].surface.soft_cfm = c->physics->contact_cfm;
            dJointAttach(dJointCreateContact(c->w->world(), c->w->contacts(), &contact[i]), ba, bb);
          }
        });
        world.Step(physics.dt);
        dJointGroupEmpty(world.contacts());
      }
    }
    dGeomDestroy(ground);
  }
  state.counters["us_per_step"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * steps * 1e-6,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_BareOde)->Arg(4)->Arg(12)->Unit(benchmark::kMillisecond);

// The same network with every neuron a CTRNN neuron (the same inputs and effectors): with a
// still walker the bodies move identically, so the difference is the controllers' alone.
Genome AsCtrnn(Genome g) {
  g.controller = "ctrnn";
  const auto convert = [](std::vector<Neuron>& neurons) {
    for (Neuron& n : neurons) {
      n.type = NeuronType::kCtrnn;
      n.params = {0.2, 0.0, 1.0};
    }
  };
  for (BlockNode& node : g.nodes) convert(node.neurons);
  convert(g.global_neurons);
  return g;
}

void BM_Evaluate(benchmark::State& state) {
  Genome g = ForBlocks(static_cast<int>(state.range(0)), state.range(1) == 0);
  if (state.range(2) == 1) g = AsCtrnn(g);
  GrowthOptions growth;
  const Phenotype p = Grow(g, growth);
  if (p.blocks.size() != static_cast<size_t>(state.range(0))) {
    state.SkipWithError("the bench creature did not grow to its size");
    return;
  }
  for (auto _ : state) {
    Result<EvaluationResult> r = Evaluate(g, BenchSpec(), PhysicsConfig{}, growth);
    if (!r.ok() || !r->valid) {
      state.SkipWithError(r.ok() ? r->invalid_reason.c_str() : r.status().message().c_str());
      return;
    }
    benchmark::DoNotOptimize(r->fitness);
  }
  state.counters["us_per_step"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 600 * 1e-6,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
// Second argument: 0 still (like for like with BM_BareOde), 1 walking. Third: 0 the Sims
// brain, 1 the same network as a CTRNN.
BENCHMARK(BM_Evaluate)
    ->Args({4, 0, 0})
    ->Args({12, 0, 0})
    ->Args({4, 1, 0})
    ->Args({12, 1, 0})
    ->Args({4, 0, 1})
    ->Args({12, 0, 1})
    ->Unit(benchmark::kMillisecond);

// The validity test alone (growth, wiring, the interpenetration check in a fresh ODE world), as
// breeding runs it once per draw since engine 5: against BM_Evaluate of the same creature, the
// share of an evaluation a redrawn birth costs.
void BM_ValidityTest(benchmark::State& state) {
  const Genome g = ForBlocks(static_cast<int>(state.range(0)), false);
  GrowthOptions growth;
  for (auto _ : state) {
    Result<std::string> why = InvalidReason(g, BenchSpec(), PhysicsConfig{}, growth);
    if (!why.ok() || !why->empty()) {
      state.SkipWithError(why.ok() ? why->c_str() : why.status().message().c_str());
      return;
    }
    benchmark::DoNotOptimize(*why);
  }
}
BENCHMARK(BM_ValidityTest)->Arg(4)->Arg(12)->Unit(benchmark::kMillisecond);

void BM_Pool(benchmark::State& state) {
  const Genome g = ForBlocks(4, false);
  std::vector<EvaluationJob> jobs(16, EvaluationJob{&g, BenchSpec()});
  for (size_t i = 0; i < jobs.size(); ++i) jobs[i].spec.food_seed = i;
  for (auto _ : state) {
    auto r = LocalEvaluator(static_cast<unsigned>(state.range(0)))
                 .EvaluateAll(jobs, PhysicsConfig{}, GrowthOptions{});
    benchmark::DoNotOptimize(r.ok());
  }
  state.counters["evaluations_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 16, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Pool)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The queue as evolution uses it: two batches (generations of two repeats) always in flight,
// of uneven cost (still 4-block and walking 12-block creatures, about 1:4), so that a thread
// which finishes its batch's last job takes the other batch's next one. 1 and 2 threads; the
// ratio of their evaluations_per_s is the pool's speedup.
void BM_PoolQueue(benchmark::State& state) {
  const Genome small = ForBlocks(4, true), large = ForBlocks(12, false);
  std::vector<EvaluationJob> jobs;
  for (int i = 0; i < 16; ++i) {
    jobs.push_back({i % 4 == 0 ? &large : &small, BenchSpec()});
    jobs.back().spec.food_seed = static_cast<uint64_t>(i);
  }
  const LocalEvaluator evaluator(static_cast<unsigned>(state.range(0)));
  std::unique_ptr<EvaluationQueue> queue = evaluator.OpenQueue();
  uint64_t tag = 0;
  for (int k = 0; k < 2; ++k) {
    if (!queue->Submit(tag++, jobs, PhysicsConfig{}, GrowthOptions{}).ok()) {
      state.SkipWithError("submit failed");
      return;
    }
  }
  for (auto _ : state) {
    Result<EvaluationQueue::Done> done = queue->Next();
    if (!done.ok() || !queue->Submit(tag++, jobs, PhysicsConfig{}, GrowthOptions{}).ok()) {
      state.SkipWithError("queue failed");
      return;
    }
    benchmark::DoNotOptimize(done->results.data());
  }
  while (queue->in_flight() > 0) (void)queue->Next();
  state.counters["evaluations_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 16, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PoolQueue)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The machine's own limit for BM_PoolQueue's work: the same 16 jobs split by hand into halves
// of equal cost (2 large and 6 small each) on two plain threads, no queue, no handing out. The
// pool's efficiency is BM_PoolQueue/2 over this, measured in the same run.
void BM_PoolIdealSplit(benchmark::State& state) {
  const Genome small = ForBlocks(4, true), large = ForBlocks(12, false);
  // Jobs 0, 4, 8 and 12 are the large ones: each half takes two of them and six small ones.
  auto half = [&](int first) {
    for (int i = first * 8; i < first * 8 + 8; ++i) {
      EvaluationSpec spec = BenchSpec();
      spec.food_seed = static_cast<uint64_t>(i);
      Result<EvaluationResult> r =
          Evaluate(i % 4 == 0 ? large : small, spec, PhysicsConfig{}, GrowthOptions{});
      benchmark::DoNotOptimize(r.ok());
    }
  };
  for (auto _ : state) {
    std::thread other([&] {
      OdeThread ode;
      half(1);
    });
    half(0);
    other.join();
  }
  state.counters["evaluations_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 16, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PoolIdealSplit)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace forage

BENCHMARK_MAIN();
