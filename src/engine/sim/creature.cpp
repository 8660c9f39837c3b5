#include "engine/sim/creature.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/math/det_math.h"
#include "engine/util/number_format.h"

namespace forage {
namespace {

void SetRotation(dBodyID body, const Eigen::Matrix3d& r) {
  dMatrix3 m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m[i * 4 + j] = r(i, j);
    m[i * 4 + 3] = 0;
  }
  dBodySetRotation(body, m);
}

bool Parallel(const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  return u.cross(v).norm() < 1e-6 * u.norm() * v.norm();
}

Eigen::Vector3d Axis(dJointID j, void (*get)(dJointID, dVector3)) {
  dVector3 v;
  get(j, v);
  return {v[0], v[1], v[2]};
}

// ODE recomputes a universal joint's reference frame whenever one axis is set, and complains
// (leaving that frame stale) if the new axis is parallel to the other one's current value.
// Setting the axes in an order that never makes them parallel avoids that; the last call
// fixes the frame from the final, perpendicular axes.
void SetUniversalAxes(dJointID j, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  auto set1 = [&](const Eigen::Vector3d& v) { dJointSetUniversalAxis1(j, v.x(), v.y(), v.z()); };
  auto set2 = [&](const Eigen::Vector3d& v) { dJointSetUniversalAxis2(j, v.x(), v.y(), v.z()); };
  if (!Parallel(a, Axis(j, dJointGetUniversalAxis2))) {
    set1(a);
    set2(b);
  } else if (!Parallel(b, Axis(j, dJointGetUniversalAxis1))) {
    set2(b);
    set1(a);
  } else {
    set2((a + b).normalized());
    set1(a);
    set2(b);
  }
}

// A box's moment of inertia about an axis through its centre (world frame).
double InertiaAbout(const GrownBlock& b, double density, const Eigen::Vector3d& axis) {
  const double m = density * b.size.x() * b.size.y() * b.size.z();
  const Eigen::Vector3d a = b.rotation.transpose() * axis.normalized();  // in the box's frame
  const double x2 = b.size.x() * b.size.x(), y2 = b.size.y() * b.size.y(),
               z2 = b.size.z() * b.size.z();
  return m / 12.0 *
         ((y2 + z2) * a.x() * a.x() + (x2 + z2) * a.y() * a.y() + (x2 + y2) * a.z() * a.z());
}

}  // namespace

Creature::Creature(OdeWorld& world, const Phenotype& phenotype, const PhysicsConfig& physics,
                   const Placement* placement) {
  // A placement turns and moves the whole grown body before it is built, so that its joints
  // are attached in place; without one nothing is transformed (the evaluation's bits).
  Eigen::Matrix3d turn = Eigen::Matrix3d::Identity();
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();
  if (placement != nullptr) {
    double sine = 0, cosine = 1;
    det::SinCos(placement->heading, &sine, &cosine);
    turn << cosine, -sine, 0, sine, cosine, 0, 0, 0, 1;
    shift = Eigen::Vector3d(placement->x, placement->y, 0);
  }
  auto place = [&](const Eigen::Vector3d& p) -> Eigen::Vector3d {
    return placement != nullptr ? Eigen::Vector3d(turn * p + shift) : p;
  };
  auto orient = [&](const Eigen::Matrix3d& r) -> Eigen::Matrix3d {
    return placement != nullptr ? Eigen::Matrix3d(turn * r) : r;
  };
  auto direct = [&](const Eigen::Vector3d& v) -> Eigen::Vector3d {
    return placement != nullptr ? Eigen::Vector3d(turn * v) : v;
  };
  // Lowest corner of any box, so that the creature can be lifted to `spawn_gap` above ground.
  double lowest = std::numeric_limits<double>::infinity();
  for (const GrownBlock& b : phenotype.blocks) {
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d local((corner & 1 ? 0.5 : -0.5) * b.size.x(),
                                  (corner & 2 ? 0.5 : -0.5) * b.size.y(),
                                  (corner & 4 ? 0.5 : -0.5) * b.size.z());
      lowest = std::min(lowest, (b.position + b.rotation * local).z());
    }
  }
  const Eigen::Vector3d lift(0, 0, physics.spawn_gap - lowest);

  for (size_t i = 0; i < phenotype.blocks.size(); ++i) {
    const GrownBlock& b = phenotype.blocks[i];
    dBodyID body = dBodyCreate(world.world());
    dMass mass;
    dMassSetBox(&mass, physics.density, b.size.x(), b.size.y(), b.size.z());
    dBodySetMass(body, &mass);
    const Eigen::Vector3d p = place(b.position + lift);
    dBodySetPosition(body, p.x(), p.y(), p.z());
    SetRotation(body, orient(b.rotation));
    dGeomID geom = dCreateBox(world.space(), b.size.x(), b.size.y(), b.size.z());
    dGeomSetBody(geom, body);
    dGeomSetData(geom, reinterpret_cast<void*>(static_cast<intptr_t>(i)));
    bodies_.push_back(body);
    geoms_.push_back(geom);
    parents_.push_back(b.parent);
    joint_types_.push_back(b.joint);
  }
  joints_.assign(phenotype.blocks.size(), nullptr);
  for (size_t i = 1; i < phenotype.blocks.size(); ++i) {
    const GrownBlock& b = phenotype.blocks[i];
    const Eigen::Vector3d anchor = place(b.anchor + lift);
    const Eigen::Vector3d axis0 = direct(b.axes[0]), axis1 = direct(b.axes[1]);
    // Motor strength scales with the cross-section of the child's attached face, and is
    // bounded by the angular acceleration it may give the lighter of the two bodies.
    const double strength = physics.motor_strength * b.size.y() * b.size.z();
    auto bounded = [&](const Eigen::Vector3d& axis) {
      if (!(physics.max_motor_acceleration > 0)) return strength;
      const double inertia =
          std::min(InertiaAbout(phenotype.blocks[b.parent], physics.density, axis),
                   InertiaAbout(b, physics.density, axis));
      return std::min(strength, physics.max_motor_acceleration * inertia);
    };
    const double fmax = bounded(b.axes[0]);
    dJointID j = nullptr;
    if (b.joint == JointType::kHinge) {
      j = dJointCreateHinge(world.world(), nullptr);
      dJointAttach(j, bodies_[b.parent], bodies_[i]);
      dJointSetHingeAnchor(j, anchor.x(), anchor.y(), anchor.z());
      dJointSetHingeAxis(j, axis0.x(), axis0.y(), axis0.z());
      dJointSetHingeParam(j, dParamLoStop, b.dof_min[0]);
      dJointSetHingeParam(j, dParamHiStop, b.dof_max[0]);
      dJointSetHingeParam(j, dParamFMax, fmax);
      dJointSetHingeParam(j, dParamVel, 0);
    } else {
      j = dJointCreateUniversal(world.world(), nullptr);
      dJointAttach(j, bodies_[b.parent], bodies_[i]);
      dJointSetUniversalAnchor(j, anchor.x(), anchor.y(), anchor.z());
      SetUniversalAxes(j, axis0, axis1);
      dJointSetUniversalParam(j, dParamLoStop, b.dof_min[0]);
      dJointSetUniversalParam(j, dParamHiStop, b.dof_max[0]);
      dJointSetUniversalParam(j, dParamLoStop2, b.dof_min[1]);
      dJointSetUniversalParam(j, dParamHiStop2, b.dof_max[1]);
      dJointSetUniversalParam(j, dParamFMax, fmax);
      dJointSetUniversalParam(j, dParamFMax2, bounded(b.axes[1]));
      dJointSetUniversalParam(j, dParamVel, 0);
      dJointSetUniversalParam(j, dParamVel2, 0);
    }
    joints_[i] = j;
  }
}

Creature::~Creature() {
  for (dJointID j : joints_) {
    if (j != nullptr) dJointDestroy(j);
  }
  for (dGeomID g : geoms_) dGeomDestroy(g);
  for (dBodyID b : bodies_) dBodyDestroy(b);
}

std::optional<std::string> Creature::FindInterpenetration(double tolerance) const {
  dContactGeom contacts[8];
  for (size_t i = 0; i < geoms_.size(); ++i) {
    for (size_t k = i + 1; k < geoms_.size(); ++k) {
      if (dAreConnectedExcluding(bodies_[i], bodies_[k], dJointTypeContact)) continue;
      const int n = dCollide(geoms_[i], geoms_[k], 8, contacts, sizeof(dContactGeom));
      for (int c = 0; c < n; ++c) {
        if (contacts[c].depth > tolerance) {
          return "blocks " + std::to_string(i) + " and " + std::to_string(k) +
                 " interpenetrate at birth (depth " + FormatDouble(contacts[c].depth) + " m)";
        }
      }
    }
  }
  return std::nullopt;
}

double Creature::RootSpeed() const {
  const dReal* v = dBodyGetLinearVel(bodies_[0]);
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

double Creature::GroundPenetration() const {
  double deepest = 0;
  for (dGeomID g : geoms_) {
    dReal aabb[6];  // min x, max x, min y, max y, min z, max z
    dGeomGetAABB(g, aabb);
    deepest = std::max(deepest, -aabb[4]);
  }
  return deepest;
}

double Creature::MechanicalEnergy(double gravity) const {
  double energy = 0;
  for (dBodyID body : bodies_) {
    dMass m;
    dBodyGetMass(body, &m);
    const dReal* v = dBodyGetLinearVel(body);
    const dReal* w = dBodyGetAngularVel(body);  // world frame
    const dReal* r = dBodyGetRotation(body);    // row-major, rows of 4
    const dReal* p = dBodyGetPosition(body);
    // The angular velocity in the body's frame, against the body-frame inertia tensor.
    double wb[3];
    for (int i = 0; i < 3; ++i) {
      wb[i] = r[0 * 4 + i] * w[0] + r[1 * 4 + i] * w[1] + r[2 * 4 + i] * w[2];
    }
    double rotational = 0;
    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < 3; ++k) rotational += wb[i] * m.I[i * 4 + k] * wb[k];
    }
    energy += 0.5 * m.mass * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) + 0.5 * rotational -
              m.mass * gravity * p[2];
  }
  return energy;
}

double Creature::TotalMass() const {
  double total = 0;
  for (dBodyID body : bodies_) {
    dMass m;
    dBodyGetMass(body, &m);
    total += m.mass;
  }
  return total;
}

double Creature::JointAngle(size_t block, uint32_t dof) const {
  dJointID j = joints_[block];
  if (j == nullptr) return 0.0;
  if (joint_types_[block] == JointType::kHinge) return dof == 0 ? dJointGetHingeAngle(j) : 0.0;
  return dof == 0 ? dJointGetUniversalAngle1(j) : dJointGetUniversalAngle2(j);
}

void Creature::SetMotor(size_t block, uint32_t dof, double velocity) {
  dJointID j = joints_[block];
  if (j == nullptr) return;
  if (joint_types_[block] == JointType::kHinge) {
    dJointSetHingeParam(j, dParamVel, velocity);
  } else {
    dJointSetUniversalParam(j, dof == 0 ? dParamVel : dParamVel2, velocity);
  }
}

Vec2 Creature::RootGroundPosition() const {
  const dReal* p = dBodyGetPosition(bodies_[0]);
  return {p[0], p[1]};
}

double Creature::RootHeight() const {
  return dBodyGetPosition(bodies_[0])[2];
}

Vec2 Creature::RootForward() const {
  const dReal* r = dBodyGetRotation(bodies_[0]);  // row-major 3x4: column 0 is the local x axis
  return {r[0], r[4]};
}

bool Creature::StateIsFinite() const {
  constexpr double kFar = 1e6;
  for (dBodyID b : bodies_) {
    for (const dReal* v : {dBodyGetPosition(b), dBodyGetLinearVel(b), dBodyGetAngularVel(b)}) {
      for (int i = 0; i < 3; ++i) {
        if (!std::isfinite(v[i]) || std::fabs(v[i]) > kFar) return false;
      }
    }
  }
  return true;
}

void Creature::SetState(std::span<const double> state) {
  for (size_t i = 0; i < bodies_.size(); ++i) {
    const double* s = state.data() + i * kStatePerBody;
    dBodySetPosition(bodies_[i], s[0], s[1], s[2]);
    dBodySetQuaternion(bodies_[i], s + 3);
    dBodySetLinearVel(bodies_[i], s[7], s[8], s[9]);
    dBodySetAngularVel(bodies_[i], s[10], s[11], s[12]);
  }
}

void Creature::EnableJointFeedback() {
  feedback_ = std::make_unique<dJointFeedback[]>(joints_.size());
  for (size_t i = 0; i < joints_.size(); ++i) {
    if (joints_[i] != nullptr) dJointSetFeedback(joints_[i], &feedback_[i]);
  }
}

double Creature::MotorPower() const {
  if (feedback_ == nullptr) return 0;
  double power = 0;
  auto about = [](const dJointFeedback& f, const dVector3 axis) {
    return f.t1[0] * axis[0] + f.t1[1] * axis[1] + f.t1[2] * axis[2];
  };
  for (size_t i = 0; i < joints_.size(); ++i) {
    dJointID j = joints_[i];
    if (j == nullptr) continue;
    dVector3 axis;
    if (joint_types_[i] == JointType::kHinge) {
      dJointGetHingeAxis(j, axis);
      power += std::fabs(about(feedback_[i], axis) * dJointGetHingeAngleRate(j));
    } else {
      dJointGetUniversalAxis1(j, axis);
      power += std::fabs(about(feedback_[i], axis) * dJointGetUniversalAngle1Rate(j));
      dJointGetUniversalAxis2(j, axis);
      power += std::fabs(about(feedback_[i], axis) * dJointGetUniversalAngle2Rate(j));
    }
  }
  return power;
}

void Creature::AppendState(std::vector<double>& out) const {
  for (dBodyID b : bodies_) {
    const dReal* p = dBodyGetPosition(b);
    const dReal* q = dBodyGetQuaternion(b);
    const dReal* v = dBodyGetLinearVel(b);
    const dReal* w = dBodyGetAngularVel(b);
    out.insert(out.end(),
               {p[0], p[1], p[2], q[0], q[1], q[2], q[3], v[0], v[1], v[2], w[0], w[1], w[2]});
  }
}

std::array<double, 7> Creature::Pose(size_t block) const {
  const dReal* p = dBodyGetPosition(bodies_[block]);
  const dReal* q = dBodyGetQuaternion(bodies_[block]);
  return {p[0], p[1], p[2], q[0], q[1], q[2], q[3]};
}

std::array<double, 3> Creature::BlockSize(size_t block) const {
  dVector3 lengths;
  dGeomBoxGetLengths(geoms_[block], lengths);
  return {lengths[0], lengths[1], lengths[2]};
}

}  // namespace forage
