// The one header a plugin author includes (plus the message packages it uses).
//
//   #include <catsim/plugin.hpp>
//   #include <catsim/msg/std_msgs.hpp>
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
// manifest whose phase the class does not implement. Anything a hook throws
// reaches the host as the one line the run stops with.
#pragma once

#include <catsim/abi.h>
#include <catsim/channel.hpp>
#include <catsim/error.hpp>
#include <catsim/params.hpp>
#include <catsim/register.hpp>
#include <catsim/step_info.hpp>
#include <catsim/vehicle.hpp>

#include <cstddef>
#include <cstdint>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
#include <type_traits>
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
    return Publisher<T>(host_, open(host_->advertise, topic, msg::Traits<T>::info()));
  }
  /// a subscriber on a topic the manifest declares under `subscribes`
  template <msg::Message T>
  Subscriber<T> subscribe(const std::string& topic) {
    return Subscriber<T>(host_, open(host_->subscribe, topic, msg::Traits<T>::info()));
  }
  /// a publisher for a type known at run time (a declared topic, or any with publishes_any)
  RawPublisher advertiseRaw(const std::string& topic, const msg::TypeInfo& type) {
    return RawPublisher(host_, open(host_->advertise, topic, type), &type);
  }
  /// a subscriber for a declared subscription (or any channel with subscribes_all), typed at run
  /// time: look the type up by the name subscriptions() gives with msg::findType (catsim/msg/types.hpp)
  RawSubscriber subscribeRaw(const std::string& topic, const msg::TypeInfo& type) {
    return RawSubscriber(host_, open(host_->subscribe, topic, type), &type, topic);
  }

  /// a topic this instance subscribes to (its manifest's, or every channel with subscribes_all)
  struct Subscription {
    std::string topic, type;  ///< resolved channel name, ROS type name
  };
  [[nodiscard]] std::vector<Subscription> subscriptions() const {
    std::vector<Subscription> out;
    int n = host_->subscription_count(ctx_);
    for (int i = 0; i < n; ++i) out.push_back({host_->subscription_topic(ctx_, i), host_->subscription_type(ctx_, i)});
    return out;
  }

  /// the scenario's vehicles (needs a host of plugin API 1.1 or later)
  [[nodiscard]] std::vector<Vehicle> vehicles() const {
    if (!CATSIM_ABI_HAS(host_, catsim_host_api_t, vehicle_param))
      throw Error("this host predates vehicles (plugin API 1.1)");
    std::vector<Vehicle> out;
    int n = host_->vehicle_count(ctx_);
    for (int i = 0; i < n; ++i) out.emplace_back(host_, ctx_, i);
    return out;
  }

  /// the run's base tick (the scenario's step), ns; 0 from a host before plugin API 1.2
  [[nodiscard]] int64_t stepNs() const {
    return CATSIM_ABI_HAS(host_, catsim_host_api_t, step_ns) ? host_->step_ns(ctx_) : 0;
  }
  /// the number of the instance's host in this process (1, 2, ... as hosts are made, never
  /// reused); 0 from a host before plugin API 1.4. What belongs to one run rather than to the
  /// process (a cache, a scene) is kept per host by it: an embedding program (a vector of
  /// Gymnasium-style envs) may run several hosts at once, one after another, or both
  [[nodiscard]] uint64_t hostId() const {
    return CATSIM_ABI_HAS(host_, catsim_host_api_t, host_id) ? host_->host_id(ctx_) : 0;
  }
  /// the sim time the run ends at, ns (its duration); nullopt when it runs until stopped (or
  /// the host predates plugin API 1.2)
  [[nodiscard]] std::optional<int64_t> endNs() const {
    if (!CATSIM_ABI_HAS(host_, catsim_host_api_t, end_ns)) return std::nullopt;
    int64_t e = host_->end_ns(ctx_);
    return e > 0 ? std::optional<int64_t>(e) : std::nullopt;
  }

  /// the instance's robot, which must be a vehicle of the scenario (a sensor on a car);
  /// throws Error ("robot: 'x' is not a vehicle of this scenario") otherwise
  [[nodiscard]] std::string vehicleRobot() const {
    std::string r = robot();
    for (auto& v : vehicles())
      if (v.robot() == r) return r;
    throw Error("robot: '" + r + "' is not a vehicle of this scenario");
  }

  void logInfo(const std::string& s) const { host_->log(ctx_, CATSIM_LOG_INFO, s.c_str()); }
  void logWarn(const std::string& s) const { host_->log(ctx_, CATSIM_LOG_WARN, s.c_str()); }
  void logError(const std::string& s) const { host_->log(ctx_, CATSIM_LOG_ERROR, s.c_str()); }
  /// true once the run is being stopped (a signal, a stop request): a configure that takes
  /// long (thousands of vehicles) checks it now and then and returns early, its work
  /// unfinished; the host then shuts the instance down without an error. False from a host
  /// before plugin API 1.2
  [[nodiscard]] bool stopping() const {
    return CATSIM_ABI_HAS(host_, catsim_host_api_t, stopping) && host_->stopping(ctx_) != 0;
  }
  /// runs fn(begin, end) over [0, n) split into one block per thread of the host (each of at
  /// least `grain` indices) and returns when every block has returned: a plugin's per-vehicle
  /// loop on the host's cores. Block b runs on the host's thread b call after call, so what a
  /// block touches (its cars' channels) stays in that core's cache, as the instances of a wave
  /// spread over the threads do. fn must touch only what its indices own (publishing on their
  /// own channels is fine); any --threads gives the same results. The whole range at once in
  /// the calling thread when the host keeps the tick on one thread (--threads 1, or the
  /// scheduler found that faster), from inside a spread wave, or before plugin API 1.3. The
  /// first block's exception that one throws (by index) is rethrown here once all returned.
  /// The Context lives as long as the instance: keep a pointer from configure to call it in a
  /// hook.
  template <class F>
  void parallelFor(size_t n, F&& fn, size_t grain = 64) const {
    if (!CATSIM_ABI_HAS(host_, catsim_host_api_t, parallel_for)) {
      fn(size_t{0}, n);
      return;
    }
    struct Job {
      std::remove_reference_t<F>* fn;
      std::mutex m;
      size_t at = SIZE_MAX;
      std::exception_ptr error;
    } job{&fn, {}, SIZE_MAX, nullptr};
    host_->parallel_for(
        ctx_, n, grain,
        [](void* a, size_t b, size_t e) {
          auto* j = static_cast<Job*>(a);
          try {
            (*j->fn)(b, e);
          } catch (...) {
            std::lock_guard<std::mutex> lock(j->m);
            if (b < j->at) j->at = b, j->error = std::current_exception();
          }
        },
        &job);
    if (job.error) std::rethrow_exception(job.error);
  }
  /// asks the host to end the run cleanly after this tick
  void requestStop(const std::string& reason) const { host_->request_stop(ctx_, reason.c_str()); }

 private:
  using OpenFn = void* (*)(void*, const char*, const char*, const char*, char*, size_t);
  void* open(OpenFn fn, const std::string& topic, const msg::TypeInfo& type) {
    char err[CATSIM_ERROR_LENGTH] = {0};
    void* h = fn(ctx_, topic.c_str(), type.name, type.md5, err, sizeof err);
    if (!h) throw Error(err);
    return h;
  }

  const catsim_host_api_t* host_;
  void* ctx_;
  Params params_;
};

}  // namespace catsim::sdk
