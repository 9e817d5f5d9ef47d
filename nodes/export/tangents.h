#pragma once
// Per-vertex tangent frames for normal mapping, as glTF's TANGENT attribute: xyz along increasing U,
// orthogonal to the normal, and w = +-1 such that cross(normal, tangent) * w points along increasing V
// with V up the image (texgraph's UV convention; Blender's too, whose glTF exporter writes its tangents
// this way), which is what a glTF normal map's +Y (green, "up") is measured against.
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <vector>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace gltf {

// Area-weighted vertex normals (unit; +Z for a vertex on degenerate triangles only).
std::vector<glm::vec3> vertex_normals(const std::vector<glm::vec3>& positions,
                                      const std::vector<uint32_t>& indices);

// Tangents from each triangle's UV gradient (Lengyel's method), summed per vertex, Gram-Schmidt
// orthogonalized against the vertex normal. `uv` is V up. A vertex whose triangles have no UV area
// gets an arbitrary unit tangent perpendicular to its normal.
std::vector<glm::vec4> vertex_tangents(const std::vector<glm::vec3>& positions,
                                       const std::vector<glm::vec3>& normals,
                                       const std::vector<glm::vec2>& uv,
                                       const std::vector<uint32_t>& indices);

}  // namespace gltf
TEXGRAPH_END_NAMESPACE  // namespace texgraph
