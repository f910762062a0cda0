#include "report.hpp"

#include "host.hpp"

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <sstream>

namespace catsim::core {

std::string statsReport(const RunFigures& f) {
  std::ostringstream o;
  char buf[256];
  std::snprintf(buf, sizeof buf, "sim time %.3f s in %.3f s wall: real-time factor %.1fx; start to first tick %.3f s\n",
                f.sim_s, f.wall_s, f.wall_s > 0 ? f.sim_s / f.wall_s : 0.0, f.first_tick_s);
  o << buf;
  if (f.startup) {
    const StartupTimes& s = *f.startup;
    std::snprintf(buf, sizeof buf,
                  "start-up: scenario %.3f s, libraries %.3f s, broker %.3f s (%.1f MiB of pools), configure %.3f s, "
                  "channels %.3f s\n",
                  s.scenario, s.libraries, s.broker, f.pool_mib, s.configure, s.connect);
    o << buf;
  }
  if (f.sched) {
    std::snprintf(buf, sizeof buf, "threads: %d", f.sched->threads());
    o << buf;
    if (!f.thread_busy_ns.empty()) {
      std::snprintf(buf, sizeof buf, "; %llu parallel waves in %.3f s of wall time, busy:",
                    static_cast<unsigned long long>(f.sched->parallelWaves()),
                    static_cast<double>(f.sched->parallelWallNs()) * 1e-9);
      o << buf;
      for (size_t i = 0; i < f.thread_busy_ns.size(); ++i) {
        std::snprintf(buf, sizeof buf, " %zu: %.3f s", i, static_cast<double>(f.thread_busy_ns[i]) * 1e-9);
        o << buf;
      }
    }
    o << "\n";
  }
  o << "plugin                           calls      mean us     max us\n";
  if (f.sched)
    for (auto& [task, st] : f.sched->stats()) {
      std::snprintf(buf, sizeof buf, "%-30s %8" PRIu64 " %12.2f %10.2f\n", task->name.c_str(), st.calls,
                    st.calls ? static_cast<double>(st.total_ns) / 1e3 / static_cast<double>(st.calls) : 0.0,
                    static_cast<double>(st.max_ns) / 1e3);
      o << buf;
    }
  o << "topic                                    messages\n";
  for (auto& [t, c] : f.messages) {
    std::snprintf(buf, sizeof buf, "%-40s %8" PRIu64 "\n", t.c_str(), c);
    o << buf;
  }
  return o.str();
}

void printProgress(double sim, double wall, std::optional<double> duration, bool final_line) {
  double rtf = wall > 0 ? sim / wall : 0;
  char line[160];
  if (duration) {
    double left = rtf > 0 ? (*duration - sim) / rtf : 0;
    std::snprintf(line, sizeof line, "\rsim %.2f / %.2f s  rtf %.1fx  left %.1f s   ", sim, *duration, rtf,
                  std::max(0.0, left));
  } else {
    std::snprintf(line, sizeof line, "\rsim %.2f s  rtf %.1fx   ", sim, rtf);
  }
  std::fputs(line, stderr);
  if (final_line) std::fputs("\n", stderr);
  std::fflush(stderr);
}

}  // namespace catsim::core
