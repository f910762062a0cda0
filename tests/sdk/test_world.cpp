// catsim::world: /world/description's values through the message and its ROS 1 bytes,
// the text older bags carry, and the one CAT Vehicle.
#include <catsim/error.hpp>
#include <catsim/msg/wire.hpp>
#include <catsim/road/road.hpp>
#include <catsim/world/world.hpp>

#include <catch2/catch.hpp>

#include <cmath>

namespace cw = catsim::world;

namespace {
cw::Description sample() {
  cw::Description d;
  d.world = "test";
  d.file = "/some/where/test.yaml";
  d.ground_size = 300;
  d.ground_friction = 0.9;
  d.roads.push_back({"ring", catsim::msg::catsim_msgs::Road::kRing, 260, 260 / (2 * M_PI), 6, 2});
  cw::Object box;
  box.name = "house";
  box.shape = "box";
  box.size = {10, 8, 6};
  box.pose = cw::Pose::fromRpy({20, 16, 3}, 0, 0, 0.3);
  box.color = {0.5f, 0.25f, 1};
  cw::Object mesh;
  mesh.name = "barrier";
  mesh.shape = "mesh";
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0.5}};
  mesh.triangles = {{0, 1, 2}, {2, 1, 0}};
  cw::Object patch;
  patch.name = "asphalt";
  patch.shape = "patch";
  patch.collides = false;
  d.objects = {box, mesh, patch};
  cw::Model small = cw::catVehicle();
  small.name = "small";
  small.body_min.x = -1.5;
  small.mounts.resize(1);
  d.models = {cw::catVehicle(), small};
  d.vehicles = {{"a", 0}, {"b", 1}, {"c", 0}};
  return d;
}
}  // namespace

TEST_CASE("world: a description reads back as written, through the message and its ROS 1 bytes", "[sdk][world]") {
  const cw::Description d = sample();
  cw::Image img = cw::encode(d, 1500000000);
  CHECK(img.message().header.stamp.sec == 1);
  CHECK(img.message().header.frame_id.view() == "world");
  CHECK(img.message().vehicles.size() == 3);
  CHECK(cw::read(img.message()) == d);

  // the ROS bytes decode (as a bag or the bridge gives them) to the same world
  const auto& type = catsim::msg::Traits<catsim::msg::catsim_msgs::WorldDescription>::info();
  std::string wire = cw::serialize(d, 1500000000);
  auto size = catsim::msg::decodedSize(type, wire.data(), wire.size());
  REQUIRE(size);
  CHECK(*size == img.size());
  std::vector<std::max_align_t> buf(*size / sizeof(std::max_align_t) + 1);
  REQUIRE(catsim::msg::deserialize(type, wire.data(), wire.size(), buf.data(), *size));
  CHECK(cw::read(*reinterpret_cast<const catsim::msg::catsim_msgs::WorldDescription*>(buf.data())) == d);

  // what readers ask of it
  REQUIRE(d.ring());
  CHECK(d.ring()->lanes == 2);
  CHECK(d.vehicle("c") == 2);
  CHECK(d.vehicle("z") == -1);
  CHECK(d.modelOf(1).name == "small");
}

TEST_CASE("scene: one car's layout of a description is the whole layout's entry for it, and refuses a bad model",
          "[sdk][world]") {
  cw::Description d = sample();
  cw::Image img = cw::encode(d, 0);
  const auto whole = catsim::road::readLayout(img.message());
  for (std::string robot : {"a", "b", "c"}) {
    const auto one = catsim::road::readLayout(img.message(), robot);
    CHECK(one.ring_radius == whole.ring_radius);
    CHECK(one.ring_width == whole.ring_width);
    REQUIRE(one.vehicles.size() == 1);
    const auto& w = whole.vehicles[static_cast<size_t>(whole.vehicle(robot))];
    CHECK(one.vehicles[0].robot == robot);
    CHECK(one.vehicles[0].model == w.model);
    CHECK(one.vehicles[0].wheelbase == w.wheelbase);
    CHECK(one.vehicles[0].body_min == w.body_min);
    CHECK(one.vehicles[0].body_max == w.body_max);
    CHECK(one.vehicles[0].wheel_radius == w.wheel_radius);
    CHECK(one.vehicle(robot) == 0);
  }
  CHECK(catsim::road::readLayout(img.message(), "z").vehicles.empty());
  d.roads.clear();
  CHECK_FALSE(catsim::road::readLayout(cw::encode(d, 0).message(), "a").hasRing());
  // a vehicle naming a model the message lacks: the same line the whole read gives
  cw::Image bad = cw::encode(sample(), 0);
  const_cast<catsim::msg::catsim_msgs::WorldDescription&>(bad.message()).vehicles[1].model = 7;
  CHECK_THROWS_WITH(catsim::road::readLayout(bad.message(), "b"), "/world/description: vehicle 'b' names model 7 of 2");
  CHECK_THROWS_WITH(catsim::road::readLayout(bad.message()), "/world/description: vehicle 'b' names model 7 of 2");
}

TEST_CASE("world: the CAT Vehicle is one model, with the frames its sensors are mounted on", "[sdk][world]") {
  const cw::Model& m = cw::catVehicle();
  CHECK(m.front() + m.rear() == 4.43);
  CHECK(m.body_max.y - m.body_min.y == Approx(1.84));
  CHECK(m.wheel_radius == 0.367);
  REQUIRE(m.mount("front_laser_link"));
  CHECK(m.mount("front_laser_link")->pose.p == cw::Vec3{2.466, 0, 0.927});
  CHECK(m.mount("velodyne")->pose.p == cw::Vec3{-0.75, 0, 2.185});
  const auto& left = m.mount("camera_left_link")->pose;
  CHECK(2 * std::atan2(left.qz, left.qw) == Approx(M_PI / 2));
  for (const char* w :
       {"front_left_wheel_link", "front_right_wheel_link", "back_left_wheel_link", "back_right_wheel_link"})
    CHECK(m.mount(w)->pose.p.z == m.wheel_radius);
  CHECK(m.mount("nowhere") == nullptr);
}

TEST_CASE("world: the YAML text of older bags reads as the same world", "[sdk][world]") {
  // as physics_bullet wrote /world/description before catsim_msgs/WorldDescription
  const char* text =
      "world: ring\nfile: \"/data/worlds/ring.yaml\"\nground: {size: 3000, friction: 1}\n"
      "ring: {circumference: 260, radius: 41.38028520, width: 6, centre_line: true}\n"
      "objects:\n"
      "  - {name: house_2, shape: box, size: [10, 8, 6], at: [48, -17, 3], rpy: [0, 0, 0.3], collides: true}\n"
      "  - {name: barrier_1, shape: mesh, size: [0, 0, 0], at: [110, 6, 0], rpy: [0, 0, 1.5708], collides: true, "
      "vertices: [[-1.5, -0.3, 0], [1.5, -0.3, 0], [0, 0.3, 0.81]], triangles: [[0, 1, 2], [0, 1, 9]]}\n"
      "  - {name: road, shape: patch, size: [240, 8, 0], at: [60, 0, 0], rpy: [0, 0, 0], collides: false, "
      "color: [0.2, 0.2, 0.2]}\n"
      "vehicles:\n"
      "  - {robot: car0, model: catvehicle, length: 4.43, width: 1.84, height: 1.58, wheelbase: 2.6, "
      "wheel_radius: 0.367, body_min: [-2.215, -0.92, 0.4], body_max: [2.215, 0.92, 1.5]}\n"
      "  - {robot: car1, model: catvehicle, length: 4.43, width: 1.84, height: 1.58, wheelbase: 2.6, "
      "wheel_radius: 0.367, body_min: [-2.215, -0.92, 0.4], body_max: [2.215, 0.92, 1.5]}\n";
  cw::Description d = cw::fromText(text);
  CHECK(d.world == "ring");
  CHECK(d.file == "/data/worlds/ring.yaml");
  CHECK(d.ground_size == 3000);
  REQUIRE(d.ring());
  CHECK(d.ring()->length == 260);
  CHECK(d.ring()->radius == Approx(260 / (2 * M_PI)));
  REQUIRE(d.objects.size() == 3);
  CHECK(d.objects[0].pose == cw::Pose::fromRpy({48, -17, 3}, 0, 0, 0.3));
  CHECK(d.objects[0].size == cw::Vec3{10, 8, 6});
  CHECK(d.objects[1].vertices.size() == 3);
  CHECK(d.objects[1].triangles.size() == 1);  // a triangle past the vertices is left out
  CHECK_FALSE(d.objects[2].collides);
  CHECK(d.objects[2].color[0] == 0.2f);
  CHECK(d.objects[0].color[0] < 0);
  // both cars are the CAT Vehicle: one model, with its mounts
  REQUIRE(d.models.size() == 1);
  CHECK(d.models[0] == cw::catVehicle());
  CHECK(d.vehicles == std::vector<cw::Vehicle>{{"car0", 0}, {"car1", 0}});
  CHECK(cw::fromText("world: empty\nground: {size: 10}\n").vehicles.empty());
}

TEST_CASE("world: what does not fit the message or the text is one clear line", "[sdk][world]") {
  cw::Description d = sample();
  d.vehicles[1].robot = std::string(70, 'r');
  CHECK_THROWS_WITH(cw::encode(d), Catch::Contains("robot '" + std::string(70, 'r') + "' is longer than 63 bytes"));
  d = sample();
  d.vehicles[2].model = 7;
  CHECK_THROWS_WITH(cw::encode(d), Catch::Contains("vehicle 'c' names model 7 of 2"));
  CHECK_THROWS_WITH(cw::fromText("world: [1, 2"), Catch::Contains("/world/description: the text is not readable YAML"));
  CHECK_THROWS_WITH(cw::fromText("- a\n- b\n"), Catch::Contains("not a map of the world"));
}
