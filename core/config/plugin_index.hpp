// What a scenario needs to know of every plugin on the search path (its scenario key, the
// vehicle fields that insert it), without reading every manifest at every start.
#pragma once

#include "manifest.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace catsim::core {

/// a plugin of the search path as the scenario's index sees it: its manifest's name,
/// scenario_key, vehicle_params and per_vehicle (the rest of `fields` is left empty)
struct PluginSummary {
  std::string name;  // its folder's
  std::filesystem::path file;
  Manifest fields;
};

/// every plugin of the search path whose manifest reads and checks (a broken one is left out:
/// it is reported when a scenario uses it), in name order.
///
/// yaml-cpp reads a few MB a second, and two dozen manifests were most of a small scenario's
/// start-up; so the text of the four fields is kept in a cache file
/// ($XDG_CACHE_HOME/catsim/plugin-index, else ~/.cache/catsim/plugin-index) for each manifest
/// that read and checked whole, with the file's size and a hash of its bytes, under the core
/// library's identity. A manifest whose bytes differ is read whole again.
/// The cache holds only manifest text, so its reading is the manifest's own; a cache that cannot
/// be read or written is no cache (nothing fails).
std::vector<PluginSummary> summarizePlugins();

/// the cache file summarizePlugins uses (empty: none, no home)
std::filesystem::path pluginIndexCacheFile();

}  // namespace catsim::core
