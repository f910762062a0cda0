// The camera through the SDK fixture: real physics, the shared scene, OpenGL
// offscreen on Mesa (EGL surfaceless), real channels.
#include "../../support/process.hpp"

#include <catsim/msg/types.hpp>
#include <catsim/testing/plugin_fixture.hpp>

#include <cairo.h>
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <set>

namespace msg = catsim::msg;
using catsim::testing::FixtureOptions;
using catsim::testing::PluginFixture;
using namespace catsim::test;
namespace fs = std::filesystem;
using Fields = std::map<std::string, std::string>;

namespace {

FixtureOptions withPhysics(const std::string& world, std::vector<Fields> vehicles, Fields params) {
  FixtureOptions o;
  o.vehicles = std::move(vehicles);
  o.params = std::move(params);
  o.extra_plugins = {"physics_bullet"};
  o.extra_params["physics_bullet"] = {{"world", world}};
  return o;
}

/// an RGB8 image as a PNG (for a person to look at)
void savePng(const msg::sensor_msgs::Image& img, const fs::path& file) {
  fs::create_directories(file.parent_path());
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(img.width),
                                                  static_cast<int>(img.height));
  auto* px = cairo_image_surface_get_data(s);
  int stride = cairo_image_surface_get_stride(s);
  for (uint32_t y = 0; y < img.height; ++y)
    for (uint32_t x = 0; x < img.width; ++x) {
      const uint8_t* p = &img.data[y * img.step + 3 * x];
      uint32_t v = (uint32_t{p[0]} << 16) | (uint32_t{p[1]} << 8) | p[2];
      std::memcpy(px + y * stride + 4 * x, &v, 4);
    }
  cairo_surface_mark_dirty(s);
  cairo_surface_write_to_png(s, file.c_str());
  cairo_surface_destroy(s);
}

}  // namespace

TEST_CASE("camera: a red box before a grey wall lands where the pinhole model puts it, with CameraInfo and depth", "[plugins][camera]") {
  auto d = tempDir("camera_pinhole");
  // a thin red plate (its sides show less than a pixel), a low grey wall, sky above
  writeFile(d / "w.yaml",
            "name: boxes\nground: {size: 400}\nobjects:\n"
            "  - {name: wall, box: [1, 60, 4], at: [20.5, 0, 2], color: [0.5, 0.5, 0.5]}\n"
            "  - {name: red, box: [0.02, 1, 1], at: [10.01, 1.5, 1.5], color: [1, 0, 0]}\n");
  FixtureOptions o = withPhysics((d / "w.yaml").string(), {Fields{{"robot", "ego"}}},
                                 {{"width", "640"}, {"height", "480"}, {"hfov", "1.2"}, {"depth", "true"}, {"x", "2.5"}, {"z", "1.5"}});
  o.robot = "ego";  // a camera listed for its robot (custom: no switch needed)
  PluginFixture cam("camera", o);
  auto image = cam.output<msg::sensor_msgs::Image>("/ego/image");
  auto info = cam.output<msg::sensor_msgs::CameraInfo>("/ego/camera_info");
  auto depth = cam.output<msg::sensor_msgs::Image>("/ego/depth");
  auto odom = cam.output<msg::nav_msgs::Odometry>("/ego/odom");
  cam.run(0.3);
  auto img = image.takeLatest();
  auto ci = info.takeLatest();
  auto dz = depth.takeLatest();
  auto od = odom.takeLatest();
  REQUIRE(img);
  REQUIRE(ci);
  REQUIRE(dz);
  REQUIRE(od);
  savePng(*img, fs::path(CATSIM_BIN_DIR) / ".." / "tests" / "output" / "camera_red_box.png");
  CHECK(std::string(img->encoding.view()) == "rgb8");
  CHECK(img->width == 640);
  CHECK(img->height == 480);
  CHECK(img->step == 640 * 3);
  // CameraInfo: the pinhole of the image
  double fx = 320.0 / std::tan(0.6);
  CHECK(ci->width == 640);
  CHECK(ci->height == 480);
  CHECK(ci->K[0] == Approx(fx));
  CHECK(ci->K[4] == Approx(fx));
  CHECK(ci->K[2] == Approx(319.5));
  CHECK(ci->K[5] == Approx(239.5));
  CHECK(ci->P[0] == Approx(fx));
  CHECK(ci->D.size() == 5);
  CHECK(std::string(ci->distortion_model.view()) == "plumb_bob");
  // the red box's front face (x = 10 m, a square of 1 m around y = 1.5, z = 1.5 m) through K
  const auto& p = od->pose.pose.position;
  double cam_x = p.x + 2.5, cam_z = p.z + 1.5;  // ahead of the bumper, 1.5 m up, looking along +x
  double depth_face = 10.0 - cam_x;
  double u = ci->K[2] + fx * (-(1.5 - p.y)) / depth_face;  // image x grows to the right (-y)
  double v = ci->K[5] + fx * (-(1.5 - cam_z)) / depth_face;
  double su = 0, sv = 0;
  int n = 0;
  for (uint32_t y = 0; y < img->height; ++y)
    for (uint32_t x = 0; x < img->width; ++x) {
      const uint8_t* q = &img->data[y * img->step + 3 * x];
      if (q[0] > 60 && q[1] < 20 && q[2] < 20) su += x, sv += y, ++n;
    }
  REQUIRE(n > 100);
  INFO("red centroid (" << su / n << ", " << sv / n << "), pinhole (" << u << ", " << v << "), " << n << " px");
  CHECK(std::abs(su / n - u) < 2);
  CHECK(std::abs(sv / n - v) < 2);
  // the side the face covers: 1 m at depth_face
  CHECK(std::abs(std::sqrt(n) - fx / depth_face) < 3);
  // depth at the box's centre pixel is the distance along the optical axis; the wall beyond
  const float* z = reinterpret_cast<const float*>(dz->data.data());
  CHECK(std::string(dz->encoding.view()) == "32FC1");
  CHECK(z[static_cast<size_t>(std::lround(v)) * 640 + static_cast<size_t>(std::lround(u))] ==
        Approx(depth_face).margin(0.01));
  CHECK(z[240 * 640 + 100] == Approx(20.0 - cam_x).margin(0.01));
  // the sky: nothing there
  CHECK(std::isnan(z[5 * 640 + 320]));
}

TEST_CASE("camera: the CAT Vehicle's cameras in the neighbourhood, saved for a person to look at",
          "[plugins][camera]") {
  FixtureOptions o = withPhysics("neighborhood",
                                 {Fields{{"robot", "ego"}, {"X", "8"}, {"camera_left", "true"}, {"triclops", "true"}},
                                  Fields{{"robot", "other"}, {"X", "30"}, {"Y", "2"}}},
                                 {});
  PluginFixture fx("camera", o);
  auto left = fx.output<msg::sensor_msgs::Image>("/ego/camera_left/image_raw_left");
  auto front = fx.output<msg::sensor_msgs::Image>("/ego/triclops/triclops/left/image");
  auto info = fx.output<msg::sensor_msgs::CameraInfo>("/ego/camera_left/camera_info");
  fx.run(0.5);
  auto l = left.takeLatest();
  auto f = front.takeLatest();
  REQUIRE(l);
  REQUIRE(f);
  CHECK(l->width == 800);
  CHECK(l->height == 800);
  CHECK(f->width == 1280);
  CHECK(f->height == 960);
  CHECK(info.takeLatest()->K[0] == Approx(400.0 / std::tan(1.3963 / 2)));
  fs::path out = fs::path(CATSIM_BIN_DIR) / ".." / "tests" / "output";
  savePng(*l, out / "neighbourhood_camera_left.png");
  savePng(*f, out / "neighbourhood_triclops.png");
  // the front view holds ground, sky, a house and the other car: several distinct colours
  std::set<uint32_t> colours;
  for (uint32_t i = 0; i < f->width * f->height; i += 97)
    colours.insert((uint32_t{f->data[3 * i]} / 16 << 8) | (uint32_t{f->data[3 * i + 1]} / 16 << 4) |
                   (uint32_t{f->data[3 * i + 2]} / 16));
  CHECK(colours.size() >= 4);
}
