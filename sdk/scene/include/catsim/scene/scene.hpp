// The world as sensors see it: one read-only scene per host, built from
// /world/description (the static world and every car's shape) and moved from
// /world/state (every car's pose each tick), shared by every sensor of the
// host (hosts run at once in one process each see their own cars). Rays are
// cast with Intel Embree; cars are instances whose transforms change, so a tick
// costs a refit of the top level, not a rebuild.
//
//   catsim::scene::Feed feed(ctx);                 // in configure: subscribes to both topics
//   ...
//   if (!feed.sync()) return;                      // in a step: the newest world, once per tick
//   auto& s = feed.scene();
//   int me = s.vehicle(ctx.robot());
//   s.cast(origin, dirs, n, 1.5f, 180.f, me, ranges);   // never hits its own car
#pragma once

#include <catsim/msg/catsim_msgs.hpp>
#include <catsim/msg/gazebo_msgs.hpp>
#include <catsim/plugin.hpp>
#include <catsim/road/road.hpp>
#include <catsim/world/world.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace catsim::scene {

struct Vec3 {
  double x{0}, y{0}, z{0};
};

/// a rigid transform: position and rotation (unit quaternion x y z w)
struct Pose {
  Vec3 p;
  double qx{0}, qy{0}, qz{0}, qw{1};
  /// v rotated by the pose
  [[nodiscard]] Vec3 rotate(const Vec3& v) const;
  /// v (in the pose's frame) in the outer frame
  [[nodiscard]] Vec3 apply(const Vec3& v) const {
    Vec3 r = rotate(v);
    return {r.x + p.x, r.y + p.y, r.z + p.z};
  }
  /// this pose followed by `inner` (inner expressed in this pose's frame)
  [[nodiscard]] Pose compose(const Pose& inner) const;
  static Pose fromRpy(const Vec3& at, double roll, double pitch, double yaw);
  /// a world description's pose
  static Pose of(const world::Pose& w);
};

/// what a ray hit
enum class HitKind : int32_t { kNothing = -2, kStatic = -1 };  // >= 0: the vehicle of that index

/// one object of the world as /world/description lists it, as triangles in the world frame
struct Object {
  std::string name, shape;       ///< ground, box, cylinder, mesh, patch, ring
  std::array<float, 3> color{};  ///< RGB 0..1
  bool collides{true};           ///< false: drawn only (asphalt patches, the ring's paint)
  std::vector<std::array<float, 3>> vertices;
  std::vector<std::array<uint32_t, 3>> triangles;
};

/// the road's view of the world (catsim::road), as this namespace has always named it
using road::layoutOf;
using road::Lead;
using road::leaders;
using road::readLayout;
using road::RoadCar;
using road::roadCars;
using road::VehicleShape;
using road::WorldLayout;

class Scene {
 public:
  Scene();
  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  /// the scene of host `host` (sdk::Context::hostId()), shared by every sensor of that host
  /// and made on the first ask; it lasts while one holds it. Each host has its own: hosts run
  /// at once in one process (a vector of envs) see only their own cars
  static std::shared_ptr<Scene> of(uint64_t host);

  /// builds the static world and the vehicles' shapes from a world description; the same
  /// description again is a no-op
  void describe(const world::Description& d);
  [[nodiscard]] bool described() const;
  /// places the vehicles from a /world/state message stamped `sim_ns`; the same stamp again
  /// is a no-op, so every sensor of a tick may call it (thread-safe). An older stamp is placed
  /// (a bag played again from its start)
  void update(const msg::gazebo_msgs::ModelStates& state, int64_t sim_ns);
  /// the stamp of the state the scene shows (-1: none yet)
  [[nodiscard]] int64_t stateTime() const;

  /// the index of a robot's vehicle, or -1
  [[nodiscard]] int vehicle(std::string_view robot) const;
  [[nodiscard]] size_t vehicles() const;
  /// a vehicle's base_link in the world frame, as the last update placed it
  [[nodiscard]] Pose vehiclePose(int index) const;

  /// casts n rays from `origin` along `dirs` (n unit vectors, x y z, world frame) over
  /// [tmin, tmax]; writes each hit distance into `t` (+inf: nothing) and, when `what` is
  /// given, what it hit (a vehicle index, or HitKind). Vehicle `skip` (-1: none) is never hit.
  /// No allocation per ray; rays go in packets of 16. Thread-safe with other casts.
  void cast(const Vec3& origin, const float* dirs, size_t n, float tmin, float tmax, int skip, float* t,
            int32_t* what = nullptr) const;
  /// the same, each ray with its own origin (3 floats per ray)
  void cast(const float* origins, const float* dirs, size_t n, float tmin, float tmax, int skip, float* t,
            int32_t* what = nullptr) const;

  /// for renderers: the static objects (world frame) and the vehicles' shapes
  [[nodiscard]] const std::vector<Object>& objects() const;
  [[nodiscard]] const std::vector<VehicleShape>& vehicleShapes() const;
  /// counts description builds (a test sees one per host, whatever the sensors)
  [[nodiscard]] int builds() const;
  /// the last build's number, unique in the process (0: none yet): what a renderer keys the
  /// meshes it uploaded by, when it draws several hosts' scenes
  [[nodiscard]] uint64_t generation() const;

 private:
  void castAll(const float* origins, bool same_origin, const float* dirs, size_t n, float tmin, float tmax, int skip,
               float* t, int32_t* what) const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Keeps its host's scene fed from a plugin's subscriptions to /world/description
/// and /world/state (its manifest declares both).
class Feed {
 public:
  /// subscribes; call in configure
  explicit Feed(sdk::Context& ctx);
  /// takes what arrived and moves the host's scene to the newest state; call before casting.
  /// False while the world is not known yet (no description, or no state)
  bool sync();
  [[nodiscard]] Scene& scene() { return *scene_; }

 private:
  sdk::Subscriber<msg::catsim_msgs::WorldDescription> description_;
  sdk::Subscriber<msg::gazebo_msgs::ModelStates> state_;
  std::shared_ptr<Scene> scene_;
  bool have_state_{false};
};

}  // namespace catsim::scene
