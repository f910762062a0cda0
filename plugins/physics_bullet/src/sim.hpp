// The physics of catsim's cars, independent of the plugin API (the benchmark's bare loop
// drives the very same code): world files, the car and its drive, and two models of it.
#pragma once

#include <catsim/world/world.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace catsim::physics {

/// the CAT Vehicle (Ford Escape) as modelled; see the plugin README for sources
struct CarSpec {
  world::Model model = world::catVehicle();  // its shape (body box, wheels, mounts), as /world/description states it
  double length = model.front() + model.rear(), width = model.body_max.y - model.body_min.y;  // body, m
  double wheelbase = model.wheelbase;                                                         // m
  double front_track = model.track, rear_track = 1.53;                                        // m
  double mass = 1885;                              // body 1703 + 4 wheels x 20 + 2 steering links x 50, kg
  std::array<double, 3> inertia{347, 2330, 2529};  // body diagonal, kg m^2
  double cog_height = 0.55;                        // centre of mass above ground, m
  double wheel_radius = model.wheel_radius, wheel_width = model.wheel_width;  // m
  double max_steer = 0.5297;                                                  // rad
  double suspension_rest = 0.30;                                              // m
  double suspension_stiffness = 30;                                  // per unit chassis mass, 1/s^2 (about 1.7 Hz)
  double suspension_compression = 3.3, suspension_relaxation = 5.5;  // damping per unit mass
  double max_suspension_force = 1.0e5;  // N (Bullet's 6 kN default barely carries this car)
  double tyre_friction = 1.1;           // peak friction coefficient on asphalt
  double roll_influence = 0.3;
  double rolling_resistance = 0.015;  // coefficient
  double drag_area = 0.84;            // Cd * A, m^2
};

/// how the drive turns a speed set-point into wheel forces
struct DriveSpec {
  double max_accel = 3.0;    // m/s^2 (Escape: 0-100 km/h in about 9 s)
  double max_decel = 6.0;    // m/s^2 braking limit
  double tau = 0.5;          // s, time constant of the speed loop
  double max_power = 125e3;  // W at the wheels
  double steer_rate = 0;     // rad/s, 0: steering is set at once (as the CAT Vehicle)
  double speed_gain = 1.0;   // set-point scale (catvehicle compat: 2.6101 * r = 0.958)
};

struct Pose {
  double x = 0, y = 0, z = 0, roll = 0, pitch = 0, yaw = 0;
};

struct WorldObject {
  std::string name;
  std::string shape;                    // box, cylinder, mesh, patch (flat, drawn, no collision)
  std::array<double, 3> size{0, 0, 0};  // box: x y z; patch: x y; cylinder: radius, radius, height
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::array<int, 3>> triangles;
  Pose pose;
  double friction = 0.8;
  std::array<double, 3> color{-1, -1, -1};  // RGB 0..1 for cameras; -1: the shape's default
  int line = 0;                             // where it was declared
};

struct WorldDesc {
  std::string name, file;
  std::vector<WorldObject> objects;
  double ground_size = 2000;  // m, the ground plane drawn (it is infinite for physics)
  double ground_friction = 1.0;
  double ring_circumference = 0;  // > 0: the world has a ring road (centre line at this length)
  double ring_width = 0;
};

/// the shortest ring road a world may have (m): a car must fit around it
inline constexpr double kMinRing = 20.0;

/// reads a world file; throws catsim::Error "file:line:col: field: reason"
WorldDesc loadWorld(const std::string& file);

/// what a car reports each step
struct CarState {
  std::array<double, 3> position{};     // base_link (ground point below the centre of mass), world frame
  std::array<double, 4> orientation{};  // x y z w
  std::array<double, 3> linear{};       // world-frame velocity of base_link
  std::array<double, 3> angular{};      // world-frame angular velocity
  std::array<double, 3> body_linear{};  // the same, in the body frame
  std::array<double, 3> body_angular{};
};

struct Contact {
  int car;            // index of the car
  std::string other;  // a car's name or a world object's
  double impulse;     // N s
};

/// a world of cars: the Bullet model (makeBulletSim) or the kinematic one (makeKinematicSim),
/// driven alike by the plugins' one glue (vehicle_plugin.hpp)
class Sim {
 public:
  virtual ~Sim() = default;
  Sim(const Sim&) = delete;
  Sim& operator=(const Sim&) = delete;

  /// adds a car at `pose` (z: height of base_link above the ground) moving forward at `speed`
  virtual int addCar(const std::string& name, const Pose& pose, double speed) = 0;
  /// the name of whatever the car overlaps at its spawn pose, or ""
  [[nodiscard]] virtual std::string overlap(int car) const = 0;
  /// speed set-point (m/s) and steering angle (rad, clamped to the lock)
  virtual void command(int car, double speed, double steer) = 0;
  /// one physics step of dt seconds
  virtual void step(double dt) = 0;
  /// true for a model that moves each car on its own (nothing acts between cars but the
  /// contacts it reports): a step of dt is then beginStep(dt) on one thread, moveCar() of every
  /// car on any threads in any order, then endStep() on one, and the same as step(dt)
  [[nodiscard]] virtual bool movesCarsApart() const { return false; }
  virtual void beginStep(double dt) { (void)dt; }
  /// moves one car over the step's dt (movesCarsApart() models)
  virtual void moveCar(int car) { (void)car; }
  /// the rest of a step once every car has moved (movesCarsApart() models: the contacts)
  virtual void endStep() {}
  [[nodiscard]] virtual CarState state(int car) const = 0;
  /// the front wheels' mean angle (rad), as ~/steering publishes it (asked only when someone reads it)
  [[nodiscard]] virtual double steerAngle(int car) const = 0;
  [[nodiscard]] virtual size_t cars() const = 0;
  [[nodiscard]] virtual const std::string& carName(int car) const = 0;
  /// contacts that began during the last step (a pair reports once until it separates)
  [[nodiscard]] virtual const std::vector<Contact>& newContacts() const = 0;
  [[nodiscard]] const CarSpec& carSpec() const { return car_; }
  [[nodiscard]] const DriveSpec& driveSpec() const { return drive_; }

 protected:
  Sim(CarSpec car, DriveSpec drive) : car_(std::move(car)), drive_(drive) {}
  CarSpec car_;
  DriveSpec drive_;
};

/// the rigid-body car on Bullet (raycast vehicle, suspension, tyre friction)
std::unique_ptr<Sim> makeBulletSim(const WorldDesc& world, CarSpec car = {}, DriveSpec drive = {});
/// the kinematic car: the same drive on a point mass, kinematic bicycle steering, contacts by
/// overlap (reported, not resolved), on the flat ground; throws for a world it cannot hold
/// (a terrain mesh, a tilted cylinder)
std::unique_ptr<Sim> makeKinematicSim(const WorldDesc& world, CarSpec car = {}, DriveSpec drive = {});

/// the steering angles of the inner and outer front wheels for a centre angle (Ackermann)
std::array<double, 2> ackermann(double centre, double wheelbase, double track);

}  // namespace catsim::physics
