#include "engine/sim/evaluation.h"

#define XXH_INLINE_ALL
#include <xxhash.h>

#include <cmath>
#include <limits>
#include <memory>

#include "engine/brain/controller.h"
#include "engine/fitness/fitness_function.h"
#include "engine/math/det_math.h"
#include "engine/rng/distributions.h"
#include "engine/rng/philox_stream.h"
#include "engine/sim/contacts.h"
#include "engine/sim/creature.h"
#include "engine/sim/ode_runtime.h"
#include "engine/sim/sensor_set.h"
#include "engine/util/number_format.h"

namespace forage {

namespace {

struct CollisionContext {
  dWorldID world;
  dJointGroupID contacts;
  const PhysicsConfig* physics;
  const SensorSet* sensor_set;
  const SensorLayout* layout;
  std::vector<double>* sensors;  // contact slots are set here
};

void MarkContact(dGeomID g, CollisionContext* ctx) {
  const auto block = reinterpret_cast<intptr_t>(dGeomGetData(g));
  if (block >= 0)
    ctx->sensor_set->MarkContact(*ctx->layout, static_cast<uint32_t>(block), *ctx->sensors);
}

void NearCallback(void* data, dGeomID a, dGeomID b) {
  auto* ctx = static_cast<CollisionContext*>(data);
  dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
  if (ba != nullptr && bb != nullptr && dAreConnectedExcluding(ba, bb, dJointTypeContact)) return;
  const int n = AddContacts(ctx->world, ctx->contacts, *ctx->physics, a, b);
  if (n > 0) {
    MarkContact(a, ctx);
    MarkContact(b, ctx);
  }
}

// The food position before any exists (traces of the activation sequence).
constexpr Vec2 kNoFood = {std::numeric_limits<double>::quiet_NaN(),
                          std::numeric_limits<double>::quiet_NaN()};

double Distance(const Vec2& a, const Vec2& b) {
  return GroundDistance(a, b);
}

uint32_t ShuffleSeed(const EvaluationSpec& spec, uint32_t sim) {
  const uint32_t stream_id = spec.shuffle == ShuffleScope::kEvaluation ? 0 : sim;
  RandomStream stream(spec.food_seed, Purpose::kEvaluation, stream_id);
  return static_cast<uint32_t>(stream.NextU64() >> 32);
}

// Where ablated sensors see food `food` of simulation `sim`: as far from `organism` as the real
// food, in a direction of its own stream, so that the distance sensor keeps its range and the
// angle sensor is uninformative.
Vec2 DecoyFood(const EvaluationSpec& spec, uint32_t sim, uint32_t food, const Vec2& organism,
               const Vec2& real) {
  constexpr double kTwoPi = 6.28318530717958647692;
  RandomStream stream(spec.food_seed, Purpose::kDecoyFood, sim, food);
  const double angle = UniformReal(stream, 0.0, kTwoPi);
  const double d = GroundDistance(organism, real);
  return {organism[0] + d * det::Cos(angle), organism[1] + d * det::Sin(angle)};
}

class Simulation {
 public:
  Simulation(const Phenotype& phenotype, const ControllerModel& brain, const SensorSet& sensor_set,
             const EvaluationSpec& spec, const PhysicsConfig& physics, uint32_t index,
             const TraceSink* trace, std::optional<FoodAblation> fed_ablation)
      : brain_(brain),
        brain_state_(brain.NewState()),
        sensor_set_(sensor_set),
        spec_(spec),
        physics_(physics),
        index_(index),
        trace_(trace),
        fitness_(*FindFitnessFunction(spec.fitness)),  // Evaluate validated the name
        world_(ShuffleSeed(spec, index)),
        fed_ablation_(fed_ablation) {
    dWorldSetGravity(world_.world(), 0, 0, physics.gravity);
    dWorldSetERP(world_.world(), physics.erp);
    dWorldSetCFM(world_.world(), physics.cfm);
    dWorldSetQuickStepNumIterations(world_.world(), static_cast<int>(physics.solver_iterations));
    dWorldSetContactMaxCorrectingVel(world_.world(), physics.contact_max_correcting_vel);
    ground_ = dCreatePlane(world_.space(), 0, 0, 1, 0);
    dGeomSetData(ground_, reinterpret_cast<void*>(intptr_t{-1}));
    creature_ = std::make_unique<Creature>(world_, phenotype, physics);
    sensors_.assign(brain_.sensors().size(), 0.0);
    food_slots_ = sensor_set_.FoodSlots(brain_.sensors());
    hash_ = XXH3_createState();
    XXH3_64bits_reset(hash_);
  }
  ~Simulation() {
    XXH3_freeState(hash_);
    creature_.reset();
    dGeomDestroy(ground_);
  }

  const Creature& creature() const { return *creature_; }

  SimulationResult Run() {
    SimulationResult r;
    r.index = index_;
    r.direction = SimulationDirection(spec_, index_);
    // Engine 5 places the first food once the brain takes control; until then none exists.
    const bool food_at_birth = spec_.first_food_from == FoodAnchor::kBirth;
    Vec2 food = kNoFood;
    if (food_at_birth) food = PlaceFood(spec_, index_, 0, creature_->RootGroundPosition());

    const uint32_t settle_steps = SettleSteps(spec_, physics_);
    const auto timer_steps =
        static_cast<uint32_t>(std::max(1L, std::lround(spec_.timer / physics_.dt)));
    uint32_t step = 0;
    settle_energy_limit_ = creature_->MechanicalEnergy(physics_.gravity) +
                           physics_.max_settle_energy_gain * creature_->TotalMass();
    for (uint32_t k = 0; k < settle_steps; ++k) {
      Collide();
      if (!Advance(++step, r, true)) return Finish(r);
      Trace(step, false, 0, food, false, 0);
    }

    SimulationRecord record;
    r.first_position = creature_->RootGroundPosition();
    if (!food_at_birth) food = PlaceFood(spec_, index_, 0, r.first_position);
    r.foods.push_back(food);
    sensed_food_ = SensedFood(0, r.first_position, food);
    ApproachReward reward(1, Distance(r.first_position, food));
    r.episodes.push_back({reward.last_distance(), reward.last_distance(), 0.0, false});
    uint32_t episode_start = 0;
    bool all_absorbed = false;
    uint32_t timer_left = timer_steps;
    const uint32_t updates = std::max<uint32_t>(1, physics_.brain_updates_per_step);
    BrainClock clock;
    clock.dt = physics_.dt / updates;
    clock.updates_per_step = updates;
    for (uint32_t active = 0;; ++active) {
      Collide();
      Sense(sensed_food_, active == 0);
      for (uint32_t u = 0; u < updates; ++u) {
        clock.time = static_cast<double>(active * updates + u) * clock.dt;
        brain_.Update(*brain_state_, sensors_, clock);
      }
      for (size_t e = 0; e < brain_.effector_count(); ++e) {
        const double out = std::clamp(brain_.Effector(*brain_state_, e, sensors_), -1.0, 1.0);
        creature_->SetMotor(brain_.EffectorBlock(e), brain_.EffectorDof(e),
                            out * physics_.max_joint_speed);
      }
      if (!Advance(++step, r, false)) {
        record.diverged = true;
        break;
      }
      ++r.steps;
      const Vec2 position = creature_->RootGroundPosition();
      const double d = Distance(position, food);
      bool absorbed_now = false;
      if (!all_absorbed) {
        reward.Step(d);
        SimulationResult::FoodEpisode& episode = r.episodes.back();
        episode.end_distance = d;
        episode.seconds = static_cast<double>(r.steps - episode_start) * physics_.dt;
        if (d <= spec_.absorption_radius) {
          absorbed_now = true;
          r.episodes.back().absorbed = true;
          ++r.foods_absorbed;
          record.log_w_s.push_back(reward.log_reward());
          timer_left = timer_steps;
          if (r.foods.size() < spec_.foods_per_simulation) {
            food = PlaceFood(spec_, index_, static_cast<uint32_t>(r.foods.size()), position);
            sensed_food_ = SensedFood(static_cast<uint32_t>(r.foods.size()), position, food);
            r.foods.push_back(food);
            reward =
                ApproachReward(static_cast<uint32_t>(r.foods.size()), Distance(position, food));
            r.episodes.push_back({reward.last_distance(), reward.last_distance(), 0.0, false});
            episode_start = r.steps;
          } else {
            all_absorbed = true;  // the last food stays in place until the timer expires
          }
        }
      }
      Trace(step, true, static_cast<uint32_t>(r.foods.size() - 1), food, absorbed_now,
            r.foods_absorbed);
      if (all_absorbed && spec_.end_when_decided) break;
      if (!absorbed_now && --timer_left == 0) break;
    }
    if (!all_absorbed && record.log_w_s.size() < r.foods.size())
      record.log_w_s.push_back(reward.log_reward());
    r.last_position = creature_->RootGroundPosition();
    record.absorbed = r.foods_absorbed;
    record.active_steps = r.steps;
    record.first_position = r.first_position;
    record.last_position = r.last_position;
    r.log_w_s = record.log_w_s;
    r.score = ScoreSimulation(record, fitness_);
    return Finish(r);
  }

 private:
  void Collide() {
    sensor_set_.ClearContacts(brain_.sensors(), sensors_);
    CollisionContext ctx{world_.world(), world_.contacts(), &physics_,
                         &sensor_set_,   &brain_.sensors(), &sensors_};
    dSpaceCollide(world_.space(), &ctx, &NearCallback);
  }

  // The food the food sensors see: the real one, or under a decoy ablation its decoy.
  Vec2 SensedFood(uint32_t index, const Vec2& organism, const Vec2& real) const {
    if (fed_ablation_ != FoodAblation::kDecoy) return real;
    return DecoyFood(spec_, index_, index, organism, real);
  }

  // `first`: the step the brain takes control, whose food readings a frozen ablation keeps.
  void Sense(const Vec2& food, bool first) {
    sensor_set_.Measure(*creature_, food, brain_, sensors_);
    if (fed_ablation_ != FoodAblation::kFrozen) return;
    if (first) {
      frozen_.clear();
      for (uint32_t slot : food_slots_) frozen_.push_back(sensors_[slot]);
    }
    for (size_t i = 0; i < food_slots_.size(); ++i) sensors_[food_slots_[i]] = frozen_[i];
  }

  // Steps the world, hashes the state; false when the simulation diverged or became
  // implausible (then its outcome, step and reason say so).
  bool Advance(uint32_t step, SimulationResult& r, bool settling) {
    const bool stepped = world_.Step(physics_.dt);
    dJointGroupEmpty(world_.contacts());
    if (!stepped || !creature_->StateIsFinite()) {
      r.outcome = Outcome::kDiverged;
      r.diverged_at_step = step;
      return false;
    }
    state_.clear();
    creature_->AppendState(state_);
    XXH3_64bits_update(hash_, state_.data(), state_.size() * sizeof(double));
    if (step % kCheckpointInterval == 0) r.checkpoints.push_back(XXH3_64bits_digest(hash_));
    if (std::string reason = Implausibility(settling); !reason.empty()) {
      r.outcome = Outcome::kImplausible;
      r.diverged_at_step = step;
      r.end_reason = std::move(reason);
      return false;
    }
    return true;
  }

  // What no real body does: a root faster than a sprinter, a block deep in the ground, or
  // energy appearing while the motors only hold still. "" when nothing.
  std::string Implausibility(bool settling) const {
    if (std::string why = ImplausibleMotion(*creature_, physics_); !why.empty()) return why;
    if (settling) {
      const double energy = creature_->MechanicalEnergy(physics_.gravity);
      if (energy > settle_energy_limit_) {
        return "energy " + FormatDouble(energy) + " J exceeds the start's by more than " +
               FormatDouble(physics_.max_settle_energy_gain) + " J/kg while motors hold still";
      }
    }
    return "";
  }

  SimulationResult& Finish(SimulationResult& r) {
    r.trajectory_hash = XXH3_64bits_digest(hash_);
    if (r.outcome != Outcome::kCompleted) {
      SimulationRecord record;
      record.diverged = true;
      r.score = ScoreSimulation(record, fitness_);
      r.last_position = r.first_position;
    }
    return r;
  }

  void Trace(uint32_t step, bool active, uint32_t food_index, const Vec2& food, bool absorbed,
             uint32_t foods_absorbed) {
    if (trace_ == nullptr) return;
    TraceRow row;
    row.sim = index_;
    row.step = step;
    row.t = static_cast<double>(step) * physics_.dt;
    row.active = active;
    const dReal* p = dBodyGetPosition(creature_->body(0));
    row.root_x = p[0];
    row.root_y = p[1];
    row.root_z = p[2];
    row.food_index = food_index;
    row.food_x = food[0];
    row.food_y = food[1];
    row.distance = Distance({p[0], p[1]}, food);
    row.absorbed = absorbed;
    row.foods_absorbed = foods_absorbed;
    row.creature = creature_.get();
    row.trajectory_digest = XXH3_64bits_digest(hash_);
    (*trace_)(row);
  }

  const ControllerModel& brain_;
  std::unique_ptr<ControllerState> brain_state_;  // this simulation's own: nothing carries over
  const SensorSet& sensor_set_;
  const EvaluationSpec& spec_;
  const PhysicsConfig& physics_;
  uint32_t index_;
  const TraceSink* trace_;
  const FitnessFunction& fitness_;
  OdeWorld world_;
  dGeomID ground_ = nullptr;
  std::unique_ptr<Creature> creature_;
  std::vector<double> sensors_;
  std::vector<double> state_;
  XXH3_state_t* hash_ = nullptr;
  double settle_energy_limit_ = 0;  // J: the start's energy plus the allowed gain
  // Frozen or decoy food sensors, which the simulation feeds (a zero ablation is the wiring's).
  std::optional<FoodAblation> fed_ablation_;
  std::vector<uint32_t> food_slots_;
  std::vector<double> frozen_;
  Vec2 sensed_food_ = kNoFood;
};

// The organism as an evaluation simulates it: its grown body, sensor set and brain, or why the
// validity test refuses it before any world exists (one block, no sensor-to-effector path).
// The interpenetration part of the test needs a body in a world, so it is the caller's.
struct BuiltOrganism {
  Phenotype phenotype;
  const SensorSet* sensor_set = nullptr;
  std::unique_ptr<const ControllerModel> brain;
  std::string invalid_reason;
};

Result<BuiltOrganism> BuildOrganism(const Genome& genome, const EvaluationSpec& spec,
                                    const GrowthOptions& growth, const Knockout& wired) {
  BuiltOrganism o;
  o.phenotype = Grow(genome, growth);
  if (o.phenotype.blocks.size() < 2) {
    o.invalid_reason = "one block: nothing can move";
    return o;
  }
  o.sensor_set = FindSensorSet(spec.sensors);  // Validate checked the name
  const SensorLayout layout =
      o.sensor_set->Layout(static_cast<uint32_t>(o.phenotype.blocks.size()));
  Result<std::unique_ptr<const ControllerModel>> built =
      BuildController(genome, o.phenotype, layout, wired, o.sensor_set->FoodSlots(layout));
  if (!built.ok()) return built.status();
  o.brain = std::move(built).value();
  if (!o.brain->HasSensorToEffectorPath())
    o.invalid_reason = "no path in the network connects a sensor to an effector";
  return o;
}

}  // namespace

Result<EvaluationResult> Evaluate(const Genome& genome, const EvaluationSpec& spec,
                                  const PhysicsConfig& physics, const GrowthOptions& growth,
                                  const TraceSink* trace, const Knockout* knockout) {
  if (Status s = Validate(spec); !s.ok()) return s;
  if (const Status& s = OdeSelfCheck(); !s.ok()) return s;
  OdeThread thread_data;  // idempotent per thread
  EvaluationResult result;
  std::optional<FoodAblation> fed_ablation;
  Knockout wired = knockout != nullptr ? *knockout : Knockout{};
  if (wired.food_sensors && wired.food_ablation != FoodAblation::kZero) {
    fed_ablation = wired.food_ablation;
    wired.food_sensors = false;  // the wiring reads them; the simulation feeds what they read
  }
  Result<BuiltOrganism> organism = BuildOrganism(genome, spec, growth, wired);
  if (!organism.ok()) return organism.status();
  if (!organism->invalid_reason.empty()) {
    result.invalid_reason = organism->invalid_reason;
    return result;
  }
  const Phenotype& phenotype = organism->phenotype;
  const SensorSet& sensor_set = *organism->sensor_set;
  const ControllerModel& brain = *organism->brain;
  XXH3_state_t* hash = XXH3_createState();
  XXH3_64bits_reset(hash);
  std::vector<SimulationRecord> records;
  for (uint32_t i = 0; i < spec.simulations(); ++i) {
    Simulation sim(phenotype, brain, sensor_set, spec, physics, i, trace, fed_ablation);
    if (i == 0) {
      if (auto overlap = sim.creature().FindInterpenetration(physics.penetration_tolerance)) {
        XXH3_freeState(hash);
        result.invalid_reason = *overlap;
        return result;
      }
    }
    SimulationResult r = sim.Run();
    XXH3_64bits_update(hash, &r.trajectory_hash, sizeof r.trajectory_hash);
    SimulationRecord record;
    record.absorbed = r.foods_absorbed;
    record.diverged = r.outcome != Outcome::kCompleted;
    records.push_back(record);
    result.simulations.push_back(std::move(r));
  }
  result.trajectory_hash = XXH3_64bits_digest(hash);
  XXH3_freeState(hash);
  std::vector<SimulationScore> scores;
  for (const SimulationResult& r : result.simulations) scores.push_back(r.score);
  result.valid = true;
  result.fitness = CombineScores(scores, records, *FindFitnessFunction(spec.fitness));
  return result;
}

Result<std::string> InvalidReason(const Genome& genome, const EvaluationSpec& spec,
                                  const PhysicsConfig& physics, const GrowthOptions& growth) {
  if (Status s = Validate(spec); !s.ok()) return s;
  if (const Status& s = OdeSelfCheck(); !s.ok()) return s;
  OdeThread thread_data;
  Result<BuiltOrganism> organism = BuildOrganism(genome, spec, growth, Knockout{});
  if (!organism.ok()) return organism.status();
  if (!organism->invalid_reason.empty()) return organism->invalid_reason;
  OdeWorld world(0);
  const Creature creature(world, organism->phenotype, physics);
  if (auto overlap = creature.FindInterpenetration(physics.penetration_tolerance)) return *overlap;
  return std::string();
}

double GroundDistance(const Vec2& a, const Vec2& b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  return std::sqrt(dx * dx + dy * dy);
}

std::optional<bool> ReadsFoodSensors(const Genome& genome, const EvaluationSpec& spec,
                                     const GrowthOptions& growth) {
  // A plugin's sensor set may measure more of the food than the slots it names as food slots.
  if (spec.sensors != "paper") return std::nullopt;
  const Phenotype phenotype = Grow(genome, growth);
  if (phenotype.blocks.size() < 2) return std::nullopt;
  const SensorSet& sensor_set = *FindSensorSet(spec.sensors);
  const SensorLayout layout = sensor_set.Layout(static_cast<uint32_t>(phenotype.blocks.size()));
  const std::vector<uint32_t> food = sensor_set.FoodSlots(layout);
  Result<std::unique_ptr<const ControllerModel>> built =
      BuildController(genome, phenotype, layout, Knockout{}, food);
  if (!built.ok()) return std::nullopt;
  for (uint32_t slot : food) {
    if ((*built)->ReadsSensor(slot)) return true;
  }
  return false;
}

uint32_t SettleSteps(const EvaluationSpec& spec, const PhysicsConfig& physics) {
  return static_cast<uint32_t>(std::lround(spec.settle_time / physics.dt));
}

}  // namespace forage
