#include "engine/world/world.h"

#include <algorithm>
#include <cmath>

#include "engine/genome/variation.h"
#include "engine/math/det_math.h"
#include "engine/rng/distributions.h"
#include "engine/sim/contacts.h"
#include "engine/sim/evaluation.h"
#include "engine/sim/ode_runtime.h"
#include "engine/sim/sensor_set.h"
#include "engine/util/number_format.h"
#include "engine/util/stop_request.h"
#include "engine/world/step_workers.h"

namespace forage {
namespace {

constexpr double kTwoPi = 6.28318530717958647692;
constexpr double kWallThickness = 1.0, kWallHeight = 2.0;  // m

// A grown body and its brain, built from a genome: what every organism of that genome shares.
struct Anatomy {
  Phenotype phenotype;
  std::unique_ptr<const ControllerModel> brain;
};

}  // namespace

Status SensorSetKnown(const WorldConfig& config) {
  if (FindSensorSet(config.sensors) != nullptr) return Status::Ok();
  return Status::InvalidInput("world.sensors: no sensor set '" + config.sensors +
                              "' is registered (a plugin's? load it with --plugin FILE.so)");
}

namespace {

// The anatomy of `genome`, or why it cannot live (interpenetration is checked on the body).
Result<std::shared_ptr<const Anatomy>> GrowAnatomy(const Genome& genome, const WorldSetup& setup,
                                                   std::string& unfit) {
  auto a = std::make_shared<Anatomy>();
  a->phenotype = Grow(genome, setup.growth);
  if (a->phenotype.blocks.size() < 2) {
    unfit = "one block: nothing can move";
    return std::shared_ptr<const Anatomy>();
  }
  // The sensor set the founders evolved with (world.sensors), so brains meet the inputs they
  // were wired to; a plugin's set is found once its plugin is loaded.
  if (Status s = SensorSetKnown(setup.config); !s.ok()) return s;
  const SensorSet& sensors = *FindSensorSet(setup.config.sensors);
  const SensorLayout layout = sensors.Layout(static_cast<uint32_t>(a->phenotype.blocks.size()));
  Result<std::unique_ptr<const ControllerModel>> built =
      BuildController(genome, a->phenotype, layout, Knockout{}, sensors.FoodSlots(layout));
  if (!built.ok()) return built.status();
  a->brain = std::move(built).value();
  if (!a->brain->HasSensorToEffectorPath()) {
    unfit = "no path in the network connects a sensor to an effector";
    return std::shared_ptr<const Anatomy>();
  }
  return std::shared_ptr<const Anatomy>(std::move(a));
}

// The ground and four walls whose inner faces stand half the world's size from the centre,
// in `world`, under the world's physics. The walls are boxes, not planes: a plane is tested
// against every block at every step, a box only against the blocks beside it.
std::vector<dGeomID> BuildGround(OdeWorld& world, const PhysicsConfig& physics, double size) {
  dWorldSetGravity(world.world(), 0, 0, physics.gravity);
  dWorldSetERP(world.world(), physics.erp);
  dWorldSetCFM(world.world(), physics.cfm);
  dWorldSetQuickStepNumIterations(world.world(), static_cast<int>(physics.solver_iterations));
  dWorldSetContactMaxCorrectingVel(world.world(), physics.contact_max_correcting_vel);
  std::vector<dGeomID> environment;
  const double half = size / 2;
  environment.push_back(dCreatePlane(world.space(), 0, 0, 1, 0));
  const double thick = kWallThickness, tall = kWallHeight, span = size + 2 * thick;
  for (int side = 0; side < 4; ++side) {
    const double sign = side % 2 == 0 ? 1 : -1;
    const bool across_x = side < 2;  // the walls at x = +-half
    dGeomID wall =
        dCreateBox(world.space(), across_x ? thick : span, across_x ? span : thick, tall);
    const double offset = sign * (half + thick / 2);
    dGeomSetPosition(wall, across_x ? offset : 0, across_x ? 0 : offset, tall / 2);
    environment.push_back(wall);
  }
  for (dGeomID g : environment) dGeomSetData(g, reinterpret_cast<void*>(intptr_t{-1}));
  return environment;
}

// One organism's own ODE world (world.islands): its ground and walls, its shuffle stream.
struct Island {
  Island(uint32_t shuffle, const PhysicsConfig& physics, double size)
      : world(shuffle), environment(BuildGround(world, physics, size)) {}
  ~Island() {
    for (dGeomID g : environment) dGeomDestroy(g);
  }
  OdeWorld world;
  std::vector<dGeomID> environment;
};

struct Live {
  WorldOrganism record;  // bodies and brain are captured from the runtime state below
  std::shared_ptr<const Anatomy> anatomy;
  std::unique_ptr<Island> island;  // declared before the creature, so destroyed after it
  std::unique_ptr<Creature> creature;
  std::unique_ptr<ControllerState> brain;
  std::vector<double> sensors;
};

}  // namespace

class WorldRuntime {
 public:
  WorldRuntime(const WorldSetup& setup, uint32_t shuffle_state)
      : setup_(setup),
        config_(setup.config),
        physics_(setup.config.physics),
        sensor_set_(*FindSensorSet(setup.config.sensors)),  // GrowAnatomy found it first
        settle_steps_(setup.config.settle_steps()),
        max_age_steps_(setup.config.max_age_steps()),
        food_period_steps_(setup.config.food_period_steps()),
        census_steps_(setup.config.census_steps()),
        world_(shuffle_state, OdeWorld::Space::kSweepAndPrune),
        environment_(BuildGround(world_, physics_, config_.size)) {
    if (config_.islands && setup.threads > 1)
      workers_ = std::make_unique<StepWorkers>(setup.threads);
  }
  ~WorldRuntime() {
    lives_.clear();  // creatures before the world
    for (dGeomID g : environment_) dGeomDestroy(g);
  }

  const WorldSetup& setup_;
  const WorldConfig& config_;
  const PhysicsConfig& physics_;
  const SensorSet& sensor_set_;
  // The config's step counts, worked out once rather than at every step.
  const uint64_t settle_steps_, max_age_steps_, food_period_steps_, census_steps_;
  OdeWorld world_;
  std::vector<dGeomID> environment_;
  std::vector<std::unique_ptr<Live>> lives_;  // by id
  std::vector<WorldItem> items_;              // by id
  WorldState counters_;                       // step, stream counters, census counters only
  std::unique_ptr<StepWorkers> workers_;      // islands on several threads; else null

  // Builds an organism's body at its birth placement, with its state when it has one.
  Status Add(WorldOrganism record, std::shared_ptr<const Anatomy> anatomy, bool restore) {
    auto live = std::make_unique<Live>();
    live->anatomy = std::move(anatomy);
    if (config_.islands) {
      // A newborn's island shuffles from its own keyed stream; a rebuilt one continues its own.
      if (!restore) {
        record.shuffle = static_cast<uint32_t>(
            RandomStream(config_.seed, Purpose::kWorldIsland, record.id).NextU64() >> 32);
      }
      live->island = std::make_unique<Island>(record.shuffle, physics_, config_.size);
    }
    live->creature = std::make_unique<Creature>(live->island ? live->island->world : world_,
                                                live->anatomy->phenotype, physics_, &record.birth);
    if (restore) {
      if (record.bodies.size() != live->creature->block_count() * Creature::kStatePerBody) {
        return Status::InvalidInput("organism " + std::to_string(record.id) + ": " +
                                    std::to_string(record.bodies.size()) +
                                    " body values for a body of " +
                                    std::to_string(live->creature->block_count()) + " blocks");
      }
      live->creature->SetState(record.bodies);
    }
    live->creature->EnableJointFeedback();
    for (size_t b = 0; b < live->creature->block_count(); ++b)
      dBodySetData(live->creature->body(b), live.get());
    live->brain = live->anatomy->brain->NewState();
    if (restore) {
      if (Status s = live->anatomy->brain->LoadState(*live->brain, record.brain); !s.ok())
        return s.WithContext("organism " + std::to_string(record.id));
    }
    live->sensors.assign(live->anatomy->brain->sensors().size(), 0.0);
    record.bodies.clear();
    record.brain.clear();
    live->record = std::move(record);
    lives_.push_back(std::move(live));
    return Status::Ok();
  }

  // A place inside the walls, `margin` from them.
  Vec2 Clamp(Vec2 p) const {
    const double half = config_.size / 2 - config_.food_margin;
    return {std::clamp(p[0], -half, half), std::clamp(p[1], -half, half)};
  }

  // What a collision callback needs: the runtime and the ODE world whose space it collides.
  struct Colliding {
    WorldRuntime* runtime;
    OdeWorld* world;
  };
  static void Near(void* data, dGeomID a, dGeomID b) {
    auto* c = static_cast<Colliding*>(data);
    c->runtime->Collide(*c->world, a, b);
  }

  void Collide(OdeWorld& world, dGeomID a, dGeomID b) {
    dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
    if (ba == nullptr && bb == nullptr) return;  // a wall on the ground: nothing moves
    if (ba != nullptr && bb != nullptr) {
      if (dAreConnectedExcluding(ba, bb, dJointTypeContact)) return;
      if (!config_.collisions && dBodyGetData(ba) != dBodyGetData(bb)) return;
    }
    if (AddContacts(world.world(), world.contacts(), physics_, a, b) > 0) {
      Mark(a, ba);
      Mark(b, bb);
    }
  }

  void Mark(dGeomID g, dBodyID body) {
    if (body == nullptr) return;
    Live* live = static_cast<Live*>(dBodyGetData(body));
    const auto block = reinterpret_cast<intptr_t>(dGeomGetData(g));
    sensor_set_.MarkContact(live->anatomy->brain->sensors(), static_cast<uint32_t>(block),
                            live->sensors);
  }

  // The nearest item to `p` by squared ground distance (the lowest id among equals), or
  // nullptr when none lies about.
  const WorldItem* NearestItem(const Vec2& p) const {
    const WorldItem* best = nullptr;
    double best_d = INFINITY;
    for (const WorldItem& item : items_) {
      const double dx = item.x - p[0], dy = item.y - p[1];
      const double d = dx * dx + dy * dy;
      if (d < best_d) {
        best_d = d;
        best = &item;
      }
    }
    return best;
  }

  // Where the food sensors of `live` see food: the nearest item, or `root` itself when none
  // lies about. A food-blind organism sees, for each item, a decoy as far from it as the item,
  // in a direction its own stream draws once per item, so its sensors keep their range and
  // lose only the direction.
  Vec2 SensedFood(const Live& live, const Vec2& root) const {
    const WorldItem* item = NearestItem(root);
    if (item == nullptr) return root;
    const Vec2 real{item->x, item->y};
    if (config_.control_of(live.record.lineage) != WorldControl::kFoodBlind) return real;
    RandomStream decoy(config_.seed, Purpose::kWorldDecoy, live.record.id, item->id);
    const double angle = UniformReal(decoy, 0, kTwoPi);
    const double d = GroundDistance(root, real);
    double sine = 0, cosine = 1;
    det::SinCos(angle, &sine, &cosine);
    return {root[0] + d * cosine, root[1] + d * sine};
  }

  void Think(Live& live) {
    const ControllerModel& brain = *live.anatomy->brain;
    const uint64_t settle = settle_steps_;
    if (live.record.age_steps < settle) return;  // motors hold still (set to 0 at build)
    if (config_.control_of(live.record.lineage) == WorldControl::kSessile) return;  // for life
    const Vec2 food = SensedFood(live, live.creature->RootGroundPosition());
    sensor_set_.Measure(*live.creature, food, brain, live.sensors);
    const uint32_t updates = std::max<uint32_t>(1, physics_.brain_updates_per_step);
    BrainClock clock;
    clock.dt = physics_.dt / updates;
    clock.updates_per_step = updates;
    const uint64_t active = live.record.age_steps - settle;
    for (uint32_t u = 0; u < updates; ++u) {
      clock.time = static_cast<double>(active * updates + u) * clock.dt;
      brain.Update(*live.brain, live.sensors, clock);
    }
    for (size_t e = 0; e < brain.effector_count(); ++e) {
      const double out = std::clamp(brain.Effector(*live.brain, e, live.sensors), -1.0, 1.0);
      live.creature->SetMotor(brain.EffectorBlock(e), brain.EffectorDof(e),
                              out * physics_.max_joint_speed);
    }
  }

  void Die(size_t index, std::string cause, WorldEvents& events) {
    const WorldOrganism& r = lives_[index]->record;
    events.deaths.push_back({r.id, counters_.step, std::move(cause), r.energy, r.age_steps});
    ++counters_.since_census.deaths;
    lives_.erase(lives_.begin() + static_cast<std::ptrdiff_t>(index));
  }

  Status GiveBirth(Live& parent, WorldEvents& events) {
    const uint64_t n = counters_.births_drawn++;
    RandomStream place(config_.seed, Purpose::kWorldBirth, n, 0);
    const double angle = UniformReal(place, 0, kTwoPi);
    const double heading = UniformReal(place, 0, kTwoPi);
    double sine = 0, cosine = 1;
    det::SinCos(angle, &sine, &cosine);
    const Vec2 root = parent.creature->RootGroundPosition();
    const Vec2 at =
        Clamp({root[0] + config_.birth_distance * cosine, root[1] + config_.birth_distance * sine});
    Genome child = *parent.record.genome;
    RandomStream mutation(config_.seed, Purpose::kWorldBirth, n, 1);
    std::vector<MutationEvent> mutations = Mutate(child, setup_.description, mutation).events;

    WorldBirth birth;
    birth.organism = counters_.next_organism++;
    birth.parent = parent.record.id;
    birth.lineage = parent.record.lineage;
    birth.step = counters_.step;
    birth.place = {at[0], at[1], heading};
    birth.energy = parent.record.energy * config_.child_share;
    birth.key = mutation.key();
    birth.mutations = std::move(mutations);
    birth.genome = std::make_shared<const Genome>(std::move(child));
    parent.record.energy -= birth.energy;
    ++counters_.since_census.births;

    WorldOrganism record;
    record.id = birth.organism;
    record.parent = birth.parent;
    record.lineage = birth.lineage;
    record.birth = birth.place;
    record.born_step = counters_.step;
    record.energy = birth.energy;
    record.genome = birth.genome;
    events.births.push_back(birth);

    std::string unfit;
    Result<std::shared_ptr<const Anatomy>> anatomy = GrowAnatomy(*record.genome, setup_, unfit);
    if (!anatomy.ok()) return anatomy.status();
    if (unfit.empty()) {
      if (Status s = Add(std::move(record), *anatomy, false); !s.ok()) return s;
      if (auto overlap =
              lives_.back()->creature->FindInterpenetration(physics_.penetration_tolerance)) {
        unfit = *overlap;
        lives_.pop_back();
      }
    }
    if (!unfit.empty()) {
      events.deaths.push_back(
          {birth.organism, counters_.step, "stillborn: " + unfit, birth.energy, 0});
      ++counters_.since_census.deaths;
    }
    return Status::Ok();
  }

  // Collision, brains and one quickstep, each island on its own: nothing it reads is written
  // by another island, and the food it senses is only read, so the thread that steps it does
  // not matter. False when ODE could not step it.
  bool StepIsland(Live& live) {
    sensor_set_.ClearContacts(live.anatomy->brain->sensors(), live.sensors);
    Colliding c{this, &live.island->world};
    dSpaceCollide(live.island->world.space(), &c, &Near);
    Think(live);
    const bool stepped = live.island->world.Step(physics_.dt);
    dJointGroupEmpty(live.island->world.contacts());
    return stepped;
  }

  bool StepPhysics() {
    if (config_.islands) {
      std::vector<char> stepped(lives_.size(), 1);
      const auto task = [&](size_t i) { stepped[i] = StepIsland(*lives_[i]) ? 1 : 0; };
      // Below a few dozen islands a step is too short to share between threads.
      if (workers_ != nullptr && lives_.size() >= 16) {
        workers_->Run(lives_.size(), task);
      } else {
        for (size_t i = 0; i < lives_.size(); ++i) task(i);
      }
      return std::find(stepped.begin(), stepped.end(), 0) == stepped.end();
    }
    for (auto& live : lives_)
      sensor_set_.ClearContacts(live->anatomy->brain->sensors(), live->sensors);
    Colliding c{this, &world_};
    dSpaceCollide(world_.space(), &c, &Near);
    for (auto& live : lives_) Think(*live);
    const bool stepped = world_.Step(physics_.dt);
    dJointGroupEmpty(world_.contacts());
    return stepped;
  }

  Status Step(WorldEvents& events) {
    const bool stepped = StepPhysics();
    if (!stepped) {
      return Status::Internal("ODE could not step the world at step " +
                              std::to_string(counters_.step + 1) + " (out of memory?)");
    }
    ++counters_.step;
    const double dt = physics_.dt;

    // Bodies that left physics die first, before their numbers reach anything else.
    for (size_t i = 0; i < lives_.size();) {
      Live& live = *lives_[i];
      ++live.record.age_steps;
      std::string cause;
      if (!live.creature->StateIsFinite()) {
        cause = "diverged";
      } else if (std::string why = ImplausibleMotion(*live.creature, physics_); !why.empty()) {
        cause = "implausible: " + why;
      }
      if (!cause.empty()) {
        Die(i, std::move(cause), events);
        continue;
      }
      live.record.energy -=
          config_.basal_cost * dt + config_.motor_cost * live.creature->MotorPower() * dt;
      ++i;
    }
    // An item farther than the radius along x or y alone is not within it; the margin keeps
    // that shortcut from ever deciding what the distance itself would not.
    const double reach = config_.absorption_radius * (1 + 1e-9);
    for (auto& live : lives_) {
      const Vec2 root = live->creature->RootGroundPosition();
      for (size_t k = 0; k < items_.size();) {
        if (std::fabs(items_[k].x - root[0]) <= reach &&
            std::fabs(items_[k].y - root[1]) <= reach &&
            GroundDistance(root, {items_[k].x, items_[k].y}) <= config_.absorption_radius) {
          live->record.energy += config_.food_energy;
          events.absorptions.push_back(
              {items_[k].id, live->record.id, counters_.step, live->record.energy});
          ++counters_.since_census.absorptions;
          items_.erase(items_.begin() + static_cast<std::ptrdiff_t>(k));
        } else {
          ++k;
        }
      }
    }
    for (size_t i = 0; i < lives_.size();) {
      const WorldOrganism& r = lives_[i]->record;
      if (r.energy <= 0) {
        Die(i, "starved", events);
      } else if (r.age_steps >= max_age_steps_) {
        Die(i, "old age", events);
      } else {
        ++i;
      }
    }
    // Parents in id order; their children are added behind everyone, so they wait a step.
    const size_t parents = lives_.size();
    for (size_t i = 0; i < parents; ++i) {
      if (lives_.size() >= config_.cap) break;
      if (lives_[i]->record.energy >= config_.reproduce_at) {
        if (Status s = GiveBirth(*lives_[i], events); !s.ok()) return s;
      }
    }
    if (config_.food_patches > 0) {
      LayPatches(events);
    } else if (counters_.step % food_period_steps_ == 0 && items_.size() < config_.food_max) {
      WorldItem item;
      item.id = counters_.items_drawn++;
      RandomStream place(config_.seed, Purpose::kWorldFood, item.id);
      const double half = config_.size / 2 - config_.food_margin;
      item.x = UniformReal(place, -half, half);
      item.y = UniformReal(place, -half, half);
      item.appeared_step = counters_.step;
      items_.push_back(item);
      events.appearances.push_back(item);
    }
    if (counters_.step % census_steps_ == 0) {
      WorldCensus census;
      census.step = counters_.step;
      census.population = lives_.size();
      for (const auto& live : lives_) census.energy += live->record.energy;
      census.counts = counters_.since_census;
      census.items = items_.size();
      events.censuses.push_back(census);
      counters_.since_census = {};
    }
    return Status::Ok();
  }

  // Patchy food: while fewer than food.patches patches have items on the ground, a new one
  // appears. Patch n's centre comes from the stream (seed, world patch, n), drawn again (up to
  // 32 draws) while it lies within food.clearance of a living organism's root; its items lie
  // uniformly in the disc of food.patch_radius about it, each from its own item stream.
  void LayPatches(WorldEvents& events) {
    std::vector<uint64_t> lying;
    for (const WorldItem& item : items_) {
      if (std::find(lying.begin(), lying.end(), item.patch) == lying.end())
        lying.push_back(item.patch);
    }
    if (lying.size() >= config_.food_patches) return;  // most steps: nothing to lay
    std::vector<Vec2> roots;
    if (config_.food_clearance > 0) {
      for (const auto& live : lives_) roots.push_back(live->creature->RootGroundPosition());
    }
    const double half = config_.size / 2 - config_.food_margin - config_.patch_radius;
    for (size_t n = lying.size(); n < config_.food_patches; ++n) {
      const uint64_t patch = counters_.patches_drawn++;
      RandomStream place(config_.seed, Purpose::kWorldPatch, patch);
      Vec2 centre{0, 0};
      for (int attempt = 0; attempt < 32; ++attempt) {
        centre = {UniformReal(place, -half, half), UniformReal(place, -half, half)};
        bool clear = true;
        for (const Vec2& r : roots) clear &= GroundDistance(centre, r) >= config_.food_clearance;
        if (clear) break;
      }
      for (uint32_t k = 0; k < config_.patch_items; ++k) {
        WorldItem item;
        item.id = counters_.items_drawn++;
        item.patch = patch;
        RandomStream at(config_.seed, Purpose::kWorldFood, item.id);
        const double radius = config_.patch_radius * std::sqrt(UniformReal(at, 0, 1));
        const double angle = UniformReal(at, 0, kTwoPi);
        double sine = 0, cosine = 1;
        det::SinCos(angle, &sine, &cosine);
        item.x = centre[0] + radius * cosine;
        item.y = centre[1] + radius * sine;
        item.appeared_step = counters_.step;
        items_.push_back(item);
        events.appearances.push_back(item);
      }
    }
  }

  WorldState Capture() const {
    WorldState s = counters_;
    s.shuffle_state = world_.shuffle_state();
    s.items = items_;
    for (const auto& live : lives_) {
      WorldOrganism o = live->record;
      live->creature->AppendState(o.bodies);
      live->anatomy->brain->SaveState(*live->brain, o.brain);
      o.shuffle = live->island ? live->island->world.shuffle_state() : 0;
      s.organisms.push_back(std::move(o));
    }
    return s;
  }
};

std::string WhyUnfit(const Genome& genome, const WorldSetup& setup) {
  std::string unfit;
  Result<std::shared_ptr<const Anatomy>> anatomy = GrowAnatomy(genome, setup, unfit);
  if (!anatomy.ok()) return anatomy.status().message();
  if (!unfit.empty()) return unfit;
  OdeThread thread_data;
  OdeWorld world(0);
  Creature creature(world, (*anatomy)->phenotype, setup.config.physics);
  return creature.FindInterpenetration(setup.config.physics.penetration_tolerance).value_or("");
}

Result<WorldState> FoundWorld(const WorldSetup& setup, const WorldSeed& seed,
                              const WorldSeed& rival, uint64_t first_id, WorldEvents& events) {
  if (const Status& s = OdeSelfCheck(); !s.ok()) return s;
  if (Status s = SensorSetKnown(setup.config); !s.ok()) return s;
  const WorldConfig& c = setup.config;
  if (std::string why = WhyUnfit(*seed.genome, setup); !why.empty())
    return Status::InvalidInput("the founders' genome cannot live: " + why);
  if (c.rival_founders > 0) {
    if (rival.genome == nullptr) return Status::InvalidInput("rival.founders: no rival genome");
    if (std::string why = WhyUnfit(*rival.genome, setup); !why.empty())
      return Status::InvalidInput("the rival founders' genome cannot live: " + why);
  }
  WorldState state;
  state.next_organism = first_id;
  state.shuffle_state = static_cast<uint32_t>(
      RandomStream(c.seed, Purpose::kWorldFounder, UINT64_MAX).NextU64() >> 32);
  const double half = c.size / 2 - c.food_margin;
  std::vector<Vec2> taken;
  for (uint32_t i = 0; i < c.all_founders(); ++i) {
    const bool is_rival = i >= c.founders;
    const WorldSeed& from = is_rival ? rival : seed;
    // Founders stand apart where the ground allows: a few draws for a free place, else the
    // last one drawn (bodies that overlap are pushed apart by their contacts).
    RandomStream place(c.seed, Purpose::kWorldFounder, i);
    Vec2 at{0, 0};
    for (int attempt = 0; attempt < 32; ++attempt) {
      at = {UniformReal(place, -half, half), UniformReal(place, -half, half)};
      bool free = true;
      for (const Vec2& t : taken) free &= GroundDistance(at, t) >= 2 * c.birth_distance;
      if (free) break;
    }
    taken.push_back(at);
    WorldOrganism o;
    o.id = state.next_organism++;
    o.birth = {at[0], at[1], UniformReal(place, 0, kTwoPi)};
    o.energy = c.initial_energy;
    o.lineage = is_rival ? 1 : 0;
    o.genome = from.genome;
    WorldBirth b;
    b.organism = o.id;
    b.seeded_from = from.organism;
    b.lineage = o.lineage;
    b.place = o.birth;
    b.energy = o.energy;
    b.key = place.key();
    b.genome = from.genome;
    events.births.push_back(b);
    state.organisms.push_back(std::move(o));
  }
  // The bodies as built, and brains as switched on: what every epoch's state holds.
  Result<std::unique_ptr<World>> world = World::Build(setup, state);
  if (!world.ok()) return world.status();
  return (*world)->Capture();
}

World::World(std::unique_ptr<WorldRuntime> runtime) : runtime_(std::move(runtime)) {}
World::~World() = default;

Result<std::unique_ptr<World>> World::Build(const WorldSetup& setup, const WorldState& state) {
  if (const Status& s = OdeSelfCheck(); !s.ok()) return s;
  if (Status s = SensorSetKnown(setup.config); !s.ok()) return s;
  OdeThread thread_data;
  auto runtime = std::make_unique<WorldRuntime>(setup, state.shuffle_state);
  runtime->counters_.step = state.step;
  runtime->counters_.items_drawn = state.items_drawn;
  runtime->counters_.births_drawn = state.births_drawn;
  runtime->counters_.next_organism = state.next_organism;
  runtime->counters_.patches_drawn = state.patches_drawn;
  runtime->counters_.since_census = state.since_census;
  runtime->items_ = state.items;
  for (const WorldOrganism& o : state.organisms) {
    if (o.genome == nullptr)
      return Status::InvalidInput("organism " + std::to_string(o.id) + " has no genome");
    std::string unfit;
    Result<std::shared_ptr<const Anatomy>> anatomy = GrowAnatomy(*o.genome, setup, unfit);
    if (!anatomy.ok()) return anatomy.status();
    if (!unfit.empty())
      return Status::InvalidInput("organism " + std::to_string(o.id) + " cannot live: " + unfit);
    // A founder's state is empty until it is first captured: its body is the one built.
    if (Status s = runtime->Add(o, *anatomy, !o.bodies.empty()); !s.ok()) return s;
  }
  return std::unique_ptr<World>(new World(std::move(runtime)));
}

Status World::Step(WorldEvents& events) {
  return runtime_->Step(events);
}

WorldState World::Capture() const {
  return runtime_->Capture();
}

uint64_t World::step() const {
  return runtime_->counters_.step;
}

size_t World::population() const {
  return runtime_->lives_.size();
}

std::vector<World::OrganismView> World::View() const {
  std::vector<OrganismView> out;
  for (const auto& live : runtime_->lives_) {
    OrganismView v;
    v.id = live->record.id;
    v.energy = live->record.energy;
    for (size_t b = 0; b < live->creature->block_count(); ++b)
      v.blocks.push_back({live->creature->Pose(b), live->creature->BlockSize(b)});
    out.push_back(std::move(v));
  }
  return out;
}

std::vector<WorldItem> World::Items() const {
  return runtime_->items_;
}

Result<WorldState> RunEpoch(const WorldSetup& setup, const WorldState& start, WorldEvents& events,
                            const std::function<void(const World&)>* observer, uint64_t stop_at) {
  OdeThread thread_data;
  Result<std::unique_ptr<World>> world = World::Build(setup, start);
  if (!world.ok()) return world.status();
  const uint64_t epoch = setup.config.epoch_steps();
  const uint64_t end = std::min(stop_at, (start.step / epoch + 1) * epoch);
  while ((*world)->step() < end) {
    // A stop request abandons the epoch: nothing of it is kept, and a resume recomputes it.
    if (StopRequested()) return Status::Interrupted("stopped within an epoch, which was dropped");
    if (Status s = (*world)->Step(events); !s.ok()) return s;
    if (observer != nullptr) (*observer)(**world);
  }
  return (*world)->Capture();
}

}  // namespace forage
