// Errors of the kernel: catsim::Error (the one user-facing type), and the
// "file:line:col: field: message" form every error about a file takes.
#pragma once

#include <catsim/error.hpp>

#include <string>

namespace catsim::core {

/// "file:line:col: field: message" (line and column 1-based; 0 leaves them out)
std::string where(const std::string& file, int line, int col, const std::string& field, const std::string& msg);

}  // namespace catsim::core
