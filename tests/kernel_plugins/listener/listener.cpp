// listener: logs each call of its hook (it runs on ~/in) and what it took, so tests can
// check runs_on triggers and shared subscriptions.
#include <catsim/msg/std_msgs.hpp>
#include <catsim/plugin.hpp>

#include <fstream>
#include <sstream>

class Listener {
 public:
  void configure(catsim::sdk::Context& ctx) {
    file_ = ctx.params().get<std::string>("file");
    name_ = ctx.name();
    in_ = ctx.subscribe<catsim::msg::std_msgs::UInt32>("~/in");
    shared_ = ctx.subscribe<catsim::msg::std_msgs::UInt32>("/shared");
  }
  void postStep(const catsim::sdk::StepInfo& info) {
    log_ << name_ << " call t=" << info.sim_time_ns << " it=" << info.iteration;
    while (auto m = in_.take()) log_ << " in=" << m->data << "@" << m.info().sim_time_ns;
    while (auto m = shared_.take()) log_ << " shared=" << m->data;
    log_ << "\n";
  }
  void shutdown() { std::ofstream(file_, std::ios::app) << log_.str(); }

 private:
  std::string file_, name_;
  std::ostringstream log_;
  catsim::sdk::Subscriber<catsim::msg::std_msgs::UInt32> in_, shared_;
};

CATSIM_PLUGIN(Listener)
