// The channels Python holds: a subscriber and a publisher over the host's C ABI (the one a
// plugin's channels use), for both doors: a Host driven from Python and a Python plugin.
#pragma once

#include "codec.hpp"

#include <catsim/channel.hpp>

#include <memory>
#include <string>

namespace catsim::python {

/// false once the run a channel belongs to has shut down: its handles are gone
using Alive = std::shared_ptr<bool>;

class Subscriber {
 public:
  Subscriber(sdk::RawSubscriber sub, std::string topic, const msg::TypeInfo& type, Alive alive)
      : sub_(std::move(sub)), topic_(std::move(topic)), type_(type), alive_(std::move(alive)) {}
  /// the newest message that has arrived (so far), taking what waited; None before the first
  py::object latest();
  /// the oldest message not looked at yet; None when none waits (iteration's step)
  py::object next();
  /// sim time of the newest message looked at (s); None before the first
  [[nodiscard]] py::object latestTime() const;
  [[nodiscard]] const std::string& topic() const { return topic_; }
  [[nodiscard]] const msg::TypeInfo& type() const { return type_; }

 private:
  void check() const;
  sdk::RawSubscriber sub_;
  std::string topic_;
  const msg::TypeInfo& type_;
  Alive alive_;
  py::object last_ = py::none();
  int64_t last_ns_{-1};
};

class Publisher {
 public:
  Publisher(sdk::RawPublisher pub, std::string topic, const msg::TypeInfo& type, Alive alive)
      : pub_(std::move(pub)), topic_(std::move(topic)), type_(type), alive_(std::move(alive)) {}
  /// copies the message into a chunk and publishes it; TypeError/ValueError naming the field
  void publish(py::handle message);
  [[nodiscard]] bool hasSubscribers() const;
  [[nodiscard]] const std::string& topic() const { return topic_; }
  [[nodiscard]] const msg::TypeInfo& type() const { return type_; }

 private:
  void check() const;
  sdk::RawPublisher pub_;
  std::string topic_;
  const msg::TypeInfo& type_;
  Alive alive_;
};

/// the one Python exception of catsim (catsim.Error, a RuntimeError)
py::handle errorType();
[[noreturn]] void raise(const std::string& line);

}  // namespace catsim::python
