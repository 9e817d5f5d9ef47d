#include "export/vertex_wear.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace gltf {

glm::dvec3 barycentric(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 e0 = b - a, e1 = c - a, d = p - a;
  const double d00 = glm::dot(e0, e0), d01 = glm::dot(e0, e1), d11 = glm::dot(e1, e1);
  const double d20 = glm::dot(d, e0), d21 = glm::dot(d, e1);
  const double den = d00 * d11 - d01 * d01;
  if (!(std::abs(den) > 1e-30 * std::max(1.0, d00 * d11))) return {1.0 / 3, 1.0 / 3, 1.0 / 3};
  const double v = (d11 * d20 - d01 * d21) / den, w = (d00 * d21 - d01 * d20) / den;
  glm::dvec3 bary(1.0 - v - w, v, w);
  bary = glm::max(bary, glm::dvec3(0.0));
  return bary / (bary.x + bary.y + bary.z);
}

VertexWear accumulate_vertex_wear(size_t vertex_count, const std::vector<glm::uvec3>& triangles,
                                  const std::vector<ContactOnTriangle>& contacts) {
  VertexWear out;
  out.contacts.assign(vertex_count, 0.f);
  out.depth.assign(vertex_count, 0.f);
  out.wear.assign(vertex_count, 0.f);
  // Sums in double, one pass in contact order: the same contacts give the same bits.
  std::vector<double> n(vertex_count, 0.0), depth(vertex_count, 0.0), wear(vertex_count, 0.0);
  for (const ContactOnTriangle& c : contacts) {
    if (c.triangle >= triangles.size())
      throw std::invalid_argument("contact on triangle " + std::to_string(c.triangle) + " of a mesh with " +
                                  std::to_string(triangles.size()));
    const glm::uvec3& t = triangles[c.triangle];
    for (int k = 0; k < 3; ++k) {
      if (t[k] >= vertex_count)
        throw std::invalid_argument("triangle " + std::to_string(c.triangle) + " names vertex " +
                                    std::to_string(t[k]) + " of " + std::to_string(vertex_count));
      n[t[k]] += c.bary[k];
      depth[t[k]] += c.bary[k] * double(c.depth);
      wear[t[k]] += c.bary[k] * double(c.wear);
    }
  }
  for (size_t v = 0; v < vertex_count; ++v) {
    out.contacts[v] = float(n[v]);
    out.depth[v] = float(depth[v]);
    out.wear[v] = float(wear[v]);
  }
  return out;
}

std::vector<uint32_t> weld_by_position(const std::vector<glm::vec3>& positions, size_t& count) {
  std::map<std::tuple<float, float, float>, uint32_t> ids;
  std::vector<uint32_t> out(positions.size());
  for (size_t v = 0; v < positions.size(); ++v) {
    const auto [it, fresh] =
        ids.emplace(std::make_tuple(positions[v].x, positions[v].y, positions[v].z), uint32_t(ids.size()));
    out[v] = it->second;
  }
  count = ids.size();
  return out;
}

}  // namespace gltf
TEXGRAPH_END_NAMESPACE  // namespace texgraph
