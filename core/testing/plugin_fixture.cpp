#include <catsim/testing/plugin_fixture.hpp>

#include "host/host.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace catsim::testing {

struct PluginFixture::Impl {
  std::filesystem::path scenario_file;
  std::unique_ptr<core::Host> host;
  std::unique_ptr<sdk::Context> ctx;
  int64_t step_ns{1000000};
};

static std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return q + "\"";
}

PluginFixture::PluginFixture(const std::string& plugin, FixtureOptions o) : impl_(std::make_unique<Impl>()) {
  // the fixture speaks the scenario language, so it validates exactly as catsim-host does
  static int counter = 0;
  impl_->scenario_file = std::filesystem::temp_directory_path() /
                         ("catsim_fixture_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + ".yaml");
  {
    std::ofstream f(impl_->scenario_file);
    f << "step: " << o.step << "\nseed: " << o.seed << "\n";
    auto entry = [&](const std::string& name, bool main) {
      f << "  - plugin: " << quoted(name) << "\n";
      if (!o.robot.empty()) f << "    robot: " << quoted(o.robot) << "\n";
      if (main && !o.params.empty()) {
        f << "    params:\n";
        for (auto& [k, v] : o.params) f << "      " << quoted(k) << ": " << quoted(v) << "\n";
      }
      if (main && !o.remap.empty()) {
        f << "    remap:\n";
        for (auto& [k, v] : o.remap) f << "      " << quoted(k) << ": " << quoted(v) << "\n";
      }
    };
    if (!o.vehicles.empty()) {
      f << "vehicles:\n";
      for (auto& v : o.vehicles) {
        bool first = true;
        for (auto& [k, val] : v) {
          f << (first ? "  - " : "    ") << quoted(k) << ": " << quoted(val) << "\n";
          first = false;
        }
      }
    }
    f << "plugins:\n";
    entry(plugin, true);
    for (auto& extra : o.extra_plugins) entry(extra, false);
  }
  try {
    core::Scenario sc = core::loadScenario(impl_->scenario_file.string(), {});
    impl_->step_ns = sc.step_ns;
    core::HostOptions opt;
    opt.quiet = true;
    opt.mirror_queue = 256;  // outputs are read in bulk after many ticks
    impl_->host = std::make_unique<core::Host>(std::move(sc), opt);
    auto [api, ctx] = impl_->host->addMirrorInstance();
    impl_->ctx = std::make_unique<sdk::Context>(api, ctx);
  } catch (const std::exception& e) {
    std::filesystem::remove(impl_->scenario_file);
    throw std::runtime_error(e.what());
  }
}

PluginFixture::~PluginFixture() {
  impl_->ctx.reset();
  impl_->host.reset();
  std::error_code ec;
  std::filesystem::remove(impl_->scenario_file, ec);
}

sdk::Context& PluginFixture::context() {
  return *impl_->ctx;
}

void PluginFixture::step(uint64_t ticks) {
  if (impl_->host->run(ticks) == core::StopReason::kPluginError) throw std::runtime_error(impl_->host->failure());
}

void PluginFixture::run(double seconds) {
  step(static_cast<uint64_t>(std::llround(seconds * 1e9 / static_cast<double>(impl_->step_ns))));
}

int64_t PluginFixture::simTimeNs() const {
  return impl_->host->simTimeNs();
}

}  // namespace catsim::testing
