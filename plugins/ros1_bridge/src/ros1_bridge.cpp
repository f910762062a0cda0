// ros1_bridge: catsim channels <-> a ROS 1 master, in ROS 1 serialisation (roscpp's
// ShapeShifter carries any type by its name, MD5 and definition, which every catsim type has).
#include <algorithm>
#include <catsim/bridge.hpp>
#include <catsim/msg/rosgraph_msgs.hpp>
#include <catsim/msg/types.hpp>
#include <catsim/msg/wire.hpp>
#include <catsim/plugin.hpp>
#include <catsim/strings.hpp>

#include <ros/callback_queue.h>
#include <ros/network.h>
#include <ros/ros.h>
#include <topic_tools/shape_shifter.h>
#include <xmlrpcpp/XmlRpc.h>

#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <thread>
#include <vector>

namespace msg = catsim::msg;
using catsim::Error;
using Clock = std::chrono::steady_clock;

// ROS time is the sim time plus 1 ns. rospy counts time 0 as "no time yet": a rospy.Timer or
// rospy.Rate made then sleeps from the first /clock it hears, so with /clock at the periods
// themselves its first command came a period late and lock step waited for it in vain. With
// the offset (and /clock at 1 ns as the run starts) a node's first period ends at the first
// period's /clock whether it is rospy or roscpp, made before or after the clock started.
constexpr int64_t kRosTimeOffsetNs = 1;

namespace {

// every call to the master or a node has a wall-time limit: a master that accepts the
// connection and never answers cannot hang the host (roscpp's own calls wait for ever)
constexpr double kCallTimeoutS = 2.0;

/// an XML-RPC call that gives up after `timeout_s` of wall time; false when it failed or
/// timed out (`result` then holds nothing)
bool timedExecute(XmlRpc::XmlRpcClient& client, const std::string& method, const XmlRpc::XmlRpcValue& args,
                  XmlRpc::XmlRpcValue& result, double timeout_s = kCallTimeoutS) {
  if (!client.executeNonBlock(method.c_str(), args)) return false;
  auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  while (Clock::now() < deadline) {
    client._disp.work(0.02);  // the client's own dispatcher: up to 20 ms of its socket's events
    if (client.executeCheckDone(result)) return result.valid() && !client.isFault();
  }
  client.close();  // timed out: the next call starts a fresh connection
  return false;
}

bool timedCall(const std::string& host, uint32_t port, const std::string& method, const XmlRpc::XmlRpcValue& args,
               XmlRpc::XmlRpcValue& result, double timeout_s = kCallTimeoutS) {
  XmlRpc::XmlRpcClient client(host.c_str(), static_cast<int>(port), "/");
  bool ok = timedExecute(client, method, args, result, timeout_s);
  client.close();
  return ok;
}

/// host and port of an http://HOST:PORT[/] URI; false for anything else
bool splitUri(const std::string& uri, std::string& host, uint32_t& port) {
  std::string rest;
  if (uri.rfind("http://", 0) == 0)
    rest = uri.substr(7);
  else
    return false;
  if (!rest.empty() && rest.back() == '/') rest.pop_back();
  size_t colon = rest.rfind(':');
  if (colon == std::string::npos || colon == 0) return false;
  host = rest.substr(0, colon);
  for (char c : host)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_')) return false;
  auto p = catsim::parseInt(rest.substr(colon + 1));
  if (!p || *p < 1 || *p > 65535) return false;
  port = static_cast<uint32_t>(*p);
  return true;
}

// the master, asked with a time limit (the payload of a [code, status, payload] answer)
struct Master {
  std::string uri, host;
  uint32_t port{0};
  bool call(const std::string& method, XmlRpc::XmlRpcValue& args, XmlRpc::XmlRpcValue& payload) const {
    XmlRpc::XmlRpcValue r;
    if (!timedCall(host, port, method, args, r)) return false;
    if (r.getType() != XmlRpc::XmlRpcValue::TypeArray || r.size() < 3 || static_cast<int>(r[0]) != 1) return false;
    payload = r[2];
    return true;
  }
};

// the nodes the master lists on each side of each topic, but this process
struct Graph {
  std::map<std::string, std::set<std::string>> publishers, subscribers;
};

bool systemState(const Master& m, Graph& g) {
  XmlRpc::XmlRpcValue args, payload;
  args[0] = ros::this_node::getName();
  if (!m.call("getSystemState", args, payload)) return false;
  const std::string self = ros::this_node::getName();
  try {
    for (int side = 0; side < 2 && side < payload.size(); ++side)
      for (int i = 0; i < payload[side].size(); ++i) {
        auto& entry = payload[side][i];
        auto& nodes = (side == 0 ? g.publishers : g.subscribers)[static_cast<std::string>(entry[0])];
        for (int j = 0; j < entry[1].size(); ++j)
          if (static_cast<std::string>(entry[1][j]) != self) nodes.insert(static_cast<std::string>(entry[1][j]));
      }
  } catch (const XmlRpc::XmlRpcException&) {
    return false;
  }
  return true;
}

bool nodeAddress(const Master& m, const std::string& node, std::string& host, uint32_t& port) {
  XmlRpc::XmlRpcValue args, payload;
  args[0] = ros::this_node::getName();
  args[1] = node;
  if (!m.call("lookupNode", args, payload) || payload.getType() != XmlRpc::XmlRpcValue::TypeString) return false;
  return splitUri(static_cast<std::string>(payload), host, port);
}

// a node the master still lists after it died (SIGKILL) answers nothing at its XML-RPC address
bool nodeAnswers(const Master& m, const std::string& node) {
  std::string host;
  uint32_t port = 0;
  if (!nodeAddress(m, node, host, port)) return false;
  XmlRpc::XmlRpcValue a, r;
  a[0] = ros::this_node::getName();
  try {
    return timedCall(host, port, "getPid", a, r) && r.getType() == XmlRpc::XmlRpcValue::TypeArray && r.size() >= 1 &&
           static_cast<int>(r[0]) == 1;
  } catch (const XmlRpc::XmlRpcException&) {
    return false;
  }
}

// the type a node says it publishes on a topic ("" if it does not answer or does not say)
std::string publishedType(const Master& m, const std::string& node, const std::string& topic) {
  std::string host;
  uint32_t port = 0;
  if (!nodeAddress(m, node, host, port)) return "";
  XmlRpc::XmlRpcValue a, r;
  a[0] = ros::this_node::getName();
  std::string type;
  try {
    if (timedCall(host, port, "getPublications", a, r) && r.getType() == XmlRpc::XmlRpcValue::TypeArray &&
        r.size() >= 3)
      for (int i = 0; i < r[2].size(); ++i)
        if (static_cast<std::string>(r[2][i][0]) == topic) type = static_cast<std::string>(r[2][i][1]);
  } catch (const XmlRpc::XmlRpcException&) {
  }
  return type;
}

// the manifest's publishes_any max_size: commands and small messages (the broker's pools are
// sized for it at start, so a larger bound costs start-up time for every run)
constexpr size_t kMaxFromRos = 65536;

using catsim::rosName;
std::string seconds(double s) {
  return catsim::secondsText(s);
}

class Ros1Bridge {
 public:
  void configure(catsim::sdk::Context& ctx) {
    const auto& p = ctx.params();
    ctx_ = &ctx;
    uri_ = p.get<std::string>("master_uri");
    bool uri_from_env = false;
    if (uri_.empty()) {
      const char* env = std::getenv("ROS_MASTER_URI");
      uri_from_env = env && *env;
      uri_ = uri_from_env ? env : "http://localhost:11311";
    }
    // every parameter is checked before roscpp sees it: roscpp aborts (or traps) on a bad one
    master_.uri = uri_;
    if (!splitUri(uri_, master_.host, master_.port))
      throw Error(std::string(uri_from_env ? "master_uri (from $ROS_MASTER_URI)" : "master_uri") + ": '" +
                  catsim::printable(catsim::clip(uri_, 100)) +
                  "' is not a ROS master URI (http://HOST:PORT, port 1 to 65535)");
    std::string node = p.get<std::string>("node_name");
    if (!rosName(node))
      throw Error("node_name: '" + catsim::printable(catsim::clip(node, 100)) +
                  "' is not a ROS node name (a letter, then letters, digits and _)");
    lock_ = catsim::Lockstep::fromParams(p);
    stop_on_master_lost_ = p.get<std::string>("on_master_lost") == "stop";
    auto queue = static_cast<uint32_t>(p.get<int>("queue_size"));

    // the channels out and in, with their types (subscribes_all lists every channel of the run)
    const catsim::BridgeTopics topics = catsim::bridgeTopics(ctx, "to_ros", "from_ros");
    std::map<std::string, const msg::TypeInfo*> channels;
    std::vector<std::string> out_topics, in_topics;
    for (auto& [t, ti] : topics.out) out_topics.push_back(t), channels[t] = ti;
    for (auto& [t, ti] : topics.in) in_topics.push_back(t), channels[t] = ti;
    // the catsim side of every from_ros channel before roscpp starts (a channel that a plugin
    // of the run publishes, or the host's own, is refused here)
    std::vector<catsim::sdk::RawPublisher> in_pubs;
    for (auto& t : in_topics) {
      try {
        in_pubs.push_back(ctx.advertiseRaw(t, *channels[t]));
      } catch (const Error& e) {
        throw Error("from_ros: " + std::string(e.what()));
      }
    }

    // the master answers (within the wait), before roscpp is started on it
    auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                       std::chrono::duration<double>(p.get<double>("wait_for_master")));
    for (;;) {
      XmlRpc::XmlRpcValue args, payload;
      args[0] = "/catsim_probe";
      if (master_.call("getPid", args, payload)) break;
      if (Clock::now() >= deadline)
        throw Error("master_uri: no ROS master answers at " + uri_ + " within " + seconds(kCallTimeoutS) +
                    " s (start roscore, or set wait_for_master)");
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }

    // roscpp: one node per process, its callbacks run here, in lock step with the host
    ros::M_string remap{{"__master", uri_}};
    ros::init(remap, node,
              ros::init_options::NoSigintHandler | ros::init_options::NoRosout | ros::init_options::AnonymousName);
    ros_started_ = true;
    nh_ = std::make_unique<ros::NodeHandle>();
    nh_->setCallbackQueue(&queue_);
    if (p.get<bool>("use_sim_time")) {
      XmlRpc::XmlRpcValue args, payload;
      args[0] = ros::this_node::getName();
      args[1] = "/use_sim_time";
      // what it was, for the run's end (as roslaunch's parameters go with it)
      XmlRpc::XmlRpcValue before;
      had_sim_time_ = master_.call("getParam", args, before);
      if (had_sim_time_) sim_time_before_ = before;
      set_sim_time_ = true;
      args[2] = true;
      if (!master_.call("setParam", args, payload))
        throw Error("master_uri: the ROS master at " + uri_ + " did not answer setParam /use_sim_time within " +
                    seconds(kCallTimeoutS) + " s");
    }

    for (auto& t : out_topics) {
      auto o = std::make_unique<Out>();
      o->topic = t;
      o->type = channels[t];
      o->sub = ctx.subscribeRaw(t, *o->type);
      o->ss.morph(o->type->md5, o->type->name, o->type->definition, "false");
      Out* raw = o.get();
      ros::AdvertiseOptions opts(
          t, queue, o->type->md5, o->type->name, o->type->definition,
          [raw](const ros::SingleSubscriberPublisher& s) { raw->connected.insert(s.getSubscriberName()); },
          [raw](const ros::SingleSubscriberPublisher& s) { raw->connected.erase(s.getSubscriberName()); });
      // latched: a node that connects late still gets the newest clock and world
      opts.latch = t == "/clock" || t == "/world/description" || t == "/tf_static" || t == "/world/markers";
      opts.callback_queue = &queue_;
      o->pub = nh_->advertise(opts);
      if (t == "/clock")
        clock_ = std::move(o);
      else
        outs_.push_back(std::move(o));
    }
    for (size_t k = 0; k < in_topics.size(); ++k) {
      const std::string& t = in_topics[k];
      auto in = std::make_unique<In>();
      in->topic = t;
      in->type = channels[t];
      in->pub = std::move(in_pubs[k]);
      In* raw = in.get();
      // the channel's type in the connection header, so a publisher of another type is refused
      // (a "*" subscriber would take the first publisher's type and refuse the right one after)
      ros::SubscribeOptions opts;
      opts.initByFullCallbackType<const ros::MessageEvent<topic_tools::ShapeShifter const>&>(
          t, queue, [this, raw](const ros::MessageEvent<topic_tools::ShapeShifter const>& e) { received(*raw, e); });
      opts.md5sum = in->type->md5;
      opts.datatype = in->type->name;
      opts.transport_hints = ros::TransportHints().tcpNoDelay();
      in->sub = nh_->subscribe(opts);
      ins_.push_back(std::move(in));
    }
    ctx.logInfo("ROS master " + uri_ + ": " + std::to_string(outs_.size() + (clock_ ? 1 : 0)) + " topics to ROS, " +
                std::to_string(ins_.size()) + " from ROS" + (lock_.on ? ", in lock step" : ""));
    master_checked_ = Clock::now();
  }

  void preStep(const catsim::sdk::StepInfo& info) {
    watchMaster();
    // in lock step the run starts once every ROS node on a bridged topic is connected, so
    // none misses a message of the run
    if (lock_.on && !attached_) waitForNodes();
    // ROS -> catsim: what has arrived (late answers, or every message when not in lock step)
    queue_.callAvailable(ros::WallDuration(0));
    bool period = lock_.due(info.sim_time_ns);
    // catsim -> ROS: every message since the last tick, as ROS 1 bytes, and /clock last, so
    // a node's timer on /clock fires with this tick's inputs already received
    for (auto& o : outs_)
      while (auto m = o->sub.take()) forward(*o, m.data());
    if (period) {
      for (auto& in : ins_) in->used = in->arrived;
    }
    if (period) waitForDelivery();
    if (clock_) {
      bool tick = period;
      while (auto m = clock_->sub.take()) tick = true;
      if (tick) {
        msg::rosgraph_msgs::Clock c{msg::Time::fromNs(info.sim_time_ns + kRosTimeOffsetNs)};
        forward(*clock_, &c);
      }
    }
    if (period) waitForInputs(info);
  }

  void shutdown() {
    if (!ros_started_) return;  // refused before roscpp started: nothing of it to stop
    // the last tick's messages (published after this tick's pre_step) go out too, and what
    // roscpp still queues for subscribers leaves before the links close
    for (auto& o : outs_)
      while (auto m = o->sub.take()) forward(*o, m.data());
    if (ros::isStarted()) std::this_thread::sleep_for(std::chrono::milliseconds(200));
    for (auto& o : outs_) o->pub.shutdown();
    if (clock_) clock_->pub.shutdown();
    for (auto& in : ins_) in->sub.shutdown();
    // /use_sim_time back to what it was before the run (unset if it was not set): a node
    // started after catsim ends runs on wall time again
    if (set_sim_time_ && !master_lost_) {
      XmlRpc::XmlRpcValue args, payload;
      args[0] = ros::this_node::getName();
      args[1] = "/use_sim_time";
      if (had_sim_time_) {
        args[2] = sim_time_before_;
        (void)master_.call("setParam", args, payload);
      } else {
        (void)master_.call("deleteParam", args, payload);
      }
    }
    nh_.reset();
    ros::shutdown();
  }

 private:
  struct Out {
    std::string topic;
    const msg::TypeInfo* type{nullptr};
    catsim::sdk::RawSubscriber sub;
    topic_tools::ShapeShifter ss;
    ros::Publisher pub;
    std::set<std::string> connected;  // subscriber nodes with a link up
    int64_t sent{0};                  // messages published (a latched one counts again for a new link)
  };
  // a node that publishes a from_ros topic (a controller): before a period's /clock goes out,
  // the bridge asks it (getBusStats) until it has received every input message forwarded so
  // far, so its timer on /clock always computes with the period's inputs
  struct Peer {
    std::string name;
    std::unique_ptr<XmlRpc::XmlRpcClient> rpc;
    std::map<std::string, Out*> topics;   // the bridged topics it subscribes to
    std::map<std::string, int64_t> base;  // sent - received as it joined (a latched message)
    bool gone{false};
  };
  struct In {
    std::string topic;
    const msg::TypeInfo* type{nullptr};
    catsim::sdk::RawPublisher pub;
    ros::Subscriber sub;
    uint64_t arrived{0}, used{0};
    bool skipping{false};                      // missed a period (on_timeout: continue) until it answers again
    std::set<std::string> wrong;               // nodes already warned about
    std::map<std::string, std::string> types;  // publisher node -> the type it says it publishes
    std::string from;                          // the node of the last message
  };

  void forward(Out& o, const void* data) {
    wire_.clear();
    msg::serialize(*o.type, data, wire_);
    ros::serialization::IStream s(reinterpret_cast<uint8_t*>(wire_.data()), static_cast<uint32_t>(wire_.size()));
    o.ss.read(s);
    o.pub.publish(o.ss);
    ++o.sent;
  }

  // what a peer has received of each bridged topic, as roscpp counts it (just before it queues
  // the callback); false if it does not answer or does not count messages (rospy)
  static bool peerReceived(Peer& peer, std::map<std::string, int64_t>& received) {
    XmlRpc::XmlRpcValue a, r;
    a[0] = ros::this_node::getName();
    try {
      if (!timedExecute(*peer.rpc, "getBusStats", a, r) || r.getType() != XmlRpc::XmlRpcValue::TypeArray ||
          r.size() < 2)
        return false;
      // roscpp answers [publications, subscriptions, services] (its status code is
      // overwritten by the payload); the protocol says [code, status, payload]
      XmlRpc::XmlRpcValue* stats = &r;
      if (r[0].getType() == XmlRpc::XmlRpcValue::TypeInt) {
        if (static_cast<int>(r[0]) != 1 || r.size() < 3) return false;
        stats = &r[2];
      }
      auto& subs = (*stats)[1];
      for (int i = 0; i < subs.size(); ++i) {
        auto& links = subs[i][1];
        int64_t n = 0;
        for (int j = 0; j < links.size(); ++j) {
          if (links[j].size() < 5) return false;  // [id, bytes, drops, connected]: no message count
          n += static_cast<int>(links[j][2]);
        }
        received[static_cast<std::string>(subs[i][0])] += n;
      }
      return true;
    } catch (const XmlRpc::XmlRpcException&) {
      return false;
    }
  }

  // every controller has received what was sent so far, before the period's /clock goes out
  void waitForDelivery() {
    auto deadline =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(lock_.timeout_s));
    for (auto& peer : peers_) {
      while (!peer.gone) {
        std::map<std::string, int64_t> received;
        if (!peerReceived(peer, received)) {
          peer.gone = true;  // it stopped (waitForInputs says so) or cannot tell: no wait for it
          break;
        }
        bool all = true;
        for (auto& [topic, out] : peer.topics) all &= received[topic] + peer.base[topic] >= out->sent;
        if (all || Clock::now() > deadline) break;
        std::this_thread::sleep_for(std::chrono::microseconds(50));
      }
    }
  }

  void waitForNodes() {
    auto start = Clock::now();
    auto deadline = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(lock_.attach_s));
    std::set<std::string> dead;
    std::string missing;
    for (auto asked = start - std::chrono::seconds(1);;) {
      queue_.callAvailable(ros::WallDuration(0.001));
      if (Clock::now() - asked < std::chrono::milliseconds(50)) continue;
      asked = Clock::now();
      Graph g;
      if (!systemState(master_, g)) throw Error("master_uri: the ROS master at " + uri_ + " stopped answering");
      missing.clear();
      auto note = [&](const std::string& what) { missing += (missing.empty() ? "" : "; ") + what; };
      for (auto& in : ins_) {
        size_t right = checkTypes(*in, g);
        if (right == 0 || in->sub.getNumPublishers() < right) note("no ROS node publishes " + in->topic);
      }
      bool late = Clock::now() - start > std::chrono::seconds(1);
      auto check = [&](Out& o) {
        for (auto& node : g.subscribers[o.topic])
          if (!o.connected.count(node) && !dead.count(node)) {
            if (late && !nodeAnswers(master_, node)) {
              dead.insert(node);  // registered, but gone: the master has not noticed
              continue;
            }
            note(node + " is not connected to " + o.topic);
          }
      };
      for (auto& o : outs_) check(*o);
      if (clock_) check(*clock_);
      if (missing.empty()) break;
      if (Clock::now() > deadline)
        throw Error("lockstep: " + missing + " (waited " + seconds(lock_.attach_s) +
                    " s of wall time; attach_timeout)");
    }
    // every node's clock starts (at the offset: rospy counts time 0 as no time yet), then the
    // links just made finish their handshakes (a node's first command must not be lost)
    if (clock_) {
      msg::rosgraph_msgs::Clock c{msg::Time::fromNs(kRosTimeOffsetNs)};
      forward(*clock_, &c);
    }
    for (auto settle = Clock::now() + std::chrono::milliseconds(100); Clock::now() < settle;)
      queue_.callAvailable(ros::WallDuration(0.005));
    // the controllers: the nodes that publish a from_ros topic, with what they take from us
    Graph g;
    systemState(master_, g);
    std::set<std::string> controllers;
    for (auto& in : ins_)
      for (auto& node : g.publishers[in->topic])
        if (!dead.count(node)) controllers.insert(node);
    for (auto& node : controllers) {
      Peer peer;
      peer.name = node;
      std::string host;
      uint32_t port = 0;
      if (!nodeAddress(master_, node, host, port)) continue;
      peer.rpc = std::make_unique<XmlRpc::XmlRpcClient>(host.c_str(), static_cast<int>(port), "/");
      for (auto& o : outs_)
        if (g.subscribers[o->topic].count(node)) peer.topics[o->topic] = o.get();
      std::map<std::string, int64_t> received;
      if (peer.topics.empty() || !peerReceived(peer, received)) continue;
      for (auto& [topic, out] : peer.topics) peer.base[topic] = out->sent - received[topic];
      peers_.push_back(std::move(peer));
    }
    attached_ = true;
  }

  void waitForInputs(const catsim::sdk::StepInfo& info) {
    auto deadline =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(lock_.timeout_s));
    for (;;) {
      bool all = true;
      for (auto& in : ins_) all &= in->arrived > in->used || in->skipping;
      if (all) break;
      if (Clock::now() > deadline) {
        std::string missing;
        for (auto& in : ins_)
          if (in->arrived <= in->used && !in->skipping) {
            missing += (missing.empty() ? "" : ", ") + in->topic;
            if (!in->from.empty()) missing += " (last from " + in->from + ")";
          }
        char what[512];
        std::snprintf(what, sizeof what,
                      "lockstep: no message on %s from ROS within %s s of wall time (period at %.3f s of sim time; did "
                      "the node stop?)",
                      missing.c_str(), seconds(lock_.timeout_s).c_str(), info.simTime());
        if (lock_.stop_on_timeout) throw Error(what);
        ctx_->logWarn(std::string(what) + "; going on without it");
        for (auto& in : ins_)
          if (in->arrived <= in->used) in->skipping = true;
        break;
      }
      queue_.callAvailable(ros::WallDuration(0.0005));
    }
  }

  void watchMaster() {
    // once a second of wall time: a master that went away leaves the nodes' links up, but no
    // node can join (or leave) any more; a node that publishes another type on a from_ros
    // topic is refused by roscpp's handshake, so it is found here and named
    if (master_lost_ || Clock::now() - master_checked_ < std::chrono::seconds(1)) return;
    master_checked_ = Clock::now();
    Graph g;
    if (systemState(master_, g)) {
      for (auto& in : ins_) checkTypes(*in, g);
      return;
    }
    master_lost_ = true;
    std::string what = "the ROS master at " + uri_ + " stopped answering";
    if (stop_on_master_lost_) throw Error(what + " (on_master_lost: stop)");
    ctx_->logWarn(what + "; connected nodes go on, new ones cannot join (on_master_lost: continue)");
  }

  // the publishers of `in` that publish its type (each node asked once; others warned about)
  size_t checkTypes(In& in, Graph& g) {
    size_t right = 0;
    for (auto& node : g.publishers[in.topic]) {
      auto it = in.types.find(node);
      if (it == in.types.end()) {
        std::string type = publishedType(master_, node, in.topic);
        if (type.empty()) continue;  // gone (the master has not noticed), or not yet there
        it = in.types.emplace(node, type).first;
      }
      if (it->second == in.type->name) {
        ++right;
        continue;
      }
      if (in.wrong.insert(node).second)
        ctx_->logWarn(in.topic + ": " + node + " publishes " + it->second + "; catsim's channel carries " +
                      in.type->name + " (its messages are refused)");
    }
    return right;
  }

  void received(In& in, const ros::MessageEvent<topic_tools::ShapeShifter const>& e) {
    const auto& m = *e.getConstMessage();
    std::string node = e.getPublisherName();
    if (m.getMD5Sum() != in.type->md5 && m.getMD5Sum() != "*") {
      if (in.wrong.insert(node).second)
        ctx_->logWarn(in.topic + ": " + node + " publishes " + m.getDataType() + "; catsim's channel carries " +
                      in.type->name + " (its messages are refused)");
      return;
    }
    bytes_.resize(m.size());
    ros::serialization::OStream s(bytes_.data(), static_cast<uint32_t>(bytes_.size()));
    m.write(s);
    std::string err;
    auto need = msg::decodedSize(*in.type, bytes_.data(), bytes_.size(), &err);
    if (!need) {
      ctx_->logWarn(in.topic + ": a malformed message from " + node + " (" + err + ")");
      return;
    }
    if (*need > kMaxFromRos) {
      if (in.wrong.insert(node + " size").second)
        ctx_->logWarn(in.topic + ": " + node + " sent a message of " + std::to_string(*need) +
                      " B; messages from ROS hold up to " + std::to_string(kMaxFromRos) +
                      " B (publishes_any in the manifest; dropped)");
      return;
    }
    auto loan = in.pub.loan(*need);
    if (!msg::deserialize(*in.type, bytes_.data(), bytes_.size(), loan.data(), *need, &err)) return;
    in.pub.publish(std::move(loan), *need);
    ++in.arrived;
    in.from = node;
    in.skipping = false;  // it answers again
  }

  catsim::sdk::Context* ctx_{nullptr};
  std::string uri_;
  Master master_;
  bool ros_started_{false};
  bool set_sim_time_{false}, had_sim_time_{false};  // the run set /use_sim_time; it was set before
  XmlRpc::XmlRpcValue sim_time_before_;
  bool attached_{false}, stop_on_master_lost_{false}, master_lost_{false};
  catsim::Lockstep lock_;
  Clock::time_point master_checked_;
  ros::CallbackQueue queue_;
  std::unique_ptr<ros::NodeHandle> nh_;
  std::vector<std::unique_ptr<Out>> outs_;
  std::unique_ptr<Out> clock_;
  std::vector<std::unique_ptr<In>> ins_;
  std::vector<Peer> peers_;
  std::string wire_;
  std::vector<uint8_t> bytes_;
};

}  // namespace

CATSIM_PLUGIN(Ros1Bridge)
