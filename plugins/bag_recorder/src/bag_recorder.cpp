// bag_recorder: every (or the chosen) channel into a ROS 1 bag, in lock step.
#include "bag.hpp"

#include <catsim/msg/codec.hpp>
#include <catsim/plugin.hpp>

#include <algorithm>
#include <memory>
#include <set>
#include <sstream>

namespace {

class BagRecorder {
 public:
  void configure(catsim::sdk::Context& ctx) {
    const auto& p = ctx.params();
    file_ = p.get<std::string>("file");
    if (file_.empty()) throw catsim::sdk::Error("file: give the bag to write");
    opt_.compression = catsim::bag::parseCompression(p.get<std::string>("compression"));
    opt_.chunk_threshold = static_cast<size_t>(p.get<double>("chunk_size") * 1024);
    split_bytes_ = static_cast<uint64_t>(p.get<double>("split_size") * 1024 * 1024);
    split_ns_ = static_cast<int64_t>(p.get<double>("split_duration") * 1e9);
    std::set<std::string> wanted;
    std::stringstream ss(p.get<std::string>("topics"));
    for (std::string t; ss >> t;) wanted.insert(t);
    bool all = wanted.count("all") > 0;
    std::set<std::string> available;
    for (auto& s : ctx.subscriptions()) {
      available.insert(s.topic);
      if (all || wanted.count(s.topic)) subs_.push_back({ctx.subscribeRaw(s.topic), 0, false});
    }
    for (auto& w : wanted)
      if (w != "all" && !available.count(w))
        throw catsim::sdk::Error("topics: " + w + " is not a channel of this scenario");
    open();
  }

  void postStep(const catsim::sdk::StepInfo& info) {
    if (split_ns_ > 0 && info.sim_time_ns - started_ns_ >= split_ns_) rotate(info.sim_time_ns);
    // this tick's messages, in time order (a late joiner's history, stamped earlier, goes
    // first): readers such as rosbag take a bag's start from its first chunk
    size_t used = 0;
    for (size_t i = 0; i < subs_.size(); ++i) {
      auto& s = subs_[i];
      while (auto m = s.sub.take()) {
        if (!s.connected) {
          const auto& t = s.sub.type();
          s.conn = writer_->addConnection(s.sub.topic(), t.name, t.md5, t.definition, "/catsim");
          s.connected = true;
        }
        // messages from outside the host carry no sim time: they are recorded now
        int64_t t = m.info().sim_time_ns >= 0 ? m.info().sim_time_ns : info.sim_time_ns;
        if (used == batch_.size()) batch_.emplace_back();
        Item& it = batch_[used++];  // its string keeps its capacity from earlier ticks
        it.time = t;
        it.conn = s.conn;
        it.wire.clear();
        catsim::msg::serialize(s.sub.type(), m.data(), it.wire);
      }
    }
    order_.resize(used);
    for (size_t i = 0; i < used; ++i) order_[i] = i;
    std::stable_sort(order_.begin(), order_.end(), [&](size_t a, size_t b) { return batch_[a].time < batch_[b].time; });
    for (size_t i : order_)
      writer_->write(batch_[i].conn, batch_[i].time, batch_[i].wire.data(), batch_[i].wire.size());
    if (split_bytes_ > 0 && writer_->bytesWritten() >= split_bytes_) rotate(info.sim_time_ns);
  }

  void shutdown() {
    if (writer_) writer_->close();
  }

 private:
  struct Sub {
    catsim::sdk::RawSubscriber sub;
    uint32_t conn;
    bool connected;
  };

  std::string name() const {
    if (split_bytes_ == 0 && split_ns_ == 0) return file_;
    // rosbag's split naming: run.bag -> run_0.bag, run_1.bag, ...
    std::string stem = file_.size() > 4 && file_.ends_with(".bag") ? file_.substr(0, file_.size() - 4) : file_;
    return stem + "_" + std::to_string(part_) + ".bag";
  }
  void open() { writer_ = std::make_unique<catsim::bag::Writer>(name(), opt_); }
  void rotate(int64_t now) {
    writer_->close();
    ++part_;
    started_ns_ = now;
    for (auto& s : subs_) s.connected = false;
    open();
  }

  std::string file_;
  catsim::bag::WriterOptions opt_;
  uint64_t split_bytes_{0};
  int64_t split_ns_{0}, started_ns_{0};
  int part_{0};
  std::vector<Sub> subs_;
  std::unique_ptr<catsim::bag::Writer> writer_;
  struct Item {
    int64_t time;
    uint32_t conn;
    std::string wire;
  };
  std::vector<Item> batch_;
  std::vector<size_t> order_;
};

}  // namespace

CATSIM_PLUGIN(BagRecorder)
