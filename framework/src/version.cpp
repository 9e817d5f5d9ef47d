#include "texgraph/version.h"

#include "build_id.h"
#include "texgraph/registry.h"

namespace texgraph {
const char* version() { return TEXGRAPH_VERSION; }
const char* build_id() { return TEXGRAPH_VERSION "+" TEXGRAPH_BUILD_HASH; }
}  // namespace texgraph
