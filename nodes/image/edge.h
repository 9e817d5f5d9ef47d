#pragma once
// What a filter sees beyond the image border.
#include "texgraph/choice.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

enum class Edge {
  Clamp,   // the border texel repeats:            ... a a | a b c | c c ...
  Zero,    // zeros outside (the window still divides by its full size)
  Mirror,  // reflection that repeats the border:  ... b a | a b c | c b ...  (OIIO "mirror")
  Wrap,    // periodic, for tiling textures:       ... b c | a b c | a b ...
};

// Index of the texel that stands at position i of a row of n texels; -1 for Zero outside [0, n).
inline int edge_index(int i, int n, Edge e) {
  if (i >= 0 && i < n) return i;
  switch (e) {
    case Edge::Clamp:
      return i < 0 ? 0 : n - 1;
    case Edge::Zero:
      return -1;
    case Edge::Wrap: {
      const int m = i % n;
      return m < 0 ? m + n : m;
    }
    case Edge::Mirror: {
      const int period = 2 * n;
      int m = i % period;
      if (m < 0) m += period;
      return m < n ? m : period - 1 - m;
    }
  }
  return -1;
}

inline constexpr Choice<Edge> kEdges[] = {
    {"clamp", Edge::Clamp}, {"zero", Edge::Zero}, {"mirror", Edge::Mirror}, {"wrap", Edge::Wrap}};

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
