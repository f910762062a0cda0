// path_follower: pure pursuit (Coulter 1992) toward a point on the world's centre line a
// speed-dependent distance ahead of the rear axle.
#include <catsim/msg/geometry_msgs.hpp>
#include <catsim/msg/nav_msgs.hpp>
#include <catsim/msg/std_msgs.hpp>
#include <catsim/plugin.hpp>
#include <catsim/road/road.hpp>

#include <algorithm>
#include <cmath>

namespace msg = catsim::msg;

namespace {

constexpr double kMaxSteer = 0.5297;  // the CAT Vehicle's steering limit (rad)

class PathFollower {
 public:
  void configure(catsim::sdk::Context& ctx) {
    const auto& p = ctx.params();
    const auto path = p.get<std::string>("path");
    on_ring_ = path == "ring";
    auto_ = path == "auto";
    line_y_ = p.get<bool>("line_from_start") ? NAN : p.get<double>("line_y");
    ccw_ = p.get<std::string>("direction") == "ccw";
    ld_min_ = p.get<double>("lookahead_min");
    ld_time_ = p.get<double>("lookahead_time");
    robot_ = ctx.robot();
    cmd_ = ctx.subscribe<msg::geometry_msgs::Twist>("~/cmd_vel");
    odom_ = ctx.subscribe<msg::nav_msgs::Odometry>("~/odom");
    desc_ = ctx.subscribe<msg::catsim_msgs::WorldDescription>("/world/description");
    out_ = ctx.advertise<msg::geometry_msgs::Twist>("~/cmd_vel_steered");
  }

  void preStep(const catsim::sdk::StepInfo&) {
    if (auto d = desc_.takeLatest()) {
      auto w = catsim::road::readLayout(*d, robot_);  // the ring and this car only
      ring_r_ = w.ring_radius;
      if (int i = w.vehicle(robot_); i >= 0) wheelbase_ = w.vehicles[static_cast<size_t>(i)].wheelbase;
      if (on_ring_ && !w.hasRing()) throw catsim::Error("path: ring, but the world has no ring road");
    }
    if (auto o = odom_.takeLatest()) {
      const auto& q = o->pose.pose.orientation;
      x_ = o->pose.pose.position.x, y_ = o->pose.pose.position.y;
      // the heading's cosine and sine, from the quaternion (no angle needed: the law is vectors)
      double a = 2 * (q.w * q.z + q.x * q.y), b = 1 - 2 * (q.y * q.y + q.z * q.z), n = std::sqrt(a * a + b * b);
      cos_yaw_ = n > 0 ? b / n : 1.0, sin_yaw_ = n > 0 ? a / n : 0.0;
      v_ = o->twist.twist.linear.x;
      if (std::isnan(line_y_)) line_y_ = y_;  // the line the car starts on
      have_pose_ = true;
    }
    if (auto c = cmd_.takeLatest()) last_ = *c, have_cmd_ = true;
    if (!have_cmd_) return;
    msg::geometry_msgs::Twist out = last_;
    out.angular.z = have_pose_ ? steer() : 0.0;
    out_.publish(out);
  }

 private:
  double steer() {
    // the rear axle, where pure pursuit's geometry holds
    double rx = x_ - cos_yaw_ * wheelbase_ / 2, ry = y_ - sin_yaw_ * wheelbase_ / 2;
    double ld = std::max(ld_min_, ld_time_ * std::abs(v_));
    double tx, ty;
    bool ring = on_ring_ || (auto_ && ring_r_ > 0);
    if (ring) {
      // the point of the circle an arc of ld ahead of the car's own angle: the car's direction
      // from the centre turned by ld / r
      double r = std::sqrt(rx * rx + ry * ry);
      // the turn's sine and cosine (the same tick after tick while the car is below the speed
      // its least lookahead covers: the arc is then ld_min)
      const double d = (ccw_ ? 1 : -1) * ld / ring_r_;
      if (d != turn_) turn_ = d, sin_turn_ = std::sin(d), cos_turn_ = std::cos(d);
      const double sd = sin_turn_, cd = cos_turn_;
      double ux = r > 0 ? rx / r : 1.0, uy = r > 0 ? ry / r : 0.0;
      tx = ring_r_ * (ux * cd - uy * sd), ty = ring_r_ * (uy * cd + ux * sd);
    } else {
      tx = rx + ld, ty = line_y_;
    }
    double dx = tx - rx, dy = ty - ry;
    double lx = cos_yaw_ * dx + sin_yaw_ * dy, ly = -sin_yaw_ * dx + cos_yaw_ * dy;
    double dist2 = lx * lx + ly * ly;
    if (dist2 < 1e-12) return 0;
    // the curvature 2 sin(alpha) / dist, with sin(alpha) = ly / dist
    return std::clamp(std::atan(2 * wheelbase_ * ly / dist2), -kMaxSteer, kMaxSteer);
  }

  // what every call reads, first (a thousand followers' calls fetch these lines only)
  catsim::sdk::Subscriber<msg::catsim_msgs::WorldDescription> desc_;
  catsim::sdk::Subscriber<msg::nav_msgs::Odometry> odom_;
  catsim::sdk::Subscriber<msg::geometry_msgs::Twist> cmd_;
  catsim::sdk::Publisher<msg::geometry_msgs::Twist> out_;
  bool on_ring_{false}, auto_{false};  // the path is ring, auto
  bool ccw_{true}, have_pose_{false}, have_cmd_{false};
  double x_{0}, y_{0}, cos_yaw_{1}, sin_yaw_{0}, v_{0};
  double line_y_{NAN}, ld_min_{4}, ld_time_{0.8}, ring_r_{0}, wheelbase_{2.6};
  // the ring's turn to the target point, ld / r, as last computed, with its sine and cosine
  double turn_{0}, sin_turn_{0}, cos_turn_{1};
  msg::geometry_msgs::Twist last_{};
  std::string robot_;  // read when the world's description comes, once
};

}  // namespace

CATSIM_PLUGIN(PathFollower)
