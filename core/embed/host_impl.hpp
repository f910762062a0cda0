// Inside the embedding face: what a catsim::Host holds. The plugin fixture (core/testing)
// makes one from a scenario it builds in code.
#pragma once

#include <catsim/host.hpp>

#include "host/host.hpp"

#include <memory>

namespace catsim {

struct Host::Impl {
  std::unique_ptr<core::Host> host;
  core::Instance* endpoint{nullptr};  // the caller's instance
  const catsim_host_api_t* api{nullptr};
};

}  // namespace catsim
