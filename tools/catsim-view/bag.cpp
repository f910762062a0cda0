// The bag source: every message of the bag in memory, played in time order at a
// rate, with a host's controls (pause, resume, step, rtf on /catsim/control) and a
// seek (the parameter catsim.playback.time). A seek sends, for every channel, its
// last message at or before the new time: the page shows the frame at once.
#include "sources.hpp"

#include <catsim/bag/bag.hpp>
#include <catsim/msg/catsim_msgs.hpp>
#include <catsim/msg/types.hpp>
#include <catsim/msg/wire.hpp>
#include <catsim/world/world.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

namespace catsim::view {

using Clock = std::chrono::steady_clock;
using json = nlohmann::json;

BagSource::BagSource(const std::string& path) : path_(path) {
  bag::Reader r(path);
  std::map<std::string, uint32_t> ids;
  const msg::TypeInfo& world_type = msg::Traits<msg::catsim_msgs::WorldDescription>::info();
  r.forEach([&](const bag::Message& m) {
    // a bag older than catsim_msgs/WorldDescription holds the world as YAML text: the page
    // gets the message it reads from a host
    const bool text_world = m.conn->topic == world::kTopic && m.conn->type == world::kTextType;
    auto [it, fresh] = ids.emplace(m.conn->topic, static_cast<uint32_t>(ids.size() + 1));
    if (fresh) {
      // the SDK's definition when it knows the type (the live server advertises the same)
      const msg::TypeInfo* t = text_world ? &world_type : msg::findType(m.conn->type);
      channels_.push_back(
          Channel{it->second, m.conn->topic, t ? t->name : m.conn->type, t ? t->definition : m.conn->definition});
    }
    std::string bytes = m.data;
    if (text_world) {
      try {
        bytes = world::serialize(world::fromTextMessage(bytes), m.time_ns);
      } catch (const Error& e) {
        throw Error(path + ": " + e.what());
      }
    }
    recs_.push_back(Rec{it->second, m.time_ns, std::make_shared<const std::string>(std::move(bytes))});
    if (m.conn->topic == client::kClockTopic) clock_times_.push_back(m.time_ns);
  });
  if (recs_.empty()) throw Error(path + ": the bag holds no messages");
  // the player takes the host's controls: clients see the channel and its schema
  if (!ids.count(client::kControlTopic)) {
    const auto& c = msg::Traits<msg::catsim_msgs::Control>::info();
    channels_.push_back(Channel{static_cast<uint32_t>(ids.size() + 1), client::kControlTopic, c.name, c.definition});
  }
  start_ = recs_.front().t;
  end_ = recs_.back().t;
  t_ = start_;
}

json BagSource::metadata() {
  return {{"mode", "bag"},
          {"bag", path_},
          {"start", static_cast<double>(start_) * 1e-9},
          {"end", static_cast<double>(end_) * 1e-9}};
}

void BagSource::want(const std::set<uint32_t>&) {
  // every message goes to the server, which keeps the last of each channel for new subscribers
}

void BagSource::publish(ClientPublish p) {
  if (p.topic != client::kControlTopic)
    return p.refuse("publish " + p.topic + ": a bag is played, nothing takes it (only /catsim/control is)");
  const auto& type = msg::Traits<msg::catsim_msgs::Control>::info();
  msg::catsim_msgs::Control c;
  std::string err;
  if (p.type != type.name || !msg::deserialize(type, p.bytes.data(), p.bytes.size(), &c, sizeof c, &err))
    return p.refuse("publish " + p.topic + ": not a catsim_msgs/Control " + err);
  std::lock_guard lk(mu_);
  switch (c.command) {
    case msg::catsim_msgs::Control::kPause:
      paused_ = true;
      break;
    case msg::catsim_msgs::Control::kResume:
      if (t_ >= end_) seekLocked(start_);  // resume at the end plays from the start again
      paused_ = false;
      break;
    case msg::catsim_msgs::Control::kStep: {
      paused_ = true;
      int64_t t = t_;
      for (uint32_t i = 0; i < std::max<uint32_t>(c.steps, 1); ++i) {
        auto it = std::upper_bound(clock_times_.begin(), clock_times_.end(), t);
        if (it == clock_times_.end()) {
          auto r = std::upper_bound(recs_.begin(), recs_.end(), t, [](int64_t v, const Rec& x) { return v < x.t; });
          t = r == recs_.end() ? end_ : r->t;
        } else {
          t = *it;
        }
      }
      t_ = std::min(t, end_);
      break;
    }
    case msg::catsim_msgs::Control::kRtf:
      if (!(c.rtf >= 0) || !std::isfinite(c.rtf)) return p.refuse("rtf must be a number >= 0");
      rate_ = c.rtf;
      break;
    default:
      p.refuse("/catsim/control: command " + std::to_string(c.command) + " is not one of PAUSE RESUME STEP RTF");
  }
}

json BagSource::getParameters(const std::vector<std::string>& names) {
  std::lock_guard lk(mu_);
  json all =
      json::array({{{"name", "catsim.bag.start"}, {"value", static_cast<double>(start_) * 1e-9}, {"type", "float64"}},
                   {{"name", "catsim.bag.end"}, {"value", static_cast<double>(end_) * 1e-9}, {"type", "float64"}},
                   {{"name", "catsim.playback.time"}, {"value", static_cast<double>(t_) * 1e-9}, {"type", "float64"}},
                   {{"name", "catsim.playback.rate"}, {"value", rate_}, {"type", "float64"}},
                   {{"name", "catsim.playback.paused"}, {"value", paused_}}});
  if (names.empty()) return all;
  json some = json::array();
  for (auto& p : all)
    if (std::find(names.begin(), names.end(), p["name"].get<std::string>()) != names.end()) some.push_back(p);
  return some;
}

std::string BagSource::setParameters(const json& params) {
  std::lock_guard lk(mu_);
  for (auto& p : params) {
    std::string name = p.value("name", "");
    const json& v = p.contains("value") ? p["value"] : json();
    if (name == "catsim.playback.time") {
      if (!v.is_number()) return name + " must be a number of seconds";
      double s = v.get<double>();
      if (!std::isfinite(s)) return name + " must be finite";
      seekLocked(std::clamp(static_cast<int64_t>(std::llround(s * 1e9)), start_, end_));
    } else if (name == "catsim.playback.rate") {
      if (!v.is_number() || !(v.get<double>() >= 0) || !std::isfinite(v.get<double>()))
        return name + " must be a number >= 0";
      rate_ = v.get<double>();
    } else if (name == "catsim.playback.paused") {
      if (!v.is_boolean()) return name + " must be true or false";
      paused_ = v.get<bool>();
    } else {
      return "no parameter " + name + " (catsim.playback.time, catsim.playback.rate, catsim.playback.paused)";
    }
  }
  return "";
}

void BagSource::seekLocked(int64_t t) {
  t_ = t;
  seeked_ = true;
}

int BagSource::run(Sink& sink, const std::function<bool()>& stop) {
  auto last = Clock::now();
  int64_t sent_time = -1;
  while (!stop()) {
    std::vector<Rec> out;
    bool reset = false;
    int64_t now_t;
    {
      std::lock_guard lk(mu_);
      auto wall = Clock::now();
      double dt = std::chrono::duration<double>(wall - last).count();
      last = wall;
      if (!paused_) {
        // rate 0: as fast as possible (a second of the bag per 2 ms loop)
        double adv = rate_ > 0 ? dt * rate_ * 1e9 : 1e9;
        t_ = std::min(end_, t_ + static_cast<int64_t>(adv));
        if (t_ >= end_) paused_ = true;  // the end: stays on the last frame
      }
      if (seeked_) {
        // the frame at t_: each channel's last message at or before it, then play on from there
        seeked_ = false;
        reset = true;
        next_ = static_cast<size_t>(
            std::upper_bound(recs_.begin(), recs_.end(), t_, [](int64_t v, const Rec& x) { return v < x.t; }) -
            recs_.begin());
        std::map<uint32_t, size_t> lastOf;
        for (size_t i = 0; i < next_; ++i) lastOf[recs_[i].channel] = i;
        std::vector<size_t> idx;
        for (auto& [ch, i] : lastOf) idx.push_back(i);
        std::sort(idx.begin(), idx.end());
        for (auto i : idx) out.push_back(recs_[i]);
      }
      while (next_ < recs_.size() && recs_[next_].t <= t_) out.push_back(recs_[next_++]);
      now_t = t_;
    }
    if (reset) sink.resetLatest();
    for (auto& r : out) sink.message(r.channel, r.t, r.bytes);
    if (now_t != sent_time) {
      sink.time(now_t);
      sent_time = now_t;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return 0;
}

}  // namespace catsim::view
