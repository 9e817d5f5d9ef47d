#include "texgraph/texgraph.h"

namespace texgraph {
const char* version() { return TEXGRAPH_VERSION; }
}  // namespace texgraph
