#include "loader.hpp"

#include <boost/dll/shared_library.hpp>

#include <dlfcn.h>

#include <filesystem>
#include <map>
#include <mutex>

namespace catsim::core {

struct LoadedPlugin::Library {
  boost::dll::shared_library lib;
};

static std::string version(uint32_t v) {
  return std::to_string(v >> 16) + "." + std::to_string(v & 0xffff);
}

LoadedPlugin loadPlugin(const Manifest& m) {
  const std::string path = m.library_path.string();
  // a plugin per vehicle asks for the same library and phase a thousand times: checked once
  static std::mutex checked_m;
  static auto* checked = new std::map<std::pair<std::string, int>, LoadedPlugin>();
  const std::pair<std::string, int> key{path, static_cast<int>(m.phase)};
  {
    std::lock_guard<std::mutex> lock(checked_m);
    if (auto it = checked->find(key); it != checked->end()) return it->second;
  }
  const std::string where = m.file.string() + ": library: ";
  if (!std::filesystem::exists(m.library_path))
    throw Error(where + "plugin " + m.name + ": library " + path + " does not exist (was the plugin built?)");
  // dlopen of a FIFO or a device waits for a writer forever: a library is a regular file
  if (!std::filesystem::is_regular_file(m.library_path))
    throw Error(where + "plugin " + m.name + ": library " + path +
                " is not a regular file (a device, pipe or socket), not a shared library");
  // one mapping per library file, shared by all instances, kept until the process exits:
  // unloading C++ libraries (and what they pull in, e.g. cairo) strands their static state
  // (never destroyed: a static map's destructor would dlclose them at exit)
  static auto* cache = new std::map<std::string, std::shared_ptr<LoadedPlugin::Library>>();
  std::shared_ptr<LoadedPlugin::Library> lib = (*cache)[path];
  if (!lib) {
    lib = std::make_shared<LoadedPlugin::Library>();
    boost::system::error_code ec;
    lib->lib.load(path, boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local, ec);
    if (ec) {
      const char* detail = ::dlerror();
      throw Error(where + "plugin " + m.name + ": cannot load " + path + ": " +
                  (detail ? std::string(detail) : ec.message()));
    }
    (*cache)[path] = lib;  // only a library that loaded is kept
  }
  if (!lib->lib.has(CATSIM_PLUGIN_ENTRY_SYMBOL))
    throw Error(where + "plugin " + m.name + ": " + path + " does not export " + CATSIM_PLUGIN_ENTRY_SYMBOL +
                " (register the class with CATSIM_PLUGIN)");
  auto& entry = lib->lib.get<const catsim_plugin_api_t*()>(CATSIM_PLUGIN_ENTRY_SYMBOL);
  const catsim_plugin_api_t* api = entry();
  if (!api) throw Error(where + "plugin " + m.name + ": " + CATSIM_PLUGIN_ENTRY_SYMBOL + " returned no table");
  if ((api->api_version >> 16) != CATSIM_API_VERSION_MAJOR)
    throw Error(where + "plugin " + m.name + " was built for catsim plugin API " + version(api->api_version) +
                " but this host speaks " + version(CATSIM_API_VERSION) + "; rebuild the plugin against this SDK");
  if (!CATSIM_ABI_HAS(api, catsim_plugin_api_t, destroy))
    throw Error(where + "plugin " + m.name + ": entry table is too small (" + std::to_string(api->struct_size) +
                " bytes); rebuild the plugin");
  // report every missing piece at once
  std::vector<std::string> missing;
  auto need = [&](bool ok, const char* what) {
    if (!ok) missing.push_back(what);
  };
  need(api->create && api->destroy && api->configure && api->reset && api->shutdown, "lifecycle functions");
  uint32_t phase_bit = m.phase == Phase::kPreStep ? CATSIM_HOOK_PRE_STEP
                       : m.phase == Phase::kStep  ? CATSIM_HOOK_STEP
                                                  : CATSIM_HOOK_POST_STEP;
  catsim_step_fn fn = m.phase == Phase::kPreStep ? api->pre_step : m.phase == Phase::kStep ? api->step : api->post_step;
  need((api->hooks & phase_bit) && fn, m.phase == Phase::kPreStep ? "preStep"
                                       : m.phase == Phase::kStep  ? "step"
                                                                  : "postStep");
  if (!missing.empty())
    throw Error(where + "plugin " + m.name + " (class " + (api->class_name ? api->class_name : "?") + ") lacks " +
                join(missing) + ", which its manifest's phase " + phaseName(m.phase) + " needs");
  LoadedPlugin loaded{lib, api};
  std::lock_guard<std::mutex> lock(checked_m);
  checked->emplace(key, loaded);
  return loaded;
}

}  // namespace catsim::core
