// bag_player: a recording's messages back onto their channels, in lock step.
#include "bag.hpp"

#include <catsim/msg/codec.hpp>
#include <catsim/plugin.hpp>

#include <map>
#include <set>
#include <sstream>

namespace {

class BagPlayer {
 public:
  void configure(catsim::sdk::Context& ctx) {
    const auto& p = ctx.params();
    std::string file = p.get<std::string>("file");
    offset_ns_ = static_cast<int64_t>(p.get<double>("offset") * 1e9);
    std::set<std::string> wanted;
    std::stringstream ss(p.get<std::string>("topics"));
    for (std::string t; ss >> t;) wanted.insert(t);
    bool all = wanted.count("all") > 0;
    catsim::bag::Reader reader(file);
    std::set<std::string> present;
    for (auto& c : reader.info().connections) {
      present.insert(c.topic);
      if (!all && !wanted.count(c.topic)) continue;
      const catsim::msg::TypeInfo* t = catsim::msg::findType(c.type);
      if (!t) throw catsim::sdk::Error(file + ": " + c.topic + " has type " + c.type + ", which catsim cannot decode");
      if (!pubs_.count(c.topic)) pubs_.emplace(c.topic, ctx.advertiseRaw(c.topic, *t));
    }
    for (auto& w : wanted)
      if (w != "all" && !present.count(w)) throw catsim::sdk::Error("topics: " + w + " is not in " + file);
    reader.forEach([&](const catsim::bag::Message& m) {
      if (pubs_.count(m.conn->topic)) queue_.push_back({m.time_ns + offset_ns_, m.conn->topic, m.data});
    });
  }

  void preStep(const catsim::sdk::StepInfo& info) {
    // everything recorded at or before this tick, in record order
    while (next_ < queue_.size() && queue_[next_].time_ns <= info.sim_time_ns) {
      const Item& it = queue_[next_++];
      auto& pub = pubs_.at(it.topic);
      std::string err;
      auto need = catsim::msg::decodedSize(pub.type(), it.data.data(), it.data.size(), &err);
      if (!need) throw catsim::sdk::Error(it.topic + ": a recorded message is malformed: " + err);
      void* chunk = pub.loan(*need);
      catsim::msg::deserialize(pub.type(), it.data.data(), it.data.size(), chunk, *need, &err);
      pub.publish(chunk, *need);
    }
  }

 private:
  struct Item {
    int64_t time_ns;
    std::string topic, data;
  };
  int64_t offset_ns_{0};
  std::map<std::string, catsim::sdk::RawPublisher> pubs_;
  std::vector<Item> queue_;
  size_t next_{0};
};

}  // namespace

CATSIM_PLUGIN(BagPlayer)
