// catsim-plot: time series from a bag, e.g.
//   catsim-plot run.bag /leader/vel:linear.x /ego/vel:linear.x /ego/lead_dist:data -o run.png
#include "bag.hpp"
#include "plot.hpp"

#include <catsim/msg/codec.hpp>
#include <catsim/msg/types.hpp>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

using namespace catsim;

namespace {
const char* kUsage =
    "usage: catsim-plot BAG /topic:field [/topic:field ...] -o OUT.png|svg|pdf [-W PX] [-H PX] [--title T]\n"
    "\n"
    "Plots fields of a recorded run against sim time, one line per series,\n"
    "labelled with topic, field and unit, e.g. /ego/vel:linear.x /ego/lead_dist:data.\n";

[[noreturn]] void fail(const std::string& m, int code = 1) {
  std::fprintf(stderr, "catsim-plot: %s\n", m.c_str());
  std::exit(code);
}
}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::fputs(kUsage, args.empty() ? stderr : stdout);
    return args.empty() ? 2 : 0;
  }
  plot::Options opt;
  std::string out, bagfile;
  std::vector<std::string> specs;
  for (size_t i = 0; i < args.size(); ++i) {
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) fail(args[i] + " needs a value", 2);
      return args[++i];
    };
    if (args[i] == "-o") out = value();
    else if (args[i] == "-W") opt.width = std::atoi(value().c_str());
    else if (args[i] == "-H") opt.height = std::atoi(value().c_str());
    else if (args[i] == "--title") opt.title = value();
    else if (bagfile.empty()) bagfile = args[i];
    else specs.push_back(args[i]);
  }
  if (bagfile.empty() || specs.empty() || out.empty()) fail("usage: catsim-plot BAG /topic:field ... -o OUT.png", 2);
  try {
    bag::Reader r(bagfile);
    std::map<std::string, const bag::Connection*> conns;
    for (auto& c : r.info().connections) conns[c.topic] = &c;
    std::vector<plot::Series> series;
    std::vector<std::pair<std::string, std::string>> parsed;
    std::vector<std::string> topics;
    for (auto& s : specs) {
      auto [topic, field] = plot::parseSpec(s);
      auto it = conns.find(topic);
      if (it == conns.end()) fail(bagfile + ": no topic " + topic + " in the bag");
      if (!msg::findType(it->second->type)) fail(bagfile + ": " + topic + " has type " + it->second->type + ", which catsim cannot decode");
      std::string unit = plot::unitOf(it->second->type, topic, field);
      series.push_back({topic + ":" + field + (unit.empty() ? "" : " [" + unit + "]"), {}, {}});
      parsed.emplace_back(topic, field);
      topics.push_back(topic);
    }
    std::vector<uint64_t> buf;
    std::map<std::string, bool> field_seen;
    r.forEach(
        [&](const bag::Message& m) {
          const msg::TypeInfo* t = msg::findType(m.conn->type);
          std::string err;
          auto need = msg::decodedSize(*t, m.data.data(), m.data.size(), &err);
          if (!need) fail(bagfile + ": a message on " + m.conn->topic + " is malformed: " + err);
          buf.assign(*need / 8 + 2, 0);
          msg::deserialize(*t, m.data.data(), m.data.size(), buf.data(), buf.size() * 8, &err);
          auto cols = msg::flatten(*t, buf.data());
          for (size_t k = 0; k < parsed.size(); ++k) {
            if (parsed[k].first != m.conn->topic) continue;
            for (auto& [name, v] : cols)
              if (name == parsed[k].second) {
                double y = v == "True" ? 1 : v == "False" ? 0 : std::strtod(v.c_str(), nullptr);
                series[k].t.push_back(static_cast<double>(m.time_ns) * 1e-9);
                series[k].y.push_back(y);
                field_seen[specs[k]] = true;
              }
            if (!field_seen[specs[k]] && series[k].t.empty()) {
              std::string known;
              for (size_t c = 0; c < cols.size() && c < 12; ++c) known += (c ? ", " : "") + cols[c].first;
              fail(specs[k] + ": " + m.conn->type + " has no field '" + parsed[k].second + "' (fields: " + known + ")");
            }
          }
        },
        topics);
    plot::draw(series, opt, out);
    std::printf("%s\n", out.c_str());
  } catch (const std::exception& e) {
    fail(e.what());
  }
  return 0;
}
