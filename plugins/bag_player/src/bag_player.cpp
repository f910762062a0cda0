// bag_player: a recording's messages back onto their channels, in lock step.
#include <catsim/bag/recorder.hpp>
#include <catsim/plugin.hpp>
#include <catsim/world/world.hpp>

#include <cstring>
#include <memory>

namespace {

class BagPlayer {
 public:
  void configure(catsim::sdk::Context& ctx) {
    const auto& p = ctx.params();
    player_ = std::make_unique<catsim::bag::Player>(p.get<std::string>("file"),
                                                    catsim::bag::TopicSelection::parse(p.get<std::string>("topics")),
                                                    static_cast<int64_t>(p.get<double>("offset") * 1e9));
    const bool all = p.get<std::string>("topics") == "all";
    std::string replaced;
    for (auto& t : player_->topics()) {
      // a bag older than catsim_msgs/WorldDescription holds the world as YAML text: it plays
      // as the message every reader of the world now takes
      bool text_world = t.name == catsim::world::kTopic && std::string_view(t.type->name) == catsim::world::kTextType;
      upgrade_.push_back(text_world);
      try {
        pubs_.push_back(ctx.advertiseRaw(
            t.name, text_world ? catsim::msg::Traits<catsim::msg::catsim_msgs::WorldDescription>::info() : *t.type));
      } catch (const catsim::Error& e) {
        // topics: all replays what the run does not make itself: a sensor re-run on a bag
        // replaces the sensor's topics and keeps the rest (a topic asked for by name is refused)
        if (!all || std::string_view(e.what()).find("publishes it in this run") == std::string_view::npos) throw;
        pubs_.emplace_back();
        replaced += (replaced.empty() ? "" : ", ") + t.name;
      }
    }
    if (!replaced.empty()) ctx.logInfo("not replayed (this run publishes them): " + replaced);
    if (player_->skipped())
      ctx.logWarn(std::to_string(player_->skipped()) +
                  " messages left out: their record times disagree with the bag's index (a damaged bag)");
  }

  void preStep(const catsim::sdk::StepInfo& info) {
    // everything recorded at or before this tick, in record order
    while (const auto* it = player_->peek()) {
      if (it->time_ns > info.sim_time_ns) break;
      auto& pub = pubs_[it->topic];
      if (!pub.valid()) {
        player_->pop();  // a topic this run publishes itself
        continue;
      }
      if (upgrade_[it->topic]) {
        publishTextWorld(pub, *it);
      } else {
        auto chunk = pub.loan(it->size);
        player_->decode(*it, chunk.data());
        pub.publish(std::move(chunk), it->size);
      }
      player_->pop();
    }
  }

 private:
  void publishTextWorld(catsim::sdk::RawPublisher& pub, const catsim::bag::Player::Item& it) {
    auto world = catsim::world::encode(catsim::world::fromTextMessage(it.wire), it.time_ns);
    auto chunk = pub.loan(world.size());
    std::memcpy(chunk.data(), world.data(), world.size());
    pub.publish(std::move(chunk), world.size());
  }

  std::unique_ptr<catsim::bag::Player> player_;
  std::vector<catsim::sdk::RawPublisher> pubs_;
  std::vector<bool> upgrade_;
};

}  // namespace

CATSIM_PLUGIN(BagPlayer)
