// bag_recorder: every (or the chosen) channel into a ROS 1 bag, in lock step.
#include <catsim/bag/recorder.hpp>
#include <catsim/msg/types.hpp>
#include <catsim/plugin.hpp>

#include <memory>
#include <set>

namespace {

class BagRecorder {
 public:
  void configure(catsim::sdk::Context& ctx) {
    const auto& p = ctx.params();
    catsim::bag::RecorderOptions o;
    o.file = p.get<std::string>("file");
    o.writer.compression = catsim::bag::parseCompression(p.get<std::string>("compression"));
    o.writer.chunk_threshold = static_cast<size_t>(p.get<double>("chunk_size") * 1024);
    o.writer.chunk_duration_ns = static_cast<int64_t>(p.get<double>("chunk_duration") * 1e9);
    o.split_bytes = static_cast<uint64_t>(p.get<double>("split_size") * 1024 * 1024);
    o.split_ns = static_cast<int64_t>(p.get<double>("split_duration") * 1e9);
    o.callerid = "/catsim";
    auto wanted = catsim::bag::TopicSelection::parse(p.get<std::string>("topics"));
    std::set<std::string> available;
    std::vector<std::pair<std::string, const catsim::msg::TypeInfo*>> chosen;
    for (auto& s : ctx.subscriptions()) {
      available.insert(s.topic);
      if (!wanted.wants(s.topic)) continue;
      const catsim::msg::TypeInfo* t = catsim::msg::findType(s.type);
      if (!t) throw catsim::Error("topics: " + s.topic + " has type " + s.type + ", unknown to this plugin");
      chosen.emplace_back(s.topic, t);
    }
    wanted.requireIn(available, "a channel of this scenario");
    rec_ = std::make_unique<catsim::bag::Recorder>(o);
    for (auto& [topic, t] : chosen) subs_.push_back({ctx.subscribeRaw(topic, *t), rec_->topic(topic, *t)});
  }

  void postStep(const catsim::sdk::StepInfo& info) {
    for (auto& s : subs_)
      while (auto m = s.sub.take())
        // messages from outside the host carry no sim time: they are recorded now
        rec_->add(s.topic, m.info().hasSimTime() ? m.info().sim_time_ns : info.sim_time_ns, m.data());
    rec_->flush(info.sim_time_ns);
  }

  void shutdown() {
    if (rec_) rec_->close();
  }

 private:
  struct Sub {
    catsim::sdk::RawSubscriber sub;
    size_t topic;
  };
  std::unique_ptr<catsim::bag::Recorder> rec_;
  std::vector<Sub> subs_;
};

}  // namespace

CATSIM_PLUGIN(BagRecorder)
