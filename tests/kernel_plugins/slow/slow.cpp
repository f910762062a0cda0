// slow: sleeps in configure (a plugin loading a big map, say) and writes a mark
// when shut down, so a test can see that a signal during start-up is honoured; it can
// watch Context::stopping() and give up early.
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
    auto until =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(ctx.params().get<double>("configure_s"));
    const int64_t check = ctx.params().get<int64_t>("stop_check");
    while (std::chrono::steady_clock::now() < until) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      if (check == 0 || !ctx.stopping()) continue;
      if (!mark_.empty()) std::ofstream(mark_, std::ios::app) << name_ << " gave up\n";
      if (check == 2) throw catsim::sdk::Error("stopped while configuring");
      return;
    }
  }
  void preStep(const catsim::sdk::StepInfo&) {}
  void shutdown() {
    if (!mark_.empty()) std::ofstream(mark_, std::ios::app) << name_ << " shut down\n";
  }

 private:
  std::string name_, mark_;
};

CATSIM_PLUGIN(Slow)
