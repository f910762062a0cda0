// state_dump: the /world/state stream, byte for byte, for determinism tests.
#include <catsim/msg/gazebo_msgs.hpp>
#include <catsim/msg/wire.hpp>
#include <catsim/plugin.hpp>

#include <cstdio>
#include <fstream>
#include <string>

class StateDump {
 public:
  void configure(catsim::sdk::Context& ctx) {
    file_ = ctx.params().get<std::string>("file");
    sub_ = ctx.subscribe<catsim::msg::gazebo_msgs::ModelStates>("/world/state");
  }
  void postStep(const catsim::sdk::StepInfo&) {
    const auto& ti = catsim::msg::Traits<catsim::msg::gazebo_msgs::ModelStates>::info();
    while (auto m = sub_.take()) {
      std::string wire;
      catsim::msg::serialize(ti, &*m, wire);
      out_ += std::to_string(m.info().sim_time_ns) + " ";
      static const char* kHex = "0123456789abcdef";
      for (unsigned char c : wire) {
        out_ += kHex[c >> 4];
        out_ += kHex[c & 15];
      }
      out_ += "\n";
    }
  }
  void shutdown() { std::ofstream(file_) << out_; }

 private:
  std::string file_, out_;
  catsim::sdk::Subscriber<catsim::msg::gazebo_msgs::ModelStates> sub_;
};

CATSIM_PLUGIN(StateDump)
