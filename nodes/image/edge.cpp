#include "image/edge.h"

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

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

const char* edge_name(Edge e) {
  switch (e) {
    case Edge::Clamp:
      return "clamp";
    case Edge::Zero:
      return "zero";
    case Edge::Mirror:
      return "mirror";
    case Edge::Wrap:
      return "wrap";
  }
  return "?";
}

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
