// catsim's own messages (no ROS package has them): Control, what the host takes on
// /catsim/control (the viewer's buttons, `catsim-topic pub`), and WorldDescription, the
// world physics built (/world/description). Laid out for zero copy; their ROS 1
// definitions and MD5s are generated with the others (msg/ros_definitions.hpp).
#pragma once

#include <catsim/msg/detail/define.hpp>
#include <catsim/msg/geometry_msgs.hpp>
#include <catsim/msg/std_msgs.hpp>

namespace catsim::msg {
namespace catsim_msgs {
/// a request to catsim-host: pause, resume, step (run `steps` ticks, then pause), or rtf
/// (pace at `rtf` times real time from now on; 0: as fast as possible)
struct Control {
  static constexpr uint8_t kPause = 1, kResume = 2, kStep = 3, kRtf = 4;
  uint8_t command{0};
  uint32_t steps{0};
  double rtf{0};
};

/// a road of the world; a ring is a circle centred on the origin, driven counter-clockwise
struct Road {
  static constexpr uint8_t kRing = 1;
  String<64> name;
  uint8_t kind{0};
  double length{0};  ///< along its centre line (m): a ring's circumference
  double radius{0};  ///< ring: its centre line's radius (m)
  double width{0};   ///< m
  uint32_t lanes{1};
};

/// a static object of the world, as its world file states it
struct WorldObject {
  String<64> name;
  String<16> shape;                      ///< box, cylinder, patch (drawn on the ground), mesh
  geometry_msgs::Vector3 size;           ///< box: x y z; cylinder: radius, 0, height; patch: x y 0 (m)
  geometry_msgs::Pose pose;              ///< its centre (a mesh: its origin) in the world frame
  bool collides{true};                   ///< false: drawn only
  float color[3]{-1, -1, -1};            ///< RGB 0..1; color[0] < 0: the renderer's default for the shape
  Array<geometry_msgs::Point> vertices;  ///< mesh: in the object's frame (m)
  Array<uint32_t> triangles;             ///< mesh: three vertex indices a triangle
};

/// a frame fixed on base_link: a wheel's or a sensor's (frame id <robot>/<name>)
struct Mount {
  String<64> name;
  geometry_msgs::Pose pose;  ///< on base_link
};

/// the shape of a kind of vehicle, in its base_link frame (x forward, z up, m)
struct VehicleModel {
  String<64> name;                            ///< catvehicle: the CAT Vehicle's Ford Escape
  geometry_msgs::Vector3 body_min, body_max;  ///< the body's box
  double wheelbase{0}, track{0}, wheel_radius{0}, wheel_width{0};
  Array<Mount> mounts;  ///< its wheels' and sensors' frames
};

/// one vehicle of the world
struct VehicleDescription {
  String<64> robot;   ///< its namespace, as in /world/state
  uint32_t model{0};  ///< its shape: an index into WorldDescription::models
};

/// the world as physics built it (/world/description, once before the first tick, kept for
/// late joiners). Build and read it through catsim::world (<catsim/world/world.hpp>).
struct WorldDescription {
  std_msgs::Header header;
  String<64> world;  ///< its name (empty, ring, neighborhood)
  VarString file;    ///< the world file it was read from
  double ground_size{0}, ground_friction{0};
  Array<Road> roads;
  Array<WorldObject> objects;
  Array<VehicleModel> models;
  Array<VehicleDescription> vehicles;  ///< in /world/state's order
};
}  // namespace catsim_msgs
}  // namespace catsim::msg

CATSIM_DEF_(CATSIM_T_(catsim_msgs, Control), CATSIM_F_(catsim_msgs, Control, command),
            CATSIM_F_(catsim_msgs, Control, steps), CATSIM_F_(catsim_msgs, Control, rtf));
CATSIM_DEF_(CATSIM_T_(catsim_msgs, Road), CATSIM_F_(catsim_msgs, Road, name), CATSIM_F_(catsim_msgs, Road, kind),
            CATSIM_F_(catsim_msgs, Road, length), CATSIM_F_(catsim_msgs, Road, radius),
            CATSIM_F_(catsim_msgs, Road, width), CATSIM_F_(catsim_msgs, Road, lanes));
CATSIM_DEF_(CATSIM_T_(catsim_msgs, WorldObject), CATSIM_F_(catsim_msgs, WorldObject, name),
            CATSIM_F_(catsim_msgs, WorldObject, shape), CATSIM_F_(catsim_msgs, WorldObject, size),
            CATSIM_F_(catsim_msgs, WorldObject, pose), CATSIM_F_(catsim_msgs, WorldObject, collides),
            CATSIM_F_(catsim_msgs, WorldObject, color), CATSIM_F_(catsim_msgs, WorldObject, vertices),
            CATSIM_F_(catsim_msgs, WorldObject, triangles));
CATSIM_DEF_(CATSIM_T_(catsim_msgs, Mount), CATSIM_F_(catsim_msgs, Mount, name), CATSIM_F_(catsim_msgs, Mount, pose));
CATSIM_DEF_(CATSIM_T_(catsim_msgs, VehicleModel), CATSIM_F_(catsim_msgs, VehicleModel, name),
            CATSIM_F_(catsim_msgs, VehicleModel, body_min), CATSIM_F_(catsim_msgs, VehicleModel, body_max),
            CATSIM_F_(catsim_msgs, VehicleModel, wheelbase), CATSIM_F_(catsim_msgs, VehicleModel, track),
            CATSIM_F_(catsim_msgs, VehicleModel, wheel_radius), CATSIM_F_(catsim_msgs, VehicleModel, wheel_width),
            CATSIM_F_(catsim_msgs, VehicleModel, mounts));
CATSIM_DEF_(CATSIM_T_(catsim_msgs, VehicleDescription), CATSIM_F_(catsim_msgs, VehicleDescription, robot),
            CATSIM_F_(catsim_msgs, VehicleDescription, model));
CATSIM_DEF_(CATSIM_T_(catsim_msgs, WorldDescription), CATSIM_F_(catsim_msgs, WorldDescription, header),
            CATSIM_F_(catsim_msgs, WorldDescription, world), CATSIM_F_(catsim_msgs, WorldDescription, file),
            CATSIM_F_(catsim_msgs, WorldDescription, ground_size),
            CATSIM_F_(catsim_msgs, WorldDescription, ground_friction), CATSIM_F_(catsim_msgs, WorldDescription, roads),
            CATSIM_F_(catsim_msgs, WorldDescription, objects), CATSIM_F_(catsim_msgs, WorldDescription, models),
            CATSIM_F_(catsim_msgs, WorldDescription, vehicles));
