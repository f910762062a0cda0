// What every step hook receives.
#pragma once

#include <catsim/abi.h>

#include <cstdint>

namespace catsim::sdk {

/// Time of the tick being run. `sim_time_ns` is the time reached after the
/// step (gz-sim's rule), the same for every phase of one tick.
struct StepInfo {
  int64_t sim_time_ns{0};  ///< simulation time after this tick, ns
  int64_t dt_ns{0};        ///< simulation time since this instance last ran, ns
  uint64_t iteration{0};   ///< host tick counter, 1 for the first tick
  bool paused{false};      ///< true while the simulation is paused

  [[nodiscard]] double simTime() const { return static_cast<double>(sim_time_ns) * 1e-9; }
  [[nodiscard]] double dt() const { return static_cast<double>(dt_ns) * 1e-9; }

  static StepInfo from(const catsim_step_info_t& c) {
    return StepInfo{c.sim_time_ns, c.dt_ns, c.iteration, c.paused != 0};
  }
};

}  // namespace catsim::sdk
