#include "broker_gateway.hpp"

#include "../bus/protocol.hpp"

#include <catsim/msg/std_msgs.hpp>
#include <catsim/msg/wire.hpp>
#include <catsim/strings.hpp>

#include <cstdio>

#include <cerrno>

#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

namespace catsim::core {

BrokerGateway::BrokerGateway(Bus& bus, PoolPlan plan, GatewayOptions options)
    : bus_(bus), plan_(std::move(plan)), opt_(std::move(options)) {
  if (opt_.lazy && !opt_.external_broker) {
    doorbell_ = openDoorbell();
    if (::pipe2(wake_, O_CLOEXEC) != 0) throw Error("doorbell: no pipe");
  }
  thread_ = std::thread([this] { thread(); });
}

BrokerGateway::~BrokerGateway() {
  {
    std::lock_guard<std::mutex> lock(m_);
    stop_ = true;
  }
  cv_.notify_all();
  if (wake_[1] >= 0) {
    char c = 1;
    (void)!::write(wake_[1], &c, 1);
  }
  if (thread_.joinable()) thread_.join();
  if (doorbell_ >= 0) {
    ::close(doorbell_);
    ::unlink(doorbellPath());
  }
  for (int fd : wake_)
    if (fd >= 0) ::close(fd);
  watch_.reset();
  asks_.reset();
  requests_.reset();
}

void BrokerGateway::configured(GatewayChannels channels) {
  {
    std::lock_guard<std::mutex> lock(m_);
    channels_ = std::move(channels);
    configured_ = true;
  }
  cv_.notify_all();
}

bool BrokerGateway::waitUp(const std::atomic<int>& stop) {
  std::unique_lock<std::mutex> lock(m_);
  while (!up_ && error_.empty()) {
    if (stop.load()) return false;
    cv_.wait_for(lock, std::chrono::milliseconds(100));
  }
  if (!error_.empty()) throw Error(error_);
  return true;
}

std::string BrokerGateway::error() {
  std::lock_guard<std::mutex> lock(m_);
  return error_;
}

void BrokerGateway::thread() {
  // the broker starts while instances configure (and, but for external topics, while the
  // first ticks run); then what other processes take part in goes to it
  try {
    if (doorbell_ >= 0) {
      // lazy: nobody watches until a tool rings (the broker's start, ~0.25 s of a core, and its
      // end are not paid by a run nobody attaches to)
      for (;;) {
        pollfd fds[2] = {{doorbell_, POLLIN, 0}, {wake_[0], POLLIN, 0}};
        if (::poll(fds, 2, -1) < 0 && errno != EINTR) break;
        if (fds[1].revents) return;
        if (fds[0].revents) {
          int c = ::accept4(doorbell_, nullptr, nullptr, SOCK_CLOEXEC);
          if (c >= 0) ::close(c);
          break;
        }
      }
    }
    if (opt_.external_broker)
      bus_.attachBroker(opt_.runtime_name);
    else
      bus_.startBroker(plan_, opt_.runtime_name);
    {
      std::unique_lock<std::mutex> lock(m_);
      cv_.wait(lock, [&] { return configured_ || stop_; });
      if (stop_) return;
    }
    bus_.offer(kGraphTopic, kGraphType).orThrow(std::string(kGraphTopic) + ": ");
    for (auto& [topic, type] : channels_.external_out) bus_.offer(topic, type).orThrow(topic + ": ");
    for (auto& [topic, type] : channels_.external_in) bus_.listen(topic, type).orThrow(topic + ": ");
    requests_ = bus_.subscribeBroker(kRequestTopic, kRequestType, kMaxQueue, kMaxHistory);
    requests_->onArrival([this] {
      {
        std::lock_guard<std::mutex> lock(m_);
        pending_ = true;
      }
      cv_.notify_all();
    });
    if (!channels_.wanted.empty()) {
      // as many as the broker's subscriber ports hold: the rest is one warning, and the
      // broker still serves every tool (one that publishes asks again)
      asks_ = bus_.advertiseBroker(kRequestTopic, kRequestType, kMaxHistory);
      std::vector<std::string> deaf;
      for (auto it = channels_.wanted.begin(); it != channels_.wanted.end();)
        if (auto heard = bus_.listen(it->first, it->second)) {
          ++it;
        } else {
          if (deaf.empty()) deaf.push_back(heard.why());
          deaf.push_back(it->first);
          it = channels_.wanted.erase(it);
        }
      if (!deaf.empty())
        std::fprintf(stderr,
                     "catsim-host: warning: %zu channels this host subscribes and nothing in it publishes (the "
                     "first %s) are not heard from other processes: %s (the run goes on)\n",
                     deaf.size() - 1, printable(deaf[1]).c_str(), printable(deaf[0]).c_str());
    }
  } catch (const std::exception& e) {
    {
      std::lock_guard<std::mutex> lock(m_);
      error_ = std::string("the broker: ") + e.what();
    }
    cv_.notify_all();
    return;
  }
  up_ = true;
  cv_.notify_all();
  serve();
}

void BrokerGateway::handle(const std::string& text, std::set<std::string>& refused) {
  auto r = parseRequest(text);
  if (!r || r->runtime == opt_.runtime_name) return;  // not a request, or this host's own
  auto done = r->op == "offer" ? bus_.offer(r->topic, r->type, r->max_hz) : bus_.listen(r->topic, r->type);
  // a channel this host does not have is another host's: no line for that
  if (!done && !done.why().starts_with("no ") && refused.insert(r->runtime + " " + r->op + " " + r->topic).second)
    std::fprintf(stderr, "catsim-host: warning: %s asked for %s: refused: %s (the run goes on)\n",
                 printable(describeRuntime(r->runtime)).c_str(), printable(r->topic).c_str(),
                 printable(done.why()).c_str());
}

void BrokerGateway::serve() {
  // a tool's request: "offer TOPIC TYPE RUNTIME" (it subscribes) or "listen TOPIC TYPE RUNTIME"
  // (it publishes), served the moment it arrives; refusals are one line each, once per tool
  // and topic. Besides: other hosts are asked again each second (one that starts later), and
  // tools that die or stop answering are named twice a second, whatever the run does
  std::set<std::string> refused;
  if (opt_.watch_tools) watch_ = std::make_unique<ToolWatch>(opt_.runtime_name);
  using Clock = std::chrono::steady_clock;
  auto next_ask = Clock::now(), next_watch = Clock::now() + std::chrono::milliseconds(500);
  const auto& ti = msg::Traits<msg::std_msgs::String>::info();
  for (;;) {
    auto now = Clock::now();
    if (asks_ && now >= next_ask) {
      next_ask = now + std::chrono::seconds(1);
      for (auto& [topic, type] : channels_.wanted) sendRequest(*asks_, "offer", topic, type, opt_.runtime_name);
    }
    if (watch_ && now >= next_watch) {
      next_watch = now + std::chrono::milliseconds(500);
      watch_->poll();
    }
    const void* p = nullptr;
    ChunkMeta meta;
    while (requests_->take(&p, &meta)) {
      std::string text;
      if (msg::validateLayout(ti, p, meta.used))
        text = std::string(static_cast<const msg::std_msgs::String*>(p)->data.view());
      requests_->release(p);
      handle(text, refused);
    }
    std::unique_lock<std::mutex> lock(m_);
    auto until = watch_ ? next_watch : Clock::now() + std::chrono::minutes(1);
    if (asks_ && next_ask < until) until = next_ask;
    cv_.wait_until(lock, until, [&] { return pending_ || stop_; });
    if (stop_) return;
    pending_ = false;
  }
}

}  // namespace catsim::core
