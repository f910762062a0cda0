// ros1_bridge: catsim channels <-> a ROS 1 master, in ROS 1 serialisation (roscpp's
// ShapeShifter carries any type by its name, MD5 and definition, which every catsim type has).
#include <catsim/msg/types.hpp>
#include <catsim/msg/wire.hpp>
#include <catsim/plugin.hpp>
#include <catsim/strings.hpp>

#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <topic_tools/shape_shifter.h>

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

namespace {

std::vector<std::string> words(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

class Ros1Bridge {
 public:
  void configure(catsim::sdk::Context& ctx) {
    const auto& p = ctx.params();
    ctx_ = &ctx;
    std::string uri = p.get<std::string>("master_uri");
    if (uri.empty()) {
      const char* env = std::getenv("ROS_MASTER_URI");
      uri = env && *env ? env : "http://localhost:11311";
    }
    lockstep_ = p.get<bool>("lockstep");
    period_ns_ = static_cast<int64_t>(std::llround(1e9 / p.get<double>("lockstep_rate")));
    next_period_ns_ = period_ns_;
    timeout_ = std::chrono::duration<double>(p.get<double>("lockstep_timeout"));

    // the channels: what the scenario has (subscribes_all lists every channel with its type)
    std::map<std::string, const msg::TypeInfo*> channels;
    for (auto& s : ctx.subscriptions()) channels[s.topic] = msg::findType(s.type);
    std::string to = p.get<std::string>("to_ros");
    std::vector<std::string> out_topics;
    if (to == "all") {
      for (auto& [t, ti] : channels)
        if (t.rfind("/catsim/", 0) != 0) out_topics.push_back(t);
    } else {
      out_topics = words(to);
    }
    for (auto& t : out_topics)
      if (!channels.count(t) || !channels[t]) throw Error("to_ros: " + t + " is not a channel of this scenario");
    std::vector<std::string> in_topics = words(p.get<std::string>("from_ros"));
    for (auto& t : in_topics)
      if (!channels.count(t) || !channels[t])
        throw Error("from_ros: " + t + " is not a channel of this scenario (its type comes from the channel)");

    // roscpp: one node per process, its callbacks run here, in lock step with the host
    ros::M_string remap{{"__master", uri}};
    ros::init(remap, p.get<std::string>("node_name"),
              ros::init_options::NoSigintHandler | ros::init_options::NoRosout | ros::init_options::AnonymousName);
    auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                       std::chrono::duration<double>(p.get<double>("wait_for_master")));
    while (!ros::master::check()) {
      if (Clock::now() >= deadline)
        throw Error("master_uri: no ROS master answers at " + uri + " (start roscore, or set wait_for_master)");
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    nh_ = std::make_unique<ros::NodeHandle>();
    nh_->setCallbackQueue(&queue_);
    if (p.get<bool>("use_sim_time")) ros::param::set("/use_sim_time", true);

    for (auto& t : out_topics) {
      Out o;
      o.type = channels[t];
      o.sub = ctx.subscribeRaw(t, *o.type);
      o.ss.morph(o.type->md5, o.type->name, o.type->definition, "false");
      // latched: a node that connects late still gets the newest clock and world
      o.pub = o.ss.advertise(*nh_, t, 16, t == "/clock" || t == "/world/description");
      outs_.push_back(std::move(o));
    }
    for (auto& t : in_topics) {
      auto in = std::make_unique<In>();
      in->topic = t;
      in->type = channels[t];
      in->pub = ctx.advertiseRaw(t, *in->type);
      In* raw = in.get();
      in->sub = nh_->subscribe<topic_tools::ShapeShifter>(
          t, 16, [this, raw](const topic_tools::ShapeShifter::ConstPtr& m) { received(*raw, *m); });
      ins_.push_back(std::move(in));
    }
    ctx.logInfo("ROS master " + uri + ": " + std::to_string(outs_.size()) + " topics to ROS, " +
                std::to_string(ins_.size()) + " from ROS" + (lockstep_ ? ", in lock step" : ""));
  }

  void preStep(const catsim::sdk::StepInfo& info) {
    // catsim -> ROS: every message since the last tick, as ROS 1 bytes
    for (auto& o : outs_)
      while (auto m = o.sub.take()) {
        wire_.clear();
        msg::serialize(*o.type, m.data(), wire_);
        ros::serialization::IStream s(reinterpret_cast<uint8_t*>(wire_.data()), static_cast<uint32_t>(wire_.size()));
        o.ss.read(s);
        o.pub.publish(o.ss);
      }
    // ROS -> catsim: what has arrived; in lock step, at each period, until every input came
    queue_.callAvailable(ros::WallDuration(0));
    // the periods fall on multiples of the period, as a node's timer on /clock does
    if (!lockstep_ || info.sim_time_ns < next_period_ns_) return;
    next_period_ns_ = (info.sim_time_ns / period_ns_ + 1) * period_ns_;
    auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(timeout_);
    for (;;) {
      // the first period waits for the nodes to be there (a node's timer on /clock starts
      // with the first clock it sees, so its first command comes a period later); every
      // later one for a message on each input since the period before
      bool all = true;
      for (auto& in : ins_) all &= first_period_ ? in->sub.getNumPublishers() > 0 : in->arrived > in->used;
      if (all) break;
      if (Clock::now() > deadline) {
        std::string missing;
        for (auto& in : ins_)
          if (first_period_ ? in->sub.getNumPublishers() == 0 : in->arrived <= in->used)
            missing += (missing.empty() ? "" : ", ") + in->topic;
        if (first_period_)
          throw Error("lockstep: no ROS node publishes " + missing + " (waited " + std::to_string(timeout_.count()) +
                      " s of wall time for one to connect)");
        char secs[32];
        std::snprintf(secs, sizeof secs, "%g", timeout_.count());
        throw Error("lockstep: no message on " + missing + " from ROS within " + secs +
                    " s of wall time (is the ROS node running?)");
      }
      queue_.callAvailable(ros::WallDuration(0.0005));
    }
    for (auto& in : ins_) in->used = in->arrived;
    first_period_ = false;
  }

  void shutdown() {
    for (auto& o : outs_) o.pub.shutdown();
    for (auto& in : ins_) in->sub.shutdown();
    nh_.reset();
    ros::shutdown();
  }

 private:
  struct Out {
    const msg::TypeInfo* type{nullptr};
    catsim::sdk::RawSubscriber sub;
    topic_tools::ShapeShifter ss;
    ros::Publisher pub;
  };
  struct In {
    std::string topic;
    const msg::TypeInfo* type{nullptr};
    catsim::sdk::RawPublisher pub;
    ros::Subscriber sub;
    uint64_t arrived{0}, used{0};
    bool warned{false};
  };

  void received(In& in, const topic_tools::ShapeShifter& m) {
    if (m.getMD5Sum() != in.type->md5 && m.getMD5Sum() != "*") {
      if (!in.warned)
        ctx_->logWarn(in.topic + ": a ROS node publishes " + m.getDataType() + "; catsim's channel carries " +
                      in.type->name + " (dropped)");
      in.warned = true;
      return;
    }
    bytes_.resize(m.size());
    ros::serialization::OStream s(bytes_.data(), static_cast<uint32_t>(bytes_.size()));
    m.write(s);
    std::string err;
    auto need = msg::decodedSize(*in.type, bytes_.data(), bytes_.size(), &err);
    if (!need) {
      ctx_->logWarn(in.topic + ": a malformed message from ROS (" + err + ")");
      return;
    }
    auto loan = in.pub.loan(*need);
    if (!msg::deserialize(*in.type, bytes_.data(), bytes_.size(), loan.data(), *need, &err)) return;
    in.pub.publish(std::move(loan), *need);
    ++in.arrived;
  }

  catsim::sdk::Context* ctx_{nullptr};
  bool lockstep_{false}, first_period_{true};
  int64_t period_ns_{50000000}, next_period_ns_{50000000};
  std::chrono::duration<double> timeout_{5};
  ros::CallbackQueue queue_;
  std::unique_ptr<ros::NodeHandle> nh_;
  std::vector<Out> outs_;
  std::vector<std::unique_ptr<In>> ins_;
  std::string wire_;
  std::vector<uint8_t> bytes_;
};

}  // namespace

CATSIM_PLUGIN(Ros1Bridge)
