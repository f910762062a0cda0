// What a tool attached to a host sees: the host's topics (from /catsim/graph)
// plus every channel offered on the broker by other processes.
#pragma once

#include "bus.hpp"

#include <chrono>
#include <map>
#include <string>
#include <vector>

namespace catsim::core {

struct TopicRow {
  std::string name, type;
  uint32_t max_size{0};  // 0: unknown (offered by another process)
  std::vector<std::string> pubs, subs;
  bool in_graph{false};
};

/// every topic of the running host, waiting up to `wait` for its graph
std::map<std::string, TopicRow> listTopics(Bus& bus, std::chrono::milliseconds wait = std::chrono::milliseconds(1500));

}  // namespace catsim::core
