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
  explicit Error(const std::string& line) : std::runtime_error(line) {}
  Error(const std::string& line, Location at) : std::runtime_error(line), at_(std::move(at)) {}
  /// the file position the line names, when it names one
  [[nodiscard]] const Location& location() const { return at_; }

 private:
  Location at_;
};

namespace sdk {
using catsim::Error;
}  // namespace sdk

}  // namespace catsim
