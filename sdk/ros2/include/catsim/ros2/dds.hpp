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

#include <array>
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
  /// the ROS 2 node the participant's endpoints belong to, announced on ros_discovery_info by
  /// announce() (so `ros2 node list` shows it)
  std::string node_name{"catsim"};
  std::string node_namespace{"/"};
  bool legacy_gid{false};  ///< ros_discovery_info's Gid as Humble has it (24 bytes; Iron and later: 16)
};

/// a DDS entity's GUID (what ROS 2 calls its gid)
using Guid = std::array<uint8_t, 16>;

/// an endpoint of another participant, as discovery announced it
struct Endpoint {
  Guid guid{}, participant{};
  std::string topic;  ///< the DDS topic name ("rt/ego/cmd_vel")
  std::string type;   ///< the DDS type name ("geometry_msgs::msg::dds_::Twist_")
  bool writer{false};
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
    /// the GUIDs of the readers matched so far
    [[nodiscard]] std::vector<Guid> matchedReaders() const;
    /// waits up to `seconds` (wall time) until every matched reliable reader has acknowledged
    /// every message written so far; false on the timeout
    bool waitForAcks(double seconds);
    [[nodiscard]] Guid guid() const;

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
    [[nodiscard]] Guid guid() const;

   private:
    friend class Participant;
    int32_t entity_{0};
    const msg::TypeInfo* type_{nullptr};
    uint64_t malformed_{0};
  };

  /// a writer of `topic` (a catsim channel name, "/ego/vel": on the wire "rt/ego/vel")
  Writer writer(const std::string& topic, const msg::TypeInfo& type, const Qos& qos);
  Reader reader(const std::string& topic, const msg::TypeInfo& type, const Qos& qos);

  /// the participant's GUID
  [[nodiscard]] Guid guid() const;
  /// publishes ros_discovery_info (rmw_dds_common's ParticipantEntitiesInfo: the node and every
  /// reader and writer made so far), reliable and transient-local as rmw does, so ROS 2's graph
  /// (`ros2 node list`, `ros2 topic info -v`) shows the node and its endpoints
  void announce();
  /// the endpoints of other participants discovery has announced and that are still there
  [[nodiscard]] std::vector<Endpoint> discovered();
  /// other participants discovered and still there
  [[nodiscard]] size_t participants();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace catsim::ros2
