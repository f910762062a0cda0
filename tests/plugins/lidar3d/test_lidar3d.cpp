// The 3-D lidar through the SDK fixture: the VLP-16 preset's cloud layout, rings,
// and ground points in the world frame; the CAT Vehicle's block laser.
#include <catsim/msg/types.hpp>
#include <catsim/testing/plugin_fixture.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

namespace msg = catsim::msg;
using catsim::testing::FixtureOptions;
using catsim::testing::PluginFixture;
using Fields = std::map<std::string, std::string>;

namespace {
FixtureOptions lidarOn(std::vector<Fields> vehicles, Fields params = {}, const std::string& world = "neighborhood") {
  FixtureOptions o;
  o.vehicles = std::move(vehicles);
  o.params = std::move(params);
  o.extra_plugins = {"physics_bullet"};
  o.extra_params["physics_bullet"] = {{"world", world}};
  return o;
}
float f32(const uint8_t* p) {
  float v;
  std::memcpy(&v, p, 4);
  return v;
}
}  // namespace

TEST_CASE("lidar3d vlp16: points per revolution and rings exactly as configured, ground at z = 0", "[plugins][lidar]") {
  // the empty world: every return of a downward ring is the ground
  PluginFixture fx("lidar3d", lidarOn({Fields{{"robot", "ego"}, {"velodyne_points", "true"}}}, {}, "empty"));
  auto cloud = fx.output<msg::sensor_msgs::PointCloud2>("/ego/velodyne_points");
  auto odom = fx.output<msg::nav_msgs::Odometry>("/ego/odom");
  fx.run(1.0);
  auto last = cloud.takeLatest();
  REQUIRE(last);
  CHECK(last->header.seq == 10);  // 10 Hz over 1 s: at the first tick, then every 100 ms
  CHECK(last->header.stamp.toNs() == 1000000000);
  const auto& c = *last;
  CHECK(c.height == 16);
  CHECK(c.width == 1800);
  CHECK(c.point_step == 32);
  CHECK(c.row_step == 32 * 1800);
  CHECK(c.data.size() == 16u * 1800 * 32);
  CHECK(!c.is_dense);
  REQUIRE(c.fields.size() == 5);
  const char* names[] = {"x", "y", "z", "intensity", "ring"};
  for (int i = 0; i < 5; ++i) CHECK(std::string(c.fields[i].name.view()) == names[i]);
  CHECK(c.fields[4].offset == 20);
  CHECK(c.fields[4].datatype == msg::sensor_msgs::PointField::kUInt16);
  CHECK(std::string(c.header.frame_id.view()) == "ego/velodyne");
  // rings: row r carries ring r, at its elevation; the lowest rings reach the ground
  auto o = odom.takeLatest();
  REQUIRE(o);
  // sensor frame -> world: base_link's pose, then the mount (-0.75, 0, 2.185)
  const auto& q = o->pose.pose.orientation;
  const auto& b = o->pose.pose.position;
  auto rotate = [&](double x, double y, double z, double out[3]) {
    double tx = 2 * (q.y * z - q.z * y), ty = 2 * (q.z * x - q.x * z), tz = 2 * (q.x * y - q.y * x);
    out[0] = x + q.w * tx + (q.y * tz - q.z * ty);
    out[1] = y + q.w * ty + (q.z * tx - q.x * tz);
    out[2] = z + q.w * tz + (q.x * ty - q.y * tx);
  };
  auto worldZ = [&](double x, double y, double z) {
    double w[3];
    rotate(x - 0.75, y, z + 2.185, w);
    return b.z + w[2];
  };
  double sensor_z = worldZ(0, 0, 0);
  int ground = 0, checked_rings = 0;
  for (uint32_t r = 0; r < 16; ++r) {
    double elev = (-15.0 + 2.0 * r) * M_PI / 180;
    for (uint32_t col = 0; col < 1800; ++col) {
      const uint8_t* p = &c.data[(r * 1800 + col) * 32];
      uint16_t ring;
      std::memcpy(&ring, p + 20, 2);
      REQUIRE(ring == r);
      float x = f32(p), y = f32(p + 4), z = f32(p + 8);
      if (!std::isfinite(x)) continue;
      double range = std::sqrt(x * x + y * y + z * z);
      if (range > 1) CHECK(std::abs(std::asin(z / range) - elev) < 1e-3);
      REQUIRE(elev < 0);  // nothing but the ground to hit
      ++ground;
      CHECK(std::abs(worldZ(x, y, z)) < 0.02);  // on the ground: z = 0 in the world frame within 2 cm
      (void)sensor_z;
    }
    ++checked_rings;
  }
  CHECK(checked_rings == 16);
  CHECK(ground > 5000);
}

TEST_CASE("lidar3d catvehicle_block: the original's block laser as a PointCloud", "[plugins][lidar]") {
  PluginFixture fx("lidar3d", lidarOn({Fields{{"robot", "ego"}, {"velodyne_points", "true"}}},
                                      {{"preset", "catvehicle_block"}}));
  auto cloud = fx.output<msg::sensor_msgs::PointCloud>("/ego/lidar_points");
  fx.run(1.0);
  auto last = cloud.takeLatest();
  REQUIRE(last);
  CHECK(last->header.seq == 5);  // 5 Hz: at the first tick, then every 200 ms
  CHECK(last->points.size() > 0);
  CHECK(last->points.size() <= 2000);  // 100 x 20 rays, the returns only
  REQUIRE(last->channels.size() == 1);
  CHECK(std::string(last->channels[0].name.view()) == "intensity");
  CHECK(last->channels[0].values.size() == last->points.size());
  for (auto& p : last->points) {
    double r = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
    CHECK(r >= 1.0 - 1e-3);
    CHECK(r <= 50.0 + 1e-3);
    CHECK(std::abs(std::atan2(p.y, p.x)) <= 0.4 + 1e-3);
  }
}

TEST_CASE("lidar3d and camera: unknown presets and clouds too large are one-line errors", "[plugins][lidar]") {
  CHECK_THROWS_WITH(PluginFixture("lidar3d", lidarOn({Fields{{"robot", "ego"}, {"velodyne_points", "true"}}},
                                                     {{"preset", "hdl64"}})),
                    Catch::Contains("params.preset: 'hdl64' is not one of: vlp16, catvehicle_block, custom"));
  CHECK_THROWS_WITH(PluginFixture("lidar3d", lidarOn({Fields{{"robot", "ego"}, {"velodyne_points", "true"}}},
                                                     {{"horizontal_samples", "8000"}, {"vertical_samples", "64"}})),
                    Catch::Contains("horizontal_samples: 8000 x 64 points do not fit a message"));
  FixtureOptions cam = lidarOn({Fields{{"robot", "ego"}}}, {{"preset", "fisheye"}});
  cam.robot = "ego";
  CHECK_THROWS_WITH(PluginFixture("camera", cam), Catch::Contains("params.preset: 'fisheye' is not one of"));
}
