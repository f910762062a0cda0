// distance_estimator: the headway to what is ahead, from the front laser.
#include <catsim/msg/geometry_msgs.hpp>
#include <catsim/msg/sensor_msgs.hpp>
#include <catsim/msg/std_msgs.hpp>
#include <catsim/plugin.hpp>

#include <cmath>
#include <deque>

namespace msg = catsim::msg;

namespace {

class DistanceEstimator {
 public:
  void configure(catsim::sdk::Context& ctx) {
    const auto& p = ctx.params();
    catvehicle_ = p.get<std::string>("mode") == "catvehicle";
    half_ = p.get<double>("half_angle");
    window_ = catvehicle_ ? 64 : static_cast<size_t>(p.get<int64_t>("window"));
    max_rel_ = p.get<double>("max_rel_speed");
    empty_ = p.get<double>("empty_value");
    scan_ = ctx.subscribe<msg::sensor_msgs::LaserScan>("~/front_laser_points");
    dist_ = ctx.advertise<msg::std_msgs::Float64>("~/lead_dist");
    angle_ = ctx.advertise<msg::std_msgs::Float64>("~/lead_angle");
    rel_ = ctx.advertise<msg::geometry_msgs::Twist>("~/rel_vel");
  }

  void postStep(const catsim::sdk::StepInfo&) {
    while (auto s = scan_.take()) estimate(*s, s->header.stamp.toNs());
  }

 private:
  void estimate(const msg::sensor_msgs::LaserScan& s, int64_t t_ns) {
    // the nearest return: over the whole scan (catvehicle) or within the cone
    double best = INFINITY, at = 0;
    for (uint32_t i = 0; i < s.ranges.size(); ++i) {
      double a = s.angle_min + s.angle_increment * i;
      double r = s.ranges[i];
      if (!std::isfinite(r) || r < s.range_min || r > s.range_max) continue;
      if (!catvehicle_ && std::abs(a) > half_) continue;
      if (r < best) best = r, at = a;
    }
    bool seen = std::isfinite(best);
    double d = seen ? best : catvehicle_ ? 100.0 : (empty_ > 0 ? empty_ : s.range_max);
    double rate = 0;
    if (catvehicle_) {
      // the original: 64 slots of successive differences (the first scan's is 0), summed and
      // divided by 63 (a 64/63 bias), zero until all 64 are filled: the first 63 scans
      diffs_.push_back(have_last_ ? (d - last_d_) / (static_cast<double>(t_ns - last_ns_) * 1e-9) : 0.0);
      if (diffs_.size() > window_) diffs_.pop_front();
      if (diffs_.size() == window_) {
        double sum = 0;
        for (double x : diffs_) sum += x;
        rate = sum / static_cast<double>(window_ - 1);
      }
    } else {
      // unbiased: the mean of the last `window` differences; restarted when what is ahead
      // changes (a jump faster than max_rel_speed, or the cone empties or fills)
      if (have_last_ && seen && last_seen_) {
        double v = (d - last_d_) / (static_cast<double>(t_ns - last_ns_) * 1e-9);
        if (std::abs(v) > max_rel_)
          diffs_.clear();
        else
          diffs_.push_back(v);
      } else {
        diffs_.clear();
      }
      while (diffs_.size() > window_) diffs_.pop_front();
      double sum = 0;
      for (double x : diffs_) sum += x;
      rate = diffs_.empty() ? 0 : sum / static_cast<double>(diffs_.size());
    }
    have_last_ = true;
    last_seen_ = seen;
    last_d_ = d;
    last_ns_ = t_ns;
    dist_.publish(msg::std_msgs::Float64{d});
    angle_.publish(msg::std_msgs::Float64{seen ? at : 0.0});
    msg::geometry_msgs::Twist tw;
    tw.linear.z = rate;
    rel_.publish(tw);
  }

  bool catvehicle_{false}, have_last_{false}, last_seen_{false};
  double half_{0}, max_rel_{0}, empty_{0}, last_d_{0};
  int64_t last_ns_{0};
  size_t window_{10};
  std::deque<double> diffs_;
  catsim::sdk::Subscriber<msg::sensor_msgs::LaserScan> scan_;
  catsim::sdk::Publisher<msg::std_msgs::Float64> dist_, angle_;
  catsim::sdk::Publisher<msg::geometry_msgs::Twist> rel_;
};

}  // namespace

CATSIM_PLUGIN(DistanceEstimator)
