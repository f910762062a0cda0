// ros2_bridge: catsim channels <-> ROS 2 nodes over DDS, through catsim::ros2 (Cyclone DDS):
// every type by its SDK type info, in ROS 2's names, layout and CDR.
#include <catsim/bridge.hpp>
#include <catsim/msg/types.hpp>
#include <catsim/plugin.hpp>
#include <catsim/ros2/dds.hpp>
#include <catsim/ros2/types.hpp>
#include <catsim/strings.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <thread>
#include <vector>

namespace msg = catsim::msg;
using catsim::Error;
using Clock = std::chrono::steady_clock;

// ROS time is the sim time plus 1 ns, as ros1_bridge sends it: a node's clock starts at the
// offset as the run attaches (time 0 is "no time yet" to rclpy and rospy alike)
constexpr int64_t kRosTimeOffsetNs = 1;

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
    po.node_name = p.get<std::string>("node_name");
    if (!catsim::rosName(po.node_name))
      throw Error("node_name: '" + catsim::printable(catsim::clip(po.node_name, 100)) +
                  "' is not a ROS node name (a letter, then letters, digits and _)");
    po.legacy_gid = p.get<std::string>("ros_distro") == "humble";
    lock_ = catsim::Lockstep::fromParams(p);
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
      o->topic = t;
      o->type = type;
      o->qos = qosFor(t, *type);
      o->sub = ctx.subscribeRaw(t, *type);
      o->writer = participant_->writer(t, *type, o->qos);
      if (t == "/clock")
        clock_ = std::move(o);
      else
        outs_.push_back(std::move(o));
    }
    for (size_t k = 0; k < topics.in.size(); ++k) {
      auto in = std::make_unique<In>();
      in->topic = topics.in[k].first;
      in->type = topics.in[k].second;
      in->dds_name = catsim::ros2::describe(*in->type).dds_name;
      in->pub = std::move(in_pubs[k]);
      in->reader = participant_->reader(in->topic, *in->type, qosFor(in->topic, *in->type));
      ins_.push_back(std::move(in));
    }
    participant_->announce();  // the node /catsim and its endpoints, for ROS 2's graph
    where_ = "domain " + std::to_string(po.domain) + (po.peers.empty() ? "" : ", peers " + catsim::join(po.peers));
    ctx.logInfo("ROS 2 " + where_ + ": " + std::to_string(outs_.size() + (clock_ ? 1 : 0)) + " topics to ROS 2, " +
                std::to_string(ins_.size()) + " from ROS 2" + (lock_.on ? ", in lock step" : ""));
    started_ = checked_ = Clock::now();
  }

  void preStep(const catsim::sdk::StepInfo& info) {
    watchGraph();
    // in lock step the run starts once every node that publishes a from_ros2 topic is there
    // and its readers of the bridged topics are matched, so none misses a message of the run
    if (lock_.on && !attached_) waitForNodes();
    pump();  // ROS 2 -> catsim: what has arrived
    bool period = lock_.due(info.sim_time_ns);
    // catsim -> ROS 2: every message since the last tick, and /clock last, so a node's timer on
    // /clock fires with this period's inputs already received
    for (auto& o : outs_)
      while (auto m = o->sub.take()) o->writer.write(m.data());
    if (period) {
      for (auto& in : ins_) in->used = in->arrived;
      waitForDelivery();
    }
    if (clock_) {
      bool tick = period;
      while (auto m = clock_->sub.take()) tick = true;
      if (tick) writeClock(info.sim_time_ns + kRosTimeOffsetNs);
    }
    if (period) waitForInputs(info);
  }

  void shutdown() {
    // the last tick's messages (published after this tick's pre_step) go out too, and the
    // reliable ones reach their readers before the participant leaves
    if (participant_) {
      for (auto& o : outs_)
        while (auto m = o->sub.take()) o->writer.write(m.data());
      for (auto& o : outs_)
        if (o->qos.reliable) o->writer.waitForAcks(0.2);
    }
    clock_.reset();
    outs_.clear();
    ins_.clear();
    participant_.reset();
  }

 private:
  struct Out {
    std::string topic;
    const msg::TypeInfo* type{nullptr};
    catsim::ros2::Qos qos;
    catsim::sdk::RawSubscriber sub;
    catsim::ros2::Participant::Writer writer;
  };
  struct In {
    std::string topic;
    const msg::TypeInfo* type{nullptr};
    std::string dds_name;  // its type's DDS name
    catsim::sdk::RawPublisher pub;
    catsim::ros2::Participant::Reader reader;
    uint64_t warned{0};
    bool oversize{false};
    uint64_t arrived{0}, used{0};
    bool skipping{false};  // missed a period (on_timeout: continue) until it answers again
  };

  void writeClock(int64_t ns) {
    msg::rosgraph_msgs::Clock c{msg::Time::fromNs(ns)};
    clock_->writer.write(&c);
    clock_ns_ = ns;
  }

  // ROS 2 -> catsim: every message that has arrived
  void pump() {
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
        ++in->arrived;
        in->skipping = false;  // it answers again
      }
      if (in->reader.malformed() > in->warned) {
        in->warned = in->reader.malformed();
        ctx_->logWarn(in->topic + ": a message from ROS 2 that is not a " + in->type->name +
                      " in ROS 2's layout (dropped)");
      }
    }
  }

  // once a second of wall time: a node that publishes another type on a from_ros2 topic (DDS
  // never matches it: its messages cannot come in) is named once; with no participant at all
  // after attach_timeout (free-running), one line says so and the run goes on
  void watchGraph() {
    if (Clock::now() - checked_ < std::chrono::seconds(1)) return;
    checked_ = Clock::now();
    checkTypes(participant_->discovered());
    if (!lock_.on && !alone_warned_ && Clock::now() - started_ > seconds(lock_.attach_s) &&
        participant_->participants() == 0) {
      alone_warned_ = true;
      ctx_->logWarn("no ROS 2 participant found in " + where_ + " within " + catsim::secondsText(lock_.attach_s) +
                    " s of wall time (attach_timeout); the run goes on, and a node that starts later joins it");
    }
  }

  void checkTypes(const std::vector<catsim::ros2::Endpoint>& graph) {
    for (auto& in : ins_) {
      const std::string& want = in->dds_name;
      for (auto& e : graph)
        if (e.writer && e.topic == "rt" + in->topic && e.type != want && wrong_.insert(e.guid).second)
          ctx_->logWarn(in->topic + ": a ROS 2 node publishes " + e.type + " on it; catsim's channel carries " + want +
                        " (its messages are not taken)");
    }
  }

  static Clock::duration seconds(double s) {
    return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
  }

  void waitForNodes() {
    auto deadline = Clock::now() + seconds(lock_.attach_s);
    std::string missing;
    for (;;) {
      pump();
      auto graph = participant_->discovered();
      checkTypes(graph);
      missing.clear();
      auto note = [&](const std::string& what) { missing += (missing.empty() ? "" : "; ") + what; };
      // the controllers: the participants that publish a from_ros2 topic in its type
      std::set<catsim::ros2::Guid> controllers;
      for (auto& in : ins_) {
        const std::string& want = in->dds_name;
        bool any = false;
        for (auto& e : graph)
          if (e.writer && e.topic == "rt" + in->topic && e.type == want) controllers.insert(e.participant), any = true;
        if (!any || in->reader.matched() == 0) note("no ROS 2 node publishes " + in->topic);
      }
      // each of their readers of a bridged topic matched by the bridge's writer
      auto check = [&](Out& o) {
        std::vector<catsim::ros2::Guid> matched = o.writer.matchedReaders();
        for (auto& e : graph)
          if (!e.writer && controllers.count(e.participant) && e.topic == "rt" + o.topic &&
              std::find(matched.begin(), matched.end(), e.guid) == matched.end())
            note("a ROS 2 node's reader of " + o.topic + " is not matched yet");
      };
      for (auto& o : outs_) check(*o);
      if (clock_) check(*clock_);
      if (missing.empty()) break;
      if (Clock::now() > deadline)
        throw Error("lockstep: " + missing + " (waited " + catsim::secondsText(lock_.attach_s) +
                    " s of wall time; attach_timeout)");
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    // every node's clock starts at the offset, then the matches just made settle on the nodes'
    // side too (a node's reader that has not matched the bridge's writer yet drops its messages)
    if (clock_) writeClock(kRosTimeOffsetNs);
    for (auto settle = Clock::now() + std::chrono::milliseconds(100); Clock::now() < settle;) {
      pump();
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    attached_ = true;
  }

  // every reliable reader has acknowledged what was sent so far, before the period's /clock
  void waitForDelivery() {
    auto deadline = Clock::now() + seconds(lock_.timeout_s);
    for (auto& o : outs_) {
      if (!o->qos.reliable) continue;
      double left = std::chrono::duration<double>(deadline - Clock::now()).count();
      if (left <= 0 || !o->writer.waitForAcks(left)) break;  // a node that stopped: waitForInputs says so
    }
  }

  void waitForInputs(const catsim::sdk::StepInfo& info) {
    auto deadline = Clock::now() + seconds(lock_.timeout_s);
    // the period's /clock again now and then while the node does not answer: /clock is best
    // effort (ROS 2's clock QoS), so one sent before the node's side had matched the bridge's
    // writer is lost, and the node's timer never fires for the period (on a loaded machine the
    // node matched later than the attach's settling allows, and the run stopped at its first
    // period). The same time again moves no ROS 2 timer
    auto again = Clock::now() + std::chrono::milliseconds(200);
    for (;;) {
      pump();
      bool all = true;
      for (auto& in : ins_) all &= in->arrived > in->used || in->skipping;
      if (all) return;
      const auto now = Clock::now();
      if (now > deadline) break;
      if (clock_ && clock_ns_ >= 0 && now > again) {
        writeClock(clock_ns_);
        again = now + std::chrono::milliseconds(200);
      }
      std::this_thread::sleep_for(std::chrono::microseconds(20));
    }
    std::string missing;
    for (auto& in : ins_)
      if (in->arrived <= in->used && !in->skipping) missing += (missing.empty() ? "" : ", ") + in->topic;
    char what[512];
    std::snprintf(what, sizeof what,
                  "lockstep: no message on %s from ROS 2 within %s s of wall time (period at %.3f s of sim time; did "
                  "the node stop?)",
                  missing.c_str(), catsim::secondsText(lock_.timeout_s).c_str(), info.simTime());
    if (lock_.stop_on_timeout) throw Error(what);
    ctx_->logWarn(std::string(what) + "; going on without it");
    for (auto& in : ins_)
      if (in->arrived <= in->used) in->skipping = true;
  }
  static constexpr size_t kMaxFromRos2 = 65536;  // publishes_any's max_size
  catsim::sdk::Context* ctx_{nullptr};
  int64_t clock_ns_{-1};  // the last /clock written (ROS time, ns)
  std::unique_ptr<catsim::ros2::Participant> participant_;
  std::vector<std::unique_ptr<Out>> outs_;
  std::unique_ptr<Out> clock_;
  std::vector<std::unique_ptr<In>> ins_;
  std::vector<uint64_t> buf_;
  std::set<catsim::ros2::Guid> wrong_;  // publishers of another type, named once
  std::string where_;
  bool attached_{false}, alone_warned_{false};
  catsim::Lockstep lock_;
  Clock::time_point started_, checked_;
};

}  // namespace

CATSIM_PLUGIN(Ros2Bridge)
