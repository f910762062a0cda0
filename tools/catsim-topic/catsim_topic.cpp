// catsim-topic: look at and talk to a running host's channels (rostopic for catsim).
#include <catsim/client/client.hpp>
#include <catsim/msg/text.hpp>
#include <catsim/msg/types.hpp>
#include <catsim/strings.hpp>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <thread>
#include <vector>

using namespace catsim;
using client::Topic;
using Clock = std::chrono::steady_clock;

namespace {

const char* kUsage =
    "usage: catsim-topic COMMAND ...\n"
    "\n"
    "  list                          topics of the running host: type, publishers, subscribers\n"
    "  info TOPIC                    type, MD5, size limit, publishers, subscribers, definition\n"
    "  echo TOPIC [-n N] [--csv]     print messages (YAML, or CSV with a Time column in sim seconds)\n"
    "  hz TOPIC [-w N] [-n REPORTS]  message rate over the last N messages, in sim and wall time\n"
    "  pub TOPIC TYPE 'YAML' [-r HZ] [-n N]\n"
    "                                publish a message: once (after a subscriber connects), or at HZ\n"
    "  types                         every message type catsim knows\n"
    "\n"
    "Attaches to the host's shared-memory channels; says so at once when no host runs.\n";

[[noreturn]] void finish(int code) {
  client::exit(code);
}

[[noreturn]] void die(const std::string& msg, int code = 1) {
  std::fflush(stdout);
  std::fprintf(stderr, "catsim-topic: %s\n", msg.c_str());
  finish(code);
}

class Session {
 public:
  Session() {
    try {
      session_ = std::make_unique<client::Session>("catsim-topic");
    } catch (const Error& e) {
      die(e.what());
    }
    last_check_ = Clock::now();
  }
  // the session lives until the process ends (see finish())
  ~Session() { (void)session_.release(); }

  client::Session& client() { return *session_; }

  /// exits when the host went away (checked at most twice a second)
  void checkHost() {
    auto now = Clock::now();
    if (now - last_check_ < std::chrono::milliseconds(500)) return;
    last_check_ = now;
    if (!session_->hostRunning()) die("the host has stopped", 0);
  }

  /// topics from the host's graph plus everything offered on the broker
  std::map<std::string, Topic> topics() { return session_->topics(); }

  /// the type of a topic, waiting for it to appear (Ctrl-C to give up)
  Topic waitForTopic(const std::string& topic) {
    bool said = false;
    for (;;) {
      auto rows = topics();
      if (auto it = rows.find(topic); it != rows.end()) return it->second;
      if (!said) {
        std::fprintf(stderr, "catsim-topic: %s is not published yet; waiting (Ctrl-C to stop)\n", topic.c_str());
        said = true;
      }
      if (client::stopRequested()) finish(1);
      checkHost();
      session_->waitForGraph(std::chrono::milliseconds(200));  // woken by the host's next graph
    }
  }

 private:
  std::unique_ptr<client::Session> session_;
  Clock::time_point last_check_;
};

const msg::TypeInfo& typeOf(const Topic& r) {
  const msg::TypeInfo* t = msg::findType(r.type);
  if (!t) die(r.name + " carries type '" + r.type + "', which this catsim-topic does not know");
  return *t;
}

std::string joinNames(const std::vector<std::string>& v) {
  return join(v, ", ", "-");
}

int cmdList(Session& s) {
  auto rows = s.topics();
  size_t w = 5, tw = 4;
  for (auto& [n, r] : rows) {
    w = std::max(w, n.size());
    tw = std::max(tw, r.type.size());
  }
  std::printf("%-*s  %-*s  %s  |  %s\n", static_cast<int>(w), "TOPIC", static_cast<int>(tw), "TYPE", "PUBLISHERS",
              "SUBSCRIBERS");
  for (auto& [n, r] : rows)
    std::printf("%-*s  %-*s  %s  |  %s\n", static_cast<int>(w), n.c_str(), static_cast<int>(tw), r.type.c_str(),
                joinNames(r.publishers).c_str(), joinNames(r.subscribers).c_str());
  return 0;
}

int cmdInfo(Session& s, const std::string& topic) {
  auto rows = s.topics();
  auto it = rows.find(topic);
  if (it == rows.end()) die("no topic " + topic + " (catsim-topic list shows them)");
  const Topic& r = it->second;
  const msg::TypeInfo& t = typeOf(r);
  std::printf("topic:       %s\ntype:        %s\nmd5:         %s\n", r.name.c_str(), t.name, t.md5);
  if (r.max_size) std::printf("max size:    %u bytes\n", r.max_size);
  std::printf("publishers:  %s\nsubscribers: %s\n\ndefinition:\n%s\n", joinNames(r.publishers).c_str(),
              joinNames(r.subscribers).c_str(), t.definition);
  return 0;
}

int cmdEcho(Session& s, const std::string& topic, long count, bool csv) {
  Topic r = s.waitForTopic(topic);
  const msg::TypeInfo& t = typeOf(r);
  // a latched channel's kept message comes first (as rostopic echo of a latched topic); any
  // other channel keeps none for tools, so the first message is the newest
  auto sub = s.client().subscribe(topic, t, r.max_size, 1);
  long seen = 0;
  uint64_t malformed = 0;
  bool header = false;
  while (!client::stopRequested() && (count < 0 || seen < count)) {
    auto m = sub.waitFor(std::chrono::milliseconds(100));  // woken as it comes
    if (sub.malformed() != malformed) {
      malformed = sub.malformed();
      std::fprintf(stderr, "catsim-topic: skipped a malformed %s message on %s\n", t.name, topic.c_str());
    }
    if (!m) {
      s.checkHost();
      continue;
    }
    if (csv) {
      auto cols = msg::flatten(t, m.data());
      if (!header) {
        std::string h = "Time";
        for (auto& [k, v] : cols) h += "," + csvCell(k);
        std::printf("%s\n", h.c_str());
        header = true;
      }
      std::string line = msg::formatDouble(m.info().simTime());
      for (auto& [k, v] : cols) line += "," + csvCell(v);
      std::printf("%s\n", line.c_str());
    } else {
      std::printf("%s\n---\n", msg::toYaml(t, m.data()).c_str());
    }
    std::fflush(stdout);
    ++seen;
  }
  std::fflush(stdout);
  finish(0);
}

int cmdHz(Session& s, const std::string& topic, size_t window, long reports) {
  Topic r = s.waitForTopic(topic);
  const msg::TypeInfo& t = typeOf(r);
  auto sub = s.client().subscribe(topic, t, r.max_size);
  std::deque<std::pair<int64_t, double>> stamps;  // sim ns, wall s
  auto t0 = Clock::now();
  auto next = t0 + std::chrono::seconds(1);
  long printed = 0;
  while (!client::stopRequested() && (reports < 0 || printed < reports)) {
    while (auto m = sub.take()) {
      stamps.emplace_back(m.info().sim_time_ns, std::chrono::duration<double>(Clock::now() - t0).count());
      if (stamps.size() > window) stamps.pop_front();
    }
    if (Clock::now() >= next) {
      next += std::chrono::seconds(1);
      if (stamps.size() < 2) {
        std::printf("no new messages\n");
      } else {
        double sim = (stamps.back().first - stamps.front().first) * 1e-9;
        double wall = stamps.back().second - stamps.front().second;
        double n = static_cast<double>(stamps.size() - 1);
        std::vector<double> gaps;
        for (size_t i = 1; i < stamps.size(); ++i) gaps.push_back((stamps[i].first - stamps[i - 1].first) * 1e-9);
        double mean = sim / n, var = 0;
        for (double g : gaps) var += (g - mean) * (g - mean);
        auto [mn, mx] = std::minmax_element(gaps.begin(), gaps.end());
        std::printf(
            "average rate: %.3f Hz sim time, %.3f Hz wall time\n\tmin: %.6fs max: %.6fs std dev: %.6fs window: %zu\n",
            sim > 0 ? n / sim : 0.0, wall > 0 ? n / wall : 0.0, *mn, *mx, std::sqrt(var / n), stamps.size());
      }
      std::fflush(stdout);
      ++printed;
    }
    s.checkHost();
    // until the next message (woken as it comes) or the next report
    auto wait = std::min<Clock::duration>(next - Clock::now(), std::chrono::milliseconds(100));
    if (auto m = sub.waitFor(std::max<Clock::duration>(wait, Clock::duration::zero()))) {
      stamps.emplace_back(m.info().sim_time_ns, std::chrono::duration<double>(Clock::now() - t0).count());
      if (stamps.size() > window) stamps.pop_front();
    }
  }
  finish(0);
}

int cmdPub(Session& s, const std::string& topic, const std::string& type, const std::string& yaml,
           std::optional<double> rate, long count) {
  const msg::TypeInfo* t = msg::findType(type);
  if (!t) die("unknown message type '" + type + "' (catsim-topic types lists them)", 2);
  size_t size = 0;
  std::vector<uint64_t> body;
  try {
    body = client::messageFromYaml(*t, yaml, &size);
  } catch (const Error& e) {
    die(e.what(), 2);
  }
  auto rows = s.topics();
  if (auto it = rows.find(topic); it != rows.end()) {
    if (it->second.type != type) die(topic + " carries " + it->second.type + ", not " + type, 2);
    if (it->second.max_size && size > it->second.max_size)
      die("the message is " + std::to_string(size) + " bytes; " + topic + " takes at most " +
              std::to_string(it->second.max_size),
          2);
  }
  client::Publisher pub;
  try {
    pub = s.client().advertise(topic, *t);
  } catch (const Error& e) {
    die(e.what(), 2);
  }
  // wait (up to 3 s) for a subscriber, so a one-shot message is not lost
  auto deadline = Clock::now() + std::chrono::seconds(3);
  while (!pub.hasSubscribers() && Clock::now() < deadline && !client::stopRequested()) {
    s.checkHost();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  auto send = [&] {
    void* p = nullptr;
    try {
      p = pub.loan(size);
    } catch (const Error& e) {
      die(e.what());
    }
    std::memcpy(p, body.data(), size);
    // arrays are self-relative: the copy is valid where it lands
    pub.publish(p, size);
  };
  long sent = 0;
  if (!rate) {
    send();
    ++sent;
    std::fprintf(stderr, "published 1 message on %s\n", topic.c_str());
    // keep the port alive briefly so the chunk is delivered before we leave
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    finish(0);
  }
  auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / *rate));
  auto next = Clock::now();
  while (!client::stopRequested() && (count < 0 || sent < count)) {
    send();
    ++sent;
    next += period;
    std::this_thread::sleep_until(next);
    s.checkHost();
  }
  std::fprintf(stderr, "published %ld messages on %s\n", sent, topic.c_str());
  finish(0);
}

long parseCount(const char* v, const char* what) {
  auto n = parseInt(v);
  if (!n || *n < 1) die(std::string(what) + " needs a positive integer", 2);
  return static_cast<long>(*n);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args = client::startTool(argc, argv, kUsage);
  const std::string cmd = args[0];
  std::vector<std::string> pos;
  long count = -1;
  bool csv = false;
  std::optional<double> rate;
  size_t window = 100;
  for (size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= args.size()) die(a + " needs a value", 2);
      return args[++i].c_str();
    };
    if (a == "-n")
      count = parseCount(value(), "-n");
    else if (a == "--csv")
      csv = true;
    else if (a == "-w")
      window = static_cast<size_t>(std::max(2L, parseCount(value(), "-w")));
    else if (a == "-r") {
      auto r = parseDouble(value());
      if (!r || !(*r > 0)) die("-r needs a positive rate in Hz", 2);
      rate = *r;
    } else if (a.size() > 1 && a[0] == '-' && !(cmd == "pub" && pos.size() == 2))
      die("unknown option " + a, 2);
    else
      pos.push_back(a);
  }
  auto need = [&](size_t n, const char* form) {
    if (pos.size() != n) die(std::string("usage: catsim-topic ") + form, 2);
  };
  if (cmd == "types") {
    for (const msg::TypeInfo* t : msg::allTypes()) std::printf("%-32s %s\n", t->name, t->md5);
    return 0;
  }
  if (cmd != "list" && cmd != "info" && cmd != "echo" && cmd != "hz" && cmd != "pub")
    die("unknown command '" + cmd + "' (list, info, echo, hz, pub, types)", 2);
  if (cmd == "list") need(0, "list");
  if (cmd == "info") need(1, "info TOPIC");
  if (cmd == "echo") need(1, "echo TOPIC [-n N] [--csv]");
  if (cmd == "hz") need(1, "hz TOPIC [-w N] [-n REPORTS]");
  if (cmd == "pub") need(3, "pub TOPIC TYPE 'YAML' [-r HZ] [-n N]");
  Session s;
  int rc = 0;
  if (cmd == "list")
    rc = cmdList(s);
  else if (cmd == "info")
    rc = cmdInfo(s, pos[0]);
  else if (cmd == "echo")
    rc = cmdEcho(s, pos[0], count, csv);
  else if (cmd == "hz")
    rc = cmdHz(s, pos[0], window, count);
  else
    rc = cmdPub(s, pos[0], pos[1], pos[2], rate, count);
  std::fflush(stdout);
  finish(rc);
}
