// /catsim/graph: which instance publishes and subscribes which channel, with types and sizes,
// for tools (catsim-topic list, the viewer) and other hosts on the broker. Published once the
// host is configured, kept for late joiners.
#pragma once

#include "../bus/bus.hpp"
#include "instance.hpp"

#include <memory>
#include <string>
#include <vector>

namespace catsim::core {

/// publishes the graph of `instances` (and the host's own /clock and /catsim/control) on
/// `pub`, in at most `max_bytes`; throws catsim::Error when no chunk is free
void publishGraph(Bus::Pub& pub, const std::vector<std::unique_ptr<Instance>>& instances, const std::string& scenario,
                  int64_t step_ns, uint32_t max_bytes);

}  // namespace catsim::core
