#pragma once
// Points spread uniformly over a surface, so scratch results stop depending on how finely the
// scratcher happens to be tessellated. Area-weighted and stratified: the i-th of N points falls in
// the i-th equal-area stratum of the triangles' cumulative area (jittered inside it), so every
// triangle gets its area's share of points to within one; inside a triangle, points come from a
// Cranley-Patterson-rotated R2 low-discrepancy sequence, so a large triangle's points do not clump.
// Deterministic for a seed.
#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

struct AreaTriangle {
  uint32_t part = 0;  // which mesh of the object
  glm::uvec3 v{0};    // vertex indices in that mesh
  double area = 0;    // world-space area
};

struct SurfacePoint {
  uint32_t part = 0;
  glm::uvec3 v{0};
  glm::dvec3 bary{1, 0, 0};  // weights of v.x, v.y, v.z (sum 1)
};

// Number of points for an area at a density (points per square unit): round(area * density), at least 1.
size_t surface_point_count(double area, double density);

std::vector<SurfacePoint> sample_surface(const std::vector<AreaTriangle>& triangles, size_t count,
                                         uint64_t seed);

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
