// One vehicle of the scenario, as the host validated it against the manifests'
// vehicle_params (Context::vehicles()).
#pragma once

#include <catsim/abi.h>
#include <catsim/params.hpp>

#include <string>

namespace catsim::sdk {

/// One vehicle of the scenario: its robot name, whether its per-vehicle
/// channels exist, and the fields the manifests' vehicle_params declare.
class Vehicle {
 public:
  Vehicle(const catsim_host_api_t* host, void* ctx, int index) : host_(host), ctx_(ctx), index_(index) {}
  /// the robot (namespace) of the vehicle, unique in the scenario
  [[nodiscard]] std::string robot() const { return host_->vehicle_robot(ctx_, index_); }
  /// false when the scenario switched this vehicle's topics off (topics: false)
  [[nodiscard]] bool topics() const { return host_->vehicle_topics(ctx_, index_) == 1; }
  /// a field of the vehicle (X, laser_sensor, ...) as T; throws Error when no manifest declares it so
  template <class T>
  [[nodiscard]] T get(const char* name) const {
    return detail::readParam<T>(
        [&](int type, void* out) { return host_->vehicle_param(ctx_, index_, name, type, out); }, name);
  }

 private:
  const catsim_host_api_t* host_;
  void* ctx_;
  int index_;
};

}  // namespace catsim::sdk
