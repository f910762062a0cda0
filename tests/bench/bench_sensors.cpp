// Sensors, one run, ratios against baselines measured in the same run:
//  - rays per second of the shared scene through the laser plugin's own code path
//    (scene sync, rays, cast, LaserScan built and published), 1 and 2 threads, vs a bare
//    per-ray btCollisionWorld::rayTest loop over the same ring scene;
//  - a VLP-16 on one car in the neighbourhood at 1 ms, and an 800 x 800 camera at 30 Hz;
//  - the ring of 22 cars, every car with the front laser and distance estimator, vs the
//    same ring without sensors.
//   build/bin/bench_sensors [--quick]
#include "host/host.hpp"

#include <btBulletCollisionCommon.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

using namespace catsim;
using Clock = std::chrono::steady_clock;

namespace {

constexpr int kCars = 22;
constexpr double kRing = 260, kRadius = kRing / (2 * M_PI);

/// a ring of cars: driving the circle (speed > 0) or parked, with laser_sensor as asked (the
/// front laser and distance estimator), or with `lasers_only` a bare laser on every car
std::string ringScenario(bool lasers, double speed, double laser_hz, const std::string& world_extra = "",
                         bool lasers_only = false) {
  std::string s = "step: 0.001\nvehicles:\n";
  double steer = std::atan(2.60 / kRadius);
  for (int i = 0; i < kCars; ++i) {
    double th = 2 * M_PI * i / kCars, yaw = std::remainder(th + M_PI / 2, 2 * M_PI);
    s += "  - {robot: car" + std::to_string(i) + ", X: " + std::to_string(kRadius * std::cos(th)) +
         ", Y: " + std::to_string(kRadius * std::sin(th)) + ", yaw: " + std::to_string(yaw) +
         ", speed: " + std::to_string(speed) + ", cmd_speed: " + std::to_string(speed) +
         ", cmd_steer: " + std::to_string(speed > 0 ? steer : 0) + ", laser_sensor: " + (lasers ? "true" : "false") +
         "}\n";
  }
  s += "plugins:\n  - {plugin: physics_bullet, params: {world: ring" + world_extra + "}}\n";
  if (lasers) s += "  - {plugin: laser, params: {updateRate: " + std::to_string(laser_hz) + "}}\n";
  if (lasers_only)
    for (int i = 0; i < kCars; ++i)
      s += "  - {plugin: laser, robot: car" + std::to_string(i) + ", params: {updateRate: " + std::to_string(laser_hz) +
           "}}\n";
  return s;
}

struct Trial {
  std::string text;  // the scenario
  double sim_s;      // sim time it runs (after start-up)
  int threads;       // 0: the machine's cores
};

/// seconds of wall time each trial takes, best of `reps`, the trials interleaved (a
/// neighbour's burst on this shared machine then hits every trial alike)
std::vector<double> wall(const std::vector<Trial>& trials, int reps) {
  std::string file = "/tmp/bench_sensors_" + std::to_string(::getpid()) + ".yaml";
  std::vector<double> best(trials.size(), 1e300);
  for (int r = 0; r < reps; ++r)
    for (size_t i = 0; i < trials.size(); ++i) {
      std::ofstream(file) << trials[i].text;
      core::Scenario sc = core::loadScenario(file, {});
      core::HostOptions opt;
      opt.quiet = true;
      opt.threads = trials[i].threads;
      core::Host h(std::move(sc), opt);
      h.setup();
      h.run(20);  // scene built, first frames rendered
      auto t0 = Clock::now();
      h.run(static_cast<uint64_t>(std::llround(trials[i].sim_s * 1000)));
      best[i] = std::min(best[i], std::chrono::duration<double>(Clock::now() - t0).count());
      h.shutdown();
    }
  std::remove(file.c_str());
  return best;
}

/// the same ring in a bare btCollisionWorld: the rays of every car's laser, one rayTest each
double bareBulletRays(double seconds) {
  btDefaultCollisionConfiguration cfg;
  btCollisionDispatcher dispatcher(&cfg);
  btDbvtBroadphase broadphase;
  btCollisionWorld world(&dispatcher, &broadphase, &cfg);
  btStaticPlaneShape ground(btVector3(0, 0, 1), 0);
  btCollisionObject g;
  g.setCollisionShape(&ground);
  world.addCollisionObject(&g);
  btBoxShape body(btVector3(4.43 / 2, 1.84 / 2, 1.10 / 2));
  std::vector<std::unique_ptr<btCollisionObject>> cars;
  std::vector<btTransform> poses;
  for (int i = 0; i < kCars; ++i) {
    double th = 2 * M_PI * i / kCars;
    btTransform t;
    t.setIdentity();
    t.setOrigin(btVector3(kRadius * std::cos(th), kRadius * std::sin(th), 0.95));
    t.setRotation(btQuaternion(btVector3(0, 0, 1), th + M_PI / 2));
    auto o = std::make_unique<btCollisionObject>();
    o->setCollisionShape(&body);
    o->setWorldTransform(t);
    world.addCollisionObject(o.get());
    cars.push_back(std::move(o));
    poses.push_back(t);
  }
  world.updateAabbs();
  uint64_t rays = 0;
  int hits = 0;
  auto t0 = Clock::now();
  while (std::chrono::duration<double>(Clock::now() - t0).count() < seconds)
    for (int c = 0; c < kCars; ++c) {
      btTransform base = poses[static_cast<size_t>(c)];
      btVector3 from = base * btVector3(2.466, 0, 0.927 - 0.95);
      for (int k = 0; k < 180; ++k) {
        double a = -1.57 + 3.14 * k / 179;
        btVector3 to = from + base.getBasis() * btVector3(std::cos(a), std::sin(a), 0) * 180;
        btCollisionWorld::ClosestRayResultCallback cb(from, to);
        world.rayTest(from, to, cb);
        hits += cb.hasHit() ? 1 : 0;
        ++rays;
      }
    }
  double s = std::chrono::duration<double>(Clock::now() - t0).count();
  for (auto& o : cars) world.removeCollisionObject(o.get());
  world.removeCollisionObject(&g);
  if (hits == 0) std::printf("  (bare Bullet saw nothing: the scene is wrong)\n");
  return static_cast<double>(rays) / s;
}

std::string neighbourhood(const std::string& fields) {
  return "step: 0.001\nvehicles:\n  - {robot: ego, cmd_speed: 4, " + fields +
         "}\n  - {robot: other, X: 30, Y: 2}\nplugins:\n  - {plugin: physics_bullet, params: {world: neighborhood}}\n";
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = argc > 1 && std::string(argv[1]) == "--quick";
  ::setenv("CATSIM_PLUGIN_PATH", CATSIM_PLUGIN_DIR, 1);
  double scale = quick ? 0.1 : 1.0;
  int reps = quick ? 1 : 3;
  std::printf("sensors, one run; ratios against baselines of this run\n");

  // rays: 22 parked cars, every laser scanning every tick (3960 rays a tick); the lasers
  // alone (their scans published, no estimator reading them)
  double sim = 2 * scale;
  const std::string bare_ring = ringScenario(false, 0, 0), lasers = ringScenario(false, 0, 1000, "", true);
  auto w = wall({{bare_ring, sim, 1}, {lasers, sim, 1}, {bare_ring, sim, 2}, {lasers, sim, 2}}, reps);
  double base1 = w[0], with1 = w[1], base2 = w[2], with2 = w[3];
  double rays = kCars * 180.0 * sim * 1000;
  double ours1 = rays / (with1 - base1), ours2 = rays / (with2 - base2);
  double bare = bareBulletRays(quick ? 0.2 : 2.0);
  std::printf("rays per second, 22 lasers on the ring (180 rays each, every tick), messages included:\n");
  std::printf("  shared scene, 1 thread:  %6.2f Mrays/s   %5.1fx the bare Bullet loop (target >= 15x)\n", ours1 / 1e6,
              ours1 / bare);
  std::printf("  shared scene, 2 threads: %6.2f Mrays/s   %5.2fx one thread (target >= 1.7x)\n", ours2 / 1e6,
              ours2 / ours1);
  std::printf("  bare btCollisionWorld::rayTest, 1 thread: %.2f Mrays/s\n", bare / 1e6);
  std::fflush(stdout);

  // a VLP-16 (288 000 points/s) and an 800 x 800 camera, one car in the neighbourhood, 1 ms
  double nsim = 5 * scale;
  w = wall({{neighbourhood("laser_sensor: false"), nsim, 0},
            {neighbourhood("velodyne_points: true"), nsim, 0},
            {neighbourhood("camera_left: true"), nsim, 0}},
           reps);
  double plain = nsim / w[0], vlp = nsim / w[1], cam = nsim / w[2];
  std::printf("one car in the neighbourhood at 1 ms (no sensor: %.0fx real time):\n", plain);
  std::printf("  VLP-16, 10 Hz:                 %6.1fx real time (target >= 50x)\n", vlp);
  std::printf("  camera 800 x 800 rgb8, 30 Hz:  %6.1fx real time (target >= 8x)\n", cam);
  std::fflush(stdout);

  // the ring, 22 cars driving, every car with the front laser (30 Hz) and distance estimator
  double rsim = 5 * scale;
  w = wall({{ringScenario(false, 8, 0), rsim, 0}, {ringScenario(true, 8, 30), rsim, 0}}, reps);
  double without = rsim / w[0], with = rsim / w[1];
  std::printf("ring of 22 cars at 1 ms: %.1fx real time without sensors, %.1fx with every laser and estimator\n",
              without, with);
  std::printf("  with/without: %.2f (target >= 0.9; and >= 15x real time)\n", with / without);
  return 0;
}
