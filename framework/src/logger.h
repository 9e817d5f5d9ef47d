#pragma once
// texgraph's own logger ("texgraph"), never spdlog's default one: a host's spdlog setup, sinks and
// levels stay its own. log.h configures where its messages go.
#include <spdlog/logger.h>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
spdlog::logger& logger();
TEXGRAPH_END_NAMESPACE  // namespace texgraph
