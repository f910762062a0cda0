// Helpers for car-following controllers (IDM, OVM, FollowerStopper, PI, your own): the
// inputs every one of them reads and the speed command they write.
//
//   class Mine {
//    public:
//     void configure(catsim::sdk::Context& ctx) { io_.configure(ctx); }
//     void preStep(const catsim::sdk::StepInfo& info) {
//       if (!io_.update(info)) return;                 // outside active_from .. active_until
//       double a = law(io_.gap(), io_.speed(), io_.leaderSpeed());
//       io_.commandAccel(a);                           // v + a tau, so the drive accelerates at a
//     }
//    private:
//     catsim::sdk::Follower io_;
//   };
//
// The manifest declares what configure() reads: subscribes ~/lead_dist (std_msgs/Float64),
// ~/rel_vel (geometry_msgs/Twist), ~/vel (geometry_msgs/Twist); publishes ~/cmd_vel
// (geometry_msgs/Twist); parameters active_from, active_until (s), drive_tau (s),
// free_gap (m). Copy them from plugins/idm/manifest.yaml.
#pragma once

#include <catsim/msg/geometry_msgs.hpp>
#include <catsim/msg/std_msgs.hpp>
#include <catsim/plugin.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace catsim::sdk {

class Follower {
 public:
  /// subscribes and advertises; reads active_from, active_until, drive_tau and free_gap
  void configure(Context& ctx) {
    const auto& p = ctx.params();
    from_ns_ = static_cast<int64_t>(std::llround(p.get<double>("active_from") * 1e9));
    double until = p.get<double>("active_until");
    until_ns_ = until > 0 ? static_cast<int64_t>(std::llround(until * 1e9)) : INT64_MAX;
    tau_ = p.get<double>("drive_tau");
    free_gap_ = p.get<double>("free_gap");
    dist_ = ctx.subscribe<msg::std_msgs::Float64>("~/lead_dist");
    rel_ = ctx.subscribe<msg::geometry_msgs::Twist>("~/rel_vel");
    vel_ = ctx.subscribe<msg::geometry_msgs::Twist>("~/vel");
    cmd_ = ctx.advertise<msg::geometry_msgs::Twist>("~/cmd_vel");
  }

  /// takes the newest inputs; false when the controller is not active at this time (then
  /// it must not publish: another controller drives the car then)
  bool update(const StepInfo& info) {
    if (auto m = dist_.takeLatest()) gap_ = m->data, have_gap_ = true;
    if (auto m = rel_.takeLatest()) dv_ = m->linear.z;
    if (auto m = vel_.takeLatest()) v_ = m->linear.x;
    now_ = info.sim_time_ns;
    return now_ >= from_ns_ && now_ < until_ns_;
  }

  /// the gap to the leader (m); free_gap when none is known or nothing is seen (a laser
  /// that sees nothing reports its range_max, the estimator its empty value)
  [[nodiscard]] double gap() const { return have_gap_ && gap_ > 0 && gap_ < free_gap_ ? gap_ : free_gap_; }
  /// own speed (m/s)
  [[nodiscard]] double speed() const { return v_; }
  /// the leader's speed (m/s): own speed + d(gap)/dt; own speed when nothing is ahead
  [[nodiscard]] double leaderSpeed() const { return gap() >= free_gap_ ? v_ : v_ + dv_; }
  /// leader speed minus own speed (m/s), 0 when nothing is ahead
  [[nodiscard]] double relativeSpeed() const { return leaderSpeed() - v_; }
  [[nodiscard]] int64_t simTimeNs() const { return now_; }

  /// publishes the speed that makes the drive (first order toward its set-point with time
  /// constant drive_tau, as physics_bullet's is) accelerate at `a` now: v + a tau, not below 0
  void commandAccel(double a) { commandSpeed(v_ + a * tau_); }
  /// publishes a speed set-point (m/s), not below 0
  void commandSpeed(double v) {
    msg::geometry_msgs::Twist cmd;
    cmd.linear.x = std::max(0.0, v);
    cmd_.publish(cmd);
    last_cmd_ = cmd.linear.x;
  }
  /// the last speed commanded
  [[nodiscard]] double lastCommand() const { return last_cmd_; }

 private:
  int64_t from_ns_{0}, until_ns_{INT64_MAX}, now_{0};
  double tau_{0.5}, free_gap_{250}, gap_{0}, dv_{0}, v_{0}, last_cmd_{0};
  bool have_gap_{false};
  Subscriber<msg::std_msgs::Float64> dist_;
  Subscriber<msg::geometry_msgs::Twist> rel_, vel_;
  Publisher<msg::geometry_msgs::Twist> cmd_;
};

}  // namespace catsim::sdk
