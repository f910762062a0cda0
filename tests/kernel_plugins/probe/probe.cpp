// probe: records what arrives, when, so tests can check lock-step delivery.
#include <catsim/msg/rosgraph_msgs.hpp>
#include <catsim/msg/std_msgs.hpp>
#include <catsim/plugin.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>

class Probe {
 public:
  void configure(catsim::sdk::Context& ctx) {
    file_ = ctx.params().get<std::string>("file");
    forward_ = ctx.params().get<bool>("forward");
    name_ = ctx.name();
    in_ = ctx.subscribe<catsim::msg::std_msgs::UInt32>("~/in");
    clock_ = ctx.subscribe<catsim::msg::rosgraph_msgs::Clock>("/clock");
    if (forward_) out_ = ctx.advertise<catsim::msg::std_msgs::UInt32>("~/out");
  }
  void postStep(const catsim::sdk::StepInfo& info) {
    while (auto m = in_.take()) {
      log_ << name_ << " t=" << info.sim_time_ns << " it=" << info.iteration << " dt=" << info.dt_ns
           << " value=" << m->data << " stamp=" << m.info().sim_time_ns << " seq=" << m.info().seq << "\n";
      if (forward_) out_.publish(catsim::msg::std_msgs::UInt32{m->data + 1000});
    }
    // /clock is published after the tick: what arrives now is the previous tick's
    if (auto c = clock_.takeLatest()) last_clock_ = c->clock.toNs();
  }
  void shutdown() {
    std::ofstream f(file_, std::ios::app);
    f << log_.str() << name_ << " end last_clock=" << last_clock_ << "\n";
  }

 private:
  std::string file_, name_;
  bool forward_{false};
  int64_t last_clock_{-1};
  std::ostringstream log_;
  catsim::sdk::Subscriber<catsim::msg::std_msgs::UInt32> in_;
  catsim::sdk::Subscriber<catsim::msg::rosgraph_msgs::Clock> clock_;
  catsim::sdk::Publisher<catsim::msg::std_msgs::UInt32> out_;
};

CATSIM_PLUGIN(Probe)
