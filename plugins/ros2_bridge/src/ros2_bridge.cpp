// ros2_bridge: catsim channels <-> ROS 2 nodes over DDS, through catsim::ros2 (Cyclone DDS):
// every type by its SDK type info, in ROS 2's names, layout and CDR.
#include <catsim/bridge.hpp>
#include <catsim/msg/types.hpp>
#include <catsim/plugin.hpp>
#include <catsim/ros2/dds.hpp>
#include <catsim/strings.hpp>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <sstream>
#include <vector>

namespace msg = catsim::msg;
using catsim::Error;

namespace {

/// ROS 2's default QoS for a topic, as its nodes ask for it: /clock as rclcpp's ClockQoS
/// (best effort, keep last 1), sensor streams as SensorDataQoS (best effort, keep last 5),
/// /tf as tf2's listener (reliable, keep last 100), latched topics transient-local, the rest
/// rclcpp's default (reliable, volatile, keep last 10)
catsim::ros2::Qos qosFor(const std::string& topic, const msg::TypeInfo& type) {
  catsim::ros2::Qos q;
  std::string t = type.name;
  if (topic == "/clock") return {false, false, 1};
  if (topic == "/tf") return {true, false, 100};
  if (topic == "/tf_static" || topic == "/world/description" || topic == "/world/markers") return {true, true, 1};
  if (t == "sensor_msgs/LaserScan" || t == "sensor_msgs/PointCloud2" || t == "sensor_msgs/Image" ||
      t == "sensor_msgs/CameraInfo")
    return {false, false, 5};
  return q;
}

class Ros2Bridge {
 public:
  void configure(catsim::sdk::Context& ctx) {
    const auto& p = ctx.params();
    ctx_ = &ctx;
    catsim::ros2::ParticipantOptions po;
    int64_t domain = p.get<int>("domain_id");
    if (domain < 0) {
      const char* env = std::getenv("ROS_DOMAIN_ID");
      auto d = env && *env ? catsim::parseInt(env) : std::optional<int64_t>(0);
      if (!d || *d < 0 || *d > 232)
        throw Error("domain_id: $ROS_DOMAIN_ID is '" + catsim::printable(catsim::clip(env ? env : "", 40)) +
                    "', not a domain of 0 to 232");
      domain = *d;
    }
    po.domain = static_cast<uint32_t>(domain);
    std::string peers = p.get<std::string>("peers");
    bool peers_from_env = false;
    if (peers.empty())
      if (const char* env = std::getenv("ROS_STATIC_PEERS")) peers = env, peers_from_env = true;
    po.peers = catsim::splitWords(peers, ';');
    po.interface = p.get<std::string>("interface");
    if (po.interface.empty() && !po.peers.empty() &&
        std::all_of(po.peers.begin(), po.peers.end(), [](const std::string& a) { return a.rfind("127.", 0) == 0; }))
      po.interface = "127.0.0.1";  // every peer on this machine: loopback, which has no multicast

    const catsim::BridgeTopics topics = catsim::bridgeTopics(ctx, "to_ros2", "from_ros2");
    std::vector<catsim::sdk::RawPublisher> in_pubs;
    for (auto& [t, type] : topics.in) {
      try {
        in_pubs.push_back(ctx.advertiseRaw(t, *type));
      } catch (const Error& e) {
        throw Error("from_ros2: " + std::string(e.what()));
      }
    }
    try {
      participant_ = std::make_unique<catsim::ros2::Participant>(po);
    } catch (const Error& e) {
      std::string what = e.what();
      // the participant's own words, named by the parameter that gave them
      if (what.rfind("ros2: peer ", 0) == 0)
        throw Error(std::string(peers_from_env ? "peers (from $ROS_STATIC_PEERS): " : "peers: ") + what.substr(11));
      if (what.rfind("ros2: interface ", 0) == 0) throw Error("interface: " + what.substr(16));
      throw;
    }
    for (auto& [t, type] : topics.out) {
      auto o = std::make_unique<Out>();
      o->sub = ctx.subscribeRaw(t, *type);
      o->writer = participant_->writer(t, *type, qosFor(t, *type));
      outs_.push_back(std::move(o));
    }
    for (size_t k = 0; k < topics.in.size(); ++k) {
      auto in = std::make_unique<In>();
      in->topic = topics.in[k].first;
      in->type = topics.in[k].second;
      in->pub = std::move(in_pubs[k]);
      in->reader = participant_->reader(in->topic, *in->type, qosFor(in->topic, *in->type));
      ins_.push_back(std::move(in));
    }
    ctx.logInfo("ROS 2 domain " + std::to_string(po.domain) +
                (po.peers.empty() ? "" : ", peers " + catsim::join(po.peers)) + ": " + std::to_string(outs_.size()) +
                " topics to ROS 2, " + std::to_string(ins_.size()) + " from ROS 2");
  }

  void preStep(const catsim::sdk::StepInfo&) {
    // ROS 2 -> catsim: what has arrived; catsim -> ROS 2: every message since the last tick
    for (auto& in : ins_) {
      size_t size = 0;
      while (const void* m = in->reader.take(buf_, &size)) {
        if (size > kMaxFromRos2) {
          if (!in->oversize)
            ctx_->logWarn(in->topic + ": a message from ROS 2 of " + std::to_string(size) +
                          " B; messages from ROS 2 hold up to 64 KiB (dropped)");
          in->oversize = true;
          continue;
        }
        auto loan = in->pub.loan(size);
        std::memcpy(loan.data(), m, size);
        in->pub.publish(std::move(loan), size);
      }
      if (in->reader.malformed() > in->warned) {
        in->warned = in->reader.malformed();
        ctx_->logWarn(in->topic + ": a message from ROS 2 that is not a " + in->type->name +
                      " in ROS 2's layout (dropped)");
      }
    }
    for (auto& o : outs_)
      while (auto m = o->sub.take()) o->writer.write(m.data());
  }

  void shutdown() {
    outs_.clear();
    ins_.clear();
    participant_.reset();
  }

 private:
  struct Out {
    catsim::sdk::RawSubscriber sub;
    catsim::ros2::Participant::Writer writer;
  };
  struct In {
    std::string topic;
    const msg::TypeInfo* type{nullptr};
    catsim::sdk::RawPublisher pub;
    catsim::ros2::Participant::Reader reader;
    uint64_t warned{0};
    bool oversize{false};
  };
  static constexpr size_t kMaxFromRos2 = 65536;  // publishes_any's max_size
  catsim::sdk::Context* ctx_{nullptr};
  std::unique_ptr<catsim::ros2::Participant> participant_;
  std::vector<std::unique_ptr<Out>> outs_;
  std::vector<std::unique_ptr<In>> ins_;
  std::vector<uint64_t> buf_;
};

}  // namespace

CATSIM_PLUGIN(Ros2Bridge)
