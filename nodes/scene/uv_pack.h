#pragma once
// Packing the charts of a generated UV layout into the unit square: each chart turned to its
// minimum-area bounding rectangle, then the rectangles packed on shelves (tallest first) at the
// largest common scale that fits, so every chart keeps the same world size per texel.
#include <glm/vec2.hpp>
#include <vector>

namespace texgraph::scene {

// Rotates `points` so their bounding rectangle has the least area (and is at least as wide as it is
// tall), then moves them so the rectangle's corner is the origin. Returns the rectangle's size.
glm::dvec2 orient_to_bounding_rectangle(std::vector<glm::dvec2>& points);

struct ShelfPacking {
  double scale = 0;                  // UV units per input unit, the same for every rectangle
  double padding = 0;                // UV gap kept between rectangles and to the square's edges / 2
  std::vector<glm::dvec2> position;  // per rectangle: UV of its (scaled) lower-left corner
};

// Packs rectangles of `sizes` (input units, any order) into [0, 1]^2 with at least `padding` (UV)
// between any two and padding / 2 to the border, at the largest scale the shelf packer fits (to
// 0.1%). Deterministic: ties in the ordering are broken by index. When so many rectangles come that
// the padding alone does not fit, the padding is halved until it does.
ShelfPacking pack_rectangles(const std::vector<glm::dvec2>& sizes, double padding);

}  // namespace texgraph::scene
