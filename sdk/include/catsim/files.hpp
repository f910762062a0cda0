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

/// writes `text` to `path` whole or not at all (PATH.part, renamed when complete); throws
/// catsim::Error naming the file
inline void writeTextFileAtomically(const std::string& path, const std::string& text) {
  std::string part = path + ".part";
  {
    std::ofstream o(part, std::ios::binary | std::ios::trunc);
    o << text;
    o.close();
    if (!o) {
      std::remove(part.c_str());
      throw Error(path + ": cannot write (" + std::strerror(errno) + ")");
    }
  }
  if (std::rename(part.c_str(), path.c_str()) != 0) {
    std::string why = std::strerror(errno);
    std::remove(part.c_str());
    throw Error(path + ": cannot write (" + why + ")");
  }
}

}  // namespace catsim
