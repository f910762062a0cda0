// The broker's budget: the ports and shared memory a scenario needs, checked
// against what iceoryx has (limits.hpp) before the broker starts, and the
// memory pools sized from what the manifests declare.
#pragma once

#include "limits.hpp"

#include <cstdint>
#include <map>
#include <utility>
#include <vector>

namespace catsim::core {

struct Scenario;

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
  uint32_t mirror_queue{0};     ///< the test fixture's queue depth on every topic
};

/// the test fixture's queue on a channel of `max_size` bytes: `requested` (it reads outputs in
/// bulk after many ticks), but a few only of images and clouds (each holds a chunk)
inline uint32_t fixtureQueue(uint32_t requested, uint32_t max_size) {
  return isLarge(max_size) ? (requested < 4 ? requested : 4) : requested;
}

/// the pools a scenario needs; throws catsim::Error naming the scenario when it needs more
/// ports, pools or shared memory than the broker has
PoolPlan planBudget(const Scenario& sc, const BudgetOptions& opt);

}  // namespace catsim::core
