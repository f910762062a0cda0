// The road and the cars as /world/description and /world/state state them, for plugins that
// need the layout but no rays (path followers, ground-truth gaps, ring metrics): the ring road,
// each car's shape, each car's place along the road and the car ahead of it. No ray casting
// (that is catsim::scene's, which loads Embree): a plugin of this library alone loads none.
//
//   auto layout = catsim::road::readLayout(description);   // once, from /world/description
//   catsim::road::roadCars(layout, state, cars);            // each tick, from /world/state
//   catsim::road::leaders(layout, cars, 2.5, leads, order); // who is ahead of each car
#pragma once

#include <catsim/msg/catsim_msgs.hpp>
#include <catsim/msg/gazebo_msgs.hpp>
#include <catsim/world/world.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace catsim::road {

/// one vehicle's shape (base_link frame, from its model) and colour
struct VehicleShape {
  std::string robot;
  std::array<float, 3> body_min{}, body_max{};
  std::array<float, 3> color{};
  float wheel_radius{0}, wheelbase{0};
  uint32_t model{0};  ///< its model in the description
};

/// the road and the cars as /world/description states them, for plugins that need the
/// layout but no rays (path followers, ground-truth gaps, ring metrics)
struct WorldLayout {
  double ring_radius{0};               ///< the ring road's centre line (m), centred on the origin; 0: no ring
  double ring_width{0};                ///< its width (m)
  std::vector<VehicleShape> vehicles;  ///< in /world/state's order
  [[nodiscard]] bool hasRing() const { return ring_radius > 0; }
  [[nodiscard]] double circumference() const { return 2 * M_PI * ring_radius; }
  /// the vehicle of that robot, or -1
  [[nodiscard]] int vehicle(std::string_view robot) const;
};
/// the layout of a world description
WorldLayout layoutOf(const world::Description& d);
/// the layout of a /world/description message; throws catsim::Error when it is inconsistent
WorldLayout readLayout(const msg::catsim_msgs::WorldDescription& m);
/// the same with one vehicle only, `robot`'s (none when the world has no such robot): what a
/// controller of one car reads, without decoding a thousand cars' entries for each of them
WorldLayout readLayout(const msg::catsim_msgs::WorldDescription& m, std::string_view robot);

/// one car of /world/state, seen along the road
struct RoadCar {
  std::string robot;
  double x{0}, y{0};
  double cos_yaw{1}, sin_yaw{0};  ///< its heading on the ground, as the cosine and sine of its yaw
  /// its yaw (rad, from +x, counter-clockwise)
  [[nodiscard]] double yaw() const { return std::atan2(sin_yaw, cos_yaw); }
  double s{0};          ///< ring: arc position of base_link, counter-clockwise from +x (m)
  double v{0};          ///< speed along the road (ring: counter-clockwise; else along its heading)
  double vx{0}, vy{0};  ///< world-frame velocity
  double front{world::catVehicle().front()};  ///< base_link to the front bumper (m)
  double rear{world::catVehicle().rear()};    ///< base_link to the rear bumper (m)
};
/// the cars of a /world/state message, with their shapes from the layout
std::vector<RoadCar> roadCars(const WorldLayout& layout, const msg::gazebo_msgs::ModelStates& state);
/// the same into `out` (its storage reused tick after tick)
void roadCars(const WorldLayout& layout, const msg::gazebo_msgs::ModelStates& state, std::vector<RoadCar>& out);

/// who is ahead of a car and how far
struct Lead {
  int index{-1};  ///< the car ahead, -1: none
  double gap{0};  ///< bumper to bumper (m)
  double rel{0};  ///< its speed along the road minus the car's (m/s)
};
/// for every car, the car ahead: the next one counter-clockwise on the ring, else the nearest
/// in front of it within `lane_half_width` of its axis
std::vector<Lead> leaders(const WorldLayout& layout, const std::vector<RoadCar>& cars, double lane_half_width = 2.5);
/// the same into `out`, with `order` as room to sort in (both reused tick after tick)
void leaders(const WorldLayout& layout, const std::vector<RoadCar>& cars, double lane_half_width,
             std::vector<Lead>& out, std::vector<size_t>& order);

}  // namespace catsim::road
