// Loads plugin libraries through Boost.DLL and checks their entry table.
#pragma once

#include "../config/manifest.hpp"

#include <catsim/abi.h>

#include <memory>

namespace catsim::core {

/// a loaded library and its entry table; the library stays mapped while this lives
struct LoadedPlugin {
  struct Library;
  std::shared_ptr<Library> library;
  const catsim_plugin_api_t* api{nullptr};
};

/// loads the manifest's library; throws Error naming the manifest and library on any failure
/// (missing or corrupt file, no entry symbol, API version or phase mismatch)
LoadedPlugin loadPlugin(const Manifest& m);

}  // namespace catsim::core
