// The plugin fixture on the embedding face: the plugin (and its companions) in a host built
// in code, driven and observed through the caller's endpoint as any embedding program does.
#include <catsim/testing/plugin_fixture.hpp>

#include "embed/host_impl.hpp"

#include <cmath>

namespace catsim::testing {

struct PluginFixture::Impl {
  std::unique_ptr<catsim::Host> host;
  std::unique_ptr<sdk::Context> ctx;
};

PluginFixture::PluginFixture(const std::string& plugin, FixtureOptions o) : impl_(std::make_unique<Impl>()) {
  // the fixture speaks the scenario language, so it validates exactly as catsim-host does;
  // the scenario is made in code, so errors name the fixture and the field the test set
  YAML::Node doc;
  doc["step"] = o.step;
  doc["seed"] = o.seed;
  auto entry = [&](const std::string& name, bool main) {
    YAML::Node e;
    e["plugin"] = name;
    if (!o.robot.empty()) e["robot"] = o.robot;
    auto extra = o.extra_params.find(name);
    for (auto& [k, v] : main ? o.params : extra != o.extra_params.end() ? extra->second : o.params)
      if (main || extra != o.extra_params.end()) e["params"][k] = v;
    if (main)
      for (auto& [k, v] : o.remap) e["remap"][k] = v;
    doc["plugins"].push_back(e);
  };
  for (auto& v : o.vehicles) {
    YAML::Node veh;
    for (auto& [k, val] : v) veh[k] = val;
    doc["vehicles"].push_back(veh);
  }
  entry(plugin, true);
  for (auto& extra : o.extra_plugins) entry(extra, false);
  core::Scenario sc = core::loadScenario(core::Node{doc, "PluginFixture(\"" + plugin + "\")", ""}, {});
  core::HostOptions opt;
  opt.quiet = true;
  opt.watch_tools = false;
  auto h = std::make_unique<catsim::Host::Impl>();
  h->host = std::make_unique<core::Host>(std::move(sc), opt);
  h->host->setup();
  impl_->host = std::make_unique<catsim::Host>(std::move(h));
  impl_->ctx = std::make_unique<sdk::Context>(impl_->host->impl()->api, impl_->host->impl()->endpoint);
}

PluginFixture::~PluginFixture() {
  impl_->ctx.reset();
  impl_->host.reset();
}

sdk::Context& PluginFixture::context() {
  return *impl_->ctx;
}

void PluginFixture::step(uint64_t ticks) {
  impl_->host->step(ticks);
}

void PluginFixture::run(double seconds) {
  step(static_cast<uint64_t>(std::llround(seconds * 1e9 / static_cast<double>(impl_->host->stepNs()))));
}

int64_t PluginFixture::simTimeNs() const {
  return impl_->host->timeNs();
}

}  // namespace catsim::testing
