#pragma once
// The scratchee's surface for strokes laid out on it rather than on the texture: each triangle in the
// world and in the pattern's pixel space (UDIM tile 1001, x right, y down), and its neighbour across each
// edge found by shared world positions, not UVs. A stroke that walks off a UV island at a seam carries on
// in the island on the edge's other side, at the same point of the shared edge and with the same angle
// to it in the world, so one stroke is rasterised into every island it crosses.
#include <array>
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "texgraph/domain/uv_layout.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

struct SurfaceTriangle {
  std::array<glm::dvec2, 3> px;     // pixel space
  std::array<glm::dvec3, 3> world;  // scene units
  // Across edge k (vertices k and k+1): the neighbour (-1: a border, or a triangle outside tile 1001) and
  // which of its vertices are this edge's k and k+1.
  std::array<int32_t, 3> next = {-1, -1, -1};
  std::array<std::array<uint8_t, 2>, 3> next_vertex{};
  std::array<bool, 3> seam = {false, false, false};  // the neighbour's UVs of the edge differ
  double world_per_uv = 0;  // the island's (texel_density.h): strokes' width and spacing there
  // Pixel-to-world Jacobian (columns: world change per pixel in x and y) and the inverse of the pixel
  // edge matrix, for barycentric coordinates; valid = both triangles have area.
  std::array<glm::dvec3, 2> jacobian{};
  std::array<glm::dvec2, 2> inv_edges{};
  bool valid = false;
};

struct ScratchSurface {
  int width = 0, height = 0;
  std::vector<SurfaceTriangle> triangles;
  // Triangles per cell of a cells x cells grid over the image, to find the triangle under a point.
  int cells = 1;
  std::vector<std::vector<uint32_t>> grid;
  double max_world_per_uv = 0;
};

// `positions` (world) indexed by `mesh_triangles`, one per layout triangle in the same order. Throws
// std::invalid_argument on mismatched sizes or out-of-range indices.
ScratchSurface make_scratch_surface(const std::vector<glm::vec3>& positions,
                                    const std::vector<glm::uvec3>& mesh_triangles, const UvLayout& layout,
                                    int width, int height);

// The triangle (lowest index) whose pixel-space area holds `px`, or -1.
int32_t locate_triangle(const ScratchSurface& s, glm::dvec2 px);

// A stroke's point on the surface and its heading (a unit pixel-space direction in that triangle's chart).
struct SurfaceWalker {
  int32_t tri = -1;
  glm::dvec2 px{0.0}, heading{1.0, 0.0};
  glm::dvec2 carried{1.0, 0.0};  // another direction carried along (the stroke's starting heading)
};

// Where a step left one chart and entered another.
struct SeamCrossing {
  glm::dvec2 exit, entry;
  int32_t exit_tri, entry_tri;
};

// Moves `w` a world length `length` along its heading, across triangle edges (carrying heading and
// `carried` over each edge as the surface unfolded flat there), appending the seams crossed. False when
// it reaches a border of the surface first (w is then left at the last edge it reached).
bool walk_surface(const ScratchSurface& s, SurfaceWalker& w, double length, std::vector<SeamCrossing>& out);

// World length per pixel along a pixel-space direction in triangle `tri`.
double world_per_pixel(const SurfaceTriangle& t, glm::dvec2 dir);

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
