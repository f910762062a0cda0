#include "graph.hpp"

#include <catsim/msg/codec.hpp>
#include <catsim/msg/types.hpp>

#include <yaml-cpp/yaml.h>

#include <thread>

namespace catsim::core {

std::map<std::string, TopicRow> listTopics(Bus& bus, std::chrono::milliseconds wait) {
  std::map<std::string, TopicRow> rows;
  auto sub = bus.subscribe("/catsim/graph", "std_msgs/String", 1, 1);
  auto deadline = std::chrono::steady_clock::now() + wait;
  const void* p = nullptr;
  ChunkMeta meta;
  bool got = false;
  while (std::chrono::steady_clock::now() < deadline) {
    if (sub->take(&p, &meta)) {
      got = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  if (got) {
    const auto& ti = msg::Traits<msg::std_msgs::String>::info();
    if (msg::validateLayout(ti, p, meta.used)) {
      std::string text(static_cast<const msg::std_msgs::String*>(p)->data.view());
      try {
        YAML::Node g = YAML::Load(text);
        for (const auto& t : g["topics"]) {
          TopicRow r;
          r.name = t["name"].as<std::string>();
          r.type = t["type"].as<std::string>();
          r.max_size = t["max_size"].as<uint32_t>();
          for (const auto& x : t["publishers"]) r.pubs.push_back(x.as<std::string>());
          for (const auto& x : t["subscribers"]) r.subs.push_back(x.as<std::string>());
          r.in_graph = true;
          rows[r.name] = r;
        }
      } catch (const YAML::Exception&) {
        // a graph we cannot read: fall back to discovery alone
      }
    }
    sub->release(p);
  }
  for (auto& o : bus.discover()) {
    if (o.topic == "/catsim/graph") continue;
    auto& r = rows[o.topic];
    if (r.name.empty()) {
      r.name = o.topic;
      r.type = o.type;
    }
    if (!r.in_graph) r.pubs.push_back("(another process)");
  }
  return rows;
}

}  // namespace catsim::core
