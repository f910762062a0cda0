// The embedding face (catsim/host.hpp) on the kernel's Host: a scenario loaded with the
// caller's options, and one endpoint instance through which the caller takes part in the run
// (it may subscribe to what any plugin publishes and publish what any plugin subscribes to).
#include <catsim/host.hpp>

#include "host_impl.hpp"

#include "host/isolate.hpp"

#include "bus/protocol.hpp"
#include "config/manifest.hpp"
#include "host/wake.hpp"

#include <catsim/msg/rosgraph_msgs.hpp>

#include <unistd.h>

#include <csignal>

namespace catsim {

namespace {

/// paths inside an isolated host's private /tmp, as the machine names them
Error outside(const Error& e) {
  return Error(core::insideText(e.what()), e.location());
}

core::HostOptions kernelOptions(const HostOptions& o, const core::Scenario& sc) {
  core::HostOptions k;
  k.duration = o.duration;
  if (o.rtf && *o.rtf != 0 && !(*o.rtf >= core::kMinRtf && *o.rtf <= core::kMaxRtf))
    throw Error("rtf: " + std::to_string(*o.rtf) + " is not 0 (as fast as possible) or a factor from 0.001 to 1e6");
  // as catsim-host: as fast as possible with a duration, real time without one
  bool has_duration = o.duration || sc.duration;
  if (!o.rtf)
    k.rtf = has_duration ? std::nullopt : std::optional<double>(1.0);
  else if (*o.rtf > 0)
    k.rtf = *o.rtf;
  k.seed = o.seed;
  k.threads = o.threads;
  k.always_parallel = o.always_parallel;
  k.stats = o.stats;
  k.quiet = o.quiet;
  k.isolated = o.isolated;
  k.progress = o.progress && has_duration;
  k.external_broker = o.external_broker;
  k.eager_broker = o.eager_broker;
  k.no_broker = !o.broker;
  return k;
}

core::ScenarioOptions scenarioOptions(const HostOptions& o) {
  core::ScenarioOptions s;
  s.overrides = o.args;
  s.entries = o.keys;
  s.stop = &core::Host::stop_signal;
  return s;
}

/// the caller's queue on a channel: the newest 256 messages, 4 of images and clouds (each
/// holds a chunk)
uint32_t endpointQueue(uint32_t max_size) {
  return core::isLarge(max_size) ? 4 : 256;
}

}  // namespace

namespace {

/// the endpoint: it mirrors every instance (publishes what they subscribe, subscribes what
/// they publish, and /clock), unscheduled; its channel handles live in the host
void addEndpoint(Host::Impl& impl) {
  auto in = std::make_unique<core::Instance>();
  in->spec.name = "caller";
  auto deep = [&](const core::ResolvedTopic& t) {
    in->owned_specs.push_back(*t.spec);
    in->owned_specs.back().queue = endpointQueue(t.max_size);
    return core::ResolvedTopic{t.declared, t.name, &in->owned_specs.back(), t.max_size};
  };
  for (auto& other : impl.host->instances()) {
    if (in->spec.robot.empty()) in->spec.robot = other->spec.robot;
    for (auto& t : other->spec.subscribes) in->spec.publishes.push_back(t);
    for (auto& t : other->spec.publishes) in->spec.subscribes.push_back(deep(t));
  }
  in->owned_specs.push_back(core::TopicSpec{});
  core::TopicSpec& clock = in->owned_specs.back();
  clock.name = core::kClockTopic;
  clock.type = core::kClockType;
  clock.info = &msg::Traits<msg::rosgraph_msgs::Clock>::info();
  clock.max_size = clock.info->size;
  clock.queue = 64;
  in->spec.subscribes.push_back({core::kClockTopic, core::kClockTopic, &clock, clock.max_size});
  impl.endpoint = in.get();
  impl.api = impl.host->addEndpoint(std::move(in));
}

}  // namespace

Host::Host(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {
  if (!impl_->api) addEndpoint(*impl_);
}

Host::Host(const std::string& scenario_file, HostOptions options) {
  try {
    core::Scenario sc = core::loadScenario(scenario_file, scenarioOptions(options));
    core::HostOptions k = kernelOptions(options, sc);
    impl_ = std::make_unique<Impl>();
    impl_->host = std::make_unique<core::Host>(std::move(sc), k);
    impl_->host->setup();
    addEndpoint(*impl_);
  } catch (const core::LoadStopped&) {
    throw Error("stopped by a signal while the scenario loaded");
  } catch (const Error& e) {
    throw outside(e);
  }
}

Host Host::fromText(const std::string& yaml, const std::string& name, HostOptions options) {
  try {
    core::Node doc = core::loadYamlText(yaml, name);
    core::Scenario sc = core::loadScenario(doc, scenarioOptions(options));
    core::HostOptions k = kernelOptions(options, sc);
    auto impl = std::make_unique<Impl>();
    impl->host = std::make_unique<core::Host>(std::move(sc), k);
    impl->host->setup();
    return Host(std::move(impl));
  } catch (const core::LoadStopped&) {
    throw Error("stopped by a signal while the scenario loaded");
  } catch (const Error& e) {
    throw outside(e);
  }
}

Host::~Host() {
  if (impl_) shutdown();
}
Host::Host(Host&&) noexcept = default;
Host& Host::operator=(Host&&) noexcept = default;

void Host::finish(int reason) {
  switch (static_cast<core::StopReason>(reason)) {
    case core::StopReason::kTicks:
    case core::StopReason::kPredicate:
      return;
    case core::StopReason::kDuration:
      end_ = EndReason::kDuration;
      return;
    case core::StopReason::kRequested:
      end_ = EndReason::kRequested;
      return;
    case core::StopReason::kSignal:
      end_ = EndReason::kStopped;
      return;
    case core::StopReason::kPluginError:
      end_ = EndReason::kPluginError;
      throw Error(core::insideText(impl_->host->failure()));
  }
}

void Host::step(uint64_t ticks) {
  if (ended() || ticks == 0) return;
  finish(static_cast<int>(impl_->host->run(ticks)));
}

EndReason Host::run() {
  if (!ended()) finish(static_cast<int>(impl_->host->run()));
  return end_;
}

bool Host::runUntil(const std::function<bool()>& done) {
  if (ended()) return false;
  auto why = impl_->host->run(std::nullopt, &done);
  finish(static_cast<int>(why));
  return why == core::StopReason::kPredicate;
}

void Host::stop() {
  impl_->host->stop();
}

void Host::shutdown() {
  if (!impl_ || !impl_->host) return;
  impl_->host->shutdown();
  // a plugin that failed as it shut down: its line, once
  if (end_ != EndReason::kPluginError && !impl_->host->failure().empty()) {
    end_ = EndReason::kPluginError;
    throw Error(core::insideText(impl_->host->failure()));
  }
}

int64_t Host::timeNs() const {
  return impl_->host->simTimeNs();
}
int64_t Host::stepNs() const {
  return impl_->host->scenario().step_ns;
}
uint64_t Host::ticks() const {
  return impl_->host->iteration();
}
bool Host::paused() const {
  return impl_->host->paused();
}
void Host::setPaused(bool paused) {
  impl_->host->setPaused(paused);
}
std::string Host::endMessage() const {
  return impl_->host->stopRequest();
}
std::string Host::failure() const {
  return core::insideText(impl_->host->failure());
}
std::map<std::string, std::string> Host::args() const {
  return impl_->host->scenario().args;
}
std::vector<TopicInfo> Host::topics() const {
  std::map<std::string, TopicInfo> by;
  for (auto& in : impl_->host->instances())
    for (bool pub : {true, false})
      for (auto& t : pub ? in->spec.publishes : in->spec.subscribes) {
        auto& e = by[t.name];
        e.name = t.name;
        e.type = t.spec->type;
        (pub ? e.publishers : e.subscribers).push_back(in->spec.name);
      }
  std::vector<TopicInfo> out;
  for (auto& [k, v] : by) out.push_back(std::move(v));
  return out;
}
std::string Host::statsReport() const {
  return impl_->host->statsReport();
}
double Host::startToFirstTick() const {
  return impl_->host->startToFirstTick();
}

const catsim_host_api_t* Host::api() const {
  return impl_->api;
}

void* Host::open(const std::string& topic, const msg::TypeInfo& type, bool publish) {
  char err[CATSIM_ERROR_LENGTH] = {0};
  void* h = publish ? impl_->api->advertise(impl_->endpoint, topic.c_str(), type.name, type.md5, err, sizeof err)
                    : impl_->api->subscribe(impl_->endpoint, topic.c_str(), type.name, type.md5, err, sizeof err);
  if (!h) {
    std::string why = err;
    // the endpoint's manifest is the run: say it in the caller's words
    if (why.find("declares no such topic") != std::string::npos)
      why = std::string(publish ? "advertise(" : "subscribe(") + topic + "): no plugin of this run " +
            (publish ? "subscribes to it" : "publishes it");
    throw Error(why);
  }
  return h;
}

namespace {
void onSignal(int sig) {
  if (core::Host::stop_signal.exchange(sig) != 0) {
    // a second signal: the user insists (a plugin hangs in a hook): leave at once, but
    // leave no broker files behind (unlink is async-signal-safe)
    core::emergencyCleanup();
    ::_exit(128 + sig);
  }
  core::WakeRegistry::postAll();  // a host paused or pacing hears it at once
}
}  // namespace

void stopOnSignals() {
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
}

int stopSignal() {
  return core::Host::stop_signal.load();
}

std::string describePlugin(const std::string& name) {
  return core::describeManifest(core::findPlugin(name, "--describe: "));
}

std::string describeScenario(const std::string& file) {
  return core::describeScenario(core::loadScenario(file, {}));
}

std::vector<std::pair<std::string, std::string>> listPlugins() {
  std::vector<std::pair<std::string, std::string>> out;
  for (auto& [name, file] : core::listPlugins()) out.emplace_back(name, file.string());
  return out;
}

std::vector<PluginOption> pluginOptions() {
  std::vector<PluginOption> out;
  for (auto& [name, file] : core::listPlugins()) {
    try {
      core::Manifest m = core::loadManifest(file);
      if (m.option) out.push_back({m.option->flag, m.scenario_key, m.option->param, m.option->doc, m.name});
    } catch (const Error&) {
      // a broken manifest is reported when a scenario uses that plugin
    }
  }
  return out;
}

}  // namespace catsim
