#include <catsim/testing/plugin_fixture.hpp>

#include "host/host.hpp"

#include <cmath>

namespace catsim::testing {

struct PluginFixture::Impl {
  std::unique_ptr<core::Host> host;
  std::unique_ptr<sdk::Context> ctx;
  int64_t step_ns{1000000};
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
  impl_->step_ns = sc.step_ns;
  core::HostOptions opt;
  opt.quiet = true;
  opt.mirror_queue = 256;  // outputs are read in bulk after many ticks
  impl_->host = std::make_unique<core::Host>(std::move(sc), opt);
  auto [api, ctx] = impl_->host->addMirrorInstance();
  impl_->ctx = std::make_unique<sdk::Context>(api, ctx);
}

PluginFixture::~PluginFixture() {
  impl_->ctx.reset();
  impl_->host.reset();
}

sdk::Context& PluginFixture::context() {
  return *impl_->ctx;
}

void PluginFixture::step(uint64_t ticks) {
  if (impl_->host->run(ticks) == core::StopReason::kPluginError) throw Error(impl_->host->failure());
}

void PluginFixture::run(double seconds) {
  step(static_cast<uint64_t>(std::llround(seconds * 1e9 / static_cast<double>(impl_->step_ns))));
}

int64_t PluginFixture::simTimeNs() const {
  return impl_->host->simTimeNs();
}

}  // namespace catsim::testing
