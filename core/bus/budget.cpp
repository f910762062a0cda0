#include "budget.hpp"

#include "protocol.hpp"

#include <catsim/error.hpp>

#include <catsim/msg/rosgraph_msgs.hpp>

#include <sys/statvfs.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>

namespace catsim::core {

PoolPlan planPools(const std::vector<ChannelDemand>& channels) {
  // chunk payload classes are powers of two; each class gets the chunks its
  // channels can hold at once, plus room for tools that attach
  std::map<uint32_t, uint64_t> classes;
  for (auto& c : channels) {
    uint32_t cls = chunkClass(c.max_size);
    bool large = isLarge(c.max_size);
    uint32_t tools = large ? kToolsPerLargeChannel * (toolQueue(c.max_size) + 1) : kToolsPerChannel * (kToolQueue + 1);
    // loans a publisher holds at once: a few for small messages, two for images and clouds
    uint32_t loans = large ? 2 : 8;
    classes[cls] += c.history + c.queued + loans + tools;
  }
  if (classes.empty() || classes.begin()->first > 1024) classes[1024] += 0;
  PoolPlan p;
  for (auto& [size, count] : classes) {
    uint64_t n = count + (size <= 65536 ? 32 : 4);  // tools publishing (catsim-topic pub)
    p.pools.emplace_back(size, static_cast<uint32_t>(n));
    p.bytes += uint64_t{size} * n;
  }
  return p;
}

PoolPlan planBudget(const BudgetDemand& in, const BudgetOptions& opt) {
  // every channel between instances is local to the host (no broker port, no pool): the
  // broker holds the host's /clock and /catsim/graph, its request channel, the topics other
  // processes take part in (external: true), and room for channels offered when a tool asks
  std::map<std::string, ChannelDemand> demand, external;
  demand[kClockTopic] = {msg::Traits<msg::rosgraph_msgs::Clock>::info().size, 1, 0};
  // the graph names every channel with its publishers and subscribers: its chunk grows with
  // the scenario (a ring of 1000 cars is about a megabyte)
  uint64_t graph = 4096;
  std::set<std::string> seen;
  for (auto& u : in.uses) {
    graph += u.instance_name_bytes + 8;
    if (seen.insert(u.topic).second) graph += u.topic.size() + u.type.size() + 64;
  }
  uint32_t graph_bytes = static_cast<uint32_t>(std::max<uint64_t>(kGraphMaxBytes, graph + graph / 2));
  demand[kGraphTopic] = {graph_bytes, 1, 0};
  demand[kRequestTopic] = {kRequestMaxBytes, kMaxHistory, kMaxQueue};
  std::map<uint32_t, std::vector<ChannelDemand>> by_class;
  std::map<std::string, ChannelDemand> local;
  for (uint32_t size : in.any_channels) by_class[chunkClass(size)].push_back({size, 0, 0});
  for (auto& u : in.uses) {
    auto& d = (u.external ? external : local)[u.topic];
    d.max_size = std::max(d.max_size, u.max_size);
    if (u.publishes) d.history = std::max(d.history, u.history);
    if (u.external && !u.publishes) d.queued = kMaxQueue;  // the host's broker subscriber
  }
  for (auto& [name, d] : external) demand[name] = d;
  for (auto& [name, d] : local)
    if (!external.count(name)) by_class[chunkClass(d.max_size)].push_back(d);
  PoolPlan room;
  for (auto& [cls, list] : by_class) {
    uint32_t k =
        std::min<uint32_t>(static_cast<uint32_t>(list.size()), cls >= kLargeChunk ? kOfferRoomLarge : kOfferRoomSmall);
    std::sort(list.begin(), list.end(), [](auto& a, auto& b) { return a.history > b.history; });
    for (uint32_t i = 0; i < k; ++i) demand["(offer " + std::to_string(cls) + " " + std::to_string(i) + ")"] = list[i];
    room.offer_room[cls] = k;
  }
  // the host's own channels and the external ones have their pools above: room for each
  ++room.offer_room[chunkClass(graph_bytes)];
  ++room.offer_room[chunkClass(msg::Traits<msg::rosgraph_msgs::Clock>::info().size)];
  for (auto& [name, d] : external) ++room.offer_room[chunkClass(d.max_size)];
  const std::string at = in.origin + ": ";
  if (external.size() + 8 > kMaxPublishers - kReservedPublishers)
    throw Error(at + "plugins: " + std::to_string(external.size()) +
                " topics are shared with other processes (external: true); the iceoryx broker allows " +
                std::to_string(kMaxPublishers) + " publishers machine-wide");
  std::vector<ChannelDemand> list;
  for (auto& [k, v] : demand) list.push_back(v);
  PoolPlan plan = planPools(list);
  plan.graph_bytes = graph_bytes;
  plan.offer_room = room.offer_room;
  plan.offer_publishers = kMaxPublishers - kReservedPublishers - 8 - static_cast<uint32_t>(external.size());
  plan.listen_subscribers = kMaxSubscribers - kReservedSubscribers - 8 - static_cast<uint32_t>(external.size());
  if (plan.pools.size() > kMaxMemPools)
    throw Error(at + "the scenario's channels need " + std::to_string(plan.pools.size()) +
                " memory pools; iceoryx allows " + std::to_string(kMaxMemPools));
  if (!opt.external_broker) {
    struct statvfs vs {};
    if (::statvfs("/dev/shm", &vs) == 0) {
      uint64_t free_bytes = uint64_t{vs.f_bavail} * vs.f_frsize;
      if (plan.bytes + kManagementBytes > free_bytes)
        throw Error(at + "the scenario's channels need " + std::to_string((plan.bytes + kManagementBytes) >> 20) +
                    " MiB of shared memory but /dev/shm has " + std::to_string(free_bytes >> 20) +
                    " MiB free (lower max_size or queue depths, or grow /dev/shm)");
    }
  }
  return plan;
}

}  // namespace catsim::core
