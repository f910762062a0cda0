// Builds any catsim message from YAML ("{linear: {x: 1.0}}"), for tools.
#pragma once

#include "yaml_doc.hpp"

#include <catsim/msg/core.hpp>

#include <vector>

namespace catsim::core {

/// the message in chunk layout (8-byte aligned storage); fields not named stay zero.
/// Throws Error naming the field when the YAML does not fit the type.
std::vector<uint64_t> messageFromYaml(const msg::TypeInfo& t, const Node& n, size_t* size);

}  // namespace catsim::core
