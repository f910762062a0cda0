#include <catsim/road/road.hpp>

#include <catsim/error.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace catsim::road {

// --- the layout ----------------------------------------------------------------

int WorldLayout::vehicle(std::string_view robot) const {
  for (size_t i = 0; i < vehicles.size(); ++i)
    if (vehicles[i].robot == robot) return static_cast<int>(i);
  return -1;
}

namespace {
// fmod(y, c) for c > 0, the same to the bit: y in [0, 2c) (where the ring's sums fall) needs no
// division, since fmod is exact and so is y - c there (Sterbenz: c <= y < 2c); the library's
// fmod costs more than the rest of a car's arc position
double wrap(double y, double c) {
  if (y >= 0 && y < c) return y;
  if (y >= c && y < 2 * c) return y - c;
  return std::fmod(y, c);
}

// a car's shape from its model (a world::Model, or a message's VehicleModel: the same fields)
template <class Model>
VehicleShape shapeOf(std::string_view robot, const Model& m, uint32_t model) {
  VehicleShape s;
  s.robot = std::string(robot);
  s.body_min = {static_cast<float>(m.body_min.x), static_cast<float>(m.body_min.y), static_cast<float>(m.body_min.z)};
  s.body_max = {static_cast<float>(m.body_max.x), static_cast<float>(m.body_max.y), static_cast<float>(m.body_max.z)};
  s.wheel_radius = static_cast<float>(m.wheel_radius);
  s.wheelbase = static_cast<float>(m.wheelbase);
  s.model = model;
  return s;
}
}  // namespace

WorldLayout layoutOf(const world::Description& d) {
  WorldLayout w;
  if (const world::Road* r = d.ring()) {
    w.ring_radius = r->radius;
    w.ring_width = r->width;
  }
  w.vehicles.reserve(d.vehicles.size());
  for (size_t i = 0; i < d.vehicles.size(); ++i)
    w.vehicles.push_back(shapeOf(d.vehicles[i].robot, d.modelOf(i), d.vehicles[i].model));
  return w;
}

WorldLayout readLayout(const msg::catsim_msgs::WorldDescription& m) {
  return layoutOf(world::read(m));
}

WorldLayout readLayout(const msg::catsim_msgs::WorldDescription& m, std::string_view robot) {
  WorldLayout w;
  for (const auto& r : m.roads)  // the first ring, as world::Description::ring() takes it
    if (r.kind == msg::catsim_msgs::Road::kRing && r.radius > 0) {
      w.ring_radius = r.radius;
      w.ring_width = r.width;
      break;
    }
  for (const auto& v : m.vehicles) {
    if (v.robot.view() != robot) continue;
    if (v.model >= m.models.size())
      throw Error("/world/description: vehicle '" + std::string(robot) + "' names model " + std::to_string(v.model) +
                  " of " + std::to_string(m.models.size()));
    w.vehicles.push_back(shapeOf(robot, m.models[v.model], v.model));
    break;
  }
  return w;
}

std::vector<RoadCar> roadCars(const WorldLayout& layout, const msg::gazebo_msgs::ModelStates& st) {
  std::vector<RoadCar> cars;
  roadCars(layout, st, cars);
  return cars;
}

void roadCars(const WorldLayout& layout, const msg::gazebo_msgs::ModelStates& st, std::vector<RoadCar>& cars) {
  const size_t n = std::min({st.name.size(), st.pose.size(), st.twist.size()});
  cars.resize(n);
  for (size_t i = 0; i < n; ++i) {
    RoadCar& c = cars[i];
    if (const std::string_view name = st.name[i].view(); c.robot != name) c.robot.assign(name);  // as last tick, mostly
    const auto& p = st.pose[i].position;
    const auto& q = st.pose[i].orientation;
    c.x = p.x, c.y = p.y;
    // the body's x axis on the ground, from the quaternion (no angle needed)
    const double hx = 1 - 2 * (q.y * q.y + q.z * q.z), hy = 2 * (q.w * q.z + q.x * q.y),
                 hn = std::sqrt(hx * hx + hy * hy);
    c.cos_yaw = hn > 0 ? hx / hn : 1.0;
    c.sin_yaw = hn > 0 ? hy / hn : 0.0;
    const auto& t = st.twist[i].linear;
    c.vx = t.x, c.vy = t.y;
    size_t k = i < layout.vehicles.size() && layout.vehicles[i].robot == c.robot
                   ? i
                   : static_cast<size_t>(std::max(layout.vehicle(c.robot), 0));
    if (k < layout.vehicles.size()) {
      c.front = layout.vehicles[k].body_max[0];
      c.rear = -layout.vehicles[k].body_min[0];
    }
    if (layout.hasRing()) {
      double th = std::atan2(c.y, c.x), C = layout.circumference(), r = std::sqrt(c.x * c.x + c.y * c.y);
      c.s = wrap(th * layout.ring_radius + C, C);
      // along the circle through the car: (-sin th, cos th) is (-y, x) / r
      c.v = r > 0 ? (-c.y * t.x + c.x * t.y) / r : t.y;
    } else {
      c.v = c.cos_yaw * t.x + c.sin_yaw * t.y;
    }
  }
}

std::vector<Lead> leaders(const WorldLayout& layout, const std::vector<RoadCar>& cars, double lane) {
  std::vector<Lead> out;
  std::vector<size_t> order;
  leaders(layout, cars, lane, out, order);
  return out;
}

void leaders(const WorldLayout& layout, const std::vector<RoadCar>& cars, double lane, std::vector<Lead>& out,
             std::vector<size_t>& order) {
  out.assign(cars.size(), Lead{});
  const double C = layout.circumference();
  if (layout.hasRing() && cars.size() > 1) {
    // on the ring: sort by arc position; each car's leader is the next one round (the order of
    // the last tick is nearly sorted already: cars seldom pass on a ring)
    if (order.size() != cars.size()) {
      order.resize(cars.size());
      for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    }
    // insertion sort: linear on an order that is nearly right, which the last tick's is
    for (size_t k = 1; k < order.size(); ++k) {
      size_t i = order[k], m = k;
      for (; m > 0 && cars[order[m - 1]].s > cars[i].s; --m) order[m] = order[m - 1];
      order[m] = i;
    }
    for (size_t k = 0; k < order.size(); ++k) {
      size_t i = order[k], j = order[(k + 1) % order.size()];
      double ds = wrap(cars[j].s - cars[i].s + C, C);
      out[i] = {static_cast<int>(j), ds - cars[i].front - cars[j].rear, cars[j].v - cars[i].v};
    }
    return;
  }
  for (size_t i = 0; i < cars.size(); ++i) {
    const RoadCar& me = cars[i];
    const double co = me.cos_yaw, si = me.sin_yaw;
    double best = 1e300;
    for (size_t j = 0; j < cars.size(); ++j) {
      if (j == i) continue;
      double dx = cars[j].x - me.x, dy = cars[j].y - me.y;
      double ahead = co * dx + si * dy;
      double side = -si * dx + co * dy;
      if (ahead <= 0 || std::abs(side) > lane || ahead >= best) continue;
      best = ahead;
      double vl = co * cars[j].vx + si * cars[j].vy;
      out[i] = {static_cast<int>(j), ahead - me.front - cars[j].rear, vl - me.v};
    }
  }
}

}  // namespace catsim::road
