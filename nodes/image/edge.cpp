#include "image/edge.h"

namespace texgraph::imaging {

bool parse_edge(const std::string& s, Edge& out) {
  if (s == "clamp")
    out = Edge::Clamp;
  else if (s == "zero")
    out = Edge::Zero;
  else if (s == "mirror")
    out = Edge::Mirror;
  else if (s == "wrap")
    out = Edge::Wrap;
  else
    return false;
  return true;
}

}  // namespace texgraph::imaging
