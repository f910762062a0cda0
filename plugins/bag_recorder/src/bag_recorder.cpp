// bag_recorder: every (or the chosen) channel into a ROS 1 bag, in lock step.
#include <catsim/bag/recorder.hpp>
#include <catsim/msg/types.hpp>
#include <catsim/plugin.hpp>

#include <algorithm>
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
    csv_ = p.get<std::string>("csv");
    csv_style_ = *catsim::bag::csvStyleFromName(p.get<std::string>("csv_style"));  // the manifest's choices
    auto csv_wanted = catsim::bag::TopicSelection::parse(p.get<std::string>("csv_topics"));
    if (csv_.empty() && p.get<std::string>("csv_topics") != "all")
      throw catsim::Error("csv_topics: given without csv: (the folder the CSVs go to)");
    if (!csv_.empty() && (o.split_bytes || o.split_ns))
      throw catsim::Error("csv: cannot export a split recording (set split_size and split_duration to 0)");
    ctx_ = &ctx;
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
    std::set<std::string> recorded;
    for (auto& [topic, t] : chosen) recorded.insert(topic);
    csv_wanted.requireIn(recorded, "a recorded topic");
    if (!csv_.empty()) {
      // the CSVs are made from the bag's bytes as they are written, on a thread of their own:
      // when the run ends they are ready (the bag is not read again)
      csv_builder_ = std::make_unique<catsim::bag::CsvBuilder>(csv_style_);
      o.on_write = [this](size_t topic, int64_t time_ns, std::string_view wire) {
        if (topic < csv_of_.size() && csv_of_[topic] != kNoCsv) csv_builder_->add(csv_of_[topic], time_ns, wire);
      };
    }
    rec_ = std::make_unique<catsim::bag::Recorder>(o);
    for (auto& [topic, t] : chosen) {
      size_t handle = rec_->topic(topic, *t);
      subs_.push_back({ctx.subscribeRaw(topic, *t), handle});
      if (!csv_builder_) continue;
      csv_of_.resize(std::max(csv_of_.size(), handle + 1), kNoCsv);
      if (csv_wanted.wants(topic)) csv_of_[handle] = csv_builder_->topic(topic, *t);
    }
  }

  void postStep(const catsim::sdk::StepInfo& info) {
    ticked_ = true;
    for (auto& s : subs_)
      while (auto m = s.sub.take())
        // messages from outside the host carry no sim time: they are recorded now
        rec_->add(s.topic, m.info().hasSimTime() ? m.info().sim_time_ns : info.sim_time_ns, m.data());
    rec_->flush(info.sim_time_ns);
  }

  void shutdown() {
    if (!rec_) return;
    if (!ticked_) {
      // the run never started (another plugin failed to configure, a signal at start-up):
      // no empty bag, and a bag of an earlier run at this path stays as it was
      rec_->discard();
      return;
    }
    rec_->close();
    ctx_->logInfo("bag: " + rec_->file() + " (" + std::to_string(rec_->messages()) + " messages)");
    if (csv_.empty()) return;
    // the bag as bagpy users had it: one CSV per topic
    auto files = csv_builder_->finish(csv_, rec_->file());
    ctx_->logInfo("CSVs: " + csv_ + "/ (" + std::to_string(files.size()) + " files, one per topic, " +
                  (csv_style_ == catsim::bag::CsvStyle::kBagpy ? "as bagpy writes them)" : "every number a column)"));
  }

 private:
  struct Sub {
    catsim::sdk::RawSubscriber sub;
    size_t topic;
  };
  static constexpr size_t kNoCsv = static_cast<size_t>(-1);
  // before the recorder, so they outlive it: its on_write hands them what it writes
  std::unique_ptr<catsim::bag::CsvBuilder> csv_builder_;
  std::vector<size_t> csv_of_;  // by the recorder's topic handle: the CSV table's handle, or kNoCsv
  std::unique_ptr<catsim::bag::Recorder> rec_;
  bool ticked_{false};
  std::vector<Sub> subs_;
  std::string csv_;
  catsim::bag::CsvStyle csv_style_{catsim::bag::CsvStyle::kBagpy};
  catsim::sdk::Context* ctx_{nullptr};
};

}  // namespace

CATSIM_PLUGIN(BagRecorder)
