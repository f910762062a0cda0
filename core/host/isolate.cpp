#include "host/isolate.hpp"

#include <catsim/error.hpp>

#include <dirent.h>
#include <fcntl.h>
#include <sched.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cerrno>
#include <cstring>
#include <fstream>

namespace catsim::core {

namespace {

std::string why() {
  return std::strerror(errno);
}

void writeProc(const std::string& file, const std::string& text) {
  std::ofstream f(file);
  f << text;
  f.close();
  if (!f) throw Error("--isolated: cannot write " + file + " (" + why() + ")");
}

bool sameNamespace(pid_t pid, const char* ns) {
  struct stat a {
  }, b{};
  std::string mine = std::string("/proc/self/ns/") + ns, theirs = "/proc/" + std::to_string(pid) + "/ns/" + ns;
  if (::stat(mine.c_str(), &a) != 0 || ::stat(theirs.c_str(), &b) != 0) return true;
  return a.st_ino == b.st_ino && a.st_dev == b.st_dev;
}

}  // namespace

void isolate() {
  uid_t uid = ::geteuid();
  gid_t gid = ::getegid();
  if (uid == 0) {
    if (::unshare(CLONE_NEWNS) != 0) throw Error("--isolated: cannot make a private mount namespace (" + why() + ")");
  } else {
    // an unprivileged user: a user namespace first, in which we may mount
    if (::unshare(CLONE_NEWUSER | CLONE_NEWNS) != 0)
      throw Error("--isolated: user namespaces are not available here (" + why() +
                  "; see kernel.unprivileged_userns_clone), so hosts cannot run side by side");
    writeProc("/proc/self/setgroups", "deny");
    writeProc("/proc/self/uid_map", std::to_string(uid) + " " + std::to_string(uid) + " 1\n");
    writeProc("/proc/self/gid_map", std::to_string(gid) + " " + std::to_string(gid) + " 1\n");
  }
  if (::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0)
    throw Error("--isolated: cannot make the mounts private (" + why() + ")");
  if (::mount("catsim-shm", "/dev/shm", "tmpfs", MS_NOSUID | MS_NODEV, "mode=1777") != 0)
    throw Error("--isolated: cannot mount a private /dev/shm (" + why() + ")");
  if (::mkdir(kOuterTmp, 0755) != 0 && errno != EEXIST)
    throw Error(std::string("--isolated: cannot create ") + kOuterTmp + " (" + why() + ")");
  if (::mount("/tmp", kOuterTmp, nullptr, MS_BIND | MS_REC, nullptr) != 0)
    throw Error("--isolated: cannot keep /tmp reachable (" + why() + ")");
  if (::mount("catsim-tmp", "/tmp", "tmpfs", MS_NOSUID | MS_NODEV, "mode=1777") != 0)
    throw Error("--isolated: cannot mount a private /tmp (" + why() + ")");
  // what was in /tmp stays where it was, bind-mounted into the private one (a clone, a
  // scenario, a plugin's data: the same paths, canonical ones too), but for the brokers'
  // sockets and locks: those are private
  if (DIR* d = ::opendir(kOuterTmp)) {
    while (dirent* e = ::readdir(d)) {
      std::string name = e->d_name;
      if (name == "." || name == ".." || name.ends_with(".lock") || name == "roudi") continue;
      std::string from = std::string(kOuterTmp) + "/" + name, to = "/tmp/" + name;
      struct stat st {};
      if (::lstat(from.c_str(), &st) != 0 || S_ISSOCK(st.st_mode)) continue;
      if (S_ISLNK(st.st_mode)) {
        char target[4096];
        ssize_t n = ::readlink(from.c_str(), target, sizeof target - 1);
        if (n > 0) {
          target[n] = '\0';
          if (::symlink(target, to.c_str()) != 0) {
          }
        }
        continue;
      }
      bool made = S_ISDIR(st.st_mode) ? ::mkdir(to.c_str(), 0700) == 0 : [&] {
        int fd = ::open(to.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0600);
        if (fd >= 0) ::close(fd);
        return fd >= 0;
      }();
      if (made && ::mount(from.c_str(), to.c_str(), nullptr, MS_BIND | MS_REC, nullptr) != 0) {
        ::rmdir(to.c_str());
        ::unlink(to.c_str());
      }
    }
    ::closedir(d);
  }
}

std::string outsidePath(const std::string& path) {
  if (path == "/tmp") return kOuterTmp;
  if (path.rfind("/tmp/", 0) != 0) return path;
  // what /tmp held is mounted in as it was (the same path, the same bytes in a message);
  // only a new top-level entry (out:=/tmp/new_folder) must be made on the machine's /tmp
  std::string first =
      path.substr(5, path.find('/', 5) == std::string::npos ? std::string::npos : path.find('/', 5) - 5);
  struct stat st {};
  if (!first.empty() && ::lstat(("/tmp/" + first).c_str(), &st) == 0) return path;
  return std::string(kOuterTmp) + path.substr(4);
}

std::string insideText(std::string text) {
  const std::string from = kOuterTmp;
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + 4))
    text.replace(at, from.size(), "/tmp");
  return text;
}

void joinHost(pid_t pid) {
  std::string base = "/proc/" + std::to_string(pid);
  std::string exe;
  {
    char buf[4096];
    ssize_t n = ::readlink((base + "/exe").c_str(), buf, sizeof buf - 1);
    if (n <= 0) throw Error("--host " + std::to_string(pid) + ": no such process (or not ours)");
    exe.assign(buf, static_cast<size_t>(n));
  }
  if (exe.find("catsim-host") == std::string::npos)
    throw Error("--host " + std::to_string(pid) + ": not a catsim-host (" + exe + ")");
  if (sameNamespace(pid, "mnt"))
    throw Error("--host " + std::to_string(pid) + ": that host is not isolated; leave out --host");
  for (const char* ns : {"user", "mnt"}) {
    if (sameNamespace(pid, ns)) continue;
    int fd = ::open((base + "/ns/" + ns).c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0 || ::setns(fd, 0) != 0) {
      std::string e = why();
      if (fd >= 0) ::close(fd);
      throw Error("--host " + std::to_string(pid) + ": cannot join its " + ns + " namespace (" + e + ")");
    }
    ::close(fd);
  }
}

}  // namespace catsim::core
