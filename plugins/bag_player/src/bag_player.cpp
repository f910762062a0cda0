// bag_player: a recording's messages back onto their channels, in lock step.
#include <catsim/bag/recorder.hpp>
#include <catsim/plugin.hpp>

#include <memory>

namespace {

class BagPlayer {
 public:
  void configure(catsim::sdk::Context& ctx) {
    const auto& p = ctx.params();
    player_ = std::make_unique<catsim::bag::Player>(p.get<std::string>("file"),
                                                    catsim::bag::TopicSelection::parse(p.get<std::string>("topics")),
                                                    static_cast<int64_t>(p.get<double>("offset") * 1e9));
    for (auto& t : player_->topics()) pubs_.push_back(ctx.advertiseRaw(t.name, *t.type));
    if (player_->skipped())
      ctx.logWarn(std::to_string(player_->skipped()) +
                  " messages left out: their record times disagree with the bag's index (a damaged bag)");
  }

  void preStep(const catsim::sdk::StepInfo& info) {
    // everything recorded at or before this tick, in record order
    while (const auto* it = player_->peek()) {
      if (it->time_ns > info.sim_time_ns) break;
      auto& pub = pubs_[it->topic];
      auto chunk = pub.loan(it->size);
      player_->decode(*it, chunk.data());
      pub.publish(std::move(chunk), it->size);
      player_->pop();
    }
  }

 private:
  std::unique_ptr<catsim::bag::Player> player_;
  std::vector<catsim::sdk::RawPublisher> pubs_;
};

}  // namespace

CATSIM_PLUGIN(BagPlayer)
