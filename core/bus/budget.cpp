#include "budget.hpp"

#include "../config/scenario.hpp"
#include "protocol.hpp"

#include <catsim/msg/rosgraph_msgs.hpp>

#include <sys/statvfs.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>

namespace catsim::core {

PoolPlan planPools(const std::vector<ChannelDemand>& channels) {
  // chunk payload classes are powers of two; each class gets the chunks its
  // channels can hold at once, plus room for tools that attach
  std::map<uint32_t, uint64_t> classes;
  for (auto& c : channels) {
    uint32_t cls = chunkClass(c.max_size);
    bool large = isLarge(c.max_size);
    uint32_t tools = large ? kToolsPerLargeChannel * (kToolQueueLarge + 1) : kToolsPerChannel * (kToolQueue + 1);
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

PoolPlan planBudget(const Scenario& sc, const BudgetOptions& opt) {
  // ports: every declared publisher and subscriber, plus the host's own
  uint64_t pubs = 2, subs = 0;
  std::map<std::string, ChannelDemand> demand;
  demand[kClockTopic] = {msg::Traits<msg::rosgraph_msgs::Clock>::info().size, 0, opt.mirror_queue};
  demand[kGraphTopic] = {kGraphMaxBytes, 1, 0};
  for (auto& in : sc.instances) {
    pubs += in.publishes.size() + in.manifest.any_topics;
    subs += in.subscribes.size();
    for (uint32_t k = 0; k < in.manifest.any_topics; ++k)
      demand["(any " + in.name + " " + std::to_string(k) + ")"] = {in.manifest.any_max_size, 0, 8};
    for (auto& t : in.publishes) {
      auto& d = demand[t.name];
      d.max_size = std::max(d.max_size, t.max_size);
      d.history += t.spec->history;
      d.queued += 8 + fixtureQueue(opt.mirror_queue, t.max_size);  // a fixture holds up to its queue of outputs
    }
    for (auto& t : in.subscribes) {
      auto& d = demand[t.name];
      d.max_size = std::max(d.max_size, t.max_size);
      d.queued += t.spec->queue + 2;
    }
  }
  const std::string at = sc.file + ": ";
  if (pubs > kMaxPublishers - kReservedPublishers)
    throw Error(at + "plugins: the scenario declares " + std::to_string(pubs) +
                " publishers; the iceoryx broker allows " + std::to_string(kMaxPublishers) +
                " machine-wide, of which catsim keeps " + std::to_string(kReservedPublishers) +
                " for the broker and tools (switch off per-robot topics you do not need)");
  if (subs > kMaxSubscribers - kReservedSubscribers)
    throw Error(at + "plugins: the scenario declares " + std::to_string(subs) +
                " subscribers; the iceoryx broker allows " + std::to_string(kMaxSubscribers) +
                " machine-wide, of which catsim keeps " + std::to_string(kReservedSubscribers) +
                " for the broker and tools");
  std::vector<ChannelDemand> list;
  for (auto& [k, v] : demand) list.push_back(v);
  PoolPlan plan = planPools(list);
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
