// The last pass over a loaded scenario: channels wired (interposers take the place of the
// channel they sit on, recorders subscribe to every channel) and the whole checked for what
// contradicts itself (two physics, a channel of two types, an output onto its own input or
// another robot's command, interposer cycles, outputs that clash with each other or with
// what the scenario reads, limits on instances and vehicles).
#pragma once

#include "scenario.hpp"

namespace catsim::core {

/// the most plugin instances and vehicles a scenario may have (the 1000-car ring has 3000
/// instances); beyond, loading stops with one line saying which bound it hit
inline constexpr size_t kMaxInstances = 4096, kMaxVehicles = 2048;

/// wires the channels and checks the scenario; throws catsim::Error naming file:line:col
void wire(Scenario& sc);

}  // namespace catsim::core
