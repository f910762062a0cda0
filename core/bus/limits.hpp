// Every limit of iceoryx 2.0.3 as Debian builds it, in one place: the kernel
// checks a scenario against these before iceoryx sees a request (iceoryx
// aborts or silently truncates past them).
#pragma once

#include <cstddef>
#include <cstdint>

namespace catsim::core {

/// longest service, instance, event or runtime name (iox::capro::IdString_t; longer ones are truncated)
inline constexpr size_t kMaxNameLength = 100;
/// publisher and subscriber ports, machine-wide
inline constexpr uint32_t kMaxPublishers = 512;
inline constexpr uint32_t kMaxSubscribers = 1024;
/// memory pools of one shared-memory segment
inline constexpr uint32_t kMaxMemPools = 32;
/// a subscriber's queue and a publisher's history
inline constexpr uint32_t kMaxQueue = 256;
inline constexpr uint32_t kMaxHistory = 16;

/// ports kept free for the broker's own services and for tools that attach
inline constexpr uint32_t kReservedPublishers = 16;
inline constexpr uint32_t kReservedSubscribers = 32;
/// what an outside subscriber (a tool) may hold of a channel: its queue (the oldest dropped
/// beyond) plus the one message it reads; the pools keep room for kToolsPerChannel such
/// subscribers that stop taking messages (killed, suspended, slow), so they never starve the host
inline constexpr uint32_t kToolQueue = 16;
inline constexpr uint32_t kToolQueueLarge = 4;  // messages whose chunks are kLargeChunk or more
inline constexpr uint32_t kLargeChunk = 16 * 1024;
/// megabyte messages (a big scenario's graph, world and static transforms, latched and seldom
/// published): a tool queues one. Each chunk of the broker's pools is zeroed as the broker
/// starts, so their room is what a host's start costs (a signal waits for it): a 2000-car
/// ring's pools were 262 MiB, most of them room for tools' queues of such messages
inline constexpr uint32_t kToolQueueHuge = 1;
inline constexpr uint32_t kHugeChunk = 1024 * 1024;
inline constexpr uint32_t kToolsPerChannel = 4;
inline constexpr uint32_t kToolsPerLargeChannel = 2;

/// the chunk a message of `max_size` bytes takes: a power of two of at least 256 bytes
/// holding it and catsim's header (the memory pools are made of such classes)
inline constexpr uint32_t chunkClass(uint32_t max_size) {
  uint64_t need = uint64_t{max_size} + 64, cls = 256;
  while (cls < need) cls *= 2;
  return static_cast<uint32_t>(cls);
}
/// scans, paths, clouds, images: chunks of 16 KiB and more, of which few are kept anywhere
inline constexpr bool isLarge(uint32_t max_size) {
  return chunkClass(max_size) >= kLargeChunk;
}
/// the queue an outside subscriber of messages of `max_size` bytes gets
inline constexpr uint32_t toolQueue(uint32_t max_size) {
  return chunkClass(max_size) >= kHugeChunk ? kToolQueueHuge : isLarge(max_size) ? kToolQueueLarge : kToolQueue;
}

/// the broker's management segment (port tables) comes on top of the pools
inline constexpr uint64_t kManagementBytes = 80ull << 20;

}  // namespace catsim::core
