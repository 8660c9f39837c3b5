// A phenotype made physical: one ODE box per block, one hinge or universal joint per
// non-root block with its limits and motors, placed facing +x with its lowest point a small
// gap above the ground. Several creatures may share a world.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "engine/genome/growth.h"
#include "engine/sim/evaluation_spec.h"
#include "engine/sim/ode_runtime.h"
#include "engine/sim/physics_config.h"

namespace forage {

// Where a creature is born in a shared world: its grown body turned by `heading` (radians,
// counter-clockwise about +z) and moved by (x, y). Without one, a creature stands at the
// origin facing +x, exactly as every evaluation builds it.
struct Placement {
  double x = 0, y = 0, heading = 0;
  bool operator==(const Placement&) const = default;
};

class Creature {
 public:
  Creature(OdeWorld& world, const Phenotype& phenotype, const PhysicsConfig& physics,
           const Placement* placement = nullptr);
  Creature(const Creature&) = delete;
  Creature& operator=(const Creature&) = delete;

  // A description of the first pair of blocks (not joined to each other) that overlap by
  // more than the tolerance, or nullopt.
  std::optional<std::string> FindInterpenetration(double tolerance) const;

  // Joint angle of block b's joint to its parent, DOF d (0 for the root and absent DOFs).
  double JointAngle(size_t block, uint32_t dof) const;
  // Sets the motor target velocity of block b's DOF d (rad/s); FMax is fixed at build.
  void SetMotor(size_t block, uint32_t dof, double velocity);

  Vec2 RootGroundPosition() const;
  double RootHeight() const;
  // The root's forward (+x) vector projected on the ground plane (not normalised).
  Vec2 RootForward() const;

  bool StateIsFinite() const;

  // For the plausibility monitor: the root's speed (m/s), how far the lowest block reaches
  // below the ground plane (m, 0 when none does), kinetic plus potential energy (J), mass (kg).
  double RootSpeed() const;
  double GroundPenetration() const;
  double MechanicalEnergy(double gravity) const;
  double TotalMass() const;
  // Appends every body's position, quaternion, linear and angular velocity.
  void AppendState(std::vector<double>& out) const;
  static constexpr size_t kStatePerBody = 13;
  // Sets every body's state from AppendState's layout (kStatePerBody values per block).
  // Positions and velocities are taken bit for bit; ODE renormalises each quaternion.
  void SetState(std::span<const double> state);

  // Has ODE report every joint's forces after each step, for MotorPower.
  void EnableJointFeedback();
  // The power the joints spend about their own axes after the last step (W): the torque
  // each applies about each degree of freedom's axis (its motor and its limits) times that
  // axis's rate, summed as magnitudes. 0 until EnableJointFeedback.
  double MotorPower() const;

  // Block b's centre and orientation quaternion (w, x, y, z), and its box's edge lengths (m):
  // what a viewer draws.
  std::array<double, 7> Pose(size_t block) const;
  std::array<double, 3> BlockSize(size_t block) const;

  size_t block_count() const { return bodies_.size(); }
  dGeomID geom(size_t block) const { return geoms_[block]; }
  dBodyID body(size_t block) const { return bodies_[block]; }

  ~Creature();

 private:
  std::vector<dBodyID> bodies_;
  std::vector<dGeomID> geoms_;
  std::vector<dJointID> joints_;  // joints_[b] joins block b to its parent; null for the root
  std::vector<JointType> joint_types_;
  std::vector<int32_t> parents_;
  std::unique_ptr<dJointFeedback[]> feedback_;  // one per block, with EnableJointFeedback
};

}  // namespace forage
