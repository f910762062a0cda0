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
