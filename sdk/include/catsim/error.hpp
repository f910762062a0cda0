// The one user-facing error type of catsim: plugins, the kernel, the tools and
// the libraries beside the SDK all throw it. Its what() is the single line a
// user reads. Exceptions stay above the C ABI; at the ABI a failure is a
// non-zero status plus that line (see catsim/abi.h and CONTRIBUTING.md).
#pragma once

#include <stdexcept>
#include <string>

namespace catsim {

/// where in a file an error points (line and column 1-based; 0: unknown)
struct Location {
  std::string file;
  int line{0};
  int column{0};
};

/// a failure a user can act on, as one line ("file:line:col: field: what went wrong")
class Error : public std::runtime_error {
 public:
  /// the longest line an error keeps (a longer one is cut, saying so): whatever it quotes,
  /// an error stays one line a terminal can show
  static constexpr size_t kMaxLine = 4096;

  explicit Error(const std::string& line) : std::runtime_error(bounded(line)) {}
  Error(const std::string& line, Location at) : std::runtime_error(bounded(line)), at_(std::move(at)) {}
  /// the file position the line names, when it names one
  [[nodiscard]] const Location& location() const { return at_; }

 private:
  static std::string bounded(const std::string& line) {
    if (line.size() <= kMaxLine) return line;
    std::string tail = "... (" + std::to_string(line.size()) + " bytes, cut)";
    size_t n = kMaxLine - tail.size();
    while (n > 0 && (static_cast<unsigned char>(line[n]) & 0xc0) == 0x80) --n;  // not inside UTF-8
    return line.substr(0, n) + tail;
  }
  Location at_;
};

namespace sdk {
using catsim::Error;
}  // namespace sdk

}  // namespace catsim
