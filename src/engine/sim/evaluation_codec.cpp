#include "engine/sim/evaluation_codec.h"

#include <xxhash.h>

#include "engine/genome/genome_codec.h"
#include "engine/util/bytes.h"

namespace forage {
namespace {

// Bumped with any change of the layout below: both ends must agree on it.
constexpr uint32_t kWireVersion = 3;

void PutSpec(ByteWriter& w, const EvaluationSpec& s) {
  w.Text(s.fitness);
  w.U32(s.directions);
  w.U32(s.foods_per_simulation);
  w.Text(s.placement);
  w.Text(s.sensors);
  for (double v : {s.noise, s.food_distance, s.absorption_radius, s.timer, s.settle_time,
                   s.random_half_width, s.random_min_distance}) {
    w.F64(v);
  }
  w.U64(s.food_seed);
  w.U32(static_cast<uint32_t>(s.fixed_foods.size()));
  for (const auto& f : s.fixed_foods) {
    w.F64(f[0]);
    w.F64(f[1]);
  }
  w.U8(s.end_when_decided ? 1 : 0);
  w.U8(static_cast<uint8_t>(s.first_food_from));
  w.U8(static_cast<uint8_t>(s.shuffle));
}

void GetSpec(ByteReader& r, EvaluationSpec& s) {
  s.fitness = r.Text();
  s.directions = r.U32();
  s.foods_per_simulation = r.U32();
  s.placement = r.Text();
  s.sensors = r.Text();
  for (double* v : {&s.noise, &s.food_distance, &s.absorption_radius, &s.timer, &s.settle_time,
                    &s.random_half_width, &s.random_min_distance}) {
    *v = r.F64();
  }
  s.food_seed = r.U64();
  s.fixed_foods.resize(r.Count(16));
  for (auto& f : s.fixed_foods) {
    f[0] = r.F64();
    f[1] = r.F64();
  }
  s.end_when_decided = r.U8() == 1;
  s.first_food_from = r.U8() == 1 ? FoodAnchor::kBirth : FoodAnchor::kActivation;
  s.shuffle = r.U8() == 1 ? ShuffleScope::kSimulation : ShuffleScope::kEvaluation;
}

void PutContext(ByteWriter& w, const PhysicsConfig& p, const GrowthOptions& g) {
  for (double v : {p.dt, p.gravity, p.erp, p.cfm, p.friction, p.contact_erp, p.contact_cfm,
                   p.density, p.motor_strength, p.max_joint_speed, p.spawn_gap,
                   p.penetration_tolerance, p.contact_max_correcting_vel, p.max_motor_acceleration,
                   p.max_root_speed, p.max_ground_penetration, p.max_settle_energy_gain}) {
    w.F64(v);
  }
  w.U32(p.solver_iterations);
  w.U32(p.max_contacts);
  w.U32(p.brain_updates_per_step);
  w.U32(g.block_cap);
  w.F64(g.min_extent);
  w.F64(g.max_extent);
}

void GetContext(ByteReader& r, PhysicsConfig& p, GrowthOptions& g) {
  for (double* v :
       {&p.dt, &p.gravity, &p.erp, &p.cfm, &p.friction, &p.contact_erp, &p.contact_cfm, &p.density,
        &p.motor_strength, &p.max_joint_speed, &p.spawn_gap, &p.penetration_tolerance,
        &p.contact_max_correcting_vel, &p.max_motor_acceleration, &p.max_root_speed,
        &p.max_ground_penetration, &p.max_settle_energy_gain}) {
    *v = r.F64();
  }
  p.solver_iterations = r.U32();
  p.max_contacts = r.U32();
  p.brain_updates_per_step = r.U32();
  g.block_cap = r.U32();
  g.min_extent = r.F64();
  g.max_extent = r.F64();
}

Status Truncated(const char* what, const ByteReader& r) {
  return Status::InvalidInput(std::string(what) + ": malformed at byte " +
                              std::to_string(r.offset()));
}

}  // namespace

std::string EncodeJob(uint64_t id, const EvaluationJob& job, const PhysicsConfig& physics,
                      const GrowthOptions& growth, uint64_t* genome_hash) {
  ByteWriter w;
  w.U32(kWireVersion);
  w.U64(id);
  const std::vector<uint8_t> genome = EncodeBinary(*job.genome);
  if (genome_hash != nullptr) *genome_hash = XXH3_64bits(genome.data(), genome.size());
  w.Text(std::string_view(reinterpret_cast<const char*>(genome.data()), genome.size()));
  PutSpec(w, job.spec);
  w.U8(job.knockout != nullptr ? 1 : 0);
  if (job.knockout != nullptr) {
    w.U32(static_cast<uint32_t>(job.knockout->neurons.size()));
    for (uint32_t n : job.knockout->neurons) w.U32(n);
    w.U8(job.knockout->food_sensors ? 1 : 0);
    w.U8(static_cast<uint8_t>(job.knockout->food_ablation));
  }
  PutContext(w, physics, growth);
  return w.Take();
}

Result<OwnedJob> DecodeJob(std::string_view bytes) {
  ByteReader r(bytes);
  if (r.U32() != kWireVersion) return Status::InvalidInput("job: another wire version");
  OwnedJob job;
  job.id = r.U64();
  const std::string genome = r.Text();
  if (r.failed()) return Truncated("job", r);
  Result<Genome> g = DecodeBinary(genome, "job genome");
  if (!g.ok()) return g.status();
  job.genome = std::move(g).value();
  job.genome_hash = XXH3_64bits(genome.data(), genome.size());
  GetSpec(r, job.spec);
  if (r.U8() == 1) {
    Knockout k;
    k.neurons.resize(r.Count(4));
    for (uint32_t& n : k.neurons) n = r.U32();
    k.food_sensors = r.U8() == 1;
    const uint8_t ablation = r.U8();
    k.food_ablation = ablation == 1   ? FoodAblation::kFrozen
                      : ablation == 2 ? FoodAblation::kDecoy
                                      : FoodAblation::kZero;
    job.knockout = std::move(k);
  }
  GetContext(r, job.physics, job.growth);
  if (r.failed() || !r.AtEnd()) return Truncated("job", r);
  return job;
}

std::string EncodeResult(const EvaluationResult& e) {
  ByteWriter w;
  w.U32(kWireVersion);
  w.U8(e.valid ? 1 : 0);
  w.Text(e.invalid_reason);
  w.F64(e.fitness);
  w.U64(e.trajectory_hash);
  w.U32(static_cast<uint32_t>(e.engine_version));
  w.U32(static_cast<uint32_t>(e.simulations.size()));
  for (const SimulationResult& s : e.simulations) {
    w.U32(s.index);
    w.F64(s.direction);
    w.U32(static_cast<uint32_t>(s.foods.size()));
    for (const Vec2& f : s.foods) {
      w.F64(f[0]);
      w.F64(f[1]);
    }
    w.U32(s.foods_absorbed);
    w.U32(s.steps);
    for (double v : {s.first_position[0], s.first_position[1], s.last_position[0],
                     s.last_position[1], s.score.w_l, s.score.w_r, s.score.w, s.score.log_w}) {
      w.F64(v);
    }
    w.U32(static_cast<uint32_t>(s.score.w_s.size()));
    for (double v : s.score.w_s) w.F64(v);
    w.U32(static_cast<uint32_t>(s.log_w_s.size()));
    for (double v : s.log_w_s) w.F64(v);
    w.U8(static_cast<uint8_t>(s.outcome));
    w.U32(s.diverged_at_step);
    w.Text(s.end_reason);
    w.U64(s.trajectory_hash);
    w.U32(static_cast<uint32_t>(s.checkpoints.size()));
    for (uint64_t c : s.checkpoints) w.U64(c);
    w.U32(static_cast<uint32_t>(s.episodes.size()));
    for (const SimulationResult::FoodEpisode& ep : s.episodes) {
      w.F64(ep.start_distance);
      w.F64(ep.end_distance);
      w.F64(ep.seconds);
      w.U8(ep.absorbed ? 1 : 0);
    }
  }
  return w.Take();
}

Result<EvaluationResult> DecodeResult(std::string_view bytes) {
  ByteReader r(bytes);
  if (r.U32() != kWireVersion) return Status::InvalidInput("result: another wire version");
  EvaluationResult e;
  e.valid = r.U8() == 1;
  e.invalid_reason = r.Text();
  e.fitness = r.F64();
  e.trajectory_hash = r.U64();
  e.engine_version = static_cast<int>(r.U32());
  e.simulations.resize(r.Count(8));
  for (SimulationResult& s : e.simulations) {
    if (r.failed()) break;
    s.index = r.U32();
    s.direction = r.F64();
    s.foods.resize(r.Count(16));
    for (Vec2& f : s.foods) {
      f[0] = r.F64();
      f[1] = r.F64();
    }
    s.foods_absorbed = r.U32();
    s.steps = r.U32();
    for (double* v :
         {&s.first_position[0], &s.first_position[1], &s.last_position[0], &s.last_position[1],
          &s.score.w_l, &s.score.w_r, &s.score.w, &s.score.log_w}) {
      *v = r.F64();
    }
    s.score.w_s.resize(r.Count(8));
    for (double& v : s.score.w_s) v = r.F64();
    s.log_w_s.resize(r.Count(8));
    for (double& v : s.log_w_s) v = r.F64();
    const uint8_t outcome = r.U8();
    if (outcome > static_cast<uint8_t>(Outcome::kImplausible)) return Truncated("result", r);
    s.outcome = static_cast<Outcome>(outcome);
    s.diverged_at_step = r.U32();
    s.end_reason = r.Text();
    s.trajectory_hash = r.U64();
    s.checkpoints.resize(r.Count(8));
    for (uint64_t& c : s.checkpoints) c = r.U64();
    s.episodes.resize(r.Count(25));
    for (SimulationResult::FoodEpisode& ep : s.episodes) {
      ep.start_distance = r.F64();
      ep.end_distance = r.F64();
      ep.seconds = r.F64();
      ep.absorbed = r.U8() == 1;
    }
  }
  if (r.failed() || !r.AtEnd()) return Truncated("result", r);
  return e;
}

uint64_t GenomeHash64(const Genome& genome) {
  const std::vector<uint8_t> bytes = EncodeBinary(genome);
  return XXH3_64bits(bytes.data(), bytes.size());
}

uint64_t SpecHash64(const EvaluationSpec& spec, const PhysicsConfig& physics,
                    const GrowthOptions& growth) {
  ByteWriter w;
  PutSpec(w, spec);
  PutContext(w, physics, growth);
  return XXH3_64bits(w.bytes().data(), w.bytes().size());
}

}  // namespace forage
