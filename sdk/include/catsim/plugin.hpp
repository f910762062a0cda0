// The one header a plugin author includes.
//
//   #include <catsim/plugin.hpp>
//   class Hello {
//    public:
//     void configure(catsim::sdk::Context& ctx) { pub_ = ctx.advertise<catsim::msg::std_msgs::Float64>("~/hello"); }
//     void preStep(const catsim::sdk::StepInfo& info) { pub_.publish({info.simTime()}); }
//    private:
//     catsim::sdk::Publisher<catsim::msg::std_msgs::Float64> pub_;
//   };
//   CATSIM_PLUGIN(Hello)
//
// Hooks are optional member functions, detected at compile time:
//   configure(Context&), preStep(const StepInfo&), step(const StepInfo&),
//   postStep(const StepInfo&), reset(), shutdown().
// The manifest names the phase the instance runs in; the host refuses a
// manifest whose phase the class does not implement.
#pragma once

#include <catsim/abi.h>
#include <catsim/channel.hpp>
#include <catsim/error.hpp>
#include <catsim/msg/types.hpp>
#include <catsim/params.hpp>
#include <catsim/register.hpp>
#include <catsim/step_info.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace catsim::sdk {

/// What an instance can ask of the host: its parameters, robot, channels, log.
class Context {
 public:
  Context(const catsim_host_api_t* host, void* ctx) : host_(host), ctx_(ctx), params_(host, ctx) {}

  /// parameters, validated against the manifest
  [[nodiscard]] const Params& params() const { return params_; }
  /// the robot (namespace) this instance serves; "" when it has none
  [[nodiscard]] std::string robot() const { return host_->robot(ctx_); }
  /// the instance name from the scenario
  [[nodiscard]] std::string name() const { return host_->instance_name(ctx_); }
  /// a seed for this instance's random numbers (derived from the run's --seed)
  [[nodiscard]] uint64_t seed() const { return host_->seed(ctx_); }
  /// the full name of a topic ("~/vel" -> "/ego/vel", after remapping)
  [[nodiscard]] std::string resolve(const std::string& topic) const { return host_->resolve(ctx_, topic.c_str()); }

  /// a publisher on a topic the manifest declares under `publishes`
  template <msg::Message T>
  Publisher<T> advertise(const std::string& topic) {
    char err[512] = {0};
    const auto& ti = msg::Traits<T>::info();
    void* h = host_->advertise(ctx_, topic.c_str(), ti.name, ti.md5, err, sizeof err);
    if (!h) throw Error(err);
    return Publisher<T>(host_, h);
  }
  /// a subscriber on a topic the manifest declares under `subscribes`
  template <msg::Message T>
  Subscriber<T> subscribe(const std::string& topic) {
    char err[512] = {0};
    const auto& ti = msg::Traits<T>::info();
    void* h = host_->subscribe(ctx_, topic.c_str(), ti.name, ti.md5, err, sizeof err);
    if (!h) throw Error(err);
    return Subscriber<T>(host_, h);
  }

  /// a topic this instance subscribes to (its manifest's, or every channel with subscribes_all)
  struct Subscription {
    std::string topic, type;
  };
  [[nodiscard]] std::vector<Subscription> subscriptions() const {
    std::vector<Subscription> out;
    int n = host_->subscription_count(ctx_);
    for (int i = 0; i < n; ++i) out.push_back({host_->subscription_topic(ctx_, i), host_->subscription_type(ctx_, i)});
    return out;
  }
  /// a subscriber for any declared subscription, typed at run time
  RawSubscriber subscribeRaw(const std::string& topic) {
    for (auto& s : subscriptions())
      if (s.topic == topic) {
        const msg::TypeInfo* t = msg::findType(s.type);
        if (!t) throw Error("subscribeRaw(" + topic + "): type " + s.type + " is unknown to this SDK");
        char err[512] = {0};
        void* h = host_->subscribe(ctx_, topic.c_str(), t->name, t->md5, err, sizeof err);
        if (!h) throw Error(err);
        return RawSubscriber(host_, h, t, topic);
      }
    throw Error("subscribeRaw(" + topic + "): not among this instance's subscriptions");
  }

  /// a publisher for a type known at run time (a declared topic, or any with publishes_any)
  RawPublisher advertiseRaw(const std::string& topic, const msg::TypeInfo& type) {
    char err[512] = {0};
    void* h = host_->advertise(ctx_, topic.c_str(), type.name, type.md5, err, sizeof err);
    if (!h) throw Error(err);
    return RawPublisher(host_, h, &type);
  }

  /// the scenario's vehicles (needs a host of plugin API 1.1 or later)
  [[nodiscard]] std::vector<Vehicle> vehicles() const {
    if (host_->struct_size < offsetof(catsim_host_api_t, vehicle_param) + sizeof(host_->vehicle_param))
      throw Error("this host predates vehicles (plugin API 1.1)");
    std::vector<Vehicle> out;
    int n = host_->vehicle_count(ctx_);
    for (int i = 0; i < n; ++i) out.emplace_back(host_, ctx_, i);
    return out;
  }

  void logInfo(const std::string& s) const { host_->log(ctx_, CATSIM_LOG_INFO, s.c_str()); }
  void logWarn(const std::string& s) const { host_->log(ctx_, CATSIM_LOG_WARN, s.c_str()); }
  void logError(const std::string& s) const { host_->log(ctx_, CATSIM_LOG_ERROR, s.c_str()); }
  /// asks the host to end the run cleanly after this tick
  void requestStop(const std::string& reason) const { host_->request_stop(ctx_, reason.c_str()); }

 private:
  const catsim_host_api_t* host_;
  void* ctx_;
  Params params_;
};

}  // namespace catsim::sdk
