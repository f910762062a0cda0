// physics_kinematic: the CAT Vehicle as a kinematic car (physics_bullet's drive on a point mass,
// kinematic bicycle steering), stepped at the host tick up to 0.1 s, with physics_bullet's glue
// (the same topics, types and frames: vehicle_plugin.hpp of the physics core).
#include <vehicle_plugin.hpp>

namespace {

class PhysicsKinematic : public catsim::physics::VehiclePhysics {
 public:
  PhysicsKinematic() : VehiclePhysics(&catsim::physics::makeKinematicSim, 0.1) {}
};

}  // namespace

CATSIM_PLUGIN(PhysicsKinematic)
