// What a bridge plugin (ROS 1, ROS 2) carries: the channels it sends out and the topics it brings
// in, from its two parameters, checked against the run's channels (subscribes_all lists them).
//
//   auto topics = catsim::bridgeTopics(ctx, "to_ros2", "from_ros2");
//   for (auto& [topic, type] : topics.out) ...   // "all": every channel but /catsim/ and `in`
//   for (auto& [topic, type] : topics.in) ...
#pragma once

#include <catsim/error.hpp>
#include <catsim/msg/types.hpp>
#include <catsim/plugin.hpp>
#include <catsim/strings.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace catsim {

/// the words of `s`, split at spaces (and at `also`)
inline std::vector<std::string> splitWords(const std::string& s, char also = ' ') {
  std::string t = s;
  std::replace(t.begin(), t.end(), also, ' ');
  std::vector<std::string> out;
  std::istringstream in(t);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

/// a ROS graph resource name as a node takes it: a letter, then letters, digits and _
inline bool rosName(const std::string& n) {
  if (n.empty() || n.size() > 200 || !std::isalpha(static_cast<unsigned char>(n[0]))) return false;
  for (char c : n)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

/// seconds as a line says them ("5", "0.25")
inline std::string secondsText(double s) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", s);
  return b;
}

/// a bridge's lock step, from its parameters lockstep, lockstep_rate, lockstep_timeout,
/// attach_timeout and on_timeout (the ROS 1 and ROS 2 bridges declare them alike)
struct Lockstep {
  bool on{false};
  int64_t period_ns{50000000}, next_ns{50000000};  ///< the controller's period; when the next begins
  double timeout_s{5}, attach_s{30};               ///< wall time to wait in a period; before the first
  bool stop_on_timeout{true};

  static Lockstep fromParams(const sdk::Params& p) {
    Lockstep l;
    l.on = p.get<bool>("lockstep");
    l.period_ns = l.next_ns = static_cast<int64_t>(std::llround(1e9 / p.get<double>("lockstep_rate")));
    l.timeout_s = p.get<double>("lockstep_timeout");
    l.attach_s = p.get<double>("attach_timeout");
    l.stop_on_timeout = p.get<std::string>("on_timeout") == "stop";
    return l;
  }
  /// true when the tick at `sim_time_ns` begins a period (in lock step), which then moves on
  bool due(int64_t sim_time_ns) {
    if (!on || sim_time_ns < next_ns) return false;
    next_ns = (sim_time_ns / period_ns + 1) * period_ns;
    return true;
  }
};

struct BridgeTopics {
  std::vector<std::pair<std::string, const msg::TypeInfo*>> out, in;  ///< topic and the channel's type
};

/// the channels named by parameter `to_param` ("all": every channel of the run but the host's
/// /catsim/ ones and those coming in: a node would hear its own commands twice) and by
/// `from_param` (a list; each takes its channel's type). Throws Error naming the parameter for a
/// topic that is no channel of the scenario
inline BridgeTopics bridgeTopics(sdk::Context& ctx, const std::string& to_param, const std::string& from_param) {
  std::map<std::string, const msg::TypeInfo*> channels;
  for (auto& s : ctx.subscriptions()) channels[s.topic] = msg::findType(s.type);
  const auto& p = ctx.params();
  const std::vector<std::string> from = splitWords(p.get<std::string>(from_param.c_str()));
  std::vector<std::string> to;
  if (p.get<std::string>(to_param.c_str()) == "all") {
    for (auto& [t, ti] : channels)
      if (t.rfind("/catsim/", 0) != 0 && std::find(from.begin(), from.end(), t) == from.end()) to.push_back(t);
  } else {
    to = splitWords(p.get<std::string>(to_param.c_str()));
  }
  BridgeTopics out;
  for (auto& t : to) {
    if (!channels.count(t) || !channels[t])
      throw Error(to_param + ": " + printable(clip(t, 100)) + " is not a channel of this scenario");
    out.out.emplace_back(t, channels[t]);
  }
  for (auto& t : from) {
    if (!channels.count(t) || !channels[t])
      throw Error(from_param + ": " + printable(clip(t, 100)) +
                  " is not a channel of this scenario (its type comes from the channel)");
    out.in.emplace_back(t, channels[t]);
  }
  return out;
}

}  // namespace catsim
