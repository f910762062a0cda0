// The live source: a running host's channels through the client face. Every topic
// of a type the SDK knows is advertised; a channel is subscribed on the host only
// while some client subscribes to it; /clock is always read (the protocol's time).
#include "sources.hpp"

#include <catsim/msg/catsim_msgs.hpp>
#include <catsim/msg/rosgraph_msgs.hpp>
#include <catsim/msg/types.hpp>
#include <catsim/msg/wire.hpp>

#include <chrono>
#include <cstdio>
#include <map>
#include <thread>

namespace catsim::view {

using Clock = std::chrono::steady_clock;

LiveSource::LiveSource(client::Session& s, uint32_t max_rate, uint32_t max_rate_large)
    : session_(s), max_rate_(max_rate), max_rate_large_(max_rate_large) {}

nlohmann::json LiveSource::metadata() {
  return {{"mode", "live"}};
}

void LiveSource::want(const std::set<uint32_t>& channels) {
  {
    std::lock_guard lk(mu_);
    wanted_ = channels;
  }
  waiter_.wake();
}

void LiveSource::publish(ClientPublish p) {
  std::lock_guard lk(mu_);
  if (publishes_.size() >= 256) return p.refuse("publish " + p.topic + ": 256 messages wait already; dropped");
  publishes_.push_back(std::move(p));
  waiter_.wake();
}

nlohmann::json LiveSource::getParameters(const std::vector<std::string>&) {
  return nlohmann::json::array();
}

std::string LiveSource::setParameters(const nlohmann::json&) {
  return "a live run has no parameters here (pause, resume, step and rtf go on /catsim/control)";
}

void LiveSource::refresh(Sink& sink) {
  auto topics = session_.topics(std::chrono::milliseconds(first_refresh_ ? 1500 : 200));
  first_refresh_ = false;
  bool changed = false;
  for (auto& [name, t] : topics) {
    if (by_topic_.count(name)) continue;
    const msg::TypeInfo* type = msg::findType(t.type);
    if (!type) continue;  // a type the SDK does not know: nothing to decode it with
    uint32_t id = next_id_++;
    by_topic_[name] = id;
    Ch& c = chans_[id];
    c.channel = Channel{id, name, type->name, type->definition};
    c.type = type;
    c.max_size = t.max_size;
    changed = true;
  }
  if (!changed) return;
  std::vector<Channel> all;
  for (auto& [id, c] : chans_) all.push_back(c.channel);
  sink.channels(std::move(all));
}

int LiveSource::run(Sink& sink, const std::function<bool()>& stop) {
  if (first_refresh_) refresh(sink);
  auto clock_sub =
      session_.subscribe(client::kClockTopic, msg::Traits<msg::rosgraph_msgs::Clock>::info(), 0, 1, max_rate_);
  waiter_.add(clock_sub);
  auto last_refresh = Clock::now();
  std::map<std::string, client::Publisher> pubs;
  // a new publisher's first message waits (up to 1 s) until the host listens: the control
  // channel is set up before any button is pressed
  auto advertise = [&](const std::string& topic, const msg::TypeInfo& type) -> client::Publisher& {
    auto it = pubs.find(topic);
    if (it != pubs.end()) return it->second;
    auto& p = pubs.emplace(topic, session_.advertise(topic, type)).first->second;
    for (auto until = Clock::now() + std::chrono::seconds(1); !p.hasSubscribers() && Clock::now() < until;)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    return p;
  };
  advertise(client::kControlTopic, msg::Traits<msg::catsim_msgs::Control>::info());
  while (!stop()) {
    if (!session_.hostRunning()) {
      sink.status(1, "the host has stopped");
      return 0;
    }
    bool busy = false;
    if (Clock::now() - last_refresh > std::chrono::seconds(1)) {
      refresh(sink);
      last_refresh = Clock::now();
    }
    std::set<uint32_t> wanted;
    std::vector<ClientPublish> pending;
    {
      std::lock_guard lk(mu_);
      wanted = wanted_;
      pending.swap(publishes_);
    }
    for (auto& [id, c] : chans_) {
      bool want = wanted.count(id) > 0;
      if (want && !c.subscribed) {
        // at most so many messages per second of wall time (fewer of large ones: point clouds,
        // images): every message the host offers is a copy, and at 40x real time a viewer of
        // every one would take what the run needs; at real time every message comes
        c.sub = session_.subscribe(c.channel.topic, *c.type, c.max_size, 1,
                                   c.max_size > 64 * 1024 ? max_rate_large_ : max_rate_);
        waiter_.add(c.sub);
        c.subscribed = true;
      } else if (!want && c.subscribed) {
        c.sub = client::Subscriber();
        c.subscribed = false;
      }
    }
    while (auto m = clock_sub.take()) {
      auto* clk = static_cast<const msg::rosgraph_msgs::Clock*>(m.data());
      sim_ns_ = static_cast<int64_t>(clk->clock.sec) * 1000000000 + clk->clock.nsec;
      sink.time(sim_ns_);
      busy = true;
    }
    for (auto& [id, c] : chans_) {
      if (!c.subscribed) continue;
      while (auto m = c.sub.take()) {
        auto bytes = std::make_shared<std::string>();
        msg::serialize(*c.type, m.data(), *bytes);
        int64_t t = m.info().sim_time_ns >= 0 ? m.info().sim_time_ns : sim_ns_;
        sink.message(id, t, std::move(bytes));
        busy = true;
      }
    }
    for (auto& p : pending) {
      const msg::TypeInfo* type = msg::findType(p.type);
      if (!type) {
        p.refuse("publish " + p.topic + ": the SDK has no type " + p.type);
        continue;
      }
      auto known = by_topic_.find(p.topic);
      if (known != by_topic_.end() && chans_[known->second].channel.type != p.type) {
        p.refuse("publish " + p.topic + ": the topic's type is " + chans_[known->second].channel.type + ", not " +
                 p.type);
        continue;
      }
      std::string err;
      auto n = msg::decodedSize(*type, p.bytes.data(), p.bytes.size(), &err);
      if (!n) {
        p.refuse("publish " + p.topic + ": not a " + p.type + " in ROS 1 bytes: " + err);
        continue;
      }
      try {
        auto& pub = advertise(p.topic, *type);
        void* chunk = pub.loan(*n);
        msg::deserialize(*type, p.bytes.data(), p.bytes.size(), chunk, *n);
        pub.publish(chunk, *n);
      } catch (const Error& e) {
        p.refuse("publish " + p.topic + ": " + e.what());
      }
    }
    // woken by a message, a client's subscription or publish, a stop; the host's end and new
    // topics are looked for at least every 100 ms
    if (!busy) waiter_.wait(std::chrono::milliseconds(100));
  }
  return 0;
}

}  // namespace catsim::view
