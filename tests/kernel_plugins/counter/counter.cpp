// counter: publishes an increasing number; throws on request (for the host's error path).
#include <catsim/msg/std_msgs.hpp>
#include <catsim/plugin.hpp>

#include <stdexcept>

class Counter {
 public:
  void configure(catsim::sdk::Context& ctx) {
    n_ = ctx.params().get<uint32_t>("start");
    throw_at_ = ctx.params().get<int64_t>("throw_at");
    pub_ = ctx.advertise<catsim::msg::std_msgs::UInt32>("~/count");
  }
  void preStep(const catsim::sdk::StepInfo&) {
    if (throw_at_ >= 0 && n_ == static_cast<uint64_t>(throw_at_)) throw std::runtime_error("counter reached throw_at");
    pub_.publish(catsim::msg::std_msgs::UInt32{n_++});
  }

 private:
  uint32_t n_{0};
  int64_t throw_at_{-1};
  catsim::sdk::Publisher<catsim::msg::std_msgs::UInt32> pub_;
};

CATSIM_PLUGIN(Counter)
