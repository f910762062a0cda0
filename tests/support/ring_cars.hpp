// Cars for plugin tests on the kinematic car's ring: where to spawn one so that it drives round
// the circle, and the overhangs the road's layout keeps for a car.
#pragma once

#include <catsim/msg/catsim_msgs.hpp>

#include <cmath>
#include <map>
#include <string>

namespace catsim::test {

/// a car on the ring of radius r at `deg` degrees (counter-clockwise from +x), driving
/// counter-clockwise at `speed` and holding it, with the steering that keeps it on the circle:
/// the kinematic bicycle about base_link (midway between the axles, `wheelbase` apart) moves at
/// beta to the body's axis, sin(beta) = wheelbase / 2r, and tan(steer) = 2 tan(beta)
inline std::map<std::string, std::string> ringCar(const std::string& robot, double deg, double speed, double r,
                                                  double wheelbase = 2.6) {
  const double th = deg * M_PI / 180, beta = std::asin(wheelbase / (2 * r));
  return {{"robot", robot},
          {"X", std::to_string(r * std::cos(th))},
          {"Y", std::to_string(r * std::sin(th))},
          {"yaw", std::to_string(std::remainder(th + M_PI / 2 - beta, 2 * M_PI))},
          {"speed", std::to_string(speed)},
          {"cmd_speed", std::to_string(speed)},
          {"cmd_steer", std::to_string(std::atan(2 * std::tan(beta)))}};
}

/// the steering angle ringCar gives (for a test that commands the car itself)
inline double ringSteer(double r, double wheelbase = 2.6) {
  return std::atan(2 * std::tan(std::asin(wheelbase / (2 * r))));
}

/// a car's front and rear overhang from base_link (m), from the world's description, as the
/// road's layout keeps a car's shape (in floats)
struct Overhangs {
  double front, rear;
};
inline Overhangs overhangsOf(const msg::catsim_msgs::WorldDescription& d) {
  const auto& m = d.models[d.vehicles[0].model];
  return {static_cast<float>(m.body_max.x), -static_cast<double>(static_cast<float>(m.body_min.x))};
}

}  // namespace catsim::test
