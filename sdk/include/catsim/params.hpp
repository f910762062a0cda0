// Parameters, as the host validated them against the plugin's manifest.
#pragma once

#include <catsim/abi.h>
#include <catsim/error.hpp>

#include <cstdint>
#include <string>
#include <type_traits>

namespace catsim::sdk {

namespace detail {
/// reads one typed value through `call(type, out)`, which answers like catsim_host_api_t::param
template <class T, class Call>
T readParam(Call&& call, const char* name) {
  auto check = [&](int rc, const char* type) {
    if (rc == 1) throw Error(std::string("parameter '") + name + "' is not declared in the manifest");
    if (rc == 2) throw Error(std::string("parameter '") + name + "' is not of type " + type + " in the manifest");
  };
  if constexpr (std::is_same_v<T, bool>) {
    uint8_t v = 0;
    check(call(CATSIM_PARAM_BOOL, &v), "bool");
    return v != 0;
  } else if constexpr (std::is_integral_v<T>) {
    int64_t v = 0;
    check(call(CATSIM_PARAM_INT, &v), "int");
    return static_cast<T>(v);
  } else if constexpr (std::is_floating_point_v<T>) {
    double v = 0;
    check(call(CATSIM_PARAM_DOUBLE, &v), "double");
    return static_cast<T>(v);
  } else {
    static_assert(std::is_same_v<T, std::string>, "parameters are bool, integers, floating point or std::string");
    const char* v = nullptr;
    check(call(CATSIM_PARAM_STRING, &v), "string");
    return v ? std::string(v) : std::string();
  }
}
}  // namespace detail

/// Read-only view of an instance's parameters. Every parameter the manifest
/// declares has a value here (the scenario's, or the manifest default); its
/// type and range were checked before the plugin was loaded.
class Params {
 public:
  Params(const catsim_host_api_t* host, void* ctx) : host_(host), ctx_(ctx) {}

  /// the value of `name` as T (bool, an integer type, double/float or std::string);
  /// throws Error when the manifest does not declare it with that type
  template <class T>
  [[nodiscard]] T get(const char* name) const {
    return detail::readParam<T>([&](int type, void* out) { return host_->param(ctx_, name, type, out); }, name);
  }

 private:
  const catsim_host_api_t* host_;
  void* ctx_;
};

}  // namespace catsim::sdk
