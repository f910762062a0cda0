// One error type for everything a user can get wrong in a file.
#pragma once

#include <stdexcept>
#include <string>

namespace catsim::core {

/// a user-facing error; what() is the single line to print
class UserError : public std::runtime_error {
 public:
  explicit UserError(const std::string& line) : std::runtime_error(line) {}
};

/// "file:line:col: field: message" (line and column 1-based; 0 leaves them out)
std::string where(const std::string& file, int line, int col, const std::string& field, const std::string& msg);

}  // namespace catsim::core
