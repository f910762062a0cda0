#include "config/plugin_index.hpp"

#include "../support/process.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <optional>

using namespace catsim::core;
using catsim::test::readFile;
using catsim::test::SetEnv;
using catsim::test::tempDir;
using catsim::test::writeFile;

namespace {

const PluginSummary* find(const std::vector<PluginSummary>& all, const std::string& name) {
  for (auto& p : all)
    if (p.name == name) return &p;
  return nullptr;
}

const char* kAlpha =
    "name: alpha\n"
    "kind: controller\n"
    "library: catsim_alpha\n"
    "phase: step\n"
    "doc: \"a per-vehicle controller\"\n"
    "params:\n"
    "  gain: {type: double, default: 1}\n"
    "vehicle_params:\n"
    "  alpha_on: {type: bool, default: false, doc: \"one alpha on the vehicle\"}\n"
    "per_vehicle: {switch: alpha_on}\n";

const char* kBeta =
    "# a keyed plugin\n"
    "name: beta\n"
    "kind: recorder\n"
    "library: catsim_beta\n"
    "phase: post_step\n"
    "scenario_key: betakey\n";

}  // namespace

TEST_CASE("plugin index: the index fields come from the cache file until the manifest changes", "[core][config]") {
  auto d = tempDir("plugin_index");
  writeFile(d / "plugins" / "alpha" / "manifest.yaml", kAlpha);
  writeFile(d / "plugins" / "beta" / "manifest.yaml", kBeta);
  writeFile(d / "plugins" / "broken" / "manifest.yaml", "name: broken\nkind: nonsense\nlibrary: x\nphase: step\n");
  // a field whose value is an alias of another field's anchor: its text alone does not read
  writeFile(d / "plugins" / "gamma" / "manifest.yaml",
            "name: gamma\nkind: controller\nlibrary: catsim_gamma\nphase: step\n"
            "params: &p\n  gamma_on: {type: bool, default: false}\n"
            "vehicle_params: *p\nper_vehicle: {switch: gamma_on}\n");
  SetEnv path("CATSIM_PLUGIN_PATH", (d / "plugins").string());
  SetEnv cache_home("XDG_CACHE_HOME", (d / "cache").string());
  const auto cache = d / "cache" / "catsim" / "plugin-index";
  REQUIRE(pluginIndexCacheFile() == cache);

  auto first = summarizePlugins();
  REQUIRE(find(first, "alpha"));
  CHECK(find(first, "alpha")->fields.per_vehicle_instances);
  REQUIRE(find(first, "alpha")->fields.switches.size() == 1);
  CHECK(find(first, "alpha")->fields.switches[0].field == "alpha_on");
  REQUIRE(find(first, "alpha")->fields.vehicle_params.size() == 1);
  CHECK(find(first, "alpha")->fields.vehicle_params[0].doc == "one alpha on the vehicle");
  REQUIRE(find(first, "beta"));
  CHECK(find(first, "beta")->fields.scenario_key == "betakey");
  CHECK_FALSE(find(first, "broken"));  // reported when a scenario uses it, as before
  REQUIRE(find(first, "gamma"));
  CHECK(find(first, "gamma")->fields.switches.at(0).field == "gamma_on");

  // the cache keeps the four fields' text of what read whole, nothing of the broken one or
  // of the one whose fields do not read alone
  REQUIRE(std::filesystem::exists(cache));
  std::string text = readFile(cache);
  CHECK(text.find((d / "plugins" / "alpha" / "manifest.yaml").string() + "name: alpha\n") != std::string::npos);
  CHECK(text.find("per_vehicle: {switch: alpha_on}\n") != std::string::npos);
  CHECK(text.find("params:\n  gain") == std::string::npos);  // a field the index does not read
  CHECK(text.find("broken/manifest.yaml") == std::string::npos);
  CHECK(text.find("gamma/manifest.yaml") == std::string::npos);

  SECTION("an unchanged manifest is read from the cache") {
    // the cached text is what the index reads: changed in the cache alone, the index shows it
    auto at = text.find("scenario_key: betakey");
    REQUIRE(at != std::string::npos);
    text.replace(at, 21, "scenario_key: betakez");
    writeFile(cache, text);
    CHECK(find(summarizePlugins(), "beta")->fields.scenario_key == "betakez");
  }
  SECTION("a changed manifest is read whole again, and the cache follows it") {
    std::string changed = kBeta;
    changed.replace(changed.find("betakey"), 7, "betanew");
    writeFile(d / "plugins" / "beta" / "manifest.yaml", changed);  // the same size: its times tell
    CHECK(find(summarizePlugins(), "beta")->fields.scenario_key == "betanew");
    CHECK(readFile(cache).find("scenario_key: betanew") != std::string::npos);
    CHECK(find(summarizePlugins(), "beta")->fields.scenario_key == "betanew");
  }
  SECTION("a manifest broken since is left out, and a fixed one comes back") {
    writeFile(d / "plugins" / "alpha" / "manifest.yaml", std::string(kAlpha) + "nonsense_key: 1\n");
    CHECK_FALSE(find(summarizePlugins(), "alpha"));
    CHECK(readFile(cache).find("alpha/manifest.yaml") == std::string::npos);
    writeFile(d / "plugins" / "alpha" / "manifest.yaml", kAlpha);
    CHECK(find(summarizePlugins(), "alpha"));
  }
  SECTION("a cache file that is not one is no cache, and is written anew") {
    for (std::string bad : {std::string("garbage"), text.substr(0, text.size() - 5), text + "1 2 3\n"}) {
      writeFile(cache, bad);
      auto again = summarizePlugins();
      REQUIRE(find(again, "beta"));
      CHECK(find(again, "beta")->fields.scenario_key == "betakey");
      CHECK(find(again, "alpha")->fields.switches.at(0).field == "alpha_on");
    }
  }
  SECTION("no cache directory to be had: the manifests are read whole, nothing fails") {
    writeFile(d / "blocked", "a file where the cache's folder would be");
    SetEnv blocked("XDG_CACHE_HOME", (d / "blocked").string());
    auto again = summarizePlugins();
    CHECK(find(again, "beta")->fields.scenario_key == "betakey");
    CHECK(find(again, "alpha"));
  }
}
