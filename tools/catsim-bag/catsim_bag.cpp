// catsim-bag: ROS 1 bags from catsim (or rosbag): info, export, reindex, record, play.
#include <catsim/bag/bag.hpp>
#include <catsim/bag/recorder.hpp>
#include <catsim/client/client.hpp>
#include <catsim/msg/text.hpp>
#include <catsim/msg/types.hpp>
#include <catsim/strings.hpp>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cinttypes>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <thread>
#include <vector>

using namespace catsim;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

const char* kUsage =
    "usage: catsim-bag COMMAND ...\n"
    "\n"
    "  info BAG [--yaml]                  duration, start, end, messages, topics, compression\n"
    "  export BAG --csv DIR [TOPIC...]    one CSV per topic, as bagpy writes them (/ego/vel -> ego-vel.csv)\n"
    "         [--csv-style bagpy|flat]    flat: every number its own column (pose.covariance_0, ...)\n"
    "  reindex BAG [-O OUT]               recover a bag whose writer died (BAG or BAG.active)\n"
    "  record [-a | TOPIC...] -O BAG [--compression none|bz2|lz4]\n"
    "                                     record a running host's channels from another process\n"
    "  play BAG [--rate R] [TOPIC...]     publish a bag onto a running host's channels\n";

[[noreturn]] void fail(const std::string& msg, int code = 1) {
  std::fflush(stdout);
  std::fprintf(stderr, "catsim-bag: %s\n", msg.c_str());
  client::exit(code);
}

/// messages a damaged index disowns are left out, and the user told once
void warnSkipped(const std::string& path, uint64_t n) {
  if (n)
    std::fprintf(stderr,
                 "catsim-bag: warning: %s: %" PRIu64
                 " messages left out: their record times disagree with the bag's index (a damaged bag)\n",
                 path.c_str(), n);
}

std::string secs(int64_t ns) {
  char b[64];
  std::snprintf(b, sizeof b, "%.2f", static_cast<double>(ns) * 1e-9);
  return b;
}

std::string date(int64_t ns) {
  std::time_t t = static_cast<std::time_t>(ns / 1000000000);
  std::tm tm{};
  ::gmtime_r(&t, &tm);
  char b[64];
  std::strftime(b, sizeof b, "%b %d %Y %H:%M:%S", &tm);
  char c[16];
  std::snprintf(c, sizeof c, ".%02d", static_cast<int>((ns % 1000000000) / 10000000));
  return std::string(b) + c;
}

/// rosbag's sizes: always in KB or larger, one decimal
std::string human(double size) {
  for (const char* suffix : {"KB", "MB", "GB", "TB"}) {
    size /= 1024.0;
    if (size < 1024.0) {
      char b[32];
      std::snprintf(b, sizeof b, "%.1f %s", size, suffix);
      return b;
    }
  }
  return "-";
}

int cmdInfo(const std::string& path, bool yaml) {
  bag::Reader r(path);
  const auto& i = r.info();
  std::map<std::string, std::string> types;  // type -> md5
  for (auto& c : i.connections) types[c.type] = c.md5;
  std::map<std::string, std::pair<std::string, uint64_t>> topics;
  for (auto& c : i.connections) {
    auto& t = topics[c.topic];
    t.first = c.type;
    t.second += i.counts.count(c.id) ? i.counts.at(c.id) : 0;
  }
  if (yaml) {
    std::printf("path: %s\nversion: 2.0\nduration: %.9f\nstart: %.9f\nend: %.9f\nsize: %" PRIu64 "\nmessages: %" PRIu64
                "\nindexed: True\ncompression: %s\ntypes:\n",
                path.c_str(), (i.end_ns - i.start_ns) * 1e-9, i.start_ns * 1e-9, i.end_ns * 1e-9, i.size, i.messages,
                i.compression_chunks.size() == 1 ? i.compression_chunks.begin()->first.c_str() : "none");
    for (auto& [t, m] : types) std::printf("    - type: %s\n      md5: %s\n", t.c_str(), m.c_str());
    std::printf("topics:\n");
    for (auto& [t, v] : topics)
      std::printf("    - topic: %s\n      type: %s\n      messages: %" PRIu64 "\n", t.c_str(), v.first.c_str(),
                  v.second);
    return 0;
  }
  // laid out exactly as `rosbag info` lays it out
  double dur = (i.end_ns - i.start_ns) * 1e-9;
  char b[256];
  std::vector<std::pair<std::string, std::string>> rows;
  rows.emplace_back("path", path);
  rows.emplace_back("version", "2.0");
  if (dur < 60)
    std::snprintf(b, sizeof b, "%.1fs", dur);
  else
    std::snprintf(b, sizeof b, "%d:%02ds (%ds)", static_cast<int>(dur) / 60, static_cast<int>(dur) % 60,
                  static_cast<int>(dur));
  rows.emplace_back("duration", b);
  rows.emplace_back("start", date(i.start_ns) + " (" + secs(i.start_ns) + ")");
  rows.emplace_back("end", date(i.end_ns) + " (" + secs(i.end_ns) + ")");
  rows.emplace_back("size", human(static_cast<double>(i.size)));
  rows.emplace_back("messages", std::to_string(i.messages));
  bool compressed = false;
  std::string comp;
  for (auto& [k, n] : i.compression_chunks) {
    if (k == "none")
      std::snprintf(b, sizeof b, "%s [%" PRIu64 "/%u chunks]", k.c_str(), n, i.chunks);
    else {
      compressed = true;
      std::snprintf(b, sizeof b, "%s [%" PRIu64 "/%u chunks; %.2f%%]", k.c_str(), n, i.chunks,
                    100.0 * static_cast<double>(i.compressed_bytes) / static_cast<double>(i.uncompressed_bytes));
    }
    comp += (comp.empty() ? "" : ", ") + std::string(b);
  }
  rows.emplace_back("compression", comp.empty() ? "none" : comp);
  if (compressed) {
    std::string us = human(static_cast<double>(i.uncompressed_bytes)),
                cs = human(static_cast<double>(i.compressed_bytes));
    int sw = static_cast<int>(std::max(us.size(), cs.size()));
    if (dur > 0) {
      std::string ur = human(static_cast<double>(i.uncompressed_bytes) / dur),
                  cr = human(static_cast<double>(i.compressed_bytes) / dur);
      int rw = static_cast<int>(std::max(ur.size(), cr.size()));
      std::snprintf(b, sizeof b, "%*s @ %*s/s", sw, us.c_str(), rw, ur.c_str());
      rows.emplace_back("uncompressed", b);
      std::snprintf(b, sizeof b, "%*s @ %*s/s (%.2f%%)", sw, cs.c_str(), rw, cr.c_str(),
                    100.0 * static_cast<double>(i.compressed_bytes) / static_cast<double>(i.uncompressed_bytes));
      rows.emplace_back("compressed", b);
    } else {
      rows.emplace_back("uncompressed", us);
      rows.emplace_back("compressed", cs);
    }
  }
  size_t tw = 0;
  for (auto& [t, m] : types) tw = std::max(tw, t.size());
  std::string tv;
  for (auto& [t, m] : types) {
    std::snprintf(b, sizeof b, "%-*s [%s]", static_cast<int>(tw), t.c_str(), m.c_str());
    tv += (tv.empty() ? "" : "\n") + std::string(b);
  }
  rows.emplace_back("types", tv);
  size_t w = 0, cw = 0;
  for (auto& [t, v] : topics) w = std::max(w, t.size()), cw = std::max(cw, std::to_string(v.second).size());
  std::string pv;
  for (auto& [t, v] : topics) {
    std::snprintf(b, sizeof b, "%-*s   %*" PRIu64 " %-4s    : %s", static_cast<int>(w), t.c_str(), static_cast<int>(cw),
                  v.second, v.second == 1 ? "msg" : "msgs", v.first.c_str());
    pv += (pv.empty() ? "" : "\n") + std::string(b);
  }
  rows.emplace_back("topics", pv);
  size_t lw = 0;
  for (auto& [l, v] : rows) lw = std::max(lw, l.size());
  for (auto& [l, v] : rows) {
    std::string label = l + ":";
    std::string pad(lw + 2, ' ');
    std::string out = label + std::string(lw + 2 - label.size(), ' ');
    for (char c : v) out += c == '\n' ? "\n" + pad : std::string(1, c);
    std::printf("%s\n", out.c_str());
  }
  return 0;
}

int cmdExport(const std::string& path, const std::string& dir, const std::vector<std::string>& topics,
              bag::CsvStyle style) {
  bag::CsvExport x = bag::exportCsv(path, dir, topics, style);
  warnSkipped(path, x.skipped);
  for (auto& f : x.files) std::printf("%s\n", f.c_str());
  return 0;
}

int cmdReindex(const std::string& in, std::string out) {
  if (out.empty()) {
    out = in;
    if (out.ends_with(".active"))
      out = out.substr(0, out.size() - 7);
    else
      out = out.substr(0, out.size() - (out.ends_with(".bag") ? 4 : 0)) + ".reindexed.bag";
  }
  uint64_t n = bag::reindex(in, out);
  std::printf("%s: %" PRIu64 " messages recovered\n", out.c_str(), n);
  return 0;
}

std::unique_ptr<client::Session> attach() {
  try {
    return std::make_unique<client::Session>("catsim-bag");
  } catch (const Error& e) {
    fail(e.what());
  }
}

int cmdRecord(const std::vector<std::string>& topics, bool all, const std::string& out, bag::Compression comp) {
  if (!all && topics.empty()) fail("record: name topics, or -a for all", 2);
  auto selection = bag::TopicSelection::of(all ? std::vector<std::string>{} : topics);
  auto session = attach();
  bag::RecorderOptions ro;
  ro.file = out;
  ro.writer.compression = comp;
  ro.callerid = "/catsim_bag_record";
  bag::Recorder rec(ro);
  struct Source {
    client::Subscriber sub;
    size_t topic;
  };
  std::map<std::string, Source> subs;
  client::Waiter waiter;  // woken by any message (or a stop): no polling between them
  auto discover = [&] {
    for (auto& [name, row] : session->topics(std::chrono::milliseconds(300))) {
      if (subs.count(name) || !selection.wants(name)) continue;
      const msg::TypeInfo* t = msg::findType(row.type);
      if (!t) continue;
      auto it = subs.emplace(name, Source{session->subscribe(name, *t, row.max_size), rec.topic(name, *t)}).first;
      waiter.add(it->second.sub);
    }
  };
  discover();
  auto next_discovery = Clock::now() + std::chrono::seconds(1);
  while (!client::stopRequested()) {
    bool any = false;
    int64_t latest = 0;
    for (auto& [name, s] : subs)
      while (auto m = s.sub.take()) {
        any = true;
        int64_t t = m.info().hasSimTime() ? m.info().sim_time_ns : 0;
        latest = std::max(latest, t);
        rec.add(s.topic, t, m.data());
      }
    rec.flush(latest);
    if (Clock::now() > next_discovery) {
      next_discovery = Clock::now() + std::chrono::seconds(1);
      if (!session->hostRunning()) break;
      discover();
    }
    if (!any) waiter.wait(std::max(next_discovery - Clock::now(), Clock::duration::zero()));
  }
  rec.close();
  std::fprintf(stderr, "catsim-bag: %s: %" PRIu64 " messages\n", out.c_str(), rec.messages());
  client::exit(0);
}

int cmdPlay(const std::string& path, double rate, const std::vector<std::string>& topics) {
  bag::Player player(path, bag::TopicSelection::of(topics));
  auto session = attach();
  std::vector<client::Publisher> pubs;
  for (auto& t : player.topics()) pubs.push_back(session->advertise(t.name, *t.type));
  warnSkipped(path, player.skipped());
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // let subscribers connect
  auto t0 = Clock::now();
  const int64_t bag0 = player.peek() ? player.peek()->time_ns : 0;
  uint64_t n = 0;
  while (const auto* it = player.peek()) {
    if (client::stopRequested()) break;
    auto wait = std::chrono::nanoseconds(static_cast<int64_t>(static_cast<double>(it->time_ns - bag0) / rate));
    std::this_thread::sleep_until(t0 + wait);
    auto& pub = pubs[it->topic];
    void* p = pub.loan(it->size);
    player.decode(*it, p);
    pub.publish(p, it->size);
    player.pop();
    ++n;
  }
  std::fprintf(stderr, "catsim-bag: played %" PRIu64 " messages from %s\n", n, path.c_str());
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // let the last messages be taken
  client::exit(0);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args = client::startTool(argc, argv, kUsage);
  std::string cmd = args[0], out, csv_dir;
  std::vector<std::string> pos;
  bool yaml = false, all = false;
  double rate = 1.0;
  bag::Compression comp = bag::Compression::kNone;
  bag::CsvStyle csv_style = bag::CsvStyle::kBagpy;
  try {
    for (size_t i = 1; i < args.size(); ++i) {
      const std::string& a = args[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= args.size()) fail(a + " needs a value", 2);
        return args[++i];
      };
      if (a == "--yaml" || a == "-y")
        yaml = true;
      else if (a == "-a" || a == "--all")
        all = true;
      else if (a == "-O" || a == "--output")
        out = value();
      else if (a == "--csv")
        csv_dir = value();
      else if (a == "--csv-style") {
        std::string v = value();
        auto st = bag::csvStyleFromName(v);
        if (!st) fail("--csv-style: '" + printable(v) + "' is not bagpy or flat", 2);
        csv_style = *st;
      } else if (a == "--compression")
        comp = bag::parseCompression(value());
      else if (a == "--bz2" || a == "-j")
        comp = bag::Compression::kBz2;
      else if (a == "--lz4")
        comp = bag::Compression::kLz4;
      else if (a == "--rate" || a == "-r") {
        auto r = parseDouble(value());
        if (!r || !(*r > 0)) fail("--rate needs a positive factor", 2);
        rate = *r;
      } else if (a.size() > 1 && a[0] == '-')
        fail("unknown option " + a, 2);
      else
        pos.push_back(a);
    }
    if (cmd == "info") {
      if (pos.size() != 1) fail("usage: catsim-bag info BAG [--yaml]", 2);
      return cmdInfo(pos[0], yaml);
    }
    if (cmd == "export") {
      if (pos.empty() || csv_dir.empty()) fail("usage: catsim-bag export BAG --csv DIR [TOPIC...]", 2);
      return cmdExport(pos[0], csv_dir, std::vector<std::string>(pos.begin() + 1, pos.end()), csv_style);
    }
    if (cmd == "reindex") {
      if (pos.size() != 1) fail("usage: catsim-bag reindex BAG [-O OUT]", 2);
      return cmdReindex(pos[0], out);
    }
    if (cmd == "record") {
      if (out.empty()) fail("usage: catsim-bag record [-a | TOPIC...] -O BAG", 2);
      return cmdRecord(pos, all, out, comp);
    }
    if (cmd == "play") {
      if (pos.empty()) fail("usage: catsim-bag play BAG [--rate R] [TOPIC...]", 2);
      return cmdPlay(pos[0], rate, std::vector<std::string>(pos.begin() + 1, pos.end()));
    }
    fail("unknown command '" + cmd + "' (info, export, reindex, record, play)", 2);
  } catch (const std::exception& e) {
    fail(e.what());
  }
}
