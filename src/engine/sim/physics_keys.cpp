#include "engine/sim/physics_keys.h"

namespace forage {

const ConfigSchema<PhysicsConfig>& PhysicsKeys() {
  using P = PhysicsConfig;
  using config_keys::Integer;
  using config_keys::Number;
  using config_keys::With;
  static const ConfigSchema<P> keys{
      With(Number<P>("physics.dt", 0, 1, &P::dt, true), "s, the fixed step"),
      With(Number<P>("physics.gravity", -1000, 1000, &P::gravity), "m/s^2 along z"),
      With(Integer<P>("physics.solver_iterations", 1, 1000, &P::solver_iterations),
           "quickstep iterations per step"),
      With(Number<P>("physics.erp", 0, 1, &P::erp), "world error reduction parameter"),
      With(Number<P>("physics.cfm", 0, 1, &P::cfm), "world constraint force mixing"),
      With(Number<P>("physics.friction", 0, 1e9, &P::friction),
           "Coulomb friction coefficient of the ground contact"),
      With(Number<P>("physics.contact_erp", 0, 1, &P::contact_erp), "error reduction of contacts"),
      With(Number<P>("physics.contact_cfm", 0, 1, &P::contact_cfm),
           "constraint force mixing of contacts"),
      With(Integer<P>("physics.max_contacts", 1, 16, &P::max_contacts),
           "contact points per colliding pair"),
      With(Number<P>("physics.density", 0, 1e6, &P::density, true), "kg/m^3 of every block"),
      With(Number<P>("physics.motor_strength", 0, 1e12, &P::motor_strength),
           "motor torque scale (docs/simulation.md)"),
      With(Number<P>("physics.max_joint_speed", 0, 1e6, &P::max_joint_speed),
           "rad/s a motor may ask for"),
      With(Number<P>("physics.spawn_gap", 0, 100, &P::spawn_gap),
           "m between the lowest block and the ground at birth"),
      With(Number<P>("physics.penetration_tolerance", 0, 100, &P::penetration_tolerance),
           "m two blocks may overlap at birth (more: invalid)"),
      With(Integer<P>("physics.brain_updates_per_step", 1, 100, &P::brain_updates_per_step),
           "brain updates per physics step"),
      With(Number<P>("physics.contact_max_correcting_vel", 1e-6, 1e6,
                     &P::contact_max_correcting_vel),
           "m/s at most that a contact corrects penetration with"),
      With(Number<P>("physics.max_motor_acceleration", 0, 1e9, &P::max_motor_acceleration),
           "rad/s^2 at most that a motor accelerates its joint"),
      With(Number<P>("physics.max_root_speed", 1e-6, 1e9, &P::max_root_speed),
           "m/s: a faster root ends the simulation as implausible"),
      With(Number<P>("physics.max_ground_penetration", 0, 1e9, &P::max_ground_penetration),
           "m: a block deeper in the ground ends it as implausible"),
      With(Number<P>("physics.max_settle_energy_gain", 0, 1e9, &P::max_settle_energy_gain),
           "J/kg gained while the motors hold still ends it as implausible"),
  };
  return keys;
}

}  // namespace forage
