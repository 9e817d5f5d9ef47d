#pragma once
// Texels of a UV layout: every texel whose centre lies inside a triangle in UV space, with that
// triangle and the centre's barycentrics, so its 3D point follows the mesh at any time.
// Texel (x, y) of a W x H tile, row 0 at the top, has its centre at u = tile_u + (x + 0.5) / W,
// v = tile_v + 1 - (y + 0.5) / H (the common convention); tiles are UDIM tiles 1001..1100
// (u in [0, 10), v in [0, 10)). A centre on an edge shared by two triangles, or covered by
// overlapping UV shells, belongs to the lowest-numbered triangle: every texel appears at most once.
// Texels are grouped in blocks of `block` x `block` texels of one triangle: culling works per group.
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace proximity {

struct Texel {
  uint32_t triangle;
  float b1, b2;  // barycentric weights of the triangle's 2nd and 3rd vertex at the texel centre
  glm::vec2 uv;  // texel centre
  int32_t udim;
  uint16_t x, y;
};

struct TexelGroup {
  uint32_t begin, end;  // texel range
  uint32_t triangle;
  float b1_min, b1_max, b2_min, b2_max;  // bounds of the group's barycentrics (for conservative 3D boxes)
};

struct TexelSet {
  int width = 0, height = 0;
  std::vector<Texel> texels;  // ordered by triangle, then block, then row, then column
  std::vector<TexelGroup> groups;
};

TexelSet rasterize_texels(const std::vector<glm::vec2>& uv, const std::vector<glm::uvec3>& triangles,
                          int width, int height, int block = 8);

}  // namespace proximity
TEXGRAPH_END_NAMESPACE  // namespace texgraph
