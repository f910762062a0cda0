// The world as physics built it, as plain values: what /world/description
// (catsim_msgs/WorldDescription) carries, read and written in one place, and the
// CAT Vehicle's shape, every car default catsim has.
//
//   // a physics plugin: describe the world once, before the first tick
//   catsim::world::Description d;
//   d.models.push_back(catsim::world::catVehicle());
//   d.vehicles.push_back({"ego", 0});
//   catsim::world::publish(description_pub, d, 0);
//
//   // a plugin that reads it (its manifest subscribes /world/description)
//   if (auto m = sub.takeLatest()) world = catsim::world::read(*m);
//
// Bags recorded before the message existed carry the same world as YAML text in a
// std_msgs/String; fromText reads that form, so old bags still play.
#pragma once

#include <catsim/channel.hpp>
#include <catsim/msg/catsim_msgs.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace catsim::world {

/// the topic the world is described on
inline constexpr const char* kTopic = "/world/description";
/// the type an older bag's description has (its YAML text): see fromText
inline constexpr const char* kTextType = "std_msgs/String";

struct Vec3 {
  double x{0}, y{0}, z{0};
  bool operator==(const Vec3&) const = default;
};

/// a rigid transform: a position and a unit quaternion (x y z w)
struct Pose {
  Vec3 p;
  double qx{0}, qy{0}, qz{0}, qw{1};
  /// from a position and roll, pitch, yaw (rad, applied yaw first as ROS does)
  static Pose fromRpy(const Vec3& at, double roll, double pitch, double yaw);
  bool operator==(const Pose&) const = default;
};

/// a frame fixed on base_link (frame id <robot>/<name>): a wheel's or a sensor's
struct Mount {
  std::string name;
  Pose pose;
  bool operator==(const Mount&) const = default;
};

/// the shape of a kind of vehicle in its base_link frame (x forward, z up, m)
struct Model {
  std::string name;
  Vec3 body_min, body_max;  ///< the body's box
  double wheelbase{0}, track{0}, wheel_radius{0}, wheel_width{0};
  std::vector<Mount> mounts;
  /// base_link to the front and the rear bumper (m)
  [[nodiscard]] double front() const { return body_max.x; }
  [[nodiscard]] double rear() const { return -body_min.x; }
  /// the mount of that frame (its name without the robot), or nullptr
  [[nodiscard]] const Mount* mount(std::string_view frame) const;
  bool operator==(const Model&) const = default;
};

/// a road; a ring is a circle centred on the origin, driven counter-clockwise
struct Road {
  std::string name;
  uint8_t kind{msg::catsim_msgs::Road::kRing};
  double length{0}, radius{0}, width{0};
  uint32_t lanes{1};
  bool operator==(const Road&) const = default;
};

/// a static object of the world
struct Object {
  std::string name, shape;  ///< box, cylinder, patch (drawn on the ground), mesh
  Vec3 size;                ///< box: x y z; cylinder: radius, 0, height; patch: x y 0
  Pose pose;                ///< its centre (a mesh: its origin), world frame
  bool collides{true};
  std::array<float, 3> color{-1, -1, -1};  ///< RGB 0..1; color[0] < 0: the renderer's default
  std::vector<Vec3> vertices;              ///< mesh: in the object's frame
  std::vector<std::array<uint32_t, 3>> triangles;
  bool operator==(const Object&) const = default;
};

/// one vehicle: its robot and its model (an index into Description::models)
struct Vehicle {
  std::string robot;
  uint32_t model{0};
  bool operator==(const Vehicle&) const = default;
};

/// the whole world, as /world/description carries it
struct Description {
  std::string world, file;
  double ground_size{2000}, ground_friction{1};
  std::vector<Road> roads;
  std::vector<Object> objects;
  std::vector<Model> models;
  std::vector<Vehicle> vehicles;  ///< in /world/state's order

  /// the first ring road, or nullptr
  [[nodiscard]] const Road* ring() const;
  /// the index of a robot's vehicle, or -1
  [[nodiscard]] int vehicle(std::string_view robot) const;
  /// the model of vehicle i
  [[nodiscard]] const Model& modelOf(size_t i) const { return models[vehicles[i].model]; }
  bool operator==(const Description&) const = default;
};

/// the CAT Vehicle's Ford Escape: its body box, wheels, and the mounts of its front laser,
/// "velodyne", side cameras and triclops. The one place catsim keeps a car's shape.
const Model& catVehicle();

/// the values of a received message; throws catsim::Error when a vehicle names no model
Description read(const msg::catsim_msgs::WorldDescription& m);

/// the YAML text an older /world/description carried (a std_msgs/String); throws
/// catsim::Error when it is not that text
Description fromText(std::string_view yaml);
/// the same, from such a std_msgs/String's ROS 1 bytes (as a bag holds it)
Description fromTextMessage(std::string_view ros_bytes);

/// a WorldDescription message laid out in memory (as a chunk is), to copy into a loan
class Image {
 public:
  [[nodiscard]] const void* data() const { return bytes_.get(); }
  [[nodiscard]] size_t size() const { return size_; }
  [[nodiscard]] const msg::catsim_msgs::WorldDescription& message() const {
    return *static_cast<const msg::catsim_msgs::WorldDescription*>(data());
  }

 private:
  friend Image encode(const Description&, int64_t);
  std::unique_ptr<std::max_align_t[]> bytes_;
  size_t size_{0};
};

/// the message of `d`, stamped `stamp_ns` (frame "world"); throws catsim::Error when a name
/// does not fit its field (64 bytes) or a vehicle names no model
Image encode(const Description& d, int64_t stamp_ns = 0);

/// the message of `d`'s ROS 1 bytes (as a bag holds it)
std::string serialize(const Description& d, int64_t stamp_ns = 0);

/// publishes `d` on a plugin's /world/description
inline void publish(sdk::Publisher<msg::catsim_msgs::WorldDescription>& pub, const Description& d,
                    int64_t stamp_ns = 0) {
  Image img = encode(d, stamp_ns);
  auto l = pub.loan(img.size() - sizeof(msg::catsim_msgs::WorldDescription));
  l.copyFrom(img.data(), img.size());
  pub.publish(std::move(l));
}

}  // namespace catsim::world
