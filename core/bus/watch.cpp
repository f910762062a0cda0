#include "watch.hpp"

#include "bus.hpp"

#include <catsim/strings.hpp>

#include <iceoryx_posh/popo/subscriber.hpp>
#include <iceoryx_posh/roudi/introspection_types.hpp>

#include <cstdio>
#include <optional>

#include <signal.h>
#include <sys/stat.h>
#include <map>
#include <vector>

namespace catsim::core {

std::string describeRuntime(const std::string& name) {
  size_t us = name.rfind('_');
  if (us == std::string::npos || us == 0) return name;
  auto pid = parseInt(name.substr(us + 1));
  if (!pid) return name;
  std::string tool = name.substr(0, us);
  if (tool.rfind(kClientRuntimePrefix, 0) == 0)  // another program's (clientRuntimeName): its own name
    tool = tool.substr(kClientRuntimePrefix.size());
  else if (tool.rfind("catsim_", 0) == 0)  // catsim's tools are named as their programs: catsim-topic
    for (char& c : tool)
      if (c == '_') c = '-';
  return tool + " (pid " + std::to_string(*pid) + ")";
}

struct ToolWatch::Impl {
  std::string own;
  iox::popo::Subscriber<iox::roudi::PortIntrospectionFieldTopic> ports{iox::roudi::IntrospectionPortService, {1, 1}};
  iox::popo::Subscriber<iox::roudi::SubscriberPortChangingIntrospectionFieldTopic> changing{
      iox::roudi::IntrospectionSubscriberPortChangingDataService, {1, 1}};
  // the newest port list: runtime and topic of each subscriber, by index
  std::vector<std::pair<std::string, std::string>> subscribers;
  std::set<std::string> runtimes;  // every process with a port, at the last reading
  std::set<std::pair<std::string, std::string>> reported;
  std::set<std::string> dropped;
};

ToolWatch::ToolWatch(std::string own_runtime) : impl_(std::make_unique<Impl>()) {
  impl_->own = std::move(own_runtime);
}
ToolWatch::~ToolWatch() = default;

void ToolWatch::poll() {
  auto& m = *impl_;
  while (true) {
    auto r = m.ports.take();
    if (r.has_error()) break;
    // every process with a port (a tool that only publishes, as catsim-topic pub, too)
    std::set<std::string> before = m.runtimes;
    m.subscribers.clear();
    std::set<std::string> now;
    for (const auto& s : r.value()->m_subscriberList) {
      m.subscribers.emplace_back(s.m_name.c_str(), s.m_caproServiceID.c_str());
      now.insert(s.m_name.c_str());
    }
    for (const auto& p : r.value()->m_publisherList) now.insert(p.m_name.c_str());
    m.runtimes = now;
    // a process whose ports vanished while it still runs stopped answering the broker
    // (suspended, hung): the broker dropped it and took back every chunk it held
    for (auto& runtime : before) {
      if (now.count(runtime) || runtime == m.own) continue;
      size_t us = runtime.rfind('_');
      auto pid = us == std::string::npos ? std::nullopt : parseInt(runtime.substr(us + 1));
      if (!pid || *pid <= 0 || !m.dropped.insert(runtime).second) continue;
      std::string socket = "/tmp/" + runtime;
      struct stat st {};
      if (::kill(static_cast<pid_t>(*pid), 0) == 0)
        std::fprintf(stderr,
                     "catsim-host: warning: %s stopped answering; its channels were closed and what it held "
                     "taken back (the run goes on)\n",
                     printable(describeRuntime(runtime)).c_str());
      else if (::lstat(socket.c_str(), &st) == 0 && S_ISSOCK(st.st_mode))  // a clean exit removes it
        std::fprintf(stderr,
                     "catsim-host: warning: %s died without detaching; what it held was taken back (the run "
                     "goes on)\n",
                     printable(describeRuntime(runtime)).c_str());
    }
  }
  while (true) {
    auto r = m.changing.take();
    if (r.has_error()) break;
    const auto& list = r.value()->subscriberPortChangingDataList;
    std::set<std::pair<std::string, std::string>> full;
    for (size_t i = 0; i < list.size() && i < m.subscribers.size(); ++i) {
      const auto& [runtime, topic] = m.subscribers[i];
      if (runtime == m.own || topic.empty() || topic[0] != '/') continue;
      if (list[i].fifoCapacity > 0 && list[i].fifoSize >= list[i].fifoCapacity) full.insert(m.subscribers[i]);
    }
    for (auto& key : full)
      if (m.reported.insert(key).second)
        std::fprintf(stderr,
                     "catsim-host: warning: %s is not taking %s (its queue is full: it loses the oldest "
                     "messages; the run goes on)\n",
                     printable(describeRuntime(key.first)).c_str(), printable(key.second).c_str());
  }
}

}  // namespace catsim::core
