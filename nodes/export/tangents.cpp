#include "export/tangents.h"

#include <cmath>
#include <glm/geometric.hpp>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace gltf {

std::vector<glm::vec3> vertex_normals(const std::vector<glm::vec3>& positions,
                                      const std::vector<uint32_t>& indices) {
  std::vector<glm::dvec3> sum(positions.size(), glm::dvec3(0.0));
  for (size_t i = 0; i + 2 < indices.size(); i += 3) {
    const glm::dvec3 a(positions[indices[i]]), b(positions[indices[i + 1]]), c(positions[indices[i + 2]]);
    const glm::dvec3 n = glm::cross(b - a, c - a);  // length = twice the area: area weighting
    for (int k = 0; k < 3; ++k) sum[indices[i + size_t(k)]] += n;
  }
  std::vector<glm::vec3> out(positions.size());
  for (size_t v = 0; v < out.size(); ++v) {
    const double len = glm::length(sum[v]);
    out[v] = len > 0 ? glm::vec3(sum[v] / len) : glm::vec3(0, 0, 1);
  }
  return out;
}

std::vector<glm::vec4> vertex_tangents(const std::vector<glm::vec3>& positions,
                                       const std::vector<glm::vec3>& normals,
                                       const std::vector<glm::vec2>& uv,
                                       const std::vector<uint32_t>& indices) {
  std::vector<glm::dvec3> tan(positions.size(), glm::dvec3(0.0)), bit(positions.size(), glm::dvec3(0.0));
  for (size_t i = 0; i + 2 < indices.size(); i += 3) {
    const uint32_t i0 = indices[i], i1 = indices[i + 1], i2 = indices[i + 2];
    const glm::dvec3 e1 = glm::dvec3(positions[i1]) - glm::dvec3(positions[i0]);
    const glm::dvec3 e2 = glm::dvec3(positions[i2]) - glm::dvec3(positions[i0]);
    const glm::dvec2 d1 = glm::dvec2(uv[i1]) - glm::dvec2(uv[i0]),
                     d2 = glm::dvec2(uv[i2]) - glm::dvec2(uv[i0]);
    const double det = d1.x * d2.y - d2.x * d1.y;
    if (!(std::abs(det) > 1e-20)) continue;
    // dP/du and dP/dv of the triangle, weighted by its UV area's sign-free size through det.
    const glm::dvec3 t = (e1 * d2.y - e2 * d1.y) / det, b = (e2 * d1.x - e1 * d2.x) / det;
    const double w = std::abs(det);
    for (uint32_t v : {i0, i1, i2}) {
      tan[v] += t * w;
      bit[v] += b * w;
    }
  }
  std::vector<glm::vec4> out(positions.size());
  for (size_t v = 0; v < out.size(); ++v) {
    const glm::dvec3 n(normals[v]);
    glm::dvec3 t = tan[v] - n * glm::dot(n, tan[v]);
    double len = glm::length(t);
    if (!(len > 1e-12)) {  // no UV gradient: any perpendicular
      t = std::abs(n.x) < 0.9 ? glm::cross(n, glm::dvec3(1, 0, 0)) : glm::cross(n, glm::dvec3(0, 1, 0));
      len = glm::length(t);
    }
    t /= len;
    const double w = glm::dot(glm::cross(n, t), bit[v]) < 0 ? -1.0 : 1.0;
    out[v] = glm::vec4(glm::vec3(t), float(w));
  }
  return out;
}

}  // namespace gltf
TEXGRAPH_END_NAMESPACE  // namespace texgraph
