// catsim-view: what its parts share. The server (server.cpp) speaks HTTP and the
// Foxglove WebSocket protocol on one io thread; a source (live.cpp: a running host,
// bag.cpp: a bag file) runs on the main thread and feeds it.
//
//   source ──message/time/channels──▶ Hub (io thread) ──frames──▶ each client
//   source ◀──wanted channels, publishes, parameters── Hub ◀──JSON/binary── client
#pragma once

#include <nlohmann/json.hpp>

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

namespace catsim::view {

/// one advertised channel: a topic with its ROS 1 type and definition
struct Channel {
  uint32_t id{0};
  std::string topic, type, schema;
  bool operator==(const Channel&) const = default;
};

/// a message a client publishes (Foxglove "client message data"), for the source
struct ClientPublish {
  std::string topic, type;
  std::string bytes;                               ///< ROS 1 serialised
  std::function<void(const std::string&)> refuse;  ///< tells the client why, in one line (any thread)
};

/// what a source gives the server and takes from it. Every method may be called
/// from the io thread while run() runs on the main thread: implementations lock.
class Source {
 public:
  virtual ~Source() = default;
  /// "live" or "bag", and what the page shows of it
  virtual nlohmann::json metadata() = 0;
  /// the set of channels some client subscribes to changed
  virtual void want(const std::set<uint32_t>& channels) = 0;
  /// a client published: queue it (the run loop sends it)
  virtual void publish(ClientPublish p) = 0;
  /// Foxglove parameters (bag playback: catsim.playback.time, ...); empty when none
  virtual nlohmann::json getParameters(const std::vector<std::string>& names) = 0;
  /// sets them; returns an error line or ""
  virtual std::string setParameters(const nlohmann::json& params) = 0;
};

/// the server's face for a source (thread-safe: posts onto the io thread)
class Sink {
 public:
  virtual ~Sink() = default;
  virtual void channels(std::vector<Channel> all) = 0;
  virtual void message(uint32_t channel, int64_t time_ns, std::shared_ptr<const std::string> bytes) = 0;
  virtual void time(int64_t time_ns) = 0;
  virtual void status(int level, const std::string& text) = 0;
  /// forget what was last sent on each channel (a bag seeks: stale frames must not reach new clients)
  virtual void resetLatest() = 0;
};

struct ServerOptions {
  std::string bind{"127.0.0.1"};
  uint16_t port{8765};
  std::string assets;          ///< folder of the page; "" serves none
  unsigned max_clients{8};     ///< WebSocket clients at once; more get HTTP 503
  size_t max_frame{1 << 20};   ///< largest message a client may send (bytes)
  size_t max_queue{16 << 20};  ///< bytes queued for one slow client before messages are dropped
};

/// the HTTP + WebSocket server, its io thread started by start()
class Server {
 public:
  Server(ServerOptions o, Source& src);
  ~Server();
  /// binds and listens (throws catsim::Error naming the address), then serves on a thread
  void start();
  [[nodiscard]] uint16_t port() const;
  [[nodiscard]] Sink& sink();
  /// closes every client and the listener, joins the thread
  void stop();
  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

/// "/a/b.js?x" -> "a/b.js" under the assets folder, or "" when the target leaves it or is
/// not a plain path: "..", ".", hidden names, backslashes, NUL, bad or encoded "/" escapes
std::string assetPath(const std::string& target);

}  // namespace catsim::view
