// Each controller's law against the reference equations (../shared/reference/traffic-models.md,
// the CAT Vehicle tutorial), at hand-picked inputs including the branch edges: the real
// plugin in the SDK's fixture, inputs on its real topics, the command read back from its
// real output. The expected values are computed here from the equations, independently of
// the plugins' code.
#include <catsim/msg/types.hpp>
#include <catsim/testing/plugin_fixture.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace gm = catsim::msg::geometry_msgs;
namespace sm = catsim::msg::std_msgs;
using catsim::testing::FixtureOptions;
using catsim::testing::PluginFixture;
using Params = std::map<std::string, std::string>;

namespace {

struct Inputs {
  double v, dv, s;  // own speed, leader minus own speed, gap
};

/// a controller on car "ego" at a 10 ms tick; feed() publishes one set of inputs and runs
/// to the law's next step, returning what it commanded
class Law {
 public:
  Law(const std::string& plugin, Params params, double rate_hz, const std::string& out = "/ego/cmd_vel")
      : fx_(plugin, options(std::move(params))),
        vel_(fx_.input<gm::Twist>("/ego/vel")),
        rel_(fx_.input<gm::Twist>("/ego/rel_vel")),
        dist_(fx_.input<sm::Float64>("/ego/lead_dist")),
        cmd_(fx_.output<gm::Twist>(out)),
        ticks_(static_cast<uint64_t>(std::llround(1 / (rate_hz * 0.01)))) {}

  double feed(const Inputs& in) {
    gm::Twist v, r;
    v.linear.x = in.v;
    r.linear.z = in.dv;
    vel_.publish(v);
    rel_.publish(r);
    dist_.publish(sm::Float64{in.s});
    fx_.step(first_ ? 1 : ticks_);  // the law's step falls on the first tick, then every ticks_
    first_ = false;
    auto m = cmd_.takeLatest();
    REQUIRE(m);
    return m->linear.x;
  }
  PluginFixture& fixture() { return fx_; }

 private:
  static FixtureOptions options(Params p) {
    FixtureOptions o;
    o.robot = "ego";
    o.params = std::move(p);
    o.step = 0.01;
    return o;
  }
  PluginFixture fx_;
  catsim::sdk::Publisher<gm::Twist> vel_, rel_;
  catsim::sdk::Publisher<sm::Float64> dist_;
  catsim::sdk::Subscriber<gm::Twist> cmd_;
  uint64_t ticks_;
  bool first_{true};
};

constexpr double kTau = 0.5;  // drive_tau: acceleration a is commanded as v + a tau

double idmAccel(const Inputs& in) {
  const double a = 1.0, b = 1.5, v0 = 30, T = 1.0, s0 = 2, delta = 4;
  double s_star = s0 + std::max(0.0, in.v * T - in.v * in.dv / (2 * std::sqrt(a * b)));
  return a * (1 - std::pow(in.v / v0, delta) - std::pow(s_star / in.s, 2));
}

double ovmAccel(const Inputs& in) {
  const double alpha = 1, beta = 1, h_st = 2, h_go = 15, v_max = 30;
  double V = in.s <= h_st ? 0 : in.s >= h_go ? v_max : v_max / 2 * (1 - std::cos(M_PI * (in.s - h_st) / (h_go - h_st)));
  return alpha * (V - in.v) + beta * in.dv;
}

double followerStopper(const Inputs& in, double r) {
  const double x0[3] = {4.5, 5.25, 6.0}, d[3] = {1.5, 1.0, 0.5};
  double vl = in.v + in.dv, dvm = std::min(in.dv, 0.0), x[3];
  for (int k = 0; k < 3; ++k) x[k] = x0[k] + dvm * dvm / (2 * d[k]);
  double vs = std::min(std::max(vl, 0.0), r);
  if (in.s <= x[0]) return 0;
  if (in.s <= x[1]) return vs * (in.s - x[0]) / (x[1] - x[0]);
  if (in.s <= x[2]) return vs + (r - vs) * (in.s - x[1]) / (x[2] - x[1]);
  return r;
}

}  // namespace

TEST_CASE("velocity_control: the tutorial's law on each side of the headway and at it", "[plugins][controllers]") {
  {
    Law law("velocity_control", {{"r", "2.5"}}, 20);
    struct Row {
      Inputs in;
      double expect;
    };
    // v_lead = v + rel_vel; r + 0.5 v_lead above 30 m, r - 0.5 v_lead below, r at 30 m
    const Row rows[] = {
        {{4.0, 1.0, 40.0}, 2.5 + 0.5 * 5.0},
        {{4.0, -1.0, 30.5}, 2.5 + 0.5 * 3.0},
        {{4.0, 0.0, 30.0}, 2.5},
        {{4.0, 1.0, 29.5}, 2.5 - 0.5 * 5.0},
        {{0.0, 0.0, 10.0}, 2.5},
        {{6.0, 4.0, 12.0}, 2.5 - 0.5 * 10.0},  // reverse: the law's flaw
        {{0.0, 0.0, 250.0}, 2.5},
    };
    for (auto& row : rows) {
      INFO("v " << row.in.v << " rel_vel " << row.in.dv << " lead_dist " << row.in.s);
      CHECK(law.feed(row.in) == Approx(row.expect).epsilon(0).margin(1e-12));
    }
  }  // one host per process at a time
  Law clipped("velocity_control", {{"r", "2.5"}, {"min_cmd", "0"}, {"max_cmd", "4"}}, 20);
  CHECK(clipped.feed({6.0, 4.0, 12.0}) == 0.0);
  CHECK(clipped.feed({8.0, 2.0, 50.0}) == 4.0);
}

TEST_CASE("idm: the Intelligent Driver Model's acceleration as a speed command", "[plugins][controllers]") {
  Law law("idm", {{"noise", "0"}}, 10);
  const Inputs rows[] = {
      {10.0, 0.0, 20.0},   // following at equal speed
      {10.0, -3.0, 20.0},  // closing in: the dynamic term of s*
      {10.0, 3.0, 20.0},   // the leader pulls away: s* = s0 + vT - ... is clipped at s0 below
      {25.0, 20.0, 30.0},  // v dv/(2 sqrt(ab)) > vT: the max(0, .) edge
      {0.0, 0.0, 7.0},     // at rest: starts
      {5.0, -5.0, 3.0},    // close and closing: hard braking
      {29.0, 0.0, 250.0},  // free road (gap at free_gap): near v0
  };
  for (auto& in : rows) {
    INFO("v " << in.v << " dv " << in.dv << " s " << in.s);
    double expect = std::max(0.0, in.v + idmAccel(in) * kTau);
    CHECK(law.feed(in) == Approx(expect).epsilon(0).margin(1e-9));
  }
}

TEST_CASE("ovm: the Optimal Velocity Model on each side of h_st and h_go", "[plugins][controllers]") {
  Law law("ovm", {}, 10);
  const Inputs rows[] = {
      {3.0, 0.0, 1.0},  {3.0, 0.0, 2.0},  {3.0, 0.5, 2.5},   {5.0, -1.0, 8.5},
      {5.0, 1.0, 14.9}, {5.0, 0.0, 15.0}, {20.0, 0.0, 40.0},
  };
  for (auto& in : rows) {
    INFO("v " << in.v << " dv " << in.dv << " s " << in.s);
    double expect = std::max(0.0, in.v + ovmAccel(in) * kTau);
    CHECK(law.feed(in) == Approx(expect).epsilon(0).margin(1e-9));
  }
}

TEST_CASE("follower_stopper: every band and its edges, with the safety distances growing when closing",
          "[plugins][controllers]") {
  // slew limits out of the way: the law itself
  Law law("follower_stopper", {{"r", "6"}, {"accel_limit", "100"}, {"decel_limit", "100"}}, 10);
  const Inputs rows[] = {
      {5.0, 0.0, 4.0},   {5.0, 0.0, 4.5},   {5.0, 0.0, 4.9},  {5.0, 0.0, 5.25}, {5.0, 0.0, 5.6},
      {5.0, 0.0, 6.0},   {5.0, 0.0, 6.01},  {5.0, 0.0, 30.0}, {8.0, -3.0, 8.0},  // dx_k grow by dv^2/(2 d_k)
      {8.0, -3.0, 12.0}, {8.0, -3.0, 16.0}, {2.0, 5.0, 5.5},  // v* = r when the leader is faster than r
      {4.0, -6.0, 5.0},                                       // the leader reversing: v* = 0
  };
  for (auto& in : rows) {
    INFO("v " << in.v << " dv " << in.dv << " s " << in.s);
    CHECK(law.feed(in) == Approx(followerStopper(in, 6.0)).epsilon(0).margin(1e-9));
  }
}

TEST_CASE("follower_stopper: the command changes within its acceleration limits", "[plugins][controllers]") {
  Law law("follower_stopper", {{"r", "6"}}, 10);  // +1 / -3 m/s^2 at 10 Hz: +0.1 / -0.3 m/s a step
  CHECK(law.feed({2.0, 0.0, 50.0}) == Approx(2.1));
  CHECK(law.feed({2.0, 0.0, 50.0}) == Approx(2.2));
  CHECK(law.feed({2.0, 0.0, 4.0}) == Approx(1.9));
}

TEST_CASE("pi_saturation: the PI law with saturation at hand-picked gaps", "[plugins][controllers]") {
  // a fresh controller per row: U (the mean of own speed) and the previous command are its speed
  const Inputs rows[] = {
      {5.0, 0.0, 3.0},  {5.0, 0.0, 5.0},  {5.0, 0.0, 6.0}, {5.0, 0.0, 7.0}, {5.0, 0.0, 18.5},
      {5.0, 0.0, 30.0}, {5.0, 0.0, 60.0}, {5.0, 3.0, 7.0}, {5.0, 3.0, 8.0}, {5.0, -2.0, 5.0},
  };
  for (auto& in : rows) {
    INFO("v " << in.v << " dv " << in.dv << " s " << in.s);
    Law law("pi_saturation", {{"accel_limit", "100"}, {"decel_limit", "100"}}, 10);
    double U = in.v, vl = in.v + in.dv;
    double target = U + 1.0 * std::clamp((in.s - 7) / (30 - 7), 0.0, 1.0);
    double dxs = std::max(2 * in.dv, 4.0);
    double alpha = std::clamp((in.s - dxs) / 2.0, 0.0, 1.0), beta = 1 - alpha / 2;
    double expect = beta * (alpha * target + (1 - alpha) * vl) + (1 - beta) * in.v;
    CHECK(law.feed(in) == Approx(std::max(expect, 0.0)).epsilon(0).margin(1e-9));
  }
}

TEST_CASE("pi_saturation: U is the running mean of own speed over its window", "[plugins][controllers]") {
  // window 1 s at 10 Hz: 10 samples; far from the leader (alpha = 1, full catch-up 1 m/s)
  Law law("pi_saturation", {{"window", "1"}, {"accel_limit", "100"}, {"decel_limit", "100"}}, 10);
  double prev = 0;
  for (int i = 0; i < 10; ++i) prev = law.feed({static_cast<double>(i), 0.0, 100.0});
  // U = mean(0..9) = 4.5, target 5.5; v_cmd = 0.5 target + 0.5 previous command
  double before = prev;
  double now = law.feed({10.0, 0.0, 100.0});  // the window now holds 1..10: U = 5.5
  CHECK(now == Approx(0.5 * (5.5 + 1.0) + 0.5 * before));
}

TEST_CASE("controllers hand over: active_until stops one, active_from starts the other", "[plugins][controllers]") {
  {
    Law idm("idm", {{"active_until", "0.3"}}, 10);
    int sent = 0;
    catsim::sdk::Subscriber<gm::Twist> cmd = idm.fixture().output<gm::Twist>("/ego/cmd_vel");
    idm.fixture().run(1.0);
    while (cmd.take()) ++sent;
    CHECK(sent == 3);  // at 0, 0.1 and 0.2 s; nothing from 0.3 s on
  }
  Law fs("follower_stopper", {{"active_from", "0.5"}}, 10);
  auto out = fs.fixture().output<gm::Twist>("/ego/cmd_vel");
  fs.fixture().run(0.45);
  CHECK_FALSE(out.take());
  fs.fixture().run(0.1);
  CHECK(out.take());
}

TEST_CASE("idm and ovm: the same seed gives the same noise, another seed other noise", "[plugins][controllers]") {
  auto commands = [](uint64_t seed) {
    FixtureOptions o;
    o.robot = "ego";
    o.params = {{"noise", "0.2"}};
    o.step = 0.01;
    o.seed = seed;
    PluginFixture fx("idm", o);
    auto cmd = fx.output<gm::Twist>("/ego/cmd_vel");
    fx.run(1.0);
    std::vector<double> v;
    while (auto m = cmd.take()) v.push_back(m->linear.x);
    return v;
  };
  auto a = commands(3), b = commands(3), c = commands(4);
  REQUIRE(a.size() == 11);  // 0, 0.1, ..., 1.0 s
  CHECK(a == b);
  CHECK(a != c);
}

TEST_CASE("obstaclestopper: the 3-second rule, the 5 m stop, and commands passing when clear",
          "[plugins][controllers]") {
  FixtureOptions o;
  o.robot = "ego";
  o.step = 0.01;
  PluginFixture fx("obstaclestopper", o);
  auto cmd = fx.input<gm::Twist>("/ego/cmd_vel");
  auto vel = fx.input<gm::Twist>("/ego/vel");
  auto dist = fx.input<sm::Float64>("/ego/lead_dist");
  auto safe = fx.output<gm::Twist>("/ego/cmd_vel_safe");
  auto through = [&](double command, double v, double h) {
    gm::Twist c, s;
    c.linear.x = command;
    s.linear.x = v;
    cmd.publish(c);
    vel.publish(s);
    dist.publish(sm::Float64{h});
    fx.step();
    auto m = safe.takeLatest();
    REQUIRE(m);
    return m->linear.x;
  };
  // at most (h - 5 m) / 3 s
  CHECK(through(10, 10, 100) == 10);              // far: passes
  CHECK(through(10, 10, 35) == 10);               // at the cap's edge: passes
  CHECK(through(10, 10, 24) == Approx(19 / 3.));  // inside it: (24 - 5) / 3
  CHECK(through(2, 10, 11) == 2);                 // a command below the cap passes unchanged
  CHECK(through(10, 1, 5.3) == Approx(0.1));      // nearly there
  CHECK(through(10, 0, 5.0) == 0);                // at 5 m: rest
  CHECK(through(10, 0, 3.0) == 0);                // under 5 m: stopped
  CHECK(through(-1, 0, 2) == -1);                 // reversing passes
  CHECK(through(4, 0, 60) == 4);                  // clear again: drives (the original stayed stopped)
}
