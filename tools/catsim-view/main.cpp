// catsim-view: the browser viewer's server. Attaches to a running host (or starts
// one for a scenario, or opens a bag) and serves catsim's page and the Foxglove
// WebSocket protocol on one port.
#include "sources.hpp"

#include <catsim/client/process.hpp>
#include <catsim/strings.hpp>

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <thread>

namespace fs = std::filesystem;
using namespace catsim;

namespace {

const char* kUsage =
    "usage: catsim-view [--port PORT] [--bind ADDR] [--max-clients N] [--max-rate N] [--max-rate-large N]\n"
    "                   [--page DIR] [--host PID]\n"
    "                   [BAG | SCENARIO [name:=value ...] [--rtf X] [--duration S]]\n"
    "  no argument:  attach to the running catsim-host\n"
    "  BAG:          play a recording (a timeline to scrub, pause, step, change speed)\n"
    "  SCENARIO:     start catsim-host SCENARIO at real time (--rtf 1 unless given) and attach;\n"
    "                its outputs go to runs/view/NAME unless out:= is given\n"
    "  --port PORT   default 8765 (Foxglove's); 0 picks a free one\n"
    "  --bind ADDR   default 127.0.0.1 (this machine only); 0.0.0.0 serves every network\n"
    "  --max-clients WebSocket clients at once (default 8)\n"
    "  --max-rate N  messages per second (wall time) of a channel, at most (default 500; 0: all)\n"
    "  --max-rate-large N  the same for channels above 64 KiB, such as point clouds (default 30)\n"
    "                (at real time every message of a channel up to 500 Hz comes)\n"
    "It prints the page's address; Foxglove and Lichtblick open ws://ADDR:PORT.\n";

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "catsim-view: %s\n", printable(what).c_str());
  client::exit(1);
}

fs::path selfDir() {
  std::error_code ec;
  auto p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path(".") : p.parent_path();
}

bool endsWith(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

client::Process g_host;  // the scenario's host, when the viewer started one

/// does the scenario declare an `out` arg (where its bag, CSVs and figure go)? Asked of
/// catsim-host --describe, which reads it as a run would
bool declaresOut(const std::string& scenario) {
  int fds[2];
  if (::pipe(fds) != 0) return false;
  client::SpawnOptions so;
  so.stdout_fd = fds[1];
  so.stderr_path = "/dev/null";
  auto p = client::Process::spawn({client::hostProgram(), "--describe", scenario}, so);
  ::close(fds[1]);
  std::string text;
  char buf[4096];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;) text.append(buf, static_cast<size_t>(n));
  ::close(fds[0]);
  return p.wait() == 0 && text.find("\n  out default ") != std::string::npos;
}

}  // namespace

int main(int argc, char** argv) {
  auto args = client::startTool(argc, argv, kUsage, /*none_is_fine=*/true);  // no argument: the running host
  view::ServerOptions opt;
  opt.assets = (selfDir() / ".." / "share" / "catsim" / "view").lexically_normal().string();
  std::string input;
  std::vector<std::string> host_args;
  bool rtf_given = false, page_given = false;
  uint32_t max_rate = 500, max_rate_large = 30;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](const char* what) -> std::string {
      if (i + 1 >= args.size()) fail(a + " needs " + what);
      return args[++i];
    };
    if (a == "--port") {
      auto v = value("a port number");
      auto n = parseInt(v);
      if (!n || *n < 0 || *n > 65535) fail("--port " + v + ": not a port (0..65535)");
      opt.port = static_cast<uint16_t>(*n);
    } else if (a == "--bind") {
      opt.bind = value("an IP address");
    } else if (a == "--max-clients") {
      auto v = value("a number");
      auto n = parseInt(v);
      if (!n || *n < 1 || *n > 1000) fail("--max-clients " + v + ": not a number in 1..1000");
      opt.max_clients = static_cast<unsigned>(*n);
    } else if (a == "--max-rate") {
      auto v = value("a number of messages per second");
      auto n = parseInt(v);
      if (!n || *n < 0 || *n > 100000) fail("--max-rate " + v + ": not a number in 0..100000");
      max_rate = static_cast<uint32_t>(*n);
    } else if (a == "--max-rate-large") {
      auto v = value("a number of messages per second");
      auto n = parseInt(v);
      if (!n || *n < 0 || *n > 10000) fail("--max-rate-large " + v + ": not a number in 0..10000");
      max_rate_large = static_cast<uint32_t>(*n);
    } else if (a == "--page") {
      opt.assets = value("a folder");
      page_given = true;
    } else if ((a == "--rtf" || a == "--duration") && !input.empty() && !endsWith(input, ".bag")) {
      rtf_given |= a == "--rtf";
      host_args.push_back(a);
      host_args.push_back(value("a value"));
    } else if (a.find(":=") != std::string::npos && !input.empty()) {
      host_args.push_back(a);
    } else if (a.rfind("--", 0) == 0 || !input.empty()) {
      fail("unknown argument " + a + " (catsim-view --help)");
    } else {
      input = a;
    }
  }
  bool bag_mode = endsWith(input, ".bag");
  if (!input.empty() && !bag_mode && !fs::is_regular_file(input)) fail(input + ": no such bag or scenario");
  if (page_given && !fs::is_directory(opt.assets))
    fail("--page " + opt.assets + ": is not a folder (the page's folder holds index.html)");
  if (!fs::is_regular_file(fs::path(opt.assets) / "index.html")) {
    std::fprintf(stderr,
                 "catsim-view: warning: no page in %s (it is built with npm; see tools/catsim-view/README.md); "
                 "Foxglove clients still connect\n",
                 opt.assets.c_str());
    opt.assets.clear();
  }

  try {
    std::unique_ptr<client::Session> session;
    std::unique_ptr<view::Source> src;
    if (bag_mode) {
      src = std::make_unique<view::BagSource>(input);
    } else {
      if (!input.empty()) {
        // the scenario's own host, at real time unless told otherwise
        std::vector<std::string> cmd{client::hostProgram(), input};
        cmd.insert(cmd.end(), host_args.begin(), host_args.end());
        // a watched run writes into a folder of its own (runs/view/NAME), never over the
        // results of the scenario's own run, unless out:= says where
        bool out_given = false;
        for (auto& a : host_args) out_given |= a.rfind("out:=", 0) == 0;
        if (!out_given && declaresOut(input)) {
          auto dir = fs::current_path() / "runs" / "view" / fs::path(input).stem();
          cmd.push_back("out:=" + dir.string());
          std::printf("catsim-view: the watched run writes into %s (out:=DIR for another folder)\n",
                      dir.string().c_str());
        }
        if (!rtf_given) cmd.insert(cmd.end(), {"--rtf", "1"});
        // a host already running would take our tools instead of the scenario's host
        bool other = false;
        try {
          client::Session probe("catsim-view");
          other = true;
        } catch (const Error&) {
        }
        if (other) fail("another catsim-host is running; stop it, or watch it with catsim-view (no scenario)");
        // the host ends with its viewer, however the viewer ends
        client::SpawnOptions so;
        so.stdin_path.clear();
        so.die_with_parent = SIGTERM;
        g_host = client::Process::spawn(cmd, so);
        for (auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);;) {
          if (auto code = g_host.poll()) {
            // the host said why in its own one line (exit 1 or 2): nothing to add
            if (*code == 1 || *code == 2) client::exit(1);
            fail("catsim-host ended before it ran (exit status " + std::to_string(*code) + ")");
          }
          try {
            session = std::make_unique<client::Session>("catsim-view");
            break;
          } catch (const Error&) {
            if (std::chrono::steady_clock::now() > until || client::stopRequested()) {
              g_host.signal(SIGTERM);
              fail("catsim-host did not start within 30 s");
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
          }
        }
      } else {
        session = std::make_unique<client::Session>("catsim-view");
      }
      src = std::make_unique<view::LiveSource>(*session, max_rate, max_rate_large);
    }
    view::Server server(opt, *src);
    server.start();
    if (!bag_mode)
      static_cast<view::LiveSource&>(*src).refresh(server.sink());
    else
      static_cast<view::BagSource&>(*src).announce(server.sink());
    std::string shown = opt.bind.find(':') != std::string::npos ? "[" + opt.bind + "]" : opt.bind;
    if (shown == "0.0.0.0" || shown == "[::]") shown = "127.0.0.1";
    std::printf("catsim-view: http://%s:%u/ (Foxglove, Lichtblick: ws://%s:%u)\n", shown.c_str(), server.port(),
                shown.c_str(), server.port());
    if (bag_mode)
      std::printf("catsim-view: %s: %zu messages\n", input.c_str(), static_cast<view::BagSource&>(*src).messages());
    std::fflush(stdout);
    auto stop = [] {
      if (client::stopRequested()) return true;
      (void)g_host.poll();  // a host that ended is reaped; the source sees it gone
      return false;
    };
    int rc = bag_mode ? static_cast<view::BagSource&>(*src).run(server.sink(), stop)
                      : static_cast<view::LiveSource&>(*src).run(server.sink(), stop);
    server.stop();
    g_host.signal(SIGTERM);
    if (g_host.pid() > 0) g_host.wait();
    if (!bag_mode && !client::stopRequested()) std::printf("catsim-view: the host has ended\n");
    client::exit(rc);
  } catch (const Error& e) {
    g_host.signal(SIGTERM);
    fail(e.what());
  }
}
