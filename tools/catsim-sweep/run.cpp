// Runs on this machine: each an isolated catsim-host without a broker, in a folder of its
// own that appears when the run ended. Each host dies with the sweep (a parent-death
// signal, SIGKILL) and holds its run's lock (DIR/.locks/<id>) for its whole life, so a sweep called
// again never shares a folder with a host still running.
#include "sweep.hpp"

#include <catsim/client/client.hpp>
#include <catsim/client/process.hpp>
#include <catsim/files.hpp>
#include <catsim/strings.hpp>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <sstream>
#include <thread>

namespace catsim::sweep {

using Clock = std::chrono::steady_clock;

namespace {

/// an open lock file, flock()ed; closed (and so released) when dropped
class Lock {
 public:
  Lock() = default;
  explicit Lock(int fd) : fd_(fd) {}
  Lock(Lock&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
  Lock& operator=(Lock&& o) noexcept {
    std::swap(fd_, o.fd_);
    return *this;
  }
  ~Lock() {
    if (fd_ >= 0) ::close(fd_);
  }
  [[nodiscard]] int fd() const { return fd_; }

 private:
  int fd_{-1};
};

int openLockFile(const fs::path& file) {
  int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, kFileMode);
  if (fd < 0) throw Error(file.string() + ": cannot open the lock (" + std::strerror(errno) + ")");
  return fd;
}

/// the run's lock, waiting while a host of an earlier sweep (killed before it could stop
/// it) still holds it; nullopt when a stop was requested meanwhile
std::optional<Lock> lockRun(const fs::path& dir, const Run& r) {
  fs::create_directories(dir / ".locks");
  Lock l(openLockFile(dir / ".locks" / r.id));
  if (::flock(l.fd(), LOCK_EX | LOCK_NB) == 0) return l;
  std::fprintf(stderr, "catsim-sweep: run %s: a host of an earlier sweep still runs in its folder; waiting for it\n",
               r.id.c_str());
  while (::flock(l.fd(), LOCK_EX | LOCK_NB) != 0) {
    if (client::stopRequested()) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return l;
}

/// one run: an isolated host, its outputs into DIR/.<id>.part, renamed to DIR/<id> at the end
bool runOne(const Sweep& s, const Run& r, const fs::path& dir, const std::string& host, bool has_out) {
  auto lock = lockRun(dir, r);
  if (!lock) return false;
  fs::path part = dir / ("." + r.id + ".part"), done = dir / r.id;
  fs::remove_all(part);
  fs::create_directories(part);
  std::vector<std::string> argv{host, fs::absolute(s.scenario).string()};
  for (auto& k : r.order) argv.push_back(k + ":=" + r.args.at(k));
  for (auto& a : s.set) argv.push_back(a);
  if (has_out) argv.push_back("out:=" + done.string());
  for (const std::string& a :
       {std::string("--seed"), std::to_string(r.seed), std::string("--threads"), std::to_string(s.threads),
        std::string("--isolated"), std::string("--no-broker"), std::string("--quiet"), std::string("--stats")})
    argv.push_back(a);
  json args;
  args["scenario"] = s.scenario;
  for (auto& k : r.order) args["args"][k] = r.args.at(k);
  args["set"] = s.set;
  args["seed"] = r.seed;
  args["command"] = argv;
  writeTextFileAtomically((part / "args.json").string(), args.dump(2) + "\n");

  // the scenario writes into the run's final folder (out:=DIR/<id>): point that name at
  // the part folder while it runs
  fs::remove_all(done);
  std::error_code ec;
  fs::create_directory_symlink(part.filename(), done, ec);

  client::SpawnOptions o;
  o.stdout_path = (part / "stdout.txt").string();
  o.stderr_path = (part / "stderr.txt").string();
  o.cwd = part.string();
  // a process group of its own: Ctrl-C at the terminal reaches the sweep, which starts no
  // new run, and the runs under way end as they would (not cut short and taken for whole);
  // a sweep that dies (even by SIGKILL) takes its hosts with it at once (an isolated host
  // killed leaves nothing behind, and the part folder is made afresh by the next call)
  o.own_group = true;
  o.die_with_parent = SIGKILL;
  o.keep_fds = {lock->fd()};  // the host holds the run's lock as long as it lives
  auto t0 = Clock::now();
  int code = 127;
  std::string start_error;
  try {
    code = client::Process::spawn(argv, o).wait();
  } catch (const Error& e) {
    start_error = e.what();
  }
  double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  // the error, if any: the host's one line
  std::string error = start_error;
  if (code != 0 && error.empty()) {
    std::istringstream err(readTextFile((part / "stderr.txt").string(), "host's output"));
    for (std::string line; std::getline(err, line);)
      if (line.find("error:") != std::string::npos) error = line;
    if (error.empty()) error = "exit status " + std::to_string(code);
  }
  json st{{"exit", code}, {"wall_time_s", wall}};
  if (!error.empty()) st["error"] = error;
  writeTextFileAtomically((part / "status.json").string(), st.dump(2) + "\n");
  fs::remove(done, ec);
  fs::rename(part, done);
  return code == 0;
}

struct Progress {
  size_t total{0}, done{0}, failed{0};
  Clock::time_point start{Clock::now()};
  bool tty{static_cast<bool>(::isatty(STDERR_FILENO))};
  std::mutex m;
  void report(const Run& r, bool ok) {
    std::lock_guard<std::mutex> lock(m);
    ++done;
    if (!ok) ++failed;
    double el = std::chrono::duration<double>(Clock::now() - start).count();
    double eta = done > 0 ? el / static_cast<double>(done) * static_cast<double>(total - done) : 0;
    if (tty) {
      int width = 30, fill = static_cast<int>(width * static_cast<double>(done) / static_cast<double>(total));
      std::fprintf(stderr, "\r[%s%s] %zu/%zu runs, %zu failed, %.0f s, ETA %.0f s  ", std::string(fill, '=').c_str(),
                   std::string(width - fill, ' ').c_str(), done, total, failed, el, eta);
      if (done == total) std::fputc('\n', stderr);
    } else {
      std::fprintf(stderr, "catsim-sweep: %zu/%zu %s %s (ETA %.0f s)\n", done, total, ok ? "done" : "FAILED",
                   r.id.c_str(), eta);
    }
  }
};

}  // namespace

void lockFolder(const fs::path& dir) {
  static Lock held;  // for the process's life
  fs::path file = dir / ".lock";
  Lock l(openLockFile(file));
  if (::flock(l.fd(), LOCK_EX | LOCK_NB) != 0) {
    std::string pid = trim(readTextFile(file.string(), "lock file", 64));
    throw Error(dir.string() + ": another catsim-sweep" + (pid.empty() ? "" : " (pid " + pid + ")") +
                " is running in this folder; wait for it or use another --out");
  }
  std::string me = std::to_string(::getpid()) + "\n";
  if (::ftruncate(l.fd(), 0) == 0) (void)!::pwrite(l.fd(), me.data(), me.size(), 0);
  held = std::move(l);
}

bool finished(const fs::path& dir, const Run& r) {
  fs::path st = dir / r.id / "status.json";
  if (!fs::is_regular_file(st)) return false;
  try {
    return json::parse(readTextFile(st.string(), "status file")).at("exit").get<int>() == 0;
  } catch (...) {
    return false;
  }
}

size_t runAll(const Sweep& s, const std::vector<size_t>& which, const fs::path& dir, int jobs) {
  std::string host = client::hostProgram();
  auto declared = declaredArgs(s.scenario);
  bool has_out = std::binary_search(declared.begin(), declared.end(), "out");
  Progress p;
  p.total = which.size();
  std::atomic<size_t> next{0};
  // each thread waits for the hosts it starts: their parent-death signal follows the thread
  std::vector<std::thread> pool;
  for (int j = 0; j < std::max(1, jobs); ++j)
    pool.emplace_back([&] {
      for (;;) {
        size_t k = next.fetch_add(1);
        if (k >= which.size() || client::stopRequested()) return;
        const Run& r = s.runs[which[k]];
        bool ok = false;
        try {
          ok = runOne(s, r, dir, host, has_out);
        } catch (const std::exception& e) {
          std::fprintf(stderr, "catsim-sweep: run %s: %s\n", r.id.c_str(), printable(e.what()).c_str());
        }
        p.report(r, ok);
      }
    });
  for (auto& t : pool) t.join();
  return p.failed;
}

}  // namespace catsim::sweep
