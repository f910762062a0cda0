// Shorthands the message headers use to register their types (not for users:
// a new message type registers itself with CATSIM_MSG_TYPE, see core.hpp).
#pragma once

#include <catsim/msg/core.hpp>
#include <catsim/msg/ros_definitions.hpp>

#include <cstddef>

/// Type, "ns/T", its ROS MD5 and definition text
#define CATSIM_T_(ns, T) \
  catsim::msg::ns::T, #ns "/" #T, catsim::msg::ros_text::k##ns##_##T##Md5, catsim::msg::ros_text::k##ns##_##T##Def
#define CATSIM_DEF_(...) CATSIM_MSG_TYPE(__VA_ARGS__)
#define CATSIM_F_(ns, T, m) CATSIM_MSG_FIELD(catsim::msg::ns::T, m)
