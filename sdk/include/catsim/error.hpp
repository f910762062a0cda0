// The exception SDK calls throw; the registration trampolines turn it (and any
// other exception) into the one-line reason the host prints.
#pragma once

#include <stdexcept>
#include <string>

namespace catsim::sdk {

/// a failure inside a plugin, with a one-line reason
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace catsim::sdk
