// Reading the files a user names (scenarios, manifests, worlds, profiles):
// refused at once, with one line, when they are not regular files or are too
// big to be what they claim, instead of reading /dev/zero until memory runs out.
#pragma once

#include <catsim/error.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <string_view>

namespace catsim {

/// the most a scenario, manifest, world or profile file may hold: they are text a person writes
inline constexpr size_t kMaxTextFileBytes = size_t{16} << 20;

/// throws catsim::Error unless `path` is an existing regular file (not a device, FIFO,
/// socket or directory); `what` names it in the error ("scenario", "world file")
inline void requireRegularFile(const std::string& path, const std::string& what) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw Error(path + ": cannot open " + what + " (" + std::strerror(errno) + ")");
  if (S_ISDIR(st.st_mode)) throw Error(path + ": is a directory, not a " + what);
  if (!S_ISREG(st.st_mode)) throw Error(path + ": is not a regular file (a device, pipe or socket), not a " + what);
}

/// the whole text of a regular file of at most `max_bytes`; throws catsim::Error otherwise
inline std::string readTextFile(const std::string& path, const std::string& what,
                                size_t max_bytes = kMaxTextFileBytes) {
  requireRegularFile(path, what);
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) throw Error(path + ": cannot open " + what + " (" + std::strerror(errno) + ")");
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw Error(path + ": is not a regular file, not a " + what);
  }
  if (static_cast<uint64_t>(st.st_size) > max_bytes) {
    ::close(fd);
    throw Error(path + ": is " + std::to_string(st.st_size >> 20) + " MiB; a " + what + " may hold at most " +
                std::to_string(max_bytes >> 20) + " MiB");
  }
  std::string text;
  text.resize(static_cast<size_t>(st.st_size));
  size_t got = 0;
  while (got < text.size()) {
    ssize_t n = ::read(fd, text.data() + got, text.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    got += static_cast<size_t>(n);
  }
  ::close(fd);
  text.resize(got);
  return text;
}

/// what an output path names: a file catsim writes whole, or a folder it writes files into
enum class OutputKind { kFile, kFolder };

/// throws catsim::Error (one line naming the path and `what`: "bag", "metrics file") unless
/// catsim may write `path`: not under /proc, /sys or /dev; where nothing is, or over a
/// regular file (a folder: over a folder), never a link, device or pipe; inside a folder
/// (made when missing) whose nearest existing ancestor is a folder it may write in, not a
/// regular file. Checked before a run, so a run is never lost to an output it cannot write.
inline void checkOutputPath(const std::string& path, OutputKind kind, const std::string& what) {
  if (path.empty()) throw Error(what + ": the path is empty");
  std::string abs = path[0] == '/' ? path : std::string();
  if (abs.empty()) {
    char cwd[4096];
    abs = std::string(::getcwd(cwd, sizeof cwd) ? cwd : ".") + "/" + path;
  }
  for (const char* special : {"/proc", "/sys", "/dev"}) {
    size_t n = std::strlen(special);
    if (abs.compare(0, n, special) == 0 && (abs.size() == n || abs[n] == '/'))
      throw Error(path + ": is under " + special + "; give the " + what + " a path in an ordinary folder");
  }
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0) {
    if (kind == OutputKind::kFile && S_ISDIR(st.st_mode))
      throw Error(path + ": is a directory; give the " + what + " a file name");
    if (kind == OutputKind::kFolder && !S_ISDIR(st.st_mode))
      throw Error(path + ": exists and is not a folder; the " + what + " is a folder");
    if (kind == OutputKind::kFile && !S_ISREG(st.st_mode))
      throw Error(path + ": exists and is not a regular file (a device, link or pipe); catsim writes a " + what +
                  " only where nothing is or over a regular file");
  }
  // the nearest folder that exists: the output's files go there (the folders between are made)
  std::string dir = path;
  if (kind == OutputKind::kFolder && S_ISDIR(st.st_mode) && ::access(path.c_str(), W_OK | X_OK) != 0)
    throw Error(path + ": cannot write in it (" + std::strerror(errno) + ")");
  if (kind == OutputKind::kFolder && S_ISDIR(st.st_mode)) return;
  for (;;) {
    size_t slash = dir.find_last_of('/');
    dir = slash == std::string::npos ? "." : slash == 0 ? "/" : dir.substr(0, slash);
    struct stat ds {};
    if (::stat(dir.c_str(), &ds) == 0) {
      if (!S_ISDIR(ds.st_mode))
        throw Error(path + ": " + dir + " is a file, not a folder; the " + what + " cannot go under it");
      if (::access(dir.c_str(), W_OK | X_OK) != 0)
        throw Error(path + ": cannot write in " + dir + " (" + std::strerror(errno) + ")");
      return;
    }
    if (dir == "/" || dir == ".") return;
  }
}

/// the mode of every file catsim writes: rw-r--r--, less where the umask takes more, never
/// more (a process started with umask 0 still writes no world-writable file)
inline constexpr mode_t kFileMode = 0644;

/// creates `path` afresh for writing (an old file or link there is removed first, so neither
/// its mode nor its target carries over) with kFileMode; returns the descriptor. Throws
/// catsim::Error naming the file.
inline int createFile(const std::string& path) {
  if (::unlink(path.c_str()) != 0 && errno != ENOENT)
    throw Error(path + ": cannot replace (" + std::strerror(errno) + ")");
  int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, kFileMode);
  if (fd < 0) throw Error(path + ": cannot create (" + std::strerror(errno) + ")");
  // open() gives at most kFileMode & ~umask; fchmod makes sure of it whatever the filesystem
  struct stat st {};
  if (::fstat(fd, &st) == 0 && (st.st_mode & 07777 & ~kFileMode) != 0) (void)::fchmod(fd, st.st_mode & kFileMode);
  return fd;
}

/// A file written whole or not at all: the bytes go to PATH.part (created as createFile
/// does), and commit() renames it onto PATH; destroyed before commit(), it removes PATH.part
/// and PATH stays as it was.
///
///   catsim::AtomicFile f("runs/summary.json");
///   f.write(text);
///   f.commit();
class AtomicFile {
 public:
  explicit AtomicFile(std::string path) : path_(std::move(path)), part_(path_ + ".part"), fd_(createFile(part_)) {}
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile() { abandon(); }

  /// appends bytes; throws catsim::Error (the part file is removed)
  void write(const void* data, size_t n) {
    const char* p = static_cast<const char*>(data);
    while (n > 0) {
      ssize_t k = ::write(fd_, p, n);
      if (k < 0 && errno == EINTR) continue;
      if (k <= 0) {
        std::string why = std::strerror(k < 0 ? errno : ENOSPC);
        abandon();
        throw Error(path_ + ": cannot write (" + why + ")");
      }
      p += k;
      n -= static_cast<size_t>(k);
    }
  }
  void write(std::string_view text) { write(text.data(), text.size()); }
  /// closes the part file and renames it onto the path; throws catsim::Error
  void commit() {
    if (fd_ < 0) throw Error(path_ + ": cannot write (already given up)");
    int rc = ::close(fd_);
    fd_ = -1;
    if (rc != 0 || std::rename(part_.c_str(), path_.c_str()) != 0) {
      std::string why = std::strerror(errno);
      ::unlink(part_.c_str());
      throw Error(path_ + ": cannot write (" + why + ")");
    }
    committed_ = true;
  }
  /// gives up: the part file goes, the path stays as it was
  void abandon() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    if (!committed_) ::unlink(part_.c_str());
    committed_ = true;
  }
  [[nodiscard]] int fd() const { return fd_; }
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  std::string path_, part_;
  int fd_{-1};
  bool committed_{false};
};

/// writes `text` to `path` whole or not at all (an AtomicFile); throws catsim::Error naming
/// the file
inline void writeTextFileAtomically(const std::string& path, std::string_view text) {
  AtomicFile f(path);
  f.write(text);
  f.commit();
}

}  // namespace catsim
