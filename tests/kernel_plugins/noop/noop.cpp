// noop: an empty preStep, to measure what the scheduler costs per call.
#include <catsim/plugin.hpp>

class Noop {
 public:
  void preStep(const catsim::sdk::StepInfo&) {}
};

CATSIM_PLUGIN(Noop)
