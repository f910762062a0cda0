// A Python controller's context: what its configure(ctx) and step(ctx) receive.
#pragma once

#include "channels.hpp"

#include <catsim/abi.h>

namespace catsim::python {

class PluginContext {
 public:
  PluginContext(const catsim_host_api_t* host, void* ctx);
  [[nodiscard]] py::object param(const std::string& name, py::object fallback) const;
  Subscriber subscribe(const std::string& topic, py::handle type);
  Publisher advertise(const std::string& topic, py::handle type);
  [[nodiscard]] double time() const { return static_cast<double>(info_.sim_time_ns) * 1e-9; }
  [[nodiscard]] double dt() const { return static_cast<double>(info_.dt_ns) * 1e-9; }
  [[nodiscard]] uint64_t iteration() const { return info_.iteration; }
  [[nodiscard]] double stepLength() const;
  [[nodiscard]] std::string robot() const;
  [[nodiscard]] std::string name() const;
  [[nodiscard]] uint64_t seed() const;
  [[nodiscard]] std::string resolve(const std::string& topic) const;
  void log(int level, const std::string& text) const;
  void requestStop(const std::string& reason) const;

  void setStep(const catsim_step_info_t& info) { info_ = info; }
  void configured() { configured_ = true; }
  /// the instance has shut down: its channels are gone
  void closed() { *alive_ = false; }

 private:
  const catsim_host_api_t* host_;
  void* ctx_;
  Alive alive_;
  catsim_step_info_t info_{};
  bool configured_{false};
};

/// the catsim_python_bridge_t the plugin takes from the capsule
const void* pluginBridge();
void bindPlugin(py::module_& m);

}  // namespace catsim::python
