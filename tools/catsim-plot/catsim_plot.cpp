// catsim-plot: time series from a bag, e.g.
//   catsim-plot run.bag /leader/vel:linear.x /ego/vel:linear.x /ego/lead_dist:data -o run.png
#include <catsim/bag/bag.hpp>
#include <catsim/client/client.hpp>
#include <catsim/msg/text.hpp>
#include <catsim/msg/types.hpp>
#include <catsim/plot/plot.hpp>
#include <catsim/strings.hpp>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <thread>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

using namespace catsim;

namespace {
const char* kUsage =
    "usage: catsim-plot BAG /topic:field [/topic:field ...] -o OUT.png|svg|pdf [-W PX] [-H PX] [--title T]\n"
    "       catsim-plot --live SECONDS /topic:field ... -o OUT.png   (from a running host)\n"
    "\n"
    "Plots fields of a recorded run against sim time, one line per series,\n"
    "labelled with topic, field and unit, e.g. /ego/vel:linear.x /ego/lead_dist:data.\n"
    "A | between series starts a panel below (same time axis): /ego/vel:linear.x '|' /ego/lead_dist:data\n";

[[noreturn]] void fail(const std::string& m, int code = 1) {
  std::fprintf(stderr, "catsim-plot: %s\n", m.c_str());
  client::exit(code);
}

/// collects the series from a running host for `seconds` of wall time (or until it stops)
int live(double seconds, const std::vector<std::string>& specs, const plot::Options& opt, const std::string& out) {
  std::unique_ptr<client::Session> session;
  try {
    session = std::make_unique<client::Session>("catsim-plot");
  } catch (const Error& e) {
    fail(e.what());
  }
  auto rows = session->topics();
  struct Src {
    client::Subscriber sub;
    const msg::TypeInfo* type;
  };
  std::map<std::string, Src> subs;
  std::vector<plot::Series> series;
  std::vector<std::pair<std::string, std::string>> parsed;
  std::vector<std::string> named;  // the specs, without the panel breaks
  int panel = 0;
  for (auto& s : specs) {
    if (s == "|") {
      if (!series.empty() && series.back().panel == panel) ++panel;
      continue;
    }
    named.push_back(s);
    auto tf = plot::parseSpec(s);
    auto it = rows.find(tf.first);
    if (it == rows.end()) fail("no topic " + tf.first + " on the running host (catsim-topic list shows them)");
    const msg::TypeInfo* t = msg::findType(it->second.type);
    if (!t) fail(tf.first + " carries " + it->second.type + ", which catsim cannot decode");
    if (!subs.count(tf.first)) subs.emplace(tf.first, Src{session->subscribe(tf.first, *t, it->second.max_size), t});
    std::string unit = plot::unitOf(t->name, tf.first, tf.second);
    series.push_back({tf.first + ":" + tf.second + (unit.empty() ? "" : " [" + unit + "]"), {}, {}, panel});
    parsed.push_back(tf);
  }
  client::Waiter waiter;  // woken by any message (or a stop): no polling between them
  for (auto& [topic, src] : subs) waiter.add(src.sub);
  auto end = std::chrono::steady_clock::now() +
             std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(seconds));
  auto check = std::chrono::steady_clock::now();
  while (!client::stopRequested() && std::chrono::steady_clock::now() < end) {
    bool any = false;
    for (auto& [topic, src] : subs) {
      while (auto m = src.sub.take()) {
        any = true;
        for (size_t k = 0; k < parsed.size(); ++k) {
          if (parsed[k].first != topic) continue;
          auto y = msg::numericField(*src.type, m.data(), parsed[k].second);
          if (!y) fail(named[k] + ": " + src.type->name + " has no field '" + parsed[k].second + "'");
          series[k].t.push_back(m.info().simTime());
          series[k].y.push_back(*y);
        }
      }
    }
    if (std::chrono::steady_clock::now() - check > std::chrono::milliseconds(500)) {
      check = std::chrono::steady_clock::now();
      if (!session->hostRunning()) break;  // the host ended: draw what came
    }
    if (!any) {
      auto now = std::chrono::steady_clock::now();
      waiter.wait(std::max(std::min(end, check + std::chrono::milliseconds(500)) - now,
                           std::chrono::steady_clock::duration::zero()));
    }
  }
  try {
    plot::draw(series, opt, out);
  } catch (const std::exception& e) {
    fail(e.what());
  }
  std::printf("%s\n", out.c_str());
  client::exit(0);
}
}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args = client::startTool(argc, argv, kUsage);
  plot::Options opt;
  std::string out, bagfile;
  double live_s = -1;
  std::vector<std::string> specs;
  for (size_t i = 0; i < args.size(); ++i) {
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) fail(args[i] + " needs a value", 2);
      return args[++i];
    };
    if (args[i] == "-o")
      out = value();
    else if (args[i] == "-W")
      opt.width = std::atoi(value().c_str());
    else if (args[i] == "-H")
      opt.height = std::atoi(value().c_str());
    else if (args[i] == "--title")
      opt.title = value();
    else if (args[i] == "--live") {
      live_s = std::atof(value().c_str());
      if (!(live_s > 0)) fail("--live needs a positive number of seconds", 2);
    } else if (bagfile.empty())
      bagfile = args[i];
    else
      specs.push_back(args[i]);
  }
  if (live_s > 0) {
    if (!bagfile.empty()) specs.insert(specs.begin(), bagfile);
    if (specs.empty() || out.empty()) fail("usage: catsim-plot --live SECONDS /topic:field ... -o OUT.png", 2);
    try {
      return live(live_s, specs, opt, out);
    } catch (const std::exception& e) {
      fail(e.what());
    }
  }
  if (bagfile.empty() || specs.empty() || out.empty()) fail("usage: catsim-plot BAG /topic:field ... -o OUT.png", 2);
  try {
    bag::Reader r(bagfile);
    std::map<std::string, const bag::Connection*> conns;
    for (auto& c : r.info().connections) conns[c.topic] = &c;
    std::vector<plot::Series> series;
    std::vector<std::pair<std::string, std::string>> parsed;
    std::vector<std::string> topics, named;
    int panel = 0;
    for (auto& s : specs) {
      if (s == "|") {
        if (!series.empty() && series.back().panel == panel) ++panel;
        continue;
      }
      named.push_back(s);
      auto [topic, field] = plot::parseSpec(s);
      auto it = conns.find(topic);
      if (it == conns.end()) fail(bagfile + ": no topic " + topic + " in the bag");
      if (!msg::findType(it->second->type))
        fail(bagfile + ": " + topic + " has type " + it->second->type + ", which catsim cannot decode");
      std::string unit = plot::unitOf(it->second->type, topic, field);
      series.push_back({topic + ":" + field + (unit.empty() ? "" : " [" + unit + "]"), {}, {}, panel});
      parsed.emplace_back(topic, field);
      topics.push_back(topic);
    }
    std::vector<uint64_t> buf;
    r.forEach(
        [&](const bag::Message& m) {
          const msg::TypeInfo* t = msg::findType(m.conn->type);
          const void* data = bag::decode(*t, m, buf, bagfile);
          for (size_t k = 0; k < parsed.size(); ++k) {
            if (parsed[k].first != m.conn->topic) continue;
            if (auto y = msg::numericField(*t, data, parsed[k].second)) {
              series[k].t.push_back(static_cast<double>(m.time_ns) * 1e-9);
              series[k].y.push_back(*y);
            } else if (series[k].t.empty()) {
              std::vector<std::string> known;
              for (auto& [name, v] : msg::flatten(*t, data))
                if (known.size() < 12) known.push_back(name);
              fail(named[k] + ": " + m.conn->type + " has no field '" + parsed[k].second + "' (fields: " + join(known) +
                   ")");
            }
          }
        },
        topics);
    if (r.skipped())
      std::fprintf(stderr,
                   "catsim-plot: warning: %s: %llu messages left out: their record times disagree with the "
                   "bag's index (a damaged bag)\n",
                   bagfile.c_str(), static_cast<unsigned long long>(r.skipped()));
    plot::draw(series, opt, out);
    std::printf("%s\n", out.c_str());
  } catch (const std::exception& e) {
    fail(e.what());
  }
  return 0;
}
