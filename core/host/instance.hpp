// One plugin instance inside the host, and the channel handles it holds: what
// the C-ABI adapter (host_api.cpp) hands plugins as opaque pointers.
#pragma once

#include "../bus/bus.hpp"
#include "../config/scenario.hpp"
#include "../plugin/loader.hpp"

#include <catsim/abi.h>

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>

namespace catsim::core {

class Host;

/// a publisher as a plugin holds it
struct PubHandle {
  // what every publish reads first, on one line
  Host* host{nullptr};
  LocalChannel* local{nullptr};  // pub's local channel (nullptr: a broker publisher), reached directly
  uint64_t seq{0};               // the next message's number on `local`
  uint32_t max_size{0};
  uint64_t count{0};
  uint64_t* topic_published{nullptr};  // every publish on this topic inside the host (&unwatched:
                                       // no plugin's runs_on watches the topic)
  uint64_t unwatched{0};               // the count of a topic nobody watches: on this line, where the
                                       // host's per-topic count costs a line more a publish
  /// hasSubscribers() as last asked: (readersChanged() then) << 1 | the answer; the bus's
  /// count (UINT64_MAX: ask the channel)
  std::atomic<uint64_t> subscribed{UINT64_MAX};
  const std::atomic<uint64_t>* readers_changed{nullptr};
  std::unique_ptr<Bus::Pub> pub;
  std::string topic;
  std::string type;
};

/// a subscriber as a plugin holds it
struct SubHandle {
  // what every take reads first, on one cache line
  Host* host;
  const std::atomic<uint32_t>* waiting{nullptr};  // the local queue's count (nullptr: ask the bus every take)
  std::atomic<bool> arrived{false};               // wait()'s hook heard an arrival: the next take asks the channel
  bool external{false};        // another process publishes it in lock step: ask the broker every tick
  LocalQueue* local{nullptr};  // sub's local queue (nullptr: a broker subscriber)
  std::unique_ptr<Bus::Sub> sub;
  std::string topic;
  std::string type;
  // wait(): woken by an arrival
  std::mutex wait_m;
  std::condition_variable wait_cv;
  bool hooked{false};
};

struct Instance {
  Host* host;
  InstanceSpec spec;
  LoadedPlugin plugin;
  void* self{nullptr};
  bool configured{false};        // its configure ran (so its shutdown runs)
  std::string* log_to{nullptr};  // a shutdown on a thread of its own: its lines kept here, printed after in order
  uint64_t seed{0};
  uint32_t any_subscriptions{0};           // channels it subscribed to with subscribes_any
  std::vector<const void*> hot;            // its scheduler task's lines to prefetch (refreshHot)
  std::map<std::string, PubHandle*> pubs;  // by resolved topic
  std::map<std::string, SubHandle*> subs;
  std::deque<std::string> resolved_cache;  // strings returned through the C ABI (stable addresses)
  std::deque<TopicSpec> owned_specs;       // specs this instance made for itself (stable addresses)

  /// the first place in spec.publishes (or subscribes) of each name a plugin may ask for: a
  /// physics plugin of 1000 cars declares 5000 topics and asks for each (rebuilt when the
  /// list grows)
  struct TopicIndex {
    size_t built_for{SIZE_MAX};
    std::unordered_map<std::string, size_t> declared;  // declared name (not per vehicle)
    std::unordered_map<std::string, size_t> name;      // resolved name
  };
  const TopicIndex& topicIndex(bool publishes) {
    auto& list = publishes ? spec.publishes : spec.subscribes;
    TopicIndex& ix = index_[publishes ? 0 : 1];
    if (ix.built_for != list.size()) {
      ix.declared.clear();
      ix.name.clear();
      for (size_t i = 0; i < list.size(); ++i) {
        if (!list[i].spec->per_vehicle) ix.declared.emplace(list[i].declared, i);
        ix.name.emplace(list[i].name, i);
      }
      ix.built_for = list.size();
    }
    return ix;
  }

 private:
  TopicIndex index_[2];
};

/// the table of host services every instance receives (catsim_host_api_t); `ctx` is its Instance
const catsim_host_api_t* hostApiTable();

}  // namespace catsim::core
