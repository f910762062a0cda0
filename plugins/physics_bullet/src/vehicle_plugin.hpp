// The physics plugins' one glue (physics_bullet, physics_kinematic): a Sim of either model
// stepped at the host tick, every scenario vehicle driven from its cmd_vel, and what the CAT
// Vehicle publishes: vel, odom, steering, path, collisions, /world/state, /world/description.
// Included by each plugin's one source (its CATSIM_PLUGIN); the build defines
// CATSIM_SOURCE_DATA_DIR and CATSIM_WORLDS_FROM_PLUGIN for the world files.
#pragma once

#include "sim.hpp"

#include <catsim/msg/gazebo_msgs.hpp>
#include <catsim/msg/geometry_msgs.hpp>
#include <catsim/msg/nav_msgs.hpp>
#include <catsim/msg/std_msgs.hpp>
#include <catsim/msg/tf2_msgs.hpp>
#include <catsim/msg/visualization_msgs.hpp>
#include <catsim/plugin.hpp>
#include <catsim/strings.hpp>
#include <catsim/world/world.hpp>

#include <dlfcn.h>

#include <cmath>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <sstream>

namespace catsim::physics {

namespace fs = std::filesystem;

/// a world file found: where it is, and how /world/description names it
struct WorldFile {
  std::string path;   ///< to read
  std::string shown;  ///< catsim's own worlds relative to the install prefix (share/catsim/data/worlds/ring.yaml)
                      ///< or the source tree (data/worlds/ring.yaml): no machine's folders in a bag
};

/// a world name -> its file: $CATSIM_DATA_PATH/worlds, the install's share/catsim/data/worlds, the source
/// tree; a path (a '/' or .yaml in it) is itself
inline WorldFile findWorld(const std::string& world) {
  if (world.find('/') != std::string::npos || world.ends_with(".yaml")) return {world, world};
  struct Dir {
    fs::path dir, root;  // root: what `shown` is relative to (empty: shown whole)
  };
  std::vector<Dir> dirs;
  if (const char* env = std::getenv("CATSIM_DATA_PATH")) {
    std::stringstream ss(env);
    std::string part;
    while (std::getline(ss, part, ':'))
      if (!part.empty()) dirs.push_back({fs::path(part) / "worlds", {}});
  }
  Dl_info info{};
  if (::dladdr(reinterpret_cast<void*>(&findWorld), &info) && info.dli_fname) {  // lib/catsim/plugins/physics_bullet/
    fs::path here = fs::path(info.dli_fname).parent_path();
    dirs.push_back({here / CATSIM_WORLDS_FROM_PLUGIN, here / CATSIM_PREFIX_FROM_PLUGIN});
  }
  dirs.push_back({fs::path(CATSIM_SOURCE_DATA_DIR) / "worlds", fs::path(CATSIM_SOURCE_DATA_DIR).parent_path()});
  std::vector<std::string> searched;
  for (auto& d : dirs) {
    fs::path f = d.dir / (world + ".yaml");
    if (!fs::exists(f)) {
      searched.push_back(d.dir.lexically_normal().string());
      continue;
    }
    std::string path = fs::weakly_canonical(f).string();
    if (d.root.empty()) return {path, path};
    fs::path rel = fs::path(path).lexically_relative(fs::weakly_canonical(d.root));
    return {path, rel.empty() || *rel.begin() == ".." ? path : rel.string()};
  }
  throw Error("unknown world '" + world + "' (searched " + catsim::join(searched) + ")");
}

inline std::string num(double v) {
  std::ostringstream o;
  o.precision(10);
  o << v;
  return o.str();
}

constexpr size_t kPathPoses = 400;

/// the due times of a rate in Hz: the k-th is llround(k * 1e9 / rate), so they never drift
struct DueTimes {
  double rate = 0;
  /// 1e9 / rate where rate is a whole number of Hz that divides a second in whole ns (20 Hz:
  /// 5e7), else 0. Then the k-th due time is k * period_ns exactly (an exact quotient, while
  /// k * 1e9 is exact: k < 2^53 / 1e9), and the next one after now is one division away, not a
  /// loop of roundings (two a car and tick at 20 Hz on 0.1 s ticks)
  int64_t period_ns = 0;
  int64_t k = 0, due = 0;  // the last k and its due time
  static constexpr int64_t kExactK = 9007199;

  void setRate(double hz) {
    rate = hz;
    period_ns = hz >= 1 && hz <= 1e9 && hz == std::floor(hz) && 1000000000 % static_cast<int64_t>(hz) == 0
                    ? 1000000000 / static_cast<int64_t>(hz)
                    : 0;
  }
  /// the first due time after `now`
  void pass(int64_t now) {
    const int64_t next = period_ns > 0 ? std::max(k + 1, now / period_ns + 1) : kExactK;
    if (next < kExactK) {
      k = next;
      due = next * period_ns;
      return;
    }
    while (due <= now) due = static_cast<int64_t>(std::llround(static_cast<double>(++k) * 1e9 / rate));
  }
};

/// a pose of a car's path as the trail keeps it (64 bytes; the message's PoseStamped, with its
/// frame name, is three times that and is made only when the path is published)
struct TrailPose {
  int64_t stamp_ns;
  double x, y, z, qx, qy, qz, qw;
};

/// the newest kPathPoses poses of a car's path, oldest first, in a ring (no allocation a pose)
struct PathTrail {
  std::vector<TrailPose> ring;
  size_t head = 0;  // the oldest, once the ring is full
  /// where the newest pose is, kept beside the ring: the check a car makes every tick reads it
  /// with the car's other fields (the ring's newest pose, 25 kB from the next car's, misses the
  /// cache at a thousand cars: 50 ns a car a tick)
  double last_x = 0, last_y = 0;
  [[nodiscard]] bool empty() const { return ring.empty(); }
  [[nodiscard]] size_t size() const { return ring.size(); }
  [[nodiscard]] const TrailPose& operator[](size_t i) const { return ring[(head + i) % ring.size()]; }
  [[nodiscard]] const TrailPose& back() const { return (*this)[ring.size() - 1]; }
  void push(const TrailPose& p) {
    last_x = p.x;
    last_y = p.y;
    if (ring.size() < kPathPoses) {
      // grown as poses come, up to the whole ring: reserved at once, a thousand cars' 25 kB
      // rings were zeroed at their first pose, a huge page at a time (mimalloc's memory is
      // transparent huge pages), which cost the first tick 7 to 50 ms
      if (ring.size() == ring.capacity()) ring.reserve(std::min(kPathPoses, std::max<size_t>(16, 2 * ring.size())));
      ring.push_back(p);
      return;
    }
    ring[head] = p;
    head = (head + 1) % kPathPoses;
  }
};

struct Vehicle {
  std::string robot;
  std::string odom_frame, base_frame;  // <robot>/odom, <robot>/base_link (made once, not per tick)
  int car = -1;
  bool topics = false;
  DueTimes publish;  // of vel, odom and steering, at updateRate
  double speed = 0, steer = 0;
  int64_t last_cmd_ns = -1;  // -1: the standing command holds
  catsim::sdk::Subscriber<msg::geometry_msgs::Twist> cmd;
  catsim::sdk::Publisher<msg::geometry_msgs::Twist> vel;
  catsim::sdk::Publisher<msg::nav_msgs::Odometry> odom;
  catsim::sdk::Publisher<msg::geometry_msgs::Wrench> steering;
  catsim::sdk::Publisher<msg::nav_msgs::Path> path;
  catsim::sdk::Publisher<msg::std_msgs::String> collisions;
  PathTrail trail;
  uint32_t seq = 0;
  bool published = false;  // its vel and odom went out this tick
};

/// the two physics plugins' one glue: the scenario's vehicles on a Sim of either model, driven
/// from their cmd_vel, publishing what the CAT Vehicle does (the same topics, types and frames)
class VehiclePhysics {
 public:
  using MakeSim = std::unique_ptr<Sim> (*)(const WorldDesc&, CarSpec, DriveSpec);
  /// `max_step`: the longest tick the model takes (s; 0: any)
  VehiclePhysics(MakeSim make, double max_step) : make_(make), max_step_(max_step) {}

  void configure(catsim::sdk::Context& ctx) {
    ctx_ = &ctx;
    const auto& p = ctx.params();
    if (max_step_ > 0) {
      const double step = static_cast<double>(ctx.stepNs()) * 1e-9;
      if (step > max_step_ + 1e-12 || step < 1e-6)
        throw Error("step: " + num(step) + " s; this model takes steps from 1e-06 to " + num(max_step_) + " s");
    }
    WorldFile wf = findWorld(p.get<std::string>("world"));
    world_ = loadWorld(wf.path);
    world_.file = wf.shown;
    double circ = p.get<double>("circumference");
    if (circ > 0) {
      if (circ < kMinRing)
        throw Error("circumference: " + num(circ) +
                    " m is too short for a ring road (at least 20 m, or 0 for the world's)");
      if (world_.ring_circumference <= 0)
        throw Error("circumference is set but world '" + world_.name + "' has no ring");
      world_.ring_circumference = circ;
    }
    DriveSpec drive;
    drive.max_accel = p.get<double>("max_accel");
    drive.max_decel = p.get<double>("max_decel");
    drive.tau = p.get<double>("tau");
    drive.max_power = p.get<double>("max_power");
    drive.steer_rate = p.get<double>("steer_rate");
    timeout_ns_ = static_cast<int64_t>(std::llround(p.get<double>("cmd_timeout") * 1e9));
    if (p.get<std::string>("compat") == "catvehicle") {
      // the original: wheel speed = 2.6101 * v (1/r would be 2.723): settles 4 % low; the
      // only limit is a 10 kN m wheel effort cap (traction-limited); the last command holds
      drive.speed_gain = 2.6101 * 0.367;
      drive.max_accel = drive.max_decel = 9.0;
      drive.tau = 0.05;
      drive.max_power = 1.0e7;
      drive.steer_rate = 0;
      timeout_ns_ = 0;
    }
    state_due_.setRate(p.get<double>("state_rate"));
    sim_ = make_(world_, CarSpec{}, drive);

    for (const auto& v : ctx.vehicles()) {
      if (ctx.stopping()) return;  // thousands of cars take a while: a stop is honoured at once
      Vehicle veh;
      veh.robot = v.robot();
      veh.odom_frame = veh.robot + "/odom";
      veh.base_frame = veh.robot + "/base_link";
      Pose pose{v.get<double>("X"),    v.get<double>("Y"),     v.get<double>("Z"),
                v.get<double>("roll"), v.get<double>("pitch"), v.get<double>("yaw")};
      veh.car = sim_->addCar(veh.robot, pose, v.get<double>("speed"));
      veh.publish.setRate(v.get<double>("updateRate"));
      veh.speed = v.get<double>("cmd_speed");
      veh.steer = v.get<double>("cmd_steer");
      sim_->command(veh.car, veh.speed, veh.steer);
      veh.topics = v.topics() && p.get<bool>("vehicle_topics");
      if (veh.topics) {
        std::string ns = "/" + veh.robot;
        veh.cmd = ctx.subscribe<msg::geometry_msgs::Twist>(ns + "/cmd_vel");
        veh.vel = ctx.advertise<msg::geometry_msgs::Twist>(ns + "/vel");
        veh.odom = ctx.advertise<msg::nav_msgs::Odometry>(ns + "/odom");
        veh.steering = ctx.advertise<msg::geometry_msgs::Wrench>(ns + "/steering");
        veh.path = ctx.advertise<msg::nav_msgs::Path>(ns + "/path");
        veh.collisions = ctx.advertise<msg::std_msgs::String>(ns + "/collisions");
      }
      vehicles_.push_back(std::move(veh));
    }
    // nothing may start inside a wall or another car
    for (auto& veh : vehicles_) {
      if (ctx.stopping()) return;
      std::string hit = sim_->overlap(veh.car);
      if (!hit.empty()) {
        auto s = sim_->state(veh.car);
        throw Error("vehicle '" + veh.robot + "' spawned at (" + num(s.position[0]) + ", " + num(s.position[1]) +
                    ") overlaps '" + hit + "'; move it (X, Y, yaw)");
      }
    }
    state_ = ctx.advertise<msg::gazebo_msgs::ModelStates>("/world/state");
    description_ = ctx.advertise<msg::catsim_msgs::WorldDescription>("/world/description");
    tf_ = ctx.advertise<msg::tf2_msgs::TFMessage>("/tf");
    tf_static_ = ctx.advertise<msg::tf2_msgs::TFMessage>("/tf_static");
    markers_ = ctx.advertise<msg::visualization_msgs::MarkerArray>("/world/markers");
    publishDescription();
    publishStaticTransforms();
  }

  void step(const catsim::sdk::StepInfo& info) {
    const int64_t now = info.sim_time_ns;
    const double dt = static_cast<double>(info.dt_ns) * 1e-9;
    // a model that moves each car on its own moves it with its command (the car's lines at
    // hand, on the car's thread); the contacts between cars, or the whole step of one that
    // does not, on this one
    const bool apart = sim_->movesCarsApart();
    if (apart) sim_->beginStep(dt);
    // each car's own channels and state on the host's threads (a car's block stays on one
    // thread tick after tick, as its controllers' instances do)
    ctx_->parallelFor(vehicles_.size(), [&](size_t b, size_t e) {
      for (size_t i = b; i < e; ++i) {
        Vehicle& v = vehicles_[i];
        if (v.topics) {
          if (auto m = v.cmd.takeLatest()) {
            v.speed = m->linear.x;
            v.steer = m->angular.z;
            v.last_cmd_ns = m.info().hasSimTime() ? m.info().sim_time_ns : now;
          }
          // a stale command brakes the car to a stop (the CAT Vehicle kept its last wheel speed)
          if (timeout_ns_ > 0 && v.last_cmd_ns >= 0 && now - v.last_cmd_ns > timeout_ns_) v.speed = 0;
        }
        sim_->command(v.car, v.speed, v.steer);
        if (apart) sim_->moveCar(v.car);
      }
    });
    if (apart)
      sim_->endStep();
    else
      sim_->step(dt);
    // every car's state once a tick (the path, the vehicle topics and /world/state read it),
    // taken in the loop over the cars that publish theirs
    states_.resize(vehicles_.size());

    for (auto& c : sim_->newContacts()) {
      Vehicle& v = vehicles_[static_cast<size_t>(c.car)];
      std::string line = "t=" + num(info.simTime()) + " " + v.robot + " hit " + c.other + " impulse=" + num(c.impulse);
      if (v.topics) {
        auto l = v.collisions.loan(line.size());
        l.assign(l->data, line);
        v.collisions.publish(std::move(l));
      }
    }
    ctx_->parallelFor(vehicles_.size(), [&](size_t b, size_t e) {
      for (size_t i = b; i < e; ++i) {
        Vehicle& v = vehicles_[i];
        states_[i] = sim_->state(v.car);
        v.published = false;
        if (!v.topics) continue;
        extendPath(v, now);
        if (now < v.publish.due) continue;
        v.publish.pass(now);
        publishVehicle(v, now);
        v.published = true;
      }
    });
    tf_now_.clear();
    for (auto& v : vehicles_)
      if (v.published) tf_now_.push_back(&v);
    // the odometry's transforms, one message for the cars that published this tick (built only
    // for someone who reads it)
    if (!tf_now_.empty() && tf_.hasSubscribers()) publishTransforms(now);
    if (state_due_.rate <= 0 || now >= state_due_.due) {
      if (state_due_.rate > 0) state_due_.pass(now);
      if (state_.hasSubscribers()) publishState();  // built only for someone who reads it
    }
  }

 private:
  void publishVehicle(Vehicle& v, int64_t now) {
    const auto& s = states_[static_cast<size_t>(v.car)];
    msg::geometry_msgs::Twist vel;
    vel.linear = {s.body_linear[0], s.body_linear[1], s.body_linear[2]};
    vel.angular = {s.body_angular[0], s.body_angular[1], s.body_angular[2]};
    v.vel.publish(vel);

    auto o = v.odom.loan();
    o->header.seq = v.seq++;
    o->header.stamp = msg::Time::fromNs(now);
    o->header.frame_id.assign(v.odom_frame);
    o->child_frame_id.assign(v.base_frame);
    o->pose.pose.position = {s.position[0], s.position[1], s.position[2]};
    o->pose.pose.orientation = {s.orientation[0], s.orientation[1], s.orientation[2], s.orientation[3]};
    o->twist.twist = vel;
    v.odom.publish(std::move(o));

    if (v.steering.hasSubscribers()) {  // made only for someone who reads it, as /tf and /world/state
      msg::geometry_msgs::Wrench w;
      w.torque.z = sim_->steerAngle(v.car);
      v.steering.publish(w);
    }
  }

  // the path: a pose whenever the car has moved a metre (checked every tick, so at any
  // speed the poses lie a metre apart), published at once
  void extendPath(Vehicle& v, int64_t now) {
    const auto& s = states_[static_cast<size_t>(v.car)];
    bool moved = v.trail.empty();
    if (!moved) {
      const double dx = s.position[0] - v.trail.last_x, dy = s.position[1] - v.trail.last_y;
      moved = dx * dx + dy * dy >= 1.0;
    }
    if (moved) {
      v.trail.push({now, s.position[0], s.position[1], s.position[2], s.orientation[0], s.orientation[1],
                    s.orientation[2], s.orientation[3]});
      // the path message (up to 400 poses, ~70 kB) is made only for someone who reads it: a
      // subscriber that comes later still gets the whole trail
      if (!v.path.hasSubscribers()) return;
      auto p = v.path.loan(v.trail.size() * sizeof(msg::geometry_msgs::PoseStamped) + 8);
      p->header.stamp = msg::Time::fromNs(now);
      p->header.frame_id.assign(v.odom_frame);
      auto* poses = p.alloc(p->poses, static_cast<uint32_t>(v.trail.size()));
      for (size_t i = 0; i < v.trail.size(); ++i) {
        const TrailPose& t = v.trail[i];
        poses[i].header.stamp = msg::Time::fromNs(t.stamp_ns);
        poses[i].header.frame_id.assign(v.odom_frame);
        poses[i].pose.position = {t.x, t.y, t.z};
        poses[i].pose.orientation = {t.qx, t.qy, t.qz, t.qw};
      }
      v.path.publish(std::move(p));
    }
  }

  // <robot>/odom -> <robot>/base_link of the cars in tf_now_, as their odometry says
  void publishTransforms(int64_t now) {
    const auto n = static_cast<uint32_t>(tf_now_.size());
    auto m = tf_.loan(n * sizeof(msg::geometry_msgs::TransformStamped) + 8);
    auto* ts = m.alloc(m->transforms, n);
    for (uint32_t i = 0; i < n; ++i) {
      const Vehicle& v = *tf_now_[i];
      const auto& st = states_[static_cast<size_t>(v.car)];
      ts[i].header.stamp = msg::Time::fromNs(now);
      ts[i].header.frame_id.assign(v.odom_frame);
      ts[i].child_frame_id.assign(v.base_frame);
      ts[i].transform.translation = {st.position[0], st.position[1], st.position[2]};
      ts[i].transform.rotation = {st.orientation[0], st.orientation[1], st.orientation[2], st.orientation[3]};
    }
    tf_.publish(std::move(m));
  }

  // latched, once: world -> <robot>/odom (the odometry is in world coordinates, as every
  // frame catsim publishes resolves to world) and <robot>/base_link -> each mount (wheels,
  // sensors) of the car's model
  void publishStaticTransforms() {
    // the sensors' mounts (the wheels' frames name no message: they are left out, so a
    // 2000-car /tf_static stays a 4 MiB chunk, not an 8 MiB one in the broker's pools)
    std::vector<catsim::world::Mount> mounts;
    for (auto& mt : sim_->carSpec().model.mounts)
      if (mt.name.find("wheel") == std::string::npos) mounts.push_back(mt);
    uint32_t n = 0;
    for (auto& v : vehicles_)
      if (v.topics) n += 1 + static_cast<uint32_t>(mounts.size());
    auto m = tf_static_.loan(n * sizeof(msg::geometry_msgs::TransformStamped) + 8);
    auto* ts = m.alloc(m->transforms, n);
    uint32_t i = 0;
    for (auto& v : vehicles_) {
      if (!v.topics) continue;
      ts[i].header.frame_id.assign("world");
      ts[i].child_frame_id.assign(v.odom_frame);
      ++i;
      for (auto& mt : mounts) {
        ts[i].header.frame_id.assign(v.base_frame);
        ts[i].child_frame_id.assign(v.robot + "/" + mt.name);
        ts[i].transform.translation = {mt.pose.p.x, mt.pose.p.y, mt.pose.p.z};
        ts[i].transform.rotation = {mt.pose.qx, mt.pose.qy, mt.pose.qz, mt.pose.qw};
        ++i;
      }
    }
    tf_static_.publish(std::move(m));
  }

  void publishState() {
    const uint32_t n = static_cast<uint32_t>(vehicles_.size());
    auto m = state_.loan(
        n * (sizeof(msg::String<64>) + sizeof(msg::geometry_msgs::Pose) + sizeof(msg::geometry_msgs::Twist)) + 32);
    auto* names = m.alloc(m->name, n);
    auto* poses = m.alloc(m->pose, n);
    auto* twists = m.alloc(m->twist, n);
    for (uint32_t i = 0; i < n; ++i) {
      const auto& s = states_[i];
      names[i].assign(vehicles_[i].robot);
      poses[i].position = {s.position[0], s.position[1], s.position[2]};
      poses[i].orientation = {s.orientation[0], s.orientation[1], s.orientation[2], s.orientation[3]};
      twists[i].linear = {s.linear[0], s.linear[1], s.linear[2]};
      twists[i].angular = {s.angular[0], s.angular[1], s.angular[2]};
    }
    state_.publish(std::move(m));
  }

  void publishDescription() {
    // what a viewer or a sensor in another process (or replaying a bag) rebuilds the world from
    namespace cw = catsim::world;
    cw::Description d;
    d.world = world_.name;
    d.file = world_.file;
    d.ground_size = world_.ground_size;
    d.ground_friction = world_.ground_friction;
    if (world_.ring_circumference > 0)
      d.roads.push_back({"ring", msg::catsim_msgs::Road::kRing, world_.ring_circumference,
                         world_.ring_circumference / (2 * M_PI), world_.ring_width, 1});
    for (auto& ob : world_.objects) {
      cw::Object o;
      o.name = ob.name;
      o.shape = ob.shape;
      o.size = {ob.size[0], ob.size[1], ob.size[2]};
      o.pose = cw::Pose::fromRpy({ob.pose.x, ob.pose.y, ob.pose.z}, ob.pose.roll, ob.pose.pitch, ob.pose.yaw);
      o.collides = ob.shape != "patch";
      if (ob.color[0] >= 0)
        o.color = {static_cast<float>(ob.color[0]), static_cast<float>(ob.color[1]), static_cast<float>(ob.color[2])};
      for (auto& v : ob.vertices) o.vertices.push_back({v[0], v[1], v[2]});
      for (auto& t : ob.triangles)
        o.triangles.push_back({static_cast<uint32_t>(t[0]), static_cast<uint32_t>(t[1]), static_cast<uint32_t>(t[2])});
      d.objects.push_back(std::move(o));
    }
    d.models.push_back(sim_->carSpec().model);
    d.vehicles.reserve(vehicles_.size());
    for (auto& v : vehicles_) d.vehicles.push_back({v.robot, 0});
    cw::publish(description_, d);
    publishMarkers(d);
  }

  // latched, once: the static world as RViz and Foxglove draw it (frame world): the ground,
  // the ring road, every object (boxes and patches as cubes, cylinders, meshes as triangles)
  void publishMarkers(const catsim::world::Description& d) {
    namespace vm = msg::visualization_msgs;
    constexpr int kRingSegments = 128;
    constexpr size_t kMarkersMaxSize = 262144;  // the manifests' max_size of /world/markers
    struct Item {
      int32_t type;
      catsim::world::Pose pose;
      catsim::world::Vec3 scale;
      std::array<float, 4> color;
      std::vector<catsim::world::Vec3> points;
      std::string text;
    };
    std::vector<Item> items;
    items.push_back({vm::Marker::kCube,
                     {{0, 0, -0.005}},
                     {d.ground_size, d.ground_size, 0.01},
                     {0.35f, 0.37f, 0.35f, 1},
                     {},
                     "ground"});
    for (auto& road : d.roads) {
      // the ring's surface: an annulus of triangles on the ground
      Item ring{vm::Marker::kTriangleList, {}, {1, 1, 1}, {0.2f, 0.2f, 0.22f, 1}, {}, road.name};
      const double r0 = road.radius - road.width / 2, r1 = road.radius + road.width / 2, z = 0.005;
      for (int k = 0; k < kRingSegments; ++k) {
        double a = 2 * M_PI * k / kRingSegments, b = 2 * M_PI * (k + 1) / kRingSegments;
        catsim::world::Vec3 p0{r0 * std::cos(a), r0 * std::sin(a), z}, p1{r1 * std::cos(a), r1 * std::sin(a), z},
            q0{r0 * std::cos(b), r0 * std::sin(b), z}, q1{r1 * std::cos(b), r1 * std::sin(b), z};
        ring.points.insert(ring.points.end(), {p0, p1, q1, p0, q1, q0});
      }
      items.push_back(std::move(ring));
    }
    for (auto& o : d.objects) {
      std::array<float, 4> c{o.color[0] >= 0 ? o.color[0] : 0.7f, o.color[0] >= 0 ? o.color[1] : 0.7f,
                             o.color[0] >= 0 ? o.color[2] : 0.7f, 1};
      if (o.shape == "box") {
        items.push_back({vm::Marker::kCube, o.pose, o.size, c, {}, o.name});
      } else if (o.shape == "patch") {
        items.push_back({vm::Marker::kCube, o.pose, {o.size.x, o.size.y, 0.01}, c, {}, o.name});
      } else if (o.shape == "cylinder") {
        items.push_back({vm::Marker::kCylinder, o.pose, {2 * o.size.x, 2 * o.size.x, o.size.z}, c, {}, o.name});
      } else if (o.shape == "mesh") {
        Item mesh{vm::Marker::kTriangleList, o.pose, {1, 1, 1}, c, {}, o.name};
        for (auto& t : o.triangles)
          for (uint32_t k : t)
            if (k < o.vertices.size()) mesh.points.push_back(o.vertices[k]);
        items.push_back(std::move(mesh));
      }
    }
    auto size = [&] {
      size_t bytes = 8 + items.size() * sizeof(vm::Marker);
      for (auto& it : items) bytes += it.points.size() * sizeof(msg::geometry_msgs::Point) + 8;
      return bytes;
    };
    size_t bytes = size();
    if (bytes > kMarkersMaxSize) {
      // a world of large meshes: they are left out of the markers (the world's description
      // still carries them)
      for (auto& it : items)
        if (it.type == vm::Marker::kTriangleList && it.text != "ring") it.points.clear();
      bytes = size();
    }
    auto m = markers_.loan(bytes - sizeof(vm::MarkerArray));
    auto* ms = m.alloc(m->markers, static_cast<uint32_t>(items.size()));
    for (size_t i = 0; i < items.size(); ++i) {
      auto& it = items[i];
      vm::Marker& k = ms[i];
      k.header.frame_id.assign("world");
      k.ns.assign("world");
      k.id = static_cast<int32_t>(i);
      k.type = it.type;
      k.action = vm::Marker::kAdd;
      k.pose.position = {it.pose.p.x, it.pose.p.y, it.pose.p.z};
      k.pose.orientation = {it.pose.qx, it.pose.qy, it.pose.qz, it.pose.qw};
      k.scale = {it.scale.x, it.scale.y, it.scale.z};
      k.color = {it.color[0], it.color[1], it.color[2], it.color[3]};
      k.text.assign(it.text.substr(0, 63));
      auto* pts = m.alloc(k.points, static_cast<uint32_t>(it.points.size()));
      for (size_t j = 0; j < it.points.size(); ++j) pts[j] = {it.points[j].x, it.points[j].y, it.points[j].z};
    }
    markers_.publish(std::move(m));
  }

  MakeSim make_;
  double max_step_;
  catsim::sdk::Context* ctx_{nullptr};  // the instance's (it lives as long as the instance)
  WorldDesc world_;
  std::unique_ptr<Sim> sim_;
  std::vector<Vehicle> vehicles_;
  std::vector<CarState> states_;  // this tick's, by car
  int64_t timeout_ns_{0};
  DueTimes state_due_;  // of /world/state (rate 0: every tick)
  catsim::sdk::Publisher<msg::gazebo_msgs::ModelStates> state_;
  catsim::sdk::Publisher<msg::catsim_msgs::WorldDescription> description_;
  catsim::sdk::Publisher<msg::tf2_msgs::TFMessage> tf_, tf_static_;
  catsim::sdk::Publisher<msg::visualization_msgs::MarkerArray> markers_;
  std::vector<const Vehicle*> tf_now_;  // the cars whose odometry went out this tick
};

}  // namespace catsim::physics
