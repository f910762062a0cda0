// Test support: run real catsim processes and look at what they leave behind.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace catsim::test {

/// sets an environment variable for the scope (the processes started in it inherit it), then
/// puts back what was there
class SetEnv {
 public:
  SetEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* v = std::getenv(name)) old_ = v;
    ::setenv(name, value.c_str(), 1);
  }
  ~SetEnv() {
    if (old_)
      ::setenv(name_, old_->c_str(), 1);
    else
      ::unsetenv(name_);
  }
  SetEnv(const SetEnv&) = delete;
  SetEnv& operator=(const SetEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

struct Result {
  int code{-1};  // exit code, or 128+signal
  std::string out, err;
  [[nodiscard]] std::vector<std::string> errLines() const {
    std::vector<std::string> v;
    std::stringstream ss(err);
    std::string l;
    while (std::getline(ss, l))
      if (!l.empty()) v.push_back(l);
    return v;
  }
};

inline std::string readFile(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

inline void writeFile(const std::filesystem::path& p, const std::string& text) {
  std::filesystem::create_directories(p.parent_path());
  std::ofstream f(p);
  f << text;
}

/// a fresh empty directory under the system temp dir, removed when the test process ends
/// (kept with CATSIM_KEEP_TEST_DIRS=1, to look at after a failure)
inline std::vector<std::filesystem::path>* tempDirs() {
  static auto* made = [] {
    auto* v = new std::vector<std::filesystem::path>();  // never destroyed: used at exit
    std::atexit([] {
      if (std::getenv("CATSIM_KEEP_TEST_DIRS")) return;
      std::error_code ec;
      for (auto& d : *tempDirs()) std::filesystem::remove_all(d, ec);
    });
    return v;
  }();
  return made;
}

inline std::filesystem::path tempDir(const std::string& tag) {
  static int n = 0;
  auto d = std::filesystem::temp_directory_path() /
           ("catsim_test_" + tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(n++));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  tempDirs()->push_back(d);
  return d;
}

/// a child process with stdout/stderr sent to files
class Child {
 public:
  /// `cwd`: the folder it starts in (empty: this process's)
  Child(const std::vector<std::string>& argv, const std::filesystem::path& dir, const std::filesystem::path& cwd = {})
      : dir_(dir) {
    std::vector<char*> a;
    for (auto& s : argv) a.push_back(const_cast<char*>(s.c_str()));
    a.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 1, (dir / "stdout").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&fa, 2, (dir / "stderr").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (!cwd.empty()) posix_spawn_file_actions_addchdir_np(&fa, cwd.c_str());
    if (posix_spawn(&pid_, a[0], &fa, nullptr, a.data(), environ) != 0)
      throw std::runtime_error("spawn failed: " + argv[0]);
    posix_spawn_file_actions_destroy(&fa);
  }
  ~Child() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  void signal(int sig) { ::kill(pid_, sig); }
  /// waits up to `timeout`; kills the child (and reports 128+9) when it overruns
  Result wait(std::chrono::milliseconds timeout = std::chrono::seconds(60)) {
    Result r;
    auto deadline = std::chrono::steady_clock::now() + timeout;
    int status = 0;
    for (;;) {
      pid_t w = ::waitpid(pid_, &status, WNOHANG);
      if (w == pid_) break;
      if (std::chrono::steady_clock::now() > deadline) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, &status, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    pid_ = -1;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.out = readFile(dir_ / "stdout");
    r.err = readFile(dir_ / "stderr");
    return r;
  }
  [[nodiscard]] pid_t pid() const { return pid_; }

 private:
  std::filesystem::path dir_;
  pid_t pid_{-1};
};

inline Result run(const std::vector<std::string>& argv, std::chrono::milliseconds timeout = std::chrono::seconds(60),
                  const std::filesystem::path& cwd = {}) {
  auto d = tempDir("run");
  Child c(argv, d, cwd);
  Result r = c.wait(timeout);
  std::filesystem::remove_all(d);
  return r;
}

/// true when no broker state is left in /dev/shm or /tmp
/// a host with an embedded broker is up: its doorbell (the broker starts when a tool first
/// rings it) or its broker's memory (--roudi eager, or a tool has attached)
inline bool hostStarted() {
  namespace fs = std::filesystem;
  return fs::exists("/tmp/catsim-host.doorbell") || fs::exists("/dev/shm/iceoryx_mgmt");
}

inline bool noSharedMemoryLeft() {
  namespace fs = std::filesystem;
  if (fs::exists("/dev/shm/iceoryx_mgmt") || fs::exists("/tmp/catsim-host.doorbell")) return false;
  for (auto& e : fs::directory_iterator("/tmp"))
    if (e.path().filename().string().rfind("roudi", 0) == 0) return false;
  return true;
}

/// polls `pred` every 5 ms until it holds or `timeout` passes
template <class F>
bool eventually(F pred, std::chrono::milliseconds timeout = std::chrono::seconds(10)) {
  auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (pred()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return pred();
}

inline std::string bin(const std::string& tool) {
  return std::string(CATSIM_BIN_DIR) + "/" + tool;
}

}  // namespace catsim::test
