#pragma once
// Wear on the mesh itself, independent of UVs: each contact is shared among the three vertices of the
// triangle it landed on by its barycentric weights, so a vertex accumulates the contacts, depth and
// Archard wear of the surface around it, and the totals over all vertices equal the contacts' totals.
#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace gltf {

struct ContactOnTriangle {
  uint32_t triangle = 0;
  glm::dvec3 bary{1, 0, 0};  // weights of the triangle's corners, summing to 1
  float depth = 0, wear = 0;
};

struct VertexWear {
  std::vector<float> contacts;  // sum of barycentric weights: contacts near the vertex
  std::vector<float> depth;     // sum of weight x depth
  std::vector<float> wear;      // sum of weight x Archard wear
};

// Barycentric weights of the point of triangle (a, b, c) closest to p's projection onto its plane,
// clamped into the triangle and renormalized (a closest point lies on the triangle; rounding may put it a
// hair outside). A degenerate triangle gives equal thirds.
glm::dvec3 barycentric(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

// Per-vertex sums over `contacts`. Throws std::invalid_argument when a contact's triangle or a triangle's
// vertex is out of range.
VertexWear accumulate_vertex_wear(size_t vertex_count, const std::vector<glm::uvec3>& triangles,
                                  const std::vector<ContactOnTriangle>& contacts);

// Vertices with exactly equal positions share one id (0..count-1, in order of first appearance), so wear
// does not split at UV or normal seams; returns the id of each vertex and sets `count`.
std::vector<uint32_t> weld_by_position(const std::vector<glm::vec3>& positions, size_t& count);

}  // namespace gltf
TEXGRAPH_END_NAMESPACE  // namespace texgraph
