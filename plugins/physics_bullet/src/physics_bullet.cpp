// physics_bullet: steps a Bullet world at the host tick and drives every scenario vehicle from
// its cmd_vel, publishing what the CAT Vehicle did (the glue: vehicle_plugin.hpp).
#include "vehicle_plugin.hpp"

namespace {

class PhysicsBullet : public catsim::physics::VehiclePhysics {
 public:
  PhysicsBullet() : VehiclePhysics(&catsim::physics::makeBulletSim, 0) {}
};

}  // namespace

CATSIM_PLUGIN(PhysicsBullet)
