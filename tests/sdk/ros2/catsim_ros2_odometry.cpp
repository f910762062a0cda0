// catsim's side: Odometry on rt/ego/odom through catsim::ros2::Participant (Cyclone DDS),
// discovery by unicast on loopback. It reads N odometries and prints them, or writes N.
//   catsim_ros2_odometry read|write N
#include <catsim/msg/nav_msgs.hpp>
#include <catsim/ros2/dds.hpp>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <thread>
using namespace catsim;
int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: catsim_ros2_odometry read|write N\n");
    return 2;
  }
  std::string mode = argv[1];
  int n = std::atoi(argv[2]);
  ros2::Participant p({0, {"127.0.0.1"}, "127.0.0.1"});
  auto& info = msg::Traits<msg::nav_msgs::Odometry>::info();
  if (mode == "write") {
    auto w = p.writer("/ego/odom", info, ros2::Qos{});
    for (int i = 0; i < 200 && !w.matched(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::printf("matched %u\n", w.matched());
    // the reader may learn of this writer a little after this writer learnt of it: a volatile
    // topic drops what is written before
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    for (int i = 0; i < n; ++i) {
      msg::nav_msgs::Odometry o;
      o.header.stamp = {static_cast<uint32_t>(i), 500};
      o.header.frame_id.assign("ego/odom");
      o.child_frame_id.assign("ego/base_link");
      o.pose.pose.position.x = i * 1.5;
      o.pose.covariance[35] = 0.25;
      w.write(&o);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  } else {
    auto r = p.reader("/ego/odom", info, ros2::Qos{});
    std::vector<uint64_t> buf;
    int got = 0;
    for (int k = 0; k < 1500 && got < n; ++k) {  // up to 30 s
      while (auto* m = static_cast<const msg::nav_msgs::Odometry*>(r.take(buf))) {
        std::printf("x=%g sec=%u frame=%s child=%s cov35=%g\n", m->pose.pose.position.x, m->header.stamp.sec,
                    std::string(m->header.frame_id.view()).c_str(), std::string(m->child_frame_id.view()).c_str(),
                    m->pose.covariance[35]);
        ++got;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    std::printf("got %d malformed %lu\n", got, (unsigned long)r.malformed());
    return got == n ? 0 : 1;
  }
}
