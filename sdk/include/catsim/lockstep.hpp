// The lock-step protocol between the external_sync plugin and a controller in a process of
// its own (catsim::client::Controller): each period the plugin publishes the period's number
// on the robot's tick topic and waits for the controller to publish the same number on its
// done topic. Both sides take the names and the message from here.
#pragma once

#include <catsim/msg/std_msgs.hpp>

#include <string>

namespace catsim::lockstep {

/// the message of both topics: the period's number (1, 2, ...), stamped with its sim time
using Period = msg::std_msgs::UInt32;

/// the plugin's side, as its manifest declares them (relative to the robot)
inline constexpr const char* kTick = "~/external/tick";
inline constexpr const char* kDone = "~/external/done";

/// the channels of a robot: /<robot>/external/tick and /<robot>/external/done
inline std::string tickTopic(const std::string& robot) {
  return "/" + robot + "/external/tick";
}
inline std::string doneTopic(const std::string& robot) {
  return "/" + robot + "/external/done";
}

/// a waiter spins this many times before it blocks on the next message: a period of the
/// paper's run at 400x real time lasts about 125 us of wall time
inline constexpr int kSpins = 2000;

}  // namespace catsim::lockstep
