// lidar3d: a 3-D lidar on a vehicle, ray-cast against the shared scene: the
// VLP-16 a user of today wants, or the CAT Vehicle's block laser.
#include <catsim/msg/sensor_msgs.hpp>
#include <catsim/plugin.hpp>
#include <catsim/scene/scene.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <vector>

namespace msg = catsim::msg;
namespace scene = catsim::scene;
using catsim::Error;

namespace {

/// the manifest's max_size of both topics
constexpr uint64_t kMaxBytes = 1040000;

struct Geometry {
  uint32_t columns, rows;
  double h_min, h_max, v_min, v_max, range_min, range_max, rate;
  bool full_turn;
};

Geometry preset(const std::string& name) {
  if (name == "vlp16") return {1800, 16, -M_PI, M_PI, -15 * M_PI / 180, 15 * M_PI / 180, 0.9, 100, 10, true};
  if (name == "catvehicle_block") return {100, 20, -0.4, 0.4, -0.0349, 0.326, 1, 50, 5, false};
  return {1800, 16, 0, 0, -0.2618, 0.2618, 0.5, 100, 10, true};  // custom's starting point
}

class Lidar3d {
 public:
  void configure(catsim::sdk::Context& ctx) {
    const auto& p = ctx.params();
    robot_ = ctx.vehicleRobot();
    std::string name = p.get<std::string>("preset");
    g_ = preset(name);
    if (name == "custom") {
      g_.h_min = p.get<double>("h_min"), g_.h_max = p.get<double>("h_max");
      g_.full_turn = g_.h_min == 0 && g_.h_max == 0;
      if (g_.full_turn) g_.h_min = -M_PI, g_.h_max = M_PI;
      g_.v_min = p.get<double>("v_min"), g_.v_max = p.get<double>("v_max");
      if (g_.h_max < g_.h_min) throw Error("h_max: is below h_min");
      if (g_.v_max < g_.v_min) throw Error("v_max: is below v_min");
    }
    if (auto c = p.get<int64_t>("horizontal_samples")) g_.columns = static_cast<uint32_t>(c);
    if (auto r = p.get<int64_t>("vertical_samples")) g_.rows = static_cast<uint32_t>(r);
    if (auto v = p.get<double>("range_min"); v > 0) g_.range_min = v;
    if (auto v = p.get<double>("range_max"); v > 0) g_.range_max = v;
    if (g_.range_max <= g_.range_min) throw Error("range_max: must be above range_min");
    if (auto r = p.get<double>("rate"); r > 0) g_.rate = r;
    std::string fmt = p.get<std::string>("format");
    cloud2_ = fmt == "pointcloud2" || (fmt == "auto" && name != "catvehicle_block");
    // the largest cloud must fit its channel (the manifest's max_size: 32 bytes a point)
    uint64_t points = uint64_t{g_.columns} * g_.rows;
    if (points * 32 + 1024 > kMaxBytes)
      throw Error("horizontal_samples: " + std::to_string(g_.columns) + " x " + std::to_string(g_.rows) +
                  " points do not fit a message (at most " + std::to_string((kMaxBytes - 1024) / 32) + " points)");
    mount_ = scene::Pose::fromRpy({p.get<double>("x"), p.get<double>("y"), p.get<double>("z")}, p.get<double>("roll"),
                                  p.get<double>("pitch"), p.get<double>("yaw"));
    frame_ = robot_ + "/" + p.get<std::string>("frame");
    // rays column by column, the rows of a column together: a packet of 16 is one
    // coherent vertical fan (a VLP-16 firing)
    double dh = g_.full_turn ? (g_.h_max - g_.h_min) / g_.columns
                             : (g_.columns > 1 ? (g_.h_max - g_.h_min) / (g_.columns - 1) : 0);
    double dv = g_.rows > 1 ? (g_.v_max - g_.v_min) / (g_.rows - 1) : 0;
    for (uint32_t c = 0; c < g_.columns; ++c)
      for (uint32_t r = 0; r < g_.rows; ++r) {
        double h = g_.h_min + dh * c, v = g_.v_min + dv * r;
        local_.push_back({std::cos(v) * std::cos(h), std::cos(v) * std::sin(h), std::sin(v)});
      }
    dirs_.resize(3 * local_.size());
    t_.resize(local_.size());
    feed_ = std::make_unique<scene::Feed>(ctx);
    if (cloud2_)
      pc2_ = ctx.advertise<msg::sensor_msgs::PointCloud2>(name == "catvehicle_block" ? "~/lidar_points"
                                                                                     : "~/velodyne_points");
    else
      pc_ = ctx.advertise<msg::sensor_msgs::PointCloud>(name == "vlp16" ? "~/velodyne_points" : "~/lidar_points");
  }

  void postStep(const catsim::sdk::StepInfo& info) {
    // exact due times of the scan rate, like the kernel's: ceil(k 1e9 / rate)
    if (info.sim_time_ns < due_) return;
    do due_ = static_cast<int64_t>(std::ceil(static_cast<double>(++k_) * 1e9 / g_.rate - 1e-6));
    while (due_ <= info.sim_time_ns);
    if (!feed_->sync()) return;
    scene::Scene& s = feed_->scene();
    if (me_ < 0) me_ = s.vehicle(robot_);
    if (me_ < 0) throw Error("robot '" + robot_ + "' is not in /world/description");
    scene::Pose sensor = s.vehiclePose(me_).compose(mount_);
    for (size_t i = 0; i < local_.size(); ++i) {
      scene::Vec3 d = sensor.rotate(local_[i]);
      dirs_[3 * i] = static_cast<float>(d.x), dirs_[3 * i + 1] = static_cast<float>(d.y);
      dirs_[3 * i + 2] = static_cast<float>(d.z);
    }
    s.cast(sensor.p, dirs_.data(), local_.size(), static_cast<float>(g_.range_min), static_cast<float>(g_.range_max),
           me_, t_.data());
    if (cloud2_)
      publish2(info.sim_time_ns);
    else
      publish1(info.sim_time_ns);
  }

 private:
  void header(msg::std_msgs::Header& h, int64_t ns) {
    h.seq = seq_++;
    h.stamp = msg::Time::fromNs(ns);
    h.frame_id.assign(frame_);
  }

  // PointCloud2 as the velodyne driver lays it out: x y z (float32) at 0 4 8, intensity at 16,
  // ring (uint16) at 20, 32 bytes a point; organised rings x columns, NaN for no return
  void publish2(int64_t ns) {
    const uint32_t rows = g_.rows, cols = g_.columns, step = 32;
    size_t bytes = size_t{rows} * cols * step;
    auto m = pc2_.loan(bytes + 5 * sizeof(msg::sensor_msgs::PointField) + 64);
    header(m->header, ns);
    m->height = rows;
    m->width = cols;
    auto* f = m.alloc(m->fields, 5);
    const char* names[5] = {"x", "y", "z", "intensity", "ring"};
    const uint32_t offsets[5] = {0, 4, 8, 16, 20};
    for (int i = 0; i < 5; ++i) {
      f[i].name.assign(names[i]);
      f[i].offset = offsets[i];
      f[i].datatype = i == 4 ? msg::sensor_msgs::PointField::kUInt16 : msg::sensor_msgs::PointField::kFloat32;
      f[i].count = 1;
    }
    m->is_bigendian = false;
    m->point_step = step;
    m->row_step = step * cols;
    uint8_t* data = m.alloc(m->data, static_cast<uint32_t>(bytes));
    m->is_dense = false;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (uint32_t c = 0; c < cols; ++c)
      for (uint32_t r = 0; r < rows; ++r) {
        size_t i = size_t{c} * rows + r;
        uint8_t* pt = data + (size_t{r} * cols + c) * step;
        float t = t_[i];
        float xyz[3] = {nan, nan, nan}, intensity = 0;
        if (std::isfinite(t)) {
          for (int k = 0; k < 3; ++k) xyz[k] = static_cast<float>((&local_[i].x)[k] * t);
          intensity = 100;
        }
        uint16_t ring = static_cast<uint16_t>(r);
        std::memcpy(pt, xyz, 12);
        std::memcpy(pt + 16, &intensity, 4);
        std::memcpy(pt + 20, &ring, 2);
      }
    pc2_.publish(std::move(m));
  }

  // PointCloud (the CAT Vehicle's block laser): the returns only, in the sensor frame
  void publish1(int64_t ns) {
    uint32_t hits = 0;
    for (float t : t_) hits += std::isfinite(t) ? 1 : 0;
    auto m = pc_.loan(size_t{hits} * (sizeof(msg::geometry_msgs::Point32) + 4) +
                      sizeof(msg::sensor_msgs::ChannelFloat32) + 64);
    header(m->header, ns);
    auto* pts = m.alloc(m->points, hits);
    auto* ch = m.alloc(m->channels, 1);
    ch[0].name.assign("intensity");
    float* in = m.alloc(ch[0].values, hits);
    uint32_t k = 0;
    for (size_t i = 0; i < t_.size(); ++i) {
      if (!std::isfinite(t_[i])) continue;
      pts[k] = {static_cast<float>(local_[i].x * t_[i]), static_cast<float>(local_[i].y * t_[i]),
                static_cast<float>(local_[i].z * t_[i])};
      in[k++] = 100;
    }
    pc_.publish(std::move(m));
  }

  std::string robot_, frame_;
  Geometry g_{};
  bool cloud2_{true};
  scene::Pose mount_;
  std::vector<scene::Vec3> local_;
  std::vector<float> dirs_, t_;
  int64_t due_{0}, k_{0};
  uint32_t seq_{0};
  int me_{-1};
  std::unique_ptr<scene::Feed> feed_;
  catsim::sdk::Publisher<msg::sensor_msgs::PointCloud2> pc2_;
  catsim::sdk::Publisher<msg::sensor_msgs::PointCloud> pc_;
};

}  // namespace

CATSIM_PLUGIN(Lidar3d)
