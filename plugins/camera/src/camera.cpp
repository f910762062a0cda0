// camera: an RGB camera (and optional depth) on a vehicle, rendered from the
// shared scene with OpenGL offscreen.
#include "renderer.hpp"

#include <catsim/msg/sensor_msgs.hpp>
#include <catsim/plugin.hpp>
#include <catsim/scene/scene.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <random>

namespace msg = catsim::msg;
namespace scene = catsim::scene;
namespace camera = catsim::camera;
using catsim::Error;

namespace {

struct Preset {
  int width, height;
  double hfov, rate;
  const char* frame;  // a mount of the CAT Vehicle's model (catsim::world::catVehicle)
};

Preset preset(const std::string& name) {
  // the CAT Vehicle's: side cameras 800 x 800 at 30 Hz, the front triclops 1280 x 960 at 16 Hz
  if (name == "camera_left") return {800, 800, 1.3963, 30, "camera_left_link"};
  if (name == "camera_right") return {800, 800, 1.3963, 30, "camera_right_link"};
  if (name == "triclops") return {1280, 960, 1.3963, 16, "triclops_link"};
  return {640, 480, 1.3963, 30, "camera_link"};
}

class Camera {
 public:
  void configure(catsim::sdk::Context& ctx) {
    const auto& p = ctx.params();
    robot_ = ctx.vehicleRobot();
    std::string name = p.get<std::string>("preset");
    Preset pr = preset(name);
    view_.width = p.get<int>("width") ? p.get<int>("width") : pr.width;
    view_.height = p.get<int>("height") ? p.get<int>("height") : pr.height;
    view_.hfov = p.get<double>("hfov") > 0 ? p.get<double>("hfov") : pr.hfov;
    rate_ = p.get<double>("rate") > 0 ? p.get<double>("rate") : pr.rate;
    view_.near = p.get<double>("clip_near");
    view_.far = p.get<double>("clip_far");
    if (view_.far <= view_.near) throw Error("clip_far: must be beyond clip_near");
    if (size_t(view_.width) * view_.height * 3 + 256 > 3690000)
      throw Error("width: " + std::to_string(view_.width) + " x " + std::to_string(view_.height) +
                  " RGB pixels do not fit an image message (at most 1.23 megapixels)");
    if (name == "custom")
      mount_ = scene::Pose::fromRpy({p.get<double>("x"), p.get<double>("y"), p.get<double>("z")}, p.get<double>("roll"),
                                    p.get<double>("pitch"), p.get<double>("yaw"));
    else
      mount_ = scene::Pose::of(catsim::world::catVehicle().mount(pr.frame)->pose);
    frame_ = robot_ + "/" + pr.frame;
    depth_ = p.get<bool>("depth");
    noise_ = p.get<double>("noise_stddev");
    rng_.seed(ctx.seed());
    target_ = camera::Renderer::shared().target(view_.width, view_.height, depth_);
    feed_ = std::make_unique<scene::Feed>(ctx);
    image_ = ctx.advertise<msg::sensor_msgs::Image>("~/image");
    info_ = ctx.advertise<msg::sensor_msgs::CameraInfo>("~/camera_info");
    if (depth_) depth_pub_ = ctx.advertise<msg::sensor_msgs::Image>("~/depth");
  }

  void postStep(const catsim::sdk::StepInfo& info) {
    if (info.sim_time_ns < due_) return;
    do due_ = static_cast<int64_t>(std::ceil(static_cast<double>(++k_) * 1e9 / rate_ - 1e-6));
    while (due_ <= info.sim_time_ns);
    if (!feed_->sync()) return;
    scene::Scene& s = feed_->scene();
    if (me_ < 0) me_ = s.vehicle(robot_);
    if (me_ < 0) throw Error("robot '" + robot_ + "' is not in /world/description");
    view_.pose = s.vehiclePose(me_).compose(mount_);
    const uint32_t w = static_cast<uint32_t>(view_.width), h = static_cast<uint32_t>(view_.height);
    auto img = image_.loan(size_t{w} * h * 3 + 8);
    header(img->header, info.sim_time_ns);
    img->height = h, img->width = w;
    img->encoding.assign("rgb8");
    img->step = w * 3;
    uint8_t* rgb = img.alloc(img->data, w * h * 3);
    std::unique_ptr<catsim::sdk::Loan<msg::sensor_msgs::Image>> dimg;
    float* z = nullptr;
    if (depth_) {
      dimg = std::make_unique<catsim::sdk::Loan<msg::sensor_msgs::Image>>(depth_pub_.loan(size_t{w} * h * 4 + 8));
      header((*dimg)->header, info.sim_time_ns);
      (*dimg)->height = h, (*dimg)->width = w;
      (*dimg)->encoding.assign("32FC1");
      (*dimg)->step = w * 4;
      z = reinterpret_cast<float*>(dimg->alloc((*dimg)->data, w * h * 4));
    }
    camera::Renderer::shared().render(s, view_, target_, rgb, z);
    if (noise_ > 0) {
      std::normal_distribution<double> g(0, noise_ * 255);
      for (uint32_t i = 0; i < w * h * 3; ++i) rgb[i] = static_cast<uint8_t>(std::clamp(rgb[i] + g(rng_), 0.0, 255.0));
    }
    image_.publish(std::move(img));
    if (dimg) depth_pub_.publish(std::move(*dimg));
    publishInfo(info.sim_time_ns);
  }

 private:
  void header(msg::std_msgs::Header& hd, int64_t ns) {
    hd.seq = seq_;
    hd.stamp = msg::Time::fromNs(ns);
    hd.frame_id.assign(frame_);
  }

  void publishInfo(int64_t ns) {
    auto ci = info_.loan(5 * sizeof(double) + 8);
    header(ci->header, ns);
    ++seq_;
    ci->height = static_cast<uint32_t>(view_.height);
    ci->width = static_cast<uint32_t>(view_.width);
    ci->distortion_model.assign("plumb_bob");
    ci.alloc(ci->D, 5);  // no distortion
    double fx = view_.fx(), cx = view_.cx(), cy = view_.cy();
    const double K[9] = {fx, 0, cx, 0, fx, cy, 0, 0, 1}, R[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1},
                 P[12] = {fx, 0, cx, 0, 0, fx, cy, 0, 0, 0, 1, 0};
    std::memcpy(ci->K, K, sizeof K);
    std::memcpy(ci->R, R, sizeof R);
    std::memcpy(ci->P, P, sizeof P);
    info_.publish(std::move(ci));
  }

  std::string robot_, frame_;
  camera::View view_;
  double rate_{30}, noise_{0};
  bool depth_{false};
  scene::Pose mount_;
  camera::Renderer::Target* target_{nullptr};
  std::mt19937_64 rng_;
  int64_t due_{0}, k_{0};
  uint32_t seq_{0};
  int me_{-1};
  std::unique_ptr<scene::Feed> feed_;
  catsim::sdk::Publisher<msg::sensor_msgs::Image> image_, depth_pub_;
  catsim::sdk::Publisher<msg::sensor_msgs::CameraInfo> info_;
};

}  // namespace

CATSIM_PLUGIN(Camera)
