// What the host tells a user about a run: the --stats report and the progress line.
#pragma once

#include "../sched/scheduler.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <string>

namespace catsim::core {

struct StartupTimes;

struct RunFigures {
  double sim_s{0}, wall_s{0}, first_tick_s{0};
  double pool_mib{0};
  const StartupTimes* startup{nullptr};
  const Scheduler* sched{nullptr};
  std::map<std::string, uint64_t> messages;  ///< per topic, published inside the host
  std::vector<int64_t> thread_busy_ns;       ///< per thread, in waves that ran in parallel
};

/// the --stats report: real-time factor, start-up breakdown, per-plugin times, messages per topic
std::string statsReport(const RunFigures& f);

/// "\rsim 3.20 / 10.00 s  rtf 812.3x  left 0.0 s" (on stderr, a terminal)
void printProgress(double sim_s, double wall_s, std::optional<double> duration, bool final_line);

}  // namespace catsim::core
