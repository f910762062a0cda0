// laser: a planar laser scanner on a vehicle, ray-cast against the shared scene.
#include <catsim/msg/sensor_msgs.hpp>
#include <catsim/plugin.hpp>
#include <catsim/scene/scene.hpp>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

namespace msg = catsim::msg;
namespace scene = catsim::scene;
using catsim::Error;

namespace {

class Laser {
 public:
  void configure(catsim::sdk::Context& ctx) {
    const auto& p = ctx.params();
    robot_ = ctx.vehicleRobot();
    n_ = static_cast<uint32_t>(p.get<int64_t>("samples"));
    amin_ = p.get<double>("angle_min");
    amax_ = p.get<double>("angle_max");
    if (amax_ < amin_) throw Error("angle_max: is below angle_min");
    rmin_ = static_cast<float>(p.get<double>("range_min"));
    rmax_ = static_cast<float>(p.get<double>("range_max"));
    if (rmax_ <= rmin_) throw Error("range_max: must be above range_min");
    res_ = p.get<double>("resolution");
    noise_ = p.get<double>("noise_stddev");
    rng_.seed(ctx.seed());
    rate_ = p.get<double>("updateRate");
    mount_ = scene::Pose::fromRpy({p.get<double>("x"), p.get<double>("y"), p.get<double>("z")}, p.get<double>("roll"),
                                  p.get<double>("pitch"), p.get<double>("yaw"));
    frame_ = robot_ + "/" + p.get<std::string>("frame");
    inc_ = n_ > 1 ? (amax_ - amin_) / (n_ - 1) : 0;
    // the rays in the sensor frame, once
    for (uint32_t i = 0; i < n_; ++i) {
      double a = amin_ + inc_ * i;
      local_.push_back({std::cos(a), std::sin(a), 0});
    }
    dirs_.resize(3 * n_);
    ranges_.resize(n_);
    feed_ = std::make_unique<scene::Feed>(ctx);
    pub_ = ctx.advertise<msg::sensor_msgs::LaserScan>("~/front_laser_points");
  }

  void postStep(const catsim::sdk::StepInfo& info) {
    if (!feed_->sync()) return;  // no world yet (no physics, or a replay that has not begun)
    scene::Scene& s = feed_->scene();
    if (me_ < 0) me_ = s.vehicle(robot_);
    if (me_ < 0) throw Error("robot '" + robot_ + "' is not in /world/description");
    scene::Pose sensor = s.vehiclePose(me_).compose(mount_);
    for (uint32_t i = 0; i < n_; ++i) {
      scene::Vec3 d = sensor.rotate(local_[i]);
      dirs_[3 * i] = static_cast<float>(d.x), dirs_[3 * i + 1] = static_cast<float>(d.y);
      dirs_[3 * i + 2] = static_cast<float>(d.z);
    }
    s.cast(sensor.p, dirs_.data(), n_, rmin_, rmax_, me_, ranges_.data());
    auto m = pub_.loan(size_t{n_} * sizeof(float) + 8);
    m->header.seq = seq_++;
    m->header.stamp = msg::Time::fromNs(info.sim_time_ns);
    m->header.frame_id.assign(frame_);
    m->angle_min = static_cast<float>(amin_);
    m->angle_max = static_cast<float>(amax_);
    m->angle_increment = static_cast<float>(inc_);
    m->time_increment = 0;
    m->scan_time = static_cast<float>(1.0 / rate_);
    m->range_min = rmin_;
    m->range_max = rmax_;
    float* r = m.alloc(m->ranges, n_);
    const double inv_res = res_ > 0 ? 1 / res_ : 0;
    for (uint32_t i = 0; i < n_; ++i) {
      double v = ranges_[i];
      if (std::isfinite(v)) {
        if (noise_ > 0) v += noise_ * gauss_(rng_);
        if (res_ > 0) v = std::round(v * inv_res) * res_;
        if (v > rmax_) v = std::numeric_limits<double>::infinity();
      }
      r[i] = static_cast<float>(v);
    }
    pub_.publish(std::move(m));
  }

 private:
  std::string robot_, frame_;
  uint32_t n_{0}, seq_{0};
  double amin_{0}, amax_{0}, inc_{0}, res_{0}, noise_{0}, rate_{30};
  float rmin_{0}, rmax_{0};
  scene::Pose mount_;
  std::vector<scene::Vec3> local_;
  std::vector<float> dirs_, ranges_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> gauss_;
  int me_{-1};
  std::unique_ptr<scene::Feed> feed_;
  catsim::sdk::Publisher<msg::sensor_msgs::LaserScan> pub_;
};

}  // namespace

CATSIM_PLUGIN(Laser)
