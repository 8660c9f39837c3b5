// Every physical constant of a simulation (docs/protocol.md section 1). Stored with every run; the
// defaults are documented in docs/physics.md.
#pragma once

#include <cstdint>

namespace forage {

struct PhysicsConfig {
  double dt = 0.02;                 // s, fixed step (50 Hz)
  double gravity = -9.81;           // m/s^2 along z
  uint32_t solver_iterations = 20;  // quickstep SOR iterations
  double erp = 0.2;                 // world error reduction
  double cfm = 1e-5;                // world constraint force mixing
  double friction = 1.0;            // Coulomb mu for every contact
  double contact_erp = 0.2;
  double contact_cfm = 1e-4;
  uint32_t max_contacts = 4;            // per colliding pair
  double density = 500.0;               // kg/m^3 of every block
  double motor_strength = 4000.0;       // N m of motor torque per m^2 of the child's attached face
  double max_joint_speed = 4.0;         // rad/s at effector output +-1
  double spawn_gap = 0.05;              // m between the lowest point and the ground at birth
  double penetration_tolerance = 1e-3;  // m of overlap at birth that counts as interpenetration
  uint32_t brain_updates_per_step = 2;  // neural updates per physics step (Sims used 2)

  // Physics that does not reward explosions. Contacts push interpenetrating bodies apart at
  // most this fast (ODE's default is unbounded: a block driven 1 m into the ground leaves
  // it at 10 m/s and more).
  double contact_max_correcting_vel = 1.0;  // m/s
  // A motor's torque is at most this angular acceleration of the lighter of the two bodies
  // it joins (about the joint axis, through its centre of mass): a 4 kg block cannot swing a
  // 100 kg one at 1870 N m. 0: no bound.
  double max_motor_acceleration = 5000.0;  // rad/s^2

  // The plausibility monitor: a simulation that breaks one of these ends at once with the
  // outcome `implausible`, the step and the reason stored, and scores 0 like a divergence.
  double max_root_speed = 20.0;          // m/s of the root, at any step
  double max_ground_penetration = 0.25;  // m of any block below the ground plane
  double max_settle_energy_gain = 2.0;   // J per kg gained while motors hold still (settle)
};

}  // namespace forage
