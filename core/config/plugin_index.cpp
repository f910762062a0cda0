#include "plugin_index.hpp"

#include <catsim/files.hpp>

#include <sys/stat.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <vector>

namespace fs = std::filesystem;

namespace catsim::core {

namespace {

constexpr const char* kMagic = "catsim-plugin-index 1";
constexpr size_t kMaxCacheBytes = size_t{16} << 20;
constexpr size_t kMaxEntries = 1024;
// the fields the index reads (parseIndexFields): the cache keeps their text only
const char* const kIndexKeys[] = {"name", "scenario_key", "vehicle_params", "per_vehicle"};

/// what tells a manifest changed: its bytes (a rewrite within the file system's clock tick
/// keeps its size and times, not its text)
struct Identity {
  unsigned long long size{0}, hash{0};
  bool operator==(const Identity&) const = default;
};

Identity identify(const std::string& text) {
  unsigned long long h = 14695981039346656037ULL;  // FNV-1a, 64 bits
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ULL;
  return Identity{text.size(), h};
}

std::string identityText(const Identity& id) {
  return std::to_string(id.size) + " " + std::to_string(id.hash);
}

/// the core library this process runs (its path, size and times): a cache written by another
/// build of it is not read
std::string coreIdentity() {
  const fs::path lib = coreLibrary();
  struct stat st {};
  if (lib.empty() || ::stat(lib.c_str(), &st) != 0) return "";
  return lib.string() + " " + std::to_string(st.st_size) + " " + std::to_string(st.st_mtim.tv_sec) + "." +
         std::to_string(st.st_mtim.tv_nsec) + " " + std::to_string(st.st_ctim.tv_sec) + "." +
         std::to_string(st.st_ctim.tv_nsec);
}

struct Entry {
  Identity id;
  std::string slice;  // the index fields' text, as the manifest has it
};

using Cache = std::map<std::string, Entry>;  // manifest file -> entry

// "<magic>\n<core identity>\n" then per entry "<size> <hash> <path bytes> <slice bytes>\n<path><slice>"
Cache readCache(const fs::path& file, const std::string& core) {
  Cache out;
  std::string text;
  try {
    text = readTextFile(file.string(), "plugin index", kMaxCacheBytes);
  } catch (const Error&) {
    return out;  // none yet, or not one to read: no cache
  }
  std::string head = std::string(kMagic) + "\n" + core + "\n";
  if (core.empty() || text.compare(0, head.size(), head) != 0) return out;
  size_t at = head.size();
  while (at < text.size()) {
    size_t nl = text.find('\n', at);
    if (nl == std::string::npos) return {};
    Entry e;
    unsigned long long path_n = 0, slice_n = 0;
    int used = 0;
    std::string line = text.substr(at, nl - at);
    if (std::sscanf(line.c_str(), "%llu %llu %llu %llu%n", &e.id.size, &e.id.hash, &path_n, &slice_n, &used) != 4 ||
        static_cast<size_t>(used) != line.size())
      return {};
    at = nl + 1;
    if (path_n > text.size() - at || slice_n > text.size() - at - path_n) return {};
    std::string path = text.substr(at, path_n);
    e.slice = text.substr(at + path_n, slice_n);
    at += path_n + slice_n;
    out[path] = std::move(e);
  }
  return out;
}

// written whole or not at all (catsim's files: at most 0644), in a folder of the user's alone
void writeCache(const fs::path& file, const std::string& core, const Cache& cache) {
  std::error_code ec;
  std::vector<fs::path> missing;  // deepest first
  for (fs::path d = file.parent_path(); !d.empty() && d != d.root_path() && !fs::exists(d, ec); d = d.parent_path())
    missing.push_back(d);
  for (auto d = missing.rbegin(); d != missing.rend(); ++d)
    if (fs::create_directory(*d, ec)) fs::permissions(*d, fs::perms::owner_all, ec);
  std::string text = std::string(kMagic) + "\n" + core + "\n";
  for (auto& [path, e] : cache)
    text += identityText(e.id) + " " + std::to_string(path.size()) + " " + std::to_string(e.slice.size()) + "\n" +
            path + e.slice;
  try {
    writeTextFileAtomically(file.string(), text);
  } catch (const Error&) {
    // no room, no right, or another process writing it at once: the next start writes it
  }
}

/// the index fields' text of a manifest read whole, when it can be cut out: a block map at the
/// root, its keys at column 0, the text of each key up to the next
std::optional<std::string> sliceOf(const Node& root) {
  if (!root.source || !root.node.IsMap() || root.node.Style() != YAML::EmitterStyle::Block) return std::nullopt;
  const std::string& text = *root.source;
  std::vector<std::pair<size_t, std::string>> keys;  // where each key starts
  for (auto it = root.node.begin(); it != root.node.end(); ++it) {
    auto mark = it->first.Mark();
    if (mark.column != 0 || mark.pos < 0 || (!keys.empty() && static_cast<size_t>(mark.pos) <= keys.back().first))
      return std::nullopt;
    keys.emplace_back(static_cast<size_t>(mark.pos), it->first.Scalar());
  }
  std::string out;
  for (size_t i = 0; i < keys.size(); ++i) {
    bool wanted = false;
    for (const char* k : kIndexKeys) wanted |= keys[i].second == k;
    if (!wanted) continue;
    size_t end = i + 1 < keys.size() ? keys[i + 1].first : text.size();
    if (keys[i].first > text.size() || end > text.size()) return std::nullopt;
    out += text.substr(keys[i].first, end - keys[i].first);  // keys' places rise: never empty
    if (out.back() != '\n') out += '\n';
  }
  return out;
}

bool sameFields(const Manifest& a, const Manifest& b) {
  return a.name == b.name && a.scenario_key == b.scenario_key && a.per_vehicle_instances == b.per_vehicle_instances &&
         a.switches == b.switches && a.vehicle_params == b.vehicle_params;
}

/// the index fields read from a slice (throws Error as the manifest would)
Manifest fromSlice(const std::string& slice, const fs::path& file) {
  Manifest m;
  m.file = file;
  parseIndexFields(loadYamlText(slice, file.string()), m);
  return m;
}

}  // namespace

fs::path pluginIndexCacheFile() {
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && x[0] == '/') return fs::path(x) / "catsim" / "plugin-index";
  if (const char* h = std::getenv("HOME"); h && h[0] == '/') return fs::path(h) / ".cache" / "catsim" / "plugin-index";
  return {};
}

std::vector<PluginSummary> summarizePlugins() {
  const fs::path cache_file = pluginIndexCacheFile();
  const std::string core = cache_file.empty() ? "" : coreIdentity();
  Cache cache = core.empty() ? Cache{} : readCache(cache_file, core);
  bool changed = false;
  std::vector<PluginSummary> out;
  for (auto& [name, file] : listPlugins()) {
    const std::string key = file.string();
    std::string text;
    try {
      text = readTextFile(key, "manifest");
    } catch (const std::exception&) {
      continue;  // reported when a scenario uses it
    }
    const Identity id = identify(text);
    if (auto it = cache.find(key); it != cache.end() && it->second.id == id) {
      try {
        Manifest m = fromSlice(it->second.slice, file);
        if (m.name == name) {
          out.push_back({name, file, std::move(m)});
          continue;
        }
      } catch (const std::exception&) {
        // read whole below
      }
    }
    // read whole (and kept for findPlugin): the slice is cached only when it reads to the same fields
    changed |= cache.erase(key) > 0;
    try {
      Node root = loadYamlText(text, key);
      ManifestRef whole = keepManifest(file, loadManifest(root, file));
      if (whole->name != name) continue;
      if (auto slice = sliceOf(root)) {
        try {
          if (sameFields(fromSlice(*slice, file), *whole)) {
            cache[key] = Entry{id, *slice};
            changed = true;
          }
        } catch (const std::exception&) {
          // a slice that does not read alone (an alias into another field): not cached
        }
      }
      out.push_back({name, file, *whole});
    } catch (const std::exception&) {
      // a broken manifest: reported when a scenario uses that plugin
    }
  }
  if (changed && !core.empty()) {
    // entries of other plugin paths stay while their files are there, up to a bound
    for (auto it = cache.begin(); it != cache.end();) {
      std::error_code ec;
      it = fs::is_regular_file(it->first, ec) ? std::next(it) : cache.erase(it);
    }
    while (cache.size() > kMaxEntries) cache.erase(cache.begin());
    writeCache(cache_file, core, cache);
  }
  return out;
}

}  // namespace catsim::core
