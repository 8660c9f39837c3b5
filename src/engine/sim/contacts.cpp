#include "engine/sim/contacts.h"

#include <algorithm>

#include "engine/util/number_format.h"

namespace forage {

int AddContacts(dWorldID world, dJointGroupID group, const PhysicsConfig& physics, dGeomID a,
                dGeomID b) {
  dContact contact[16];
  const int max = static_cast<int>(std::min<uint32_t>(physics.max_contacts, 16));
  const int n = dCollide(a, b, max, &contact[0].geom, sizeof(dContact));
  for (int i = 0; i < n; ++i) {
    contact[i].surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
    contact[i].surface.mu = physics.friction;
    contact[i].surface.soft_erp = physics.contact_erp;
    contact[i].surface.soft_cfm = physics.contact_cfm;
    dJointID j = dJointCreateContact(world, group, &contact[i]);
    dJointAttach(j, dGeomGetBody(a), dGeomGetBody(b));
  }
  return n;
}

std::string ImplausibleMotion(const Creature& c, const PhysicsConfig& physics) {
  const double speed = c.RootSpeed();
  if (speed > physics.max_root_speed) {
    return "root speed " + FormatDouble(speed) + " m/s exceeds " +
           FormatDouble(physics.max_root_speed) + " m/s";
  }
  const double depth = c.GroundPenetration();
  if (depth > physics.max_ground_penetration) {
    return "a block reaches " + FormatDouble(depth) + " m below the ground (at most " +
           FormatDouble(physics.max_ground_penetration) + " m)";
  }
  return "";
}

}  // namespace forage
