#pragma once
// texgraph's own logger ("texgraph"), never spdlog's default one: a host's spdlog setup, sinks and
// levels stay its own. log.h configures where its messages go.
#include <spdlog/logger.h>

namespace texgraph {
spdlog::logger& logger();
}  // namespace texgraph
