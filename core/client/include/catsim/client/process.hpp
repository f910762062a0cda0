// Starting other programs from a tool: always from an argv array (no shell ever reads
// user text), with the child's files, folder, process group and fate on the parent's death
// set in one place. catsim-sweep starts its hosts and sbatch this way, catsim-view its host.
//
//   catsim::client::SpawnOptions o;
//   o.stdout_path = "run/stdout.txt";
//   o.die_with_parent = SIGTERM;                    // the host ends with the sweep
//   auto p = catsim::client::Process::spawn({"catsim-host", "ring.yaml", "--isolated"}, o);
//   int code = p.wait();                            // exit status, or 128 + signal
#pragma once

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace catsim::client {

/// how a child starts
struct SpawnOptions {
  /// the child's standard input, output and error: a file (input read, output created
  /// 0644 and truncated); empty: the parent's own
  std::string stdin_path{"/dev/null"}, stdout_path, stderr_path;
  /// or descriptors of the parent's for output and error (a pipe); -1: the paths above
  int stdout_fd{-1}, stderr_fd{-1};
  /// the folder it starts in; empty: the parent's
  std::string cwd;
  /// a process group of its own (Ctrl-C at the terminal reaches only the parent)
  bool own_group{false};
  /// a signal the child gets when the parent dies, however it dies (SIGKILL included);
  /// 0: none. Linux sends it when the thread that spawned the child ends: spawn from a
  /// thread that outlives the child (one that waits for it does)
  int die_with_parent{0};
  /// descriptors of the parent the child keeps (at the same numbers): a lock it must hold
  std::vector<int> keep_fds;
};

/// a started child; the destructor neither waits for it nor kills it (call wait())
class Process {
 public:
  Process() = default;
  Process(Process&& o) noexcept : pid_(o.pid_), code_(o.code_) { o.pid_ = -1; }
  Process& operator=(Process&& o) noexcept;
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;
  ~Process() = default;

  /// starts argv[0] (a path, or a name searched on PATH) with argv; throws catsim::Error
  /// naming the program when it cannot start
  static Process spawn(const std::vector<std::string>& argv, const SpawnOptions& options = {});

  [[nodiscard]] pid_t pid() const { return pid_; }
  /// its exit status (128 + signal when a signal ended it) once it ended; nullopt while it runs
  std::optional<int> poll();
  /// waits until it ends (at most `timeout`, then nullopt); the exit status as poll() gives it
  std::optional<int> wait(std::chrono::milliseconds timeout);
  int wait();
  /// sends a signal (nothing once it ended)
  void signal(int sig) const;

 private:
  pid_t pid_{-1};
  std::optional<int> code_;
};

/// the catsim-host a tool starts: the one beside the running program (a build's bin/ or an
/// install's), else "catsim-host" on PATH
std::string hostProgram();

/// the running program's own path (/proc/self/exe)
std::string selfProgram();

/// what a program printed and how it ended
struct Output {
  int code{-1};  ///< exit status, 128 + signal; 124 when it overran the timeout (and was killed)
  std::string out, err;
};

/// runs a program to its end from an argv array, capturing what it prints (at most 1 MiB of
/// each stream is kept), killing it after `timeout`; throws catsim::Error when it cannot start
Output runCaptured(const std::vector<std::string>& argv, std::chrono::milliseconds timeout);

}  // namespace catsim::client
