#include "graph_publisher.hpp"

#include "../bus/protocol.hpp"

#include <catsim/msg/catsim_msgs.hpp>
#include <catsim/msg/rosgraph_msgs.hpp>
#include <catsim/msg/std_msgs.hpp>

#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <map>

namespace catsim::core {

void publishGraph(Bus::Pub& pub, const std::vector<std::unique_ptr<Instance>>& instances, const std::string& scenario,
                  int64_t step_ns, uint32_t max_bytes) {
  Graph g;
  g.host_pid = ::getpid();
  g.scenario = scenario;
  g.step_ns = step_ns;
  std::map<std::string, GraphTopic> topics;
  topics[kClockTopic] = {
      kClockTopic, kClockType, msg::Traits<msg::rosgraph_msgs::Clock>::info().size, {"catsim-host"}, {}};
  topics[kControlTopic] = {
      kControlTopic, kControlType, msg::Traits<msg::catsim_msgs::Control>::info().size, {}, {"catsim-host"}};
  for (auto& in : instances)
    for (bool is_pub : {true, false})
      for (auto& t : is_pub ? in->spec.publishes : in->spec.subscribes) {
        auto& e = topics[t.name];
        e.name = t.name;
        e.type = t.spec->type;
        e.max_size = std::max(e.max_size, t.max_size);
        (is_pub ? e.publishers : e.subscribers).push_back(in->spec.name);
      }
  g.topics.reserve(topics.size());
  for (auto& [name, t] : topics) g.topics.push_back(std::move(t));
  std::string text = writeGraph(g, max_bytes - sizeof(msg::std_msgs::String));
  size_t size = sizeof(msg::std_msgs::String) + text.size();
  auto loaned = pub.loan(static_cast<uint32_t>(size));
  if (!loaned) throw Error(std::string("cannot publish ") + kGraphTopic + ": " + loaned.why());
  void* p = *loaned;
  auto* m = new (p) msg::std_msgs::String{};
  char* tail = static_cast<char*>(p) + sizeof(msg::std_msgs::String);
  std::memcpy(tail, text.data(), text.size());
  m->data.bind(tail, static_cast<uint32_t>(text.size()));
  pub.publish(p, static_cast<uint32_t>(size), 0);
}

}  // namespace catsim::core
