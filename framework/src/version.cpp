#include "texgraph/version.h"

#include "build_id.h"
#include "texgraph/registry.h"

TEXGRAPH_BEGIN_NAMESPACE
const char* version() { return TEXGRAPH_VERSION; }
const char* build_id() { return TEXGRAPH_VERSION "+" TEXGRAPH_BUILD_HASH; }
TEXGRAPH_END_NAMESPACE  // namespace texgraph
