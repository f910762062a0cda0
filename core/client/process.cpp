// Starting programs from argv arrays (process.hpp): fork, then only async-signal-safe calls
// until exec; an exec that fails reports its errno through a close-on-exec pipe.
#include <catsim/client/process.hpp>

#include <catsim/error.hpp>
#include <catsim/files.hpp>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <thread>

extern char** environ;

namespace catsim::client {

namespace {

/// argv[0] as a path: itself when it holds a '/', else the first executable of that name on PATH
std::string resolve(const std::string& name) {
  if (name.find('/') != std::string::npos) return name;
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/local/bin:/usr/bin:/bin";
  size_t b = 0;
  while (b <= dirs.size()) {
    size_t e = dirs.find(':', b);
    if (e == std::string::npos) e = dirs.size();
    std::string dir = e > b ? dirs.substr(b, e - b) : ".";
    std::string full = dir + "/" + name;
    struct stat st {};
    if (::stat(full.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(full.c_str(), X_OK) == 0) return full;
    b = e + 1;
  }
  return "";
}

int statusCode(int status) {
  return WIFEXITED(status) ? WEXITSTATUS(status) : WIFSIGNALED(status) ? 128 + WTERMSIG(status) : 1;
}

/// in the child: `fd` becomes `target` (the file opened with `flags`), or the child leaves
void redirect(const char* file, int flags, int target, int report) {
  int fd = ::open(file, flags | O_CLOEXEC, kFileMode);
  if (fd < 0 || ::dup2(fd, target) < 0) {
    int e = errno;
    (void)!::write(report, &e, sizeof e);
    ::_exit(127);
  }
  ::close(fd);
}

}  // namespace

Process& Process::operator=(Process&& o) noexcept {
  pid_ = o.pid_;
  code_ = o.code_;
  o.pid_ = -1;
  return *this;
}

Process Process::spawn(const std::vector<std::string>& argv, const SpawnOptions& o) {
  if (argv.empty()) throw Error("no program to start");
  for (auto& a : argv)
    if (a.find('\0') != std::string::npos) throw Error(argv[0] + ": an argument holds a NUL byte");
  std::string exe = resolve(argv[0]);
  if (exe.empty()) throw Error(argv[0] + ": not found on PATH");
  // everything the child needs is made before fork: after it only async-signal-safe calls
  std::vector<char*> args;
  for (auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  int pipefd[2];
  if (::pipe2(pipefd, O_CLOEXEC) != 0) throw Error(argv[0] + ": cannot start (" + std::strerror(errno) + ")");
  const pid_t parent = ::getpid();
  pid_t pid = ::fork();
  if (pid < 0) {
    int e = errno;
    ::close(pipefd[0]);
    ::close(pipefd[1]);
    throw Error(argv[0] + ": cannot start (" + std::strerror(e) + ")");
  }
  if (pid == 0) {
    int report = pipefd[1];
    auto leave = [&] {
      int e = errno;
      (void)!::write(report, &e, sizeof e);
      ::_exit(127);
    };
    if (o.die_with_parent) {
      if (::prctl(PR_SET_PDEATHSIG, o.die_with_parent) != 0) leave();
      if (::getppid() != parent) ::_exit(1);  // the parent died before prctl took effect
    }
    if (o.own_group && ::setpgid(0, 0) != 0) leave();
    // signals the parent ignores or handles start at their defaults in the child
    struct sigaction dfl {};
    dfl.sa_handler = SIG_DFL;
    for (int sig : {SIGINT, SIGTERM, SIGPIPE, SIGHUP, SIGQUIT}) ::sigaction(sig, &dfl, nullptr);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    if (!o.stdin_path.empty()) redirect(o.stdin_path.c_str(), O_RDONLY, 0, report);
    if (!o.stdout_path.empty()) redirect(o.stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 1, report);
    if (!o.stderr_path.empty()) redirect(o.stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 2, report);
    if (o.stdout_fd >= 0 && ::dup2(o.stdout_fd, 1) < 0) leave();
    if (o.stderr_fd >= 0 && ::dup2(o.stderr_fd, 2) < 0) leave();
    for (int fd : o.keep_fds) {
      int flags = ::fcntl(fd, F_GETFD);
      if (flags < 0 || ::fcntl(fd, F_SETFD, flags & ~FD_CLOEXEC) != 0) leave();
    }
    if (!o.cwd.empty() && ::chdir(o.cwd.c_str()) != 0) leave();
    ::execve(exe.c_str(), args.data(), environ);
    leave();
  }
  ::close(pipefd[1]);
  int child_errno = 0;
  ssize_t n;
  do n = ::read(pipefd[0], &child_errno, sizeof child_errno);
  while (n < 0 && errno == EINTR);
  ::close(pipefd[0]);
  if (n > 0) {
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    throw Error(argv[0] + ": cannot start (" + std::strerror(child_errno) + ")");
  }
  Process p;
  p.pid_ = pid;
  return p;
}

std::optional<int> Process::poll() {
  if (code_ || pid_ <= 0) return code_;
  int status = 0;
  pid_t w = ::waitpid(pid_, &status, WNOHANG);
  if (w == pid_) code_ = statusCode(status);
  return code_;
}

std::optional<int> Process::wait(std::chrono::milliseconds timeout) {
  auto deadline = std::chrono::steady_clock::now() + timeout;
  auto pause = std::chrono::microseconds(200);
  while (!poll()) {
    if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(pause);
    pause = std::min<std::chrono::microseconds>(pause * 2, std::chrono::milliseconds(20));
  }
  return code_;
}

int Process::wait() {
  if (code_ || pid_ <= 0) return code_.value_or(-1);
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0) {
    if (errno != EINTR) return code_.value_or(-1);
  }
  code_ = statusCode(status);
  return *code_;
}

void Process::signal(int sig) const {
  if (pid_ > 0 && !code_) ::kill(pid_, sig);
}

std::string selfProgram() {
  char self[4096];
  ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
  return n > 0 ? std::string(self, static_cast<size_t>(n)) : "";
}

std::string hostProgram() {
  char self[4096];
  ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if (n > 0) {
    std::string dir(self, static_cast<size_t>(n));
    dir = dir.substr(0, dir.rfind('/') + 1);
    struct stat st {};
    if (::stat((dir + "catsim-host").c_str(), &st) == 0 && S_ISREG(st.st_mode)) return dir + "catsim-host";
  }
  return "catsim-host";
}

Output runCaptured(const std::vector<std::string>& argv, std::chrono::milliseconds timeout) {
  // output into two pipes, read as it comes so a chatty program never blocks on a full pipe
  int out[2], err[2];
  if (::pipe2(out, O_CLOEXEC) != 0) throw Error(argv.at(0) + ": cannot start (" + std::strerror(errno) + ")");
  if (::pipe2(err, O_CLOEXEC) != 0) {
    ::close(out[0]), ::close(out[1]);
    throw Error(argv.at(0) + ": cannot start (" + std::strerror(errno) + ")");
  }
  SpawnOptions o;
  o.stdout_fd = out[1];
  o.stderr_fd = err[1];
  Process p;
  try {
    p = Process::spawn(argv, o);
  } catch (...) {
    for (int fd : {out[0], out[1], err[0], err[1]}) ::close(fd);
    throw;
  }
  ::close(out[1]);
  ::close(err[1]);
  Output r;
  constexpr size_t kKeep = size_t{1} << 20;
  auto deadline = std::chrono::steady_clock::now() + timeout;
  pollfd fds[2] = {{out[0], POLLIN, 0}, {err[0], POLLIN, 0}};
  int open = 2;
  bool overran = false;
  char buf[4096];
  while (open > 0) {
    auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      overran = true;
      break;
    }
    int k = ::poll(fds, 2, static_cast<int>(std::min<int64_t>(left.count(), 1000)));
    if (k < 0 && errno != EINTR) break;
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      ssize_t n = ::read(fds[i].fd, buf, sizeof buf);
      if (n > 0) {
        std::string& s = i == 0 ? r.out : r.err;
        if (s.size() < kKeep) s.append(buf, std::min(static_cast<size_t>(n), kKeep - s.size()));
      } else if (n == 0 || errno != EINTR) {
        ::close(fds[i].fd);
        fds[i].fd = -1;
        --open;
      }
    }
  }
  for (auto& f : fds)
    if (f.fd >= 0) ::close(f.fd);
  if (overran) {
    p.signal(SIGKILL);
    p.wait();
    r.code = 124;
    return r;
  }
  auto code = p.wait(std::chrono::milliseconds(std::max<int64_t>(
      100,
      std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count())));
  if (!code) {
    p.signal(SIGKILL);
    p.wait();
    r.code = 124;
  } else {
    r.code = *code;
  }
  return r;
}

}  // namespace catsim::client
