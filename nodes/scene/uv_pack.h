#pragma once
// Packing the charts of a generated UV layout into the unit square: each chart turned to its
// minimum-area bounding rectangle, then the rectangles packed bottom-left on a skyline (each placed,
// upright or turned 90 degrees, where its top ends lowest) or on shelves, whichever fits them at the
// larger common scale, so every chart keeps the same world size per texel.
#include <glm/vec2.hpp>
#include <vector>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

// Rotates `points` so their bounding rectangle has the least area (and is at least as wide as it is
// tall), then moves them so the rectangle's corner is the origin. Returns the rectangle's size.
glm::dvec2 orient_to_bounding_rectangle(std::vector<glm::dvec2>& points);

struct RectanglePacking {
  double scale = 0;                  // UV units per input unit, the same for every rectangle
  double padding = 0;                // UV gap kept between rectangles and to the square's edges / 2
  std::vector<glm::dvec2> position;  // per rectangle: UV of its (scaled, maybe turned) lower-left corner
  std::vector<bool> turned;          // per rectangle: turned 90 degrees counter-clockwise (size x, y swap)
};

// Packs rectangles of `sizes` (input units, any order) into [0, 1]^2 with at least `padding` (UV)
// between any two and padding / 2 to the border, at the largest scale found (to 0.1%): shelves
// (tallest first) and, for up to 2000 rectangles, the skyline in a few orderings; the largest scale
// wins, so the skyline never does worse than shelves. Deterministic: ties are broken by index and
// position. When so many rectangles come that the padding alone does not fit, the padding is halved
// until it does.
RectanglePacking pack_rectangles(const std::vector<glm::dvec2>& sizes, double padding);

// A point of a rectangle of `size` (lower-left corner at the origin) after the rectangle is turned
// 90 degrees counter-clockwise and moved back to the origin: orientation is kept (no mirroring).
inline glm::dvec2 turn_in_rectangle(glm::dvec2 p, glm::dvec2 size) { return {size.y - p.y, p.x}; }

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
