// slow: sleeps in configure (a plugin loading a big map, say) and writes a mark
// when shut down, so a test can see that a signal during start-up is honoured.
#include <catsim/plugin.hpp>

#include <chrono>
#include <fstream>
#include <thread>

class Slow {
 public:
  void configure(catsim::sdk::Context& ctx) {
    name_ = ctx.name();
    mark_ = ctx.params().get<std::string>("mark");
    if (!mark_.empty()) std::ofstream(mark_, std::ios::app) << name_ << " configuring\n";
    std::this_thread::sleep_for(std::chrono::duration<double>(ctx.params().get<double>("configure_s")));
  }
  void preStep(const catsim::sdk::StepInfo&) {}
  void shutdown() {
    if (!mark_.empty()) std::ofstream(mark_, std::ios::app) << name_ << " shut down\n";
  }

 private:
  std::string name_, mark_;
};

CATSIM_PLUGIN(Slow)
