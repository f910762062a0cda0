// traffic_metrics through the SDK's test fixture, with the kinematic car on the ring: every
// measure of summary.json against the same measure worked out here from the /world/state
// samples it saw (speeds along the circle from each pose and twist, gaps by angles), over a
// run with a hard stop, a second hard stop and a contact, and the warm-up left out.
#include "../../support/process.hpp"
#include "../../support/ring_cars.hpp"

#include <catsim/msg/types.hpp>
#include <catsim/testing/plugin_fixture.hpp>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace msg = catsim::msg;
using catsim::testing::FixtureOptions;
using catsim::testing::PluginFixture;
using namespace catsim::test;

namespace {

constexpr double kC = 260, kR = kC / (2 * M_PI), kStep = 0.1, kWarmup = 2.0, kHard = 2.0;
constexpr double kMass = 1885, kCda = 0.84, kCrr = 0.015;
const double kSteer = ringSteer(kR);

struct Car {
  std::string robot;
  double deg, speed;
};

// b's speed command: 8 m/s, a hard stop at 4 s, 8 again at 6 s, a stop for good at 9 s
double bCommand(double t) {
  return t < 4 ? 8 : t < 6 ? 0 : t < 9 ? 8 : 0;
}

}  // namespace

TEST_CASE(
    "traffic_metrics: speed mean and spread, hard braking, the least gap, contacts, the fuel proxy "
    "and the jam's speed are those of the /world/state samples after the warm-up",
    "[plugins][traffic_metrics]") {
  // counter-clockwise: a behind b, which stops twice (the second time for good, so that a
  // drives into it: a contact, which the kinematic car does not resolve), c far ahead
  const std::vector<Car> cars = {{"a", 0, 6}, {"b", 40, 8}, {"c", 200, 3}};
  const auto dir = tempDir("metrics");
  FixtureOptions o;
  o.step = kStep;
  o.params = {{"file", (dir / "summary.json").string()},
              {"warmup", std::to_string(kWarmup)},
              {"sample_rate", "10"},
              {"hard_brake", std::to_string(kHard)}};
  o.extra_plugins = {"physics_kinematic"};
  o.extra_params = {{"physics_kinematic", {{"world", "ring"}, {"circumference", std::to_string(kC)}}}};
  for (auto& c : cars) o.vehicles.push_back(ringCar(c.robot, c.deg, c.speed, kR));

  struct Sample {
    double t;
    std::vector<double> s, v, r;  // arc position (the ring's, from +x), speed along it, radius
  };
  std::vector<Sample> samples;
  Overhangs shape{0, 0};
  int contacts = 0, contacts_measured = 0;
  {
    PluginFixture fx("traffic_metrics", o);
    auto desc = fx.output<msg::catsim_msgs::WorldDescription>("/world/description");
    auto state = fx.output<msg::gazebo_msgs::ModelStates>("/world/state");
    std::vector<catsim::sdk::Subscriber<msg::std_msgs::String>> hits;
    for (auto& c : cars) hits.push_back(fx.output<msg::std_msgs::String>("/" + c.robot + "/collisions"));
    auto b_cmd = fx.input<msg::geometry_msgs::Twist>("/b/cmd_vel");
    for (int k = 1; k <= 200; ++k) {
      msg::geometry_msgs::Twist cmd;
      cmd.linear.x = bCommand(static_cast<double>(k - 1) * kStep);
      cmd.angular.z = kSteer;
      b_cmd.publish(cmd);
      fx.step(1);
      const double t = static_cast<double>(fx.simTimeNs()) * 1e-9;
      if (auto d = desc.takeLatest()) shape = overhangsOf(*d);
      auto st = state.takeLatest();
      REQUIRE(st);
      REQUIRE(st->name.size() == cars.size());
      Sample smp{t, {}, {}, {}};
      for (size_t i = 0; i < cars.size(); ++i) {
        const auto& p = st->pose[i].position;
        const auto& v = st->twist[i].linear;
        double th = std::atan2(p.y, p.x);
        if (th < 0) th += 2 * M_PI;
        const double r = std::hypot(p.x, p.y);
        smp.s.push_back(th * kR), smp.v.push_back((p.x * v.y - p.y * v.x) / r), smp.r.push_back(r);
      }
      samples.push_back(smp);
      for (auto& h : hits)
        while (auto m = h.take()) ++contacts, contacts_measured += t >= kWarmup;
    }
    REQUIRE(shape.front > 1);
  }  // the fixture's end: traffic_metrics' shutdown writes the summary

  // the cars stayed in their lane (the measures pair a car with the next one in it)
  for (auto& smp : samples)
    for (double r : smp.r) REQUIRE(std::abs(r - kR) < 1.0);
  // the run had what each measure counts: b stood, a ran into it after the warm-up
  REQUIRE(contacts >= 1);
  REQUIRE(contacts_measured == contacts);

  // the measures, worked out here from the samples (README: traffic_metrics)
  const size_t n = cars.size();
  const double dt = 0.1;
  std::vector<double> speeds, prev(n, NAN);
  std::vector<bool> braking(n, false);
  int hard_events = 0;
  double min_gap = 1e300, work = 0, distance = 0;
  std::vector<double> jam_t, jam_s;
  for (auto& smp : samples) {
    const bool measured = smp.t >= kWarmup;
    size_t slowest = 0;
    for (size_t i = 0; i < n; ++i) {
      if (smp.v[i] < smp.v[slowest]) slowest = i;
      const double a = std::isnan(prev[i]) ? 0.0 : (smp.v[i] - prev[i]) / dt;
      prev[i] = smp.v[i];
      if (!measured) continue;
      speeds.push_back(smp.v[i]);
      const bool hard = a < -kHard;
      hard_events += hard && !braking[i];
      braking[i] = hard;
      // the next car counter-clockwise, by arc along the ring
      double ahead = 1e300;
      for (size_t j = 0; j < n; ++j)
        if (j != i) ahead = std::min(ahead, std::fmod(smp.s[j] - smp.s[i] + 2 * kC, kC));
      min_gap = std::min(min_gap, ahead - shape.front - shape.rear);
      const double v = std::max(smp.v[i], 0.0);
      work += std::max(kMass * a * v + kMass * 9.81 * kCrr * v + 0.5 * 1.2 * kCda * v * v * v, 0.0) * dt;
      distance += v * dt;
    }
    if (measured) {
      double s = smp.s[slowest];
      if (!jam_s.empty()) s += std::round((jam_s.back() - s) / kC) * kC;
      jam_t.push_back(smp.t), jam_s.push_back(s);
    }
  }
  double mean = 0, var = 0;
  for (double v : speeds) mean += v;
  mean /= static_cast<double>(speeds.size());
  for (double v : speeds) var += (v - mean) * (v - mean);
  const double sd = std::sqrt(var / static_cast<double>(speeds.size() - 1));
  double mt = 0, ms = 0, stt = 0, sts = 0;
  for (size_t i = 0; i < jam_t.size(); ++i) mt += jam_t[i], ms += jam_s[i];
  mt /= static_cast<double>(jam_t.size()), ms /= static_cast<double>(jam_t.size());
  for (size_t i = 0; i < jam_t.size(); ++i)
    stt += (jam_t[i] - mt) * (jam_t[i] - mt), sts += (jam_t[i] - mt) * (jam_s[i] - ms);

  // b braked hard at each stop (and again as the brakes took hold of it at the end of each)
  REQUIRE(hard_events >= 2);
  REQUIRE(min_gap < 0);  // a overlapped b

  const auto j = nlohmann::json::parse(readFile(dir / "summary.json"));
  CHECK(j["cars"] == 3);
  CHECK(j["circumference_m"].get<double>() == Approx(kC).epsilon(0).margin(1e-9));
  CHECK(j["warmup_s"].get<double>() == kWarmup);
  CHECK(j["sim_time_s"].get<double>() == Approx(20.0).epsilon(0).margin(1e-9));
  CHECK(j["measured_s"].get<double>() == Approx(18.0).epsilon(0).margin(1e-9));
  CHECK(j["speed_mean_mps"].get<double>() == Approx(mean).epsilon(0).margin(1e-9));
  CHECK(j["speed_std_mps"].get<double>() == Approx(sd).epsilon(0).margin(1e-9));
  CHECK(j["hard_braking_events"] == hard_events);
  CHECK(j["hard_brake_mps2"].get<double>() == kHard);
  // the plugin's arcs are the road's (the layout keeps the car's shape in floats)
  CHECK(j["min_gap_m"].get<double>() == Approx(min_gap).epsilon(0).margin(1e-6));
  CHECK(j["collisions"] == contacts_measured);
  CHECK(j["collisions_whole_run"] == contacts);
  CHECK(j["fuel_proxy_kj_per_km"].get<double>() == Approx(work / distance).epsilon(0).margin(1e-9));
  CHECK(j["jam_speed_mps"].get<double>() == Approx(sts / stt).epsilon(0).margin(1e-9));
  CHECK(j["real_time_factor"].get<double>() > 0);
}
