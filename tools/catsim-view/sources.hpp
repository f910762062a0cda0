// catsim-view's two sources: a running host, a bag.
#pragma once

#include "view.hpp"

#include <catsim/client/client.hpp>

#include <map>

namespace catsim::view {

/// a running host's channels
class LiveSource final : public Source {
 public:
  /// `max_rate`, `max_rate_large`: messages per second of wall time of a channel, of one above
  /// 64 KiB (0: all)
  LiveSource(client::Session& s, uint32_t max_rate, uint32_t max_rate_large);
  nlohmann::json metadata() override;
  void want(const std::set<uint32_t>& channels) override;
  void publish(ClientPublish p) override;
  nlohmann::json getParameters(const std::vector<std::string>& names) override;
  std::string setParameters(const nlohmann::json& params) override;
  /// reads the host's topics (the channels a first client sees)
  void refresh(Sink& sink);
  /// feeds `sink` until `stop` says so or the host ends
  int run(Sink& sink, const std::function<bool()>& stop);

 private:
  struct Ch {
    Channel channel;
    const msg::TypeInfo* type{nullptr};
    uint32_t max_size{0};
    client::Subscriber sub;
    bool subscribed{false};
  };
  client::Session& session_;
  uint32_t max_rate_, max_rate_large_;
  std::map<uint32_t, Ch> chans_;
  std::map<std::string, uint32_t> by_topic_;
  uint32_t next_id_{1};
  bool first_refresh_{true};
  int64_t sim_ns_{0};
  std::mutex mu_;
  std::set<uint32_t> wanted_;
  std::vector<ClientPublish> publishes_;
  client::Waiter waiter_;  ///< the run's one wait: messages, the server's requests, a stop
};

/// a bag played at a chosen rate: pause, resume, step and rtf on /catsim/control as a
/// host takes them, and seeking through the parameter catsim.playback.time (s)
class BagSource final : public Source {
 public:
  /// reads the whole bag (throws catsim::Error naming it)
  explicit BagSource(const std::string& path);
  nlohmann::json metadata() override;
  void want(const std::set<uint32_t>& channels) override;
  void publish(ClientPublish p) override;
  nlohmann::json getParameters(const std::vector<std::string>& names) override;
  std::string setParameters(const nlohmann::json& params) override;
  /// gives the server the bag's channels
  void announce(Sink& sink) { sink.channels(channels_); }
  int run(Sink& sink, const std::function<bool()>& stop);
  [[nodiscard]] size_t messages() const { return recs_.size(); }

 private:
  struct Rec {
    uint32_t channel;
    int64_t t;
    std::shared_ptr<const std::string> bytes;
  };
  void seekLocked(int64_t t);
  std::string path_;
  std::vector<Channel> channels_;
  std::vector<Rec> recs_;
  std::vector<int64_t> clock_times_;  ///< the record times of /clock: what a step moves to
  int64_t start_{0}, end_{0};
  std::mutex mu_;
  // playback, under mu_
  int64_t t_{0};
  size_t next_{0};
  double rate_{1.0};
  bool paused_{false};
  bool seeked_{true};  ///< the frame at t_ must be sent again (start, seek)
};

}  // namespace catsim::view
