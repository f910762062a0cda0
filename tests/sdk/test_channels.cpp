// The SDK's channels through a real plugin and the host's real channels: a small message of
// fixed size (geometry_msgs/Twist) is taken as a copy (take and release in one call), a
// large one (nav_msgs/Odometry) in place in its chunk; both give the same order, the same
// newest message and the same values, and a Received keeps its message when moved.
#include <catsim/msg/types.hpp>
#include <catsim/testing/plugin_fixture.hpp>

#include <catch2/catch.hpp>

#include <cstring>
#include <optional>
#include <utility>

namespace msg = catsim::msg;
using catsim::testing::FixtureOptions;
using catsim::testing::PluginFixture;

TEST_CASE("SDK channels: a small message is taken as a copy, a large one in place, in the same order and values",
          "[sdk][channels]") {
  FixtureOptions o;
  o.vehicles = {{{"robot", "ego"}, {"speed", "5"}, {"cmd_speed", "5"}}};
  o.step = 0.1;
  PluginFixture fx("physics_kinematic", o);
  auto vel = fx.output<msg::geometry_msgs::Twist>("/ego/vel");  // 48 bytes: copied
  auto odom = fx.output<msg::nav_msgs::Odometry>("/ego/odom");  // 700-odd bytes: in place
  static_assert(sizeof(msg::nav_msgs::Odometry) > catsim::sdk::kCopiedMessageBytes);
  fx.run(0.5);  // five ticks, a message of each every tick (20 Hz on 0.1 s ticks)

  // the oldest first; a moved Received holds the message, the one moved from is empty
  auto v0 = vel.take();
  auto o0 = odom.take();
  REQUIRE(v0);
  REQUIRE(o0);
  CHECK(v0.info().seq == 0);
  CHECK(o0.info().seq == 0);
  auto v0_moved = std::move(v0);
  auto o0_moved = std::move(o0);
  CHECK_FALSE(v0);
  CHECK_FALSE(o0);
  CHECK(v0_moved->linear.x == o0_moved->twist.twist.linear.x);
  CHECK(v0_moved.info().sim_time_ns == o0_moved.info().sim_time_ns);
  CHECK(o0_moved->header.frame_id.view() == "ego/odom");

  // the next, moved out of a scope that ends (the copy goes with it), then the newest (the
  // ones between dropped), then nothing
  std::optional<catsim::sdk::Received<msg::geometry_msgs::Twist>> held;
  {
    auto v1 = vel.take();
    REQUIRE(v1);
    held.emplace(std::move(v1));
  }
  CHECK(held->info().seq == 1);
  CHECK((*held)->linear.x == v0_moved->linear.x);
  auto v_last = vel.takeLatest();
  auto o_last = odom.takeLatest();
  REQUIRE(v_last);
  REQUIRE(o_last);
  CHECK(v_last.info().seq == 4);
  CHECK(o_last.info().seq == 4);
  CHECK(v_last.info().size == sizeof(msg::geometry_msgs::Twist));
  CHECK(v_last->linear.x == o_last->twist.twist.linear.x);
  CHECK(v_last->linear.x == Approx(5).epsilon(0.05));
  CHECK_FALSE(vel.take());
  CHECK_FALSE(odom.takeLatest());

  // a copy outlives its chunk's reuse: later messages do not change it
  fx.run(0.3);
  double kept = v_last->linear.x;
  auto again = vel.takeLatest();
  REQUIRE(again);
  CHECK(again.info().seq == 7);
  CHECK(v_last->linear.x == kept);
  CHECK(v_last.info().seq == 4);
}

TEST_CASE("SDK channels: a loan is the default message to its last byte, in a chunk used before", "[sdk][channels]") {
  // a chunk that held a message of all 0xab bytes, read in place by the path follower and
  // given back, comes back as a default Odometry: zero but for the quaternions' w of 1, its
  // padding zero too (a raw copy of it goes to other processes)
  FixtureOptions o;
  o.robot = "ego";
  PluginFixture fx("path_follower", o);
  auto pub = fx.input<msg::nav_msgs::Odometry>("/ego/odom");
  const void* first = nullptr;
  {
    auto l = pub.loan();
    std::memset(static_cast<void*>(&*l), 0xab, sizeof(msg::nav_msgs::Odometry));
    first = &*l;
    pub.publish(std::move(l));
  }
  fx.step(1);  // the follower takes it and gives it back
  auto again = pub.loan();
  CHECK(static_cast<const void*>(&*again) == first);  // the same chunk, reused
  static const msg::nav_msgs::Odometry kDefault{};    // a static object's padding is zero
  CHECK(std::memcmp(&*again, &kDefault, sizeof kDefault) == 0);
  CHECK(again->pose.pose.orientation.w == 1);
  CHECK(again->pose.covariance[35] == 0);
  CHECK(again->header.frame_id.view().empty());
}
