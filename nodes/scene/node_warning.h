#pragma once
// One place where nodes report a result that is probably wrong but not an error.
#include <spdlog/spdlog.h>

#include <string>

#include "texgraph/node.h"

namespace texgraph {

inline void node_warning(ComputeContext& ctx, const std::string& message) {
  spdlog::warn("{}: {}", ctx.node_id(), message);
}

}  // namespace texgraph
