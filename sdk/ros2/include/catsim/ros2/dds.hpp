// A ROS 2 participant without ROS 2: catsim's messages on Eclipse Cyclone DDS under ROS 2's
// names (rt/<topic>, <pkg>::msg::dds_::<Type>_), in ROS 2's CDR, with each type's REP-2011 hash
// in the endpoints' USER_DATA. Discovery on a domain id, by unicast peers where a network has no
// multicast (a machine's loopback).
//
//   catsim::ros2::Participant p({.domain = 0, .peers = {"127.0.0.1"}});
//   auto w = p.writer("/ego/vel", info, catsim::ros2::Qos{});
//   w.write(chunk);
//   auto r = p.reader("/ego/cmd_vel", twist_info, catsim::ros2::Qos{});
//   std::vector<uint64_t> buf;
//   while (const void* m = r.take(buf)) use(m);
#pragma once

#include <catsim/msg/core.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace catsim::ros2 {

/// what a participant needs to find its peers
struct ParticipantOptions {
  uint32_t domain{0};              ///< ROS_DOMAIN_ID: 0 to 232
  std::vector<std::string> peers;  ///< unicast IPv4 addresses (none: multicast discovery)
  std::string interface;           ///< the IPv4 address of the network interface ("": Cyclone's choice)
};

/// a topic's QoS, as ROS 2 names its profiles
struct Qos {
  bool reliable{true};          ///< false: best effort (ROS 2's sensor-data profile)
  bool transient_local{false};  ///< late joiners get the last `depth` (a latched topic)
  uint32_t depth{10};           ///< keep last
};

class Participant {
 public:
  /// throws catsim::Error ("ros2: ...", one line) for a domain out of 0..232, a peer or
  /// interface that is not an IPv4 address, or Cyclone refusing
  explicit Participant(const ParticipantOptions& options);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  class Writer {
   public:
    /// publishes a message in catsim's chunk layout
    void write(const void* chunk);
    /// ROS 2 readers matched so far
    [[nodiscard]] uint32_t matched() const;

   private:
    friend class Participant;
    int32_t entity_{0};
    const msg::TypeInfo* type_{nullptr};
  };

  class Reader {
   public:
    /// the next message, decoded into `buf` (chunk layout; `size` gets its bytes), or nullptr
    /// when none is waiting; a malformed one is skipped and counted
    const void* take(std::vector<uint64_t>& buf, size_t* size = nullptr);
    [[nodiscard]] uint32_t matched() const;
    [[nodiscard]] uint64_t malformed() const { return malformed_; }

   private:
    friend class Participant;
    int32_t entity_{0};
    const msg::TypeInfo* type_{nullptr};
    uint64_t malformed_{0};
  };

  /// a writer of `topic` (a catsim channel name, "/ego/vel": on the wire "rt/ego/vel")
  Writer writer(const std::string& topic, const msg::TypeInfo& type, const Qos& qos);
  Reader reader(const std::string& topic, const msg::TypeInfo& type, const Qos& qos);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace catsim::ros2
