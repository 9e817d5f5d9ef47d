#pragma once
// Automatic UV layout for meshes that have none: the mesh is cut into charts along sharp edges and
// where the surface turns too far from a chart's first triangle, each chart is flattened with a
// least-squares conformal map (uv_flatten.h), a chart that would fold over itself is split until
// none does, and the charts are packed into the unit square at one common scale (uv_pack.h), so a
// texel covers the same world area on every chart.
//
// Vertices are split where charts meet: the layout has its own vertex list, each vertex a copy of
// one input vertex. Deterministic: the same input gives the same layout for any thread count.
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

struct UvGenerateOptions {
  double sharp_angle = 60;     // degrees: an edge whose two faces' normals differ by more is a seam
  double chart_angle = 60;     // degrees: no triangle of a chart turns further from its first one
  double padding = 1.0 / 256;  // UV gap between charts (4 texels at 1024), half of it to the edges
  // Larger charts are split before flattening: the sparse factorization grows faster than the chart
  // (a 90k-triangle chart took 10 s, four of 22k a quarter of that), and charts this size still
  // hold a 1M-triangle part in about 50 pieces.
  size_t max_chart_triangles = 20000;
};

struct GeneratedUvs {
  std::vector<uint32_t> source_vertex;  // per layout vertex: the input vertex it copies
  std::vector<glm::vec2> uv;            // per layout vertex, in [0, 1]^2, V up
  std::vector<glm::uvec3> triangles;    // the input triangles in input order, on layout vertices
  std::vector<uint32_t> chart;          // per triangle
  uint32_t chart_count = 0;
  double uv_per_unit = 0;  // UV length per scene unit, the same on every chart
};

// `weld_group` (one per input vertex, or empty) keeps vertices of different groups apart even where
// they coincide, so parts that only touch at rest are never charted together. Throws
// std::invalid_argument on out-of-range indices or non-finite positions.
GeneratedUvs generate_uvs(const std::vector<glm::vec3>& positions, const std::vector<glm::uvec3>& triangles,
                          const std::vector<uint32_t>& weld_group = {},
                          const UvGenerateOptions& options = {});

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
