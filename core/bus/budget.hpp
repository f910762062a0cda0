// The broker's budget: the ports and shared memory a scenario needs, checked
// against what iceoryx has (limits.hpp) before the broker starts, and the
// memory pools sized from what the manifests declare.
#pragma once

#include "limits.hpp"

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace catsim::core {

/// what one channel needs from the memory pools
struct ChannelDemand {
  uint32_t max_size{0};
  uint32_t history{0};
  uint32_t queued{0};  ///< sum of the queue depths of its subscribers in the host
};

struct PoolPlan {
  std::vector<std::pair<uint32_t, uint32_t>> pools;  ///< (payload bytes, chunk count), ascending
  uint64_t bytes{0};                                 ///< total payload memory
  /// the host's channels offered to other processes the pools keep room for, per chunk class
  std::map<uint32_t, uint32_t> offer_room;
  uint32_t offer_publishers{0}, listen_subscribers{0};  ///< broker ports offers and listens may take
  uint32_t graph_bytes{64 * 1024};                      ///< the largest /catsim/graph message
};

/// channels of one chunk class the pools keep room for at once, offered to other processes
inline constexpr uint32_t kOfferRoomSmall = 64;
inline constexpr uint32_t kOfferRoomLarge = 4;

/// sizes iceoryx memory pools from what the channels declare
PoolPlan planPools(const std::vector<ChannelDemand>& channels);

struct BudgetOptions {
  bool external_broker{false};  ///< pools belong to a running iox-roudi: no /dev/shm check
};

/// one instance's use of one channel, as the budget sees it
struct ChannelUse {
  std::string topic, type;
  uint32_t max_size{0};
  uint32_t history{0};            ///< a publisher's
  bool publishes{false};          ///< else it subscribes
  bool external{false};           ///< another process takes part in lock step: at the broker from the start
  size_t instance_name_bytes{0};  ///< the using instance's name, for the graph's size
};

/// what a run asks of the broker: every channel use, and the channels known only at run time
struct BudgetDemand {
  std::string origin;  ///< named in errors (the scenario's file)
  std::vector<ChannelUse> uses;
  std::vector<uint32_t> any_channels;  ///< max_size of each channel a player or bridge may open
};

/// the pools a run needs; throws catsim::Error naming `origin` when it needs more ports, pools
/// or shared memory than the broker has
PoolPlan planBudget(const BudgetDemand& demand, const BudgetOptions& opt);

}  // namespace catsim::core
