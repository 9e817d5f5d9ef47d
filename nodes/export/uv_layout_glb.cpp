#include "export/uv_layout_glb.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <stdexcept>

#include "export/gltf_builder.h"
#include "export/pbr_material.h"
#include "export/scene_export.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace gltf {

std::string uv_layout_glb(const UvLayoutMesh& m, const std::string& generator) {
  const size_t n = m.positions.size();
  if (n == 0 || m.triangles.empty()) throw std::invalid_argument("the scratchee mesh is empty");
  if (m.uvs.size() != n || (!m.normals.empty() && m.normals.size() != n))
    throw std::invalid_argument("the UV layout has " + std::to_string(m.uvs.size()) + " UVs for " +
                                std::to_string(n) + " vertices");
  Builder b(generator);
  json attributes;
  attributes["POSITION"] = b.add_floats(&m.positions[0].x, n, 3);
  if (!m.normals.empty()) {
    std::vector<glm::vec3> unit(n);
    bool ok = true;
    for (size_t v = 0; v < n && ok; ++v) {
      const double len = glm::length(glm::dvec3(m.normals[v]));
      ok = len > 1e-20 && std::isfinite(len);
      if (ok) unit[v] = glm::vec3(glm::dvec3(m.normals[v]) / len);
    }
    if (ok) attributes["NORMAL"] = b.add_floats(&unit[0].x, n, 3);
  }
  std::vector<glm::vec2> uv(n);
  for (size_t v = 0; v < n; ++v) uv[v] = gltf_uv(m.uvs[v]);
  attributes["TEXCOORD_0"] = b.add_floats(&uv[0].x, n, 2);
  std::vector<uint32_t> indices;
  indices.reserve(3 * m.triangles.size());
  for (const auto& t : m.triangles) {
    if (t.x >= n || t.y >= n || t.z >= n)
      throw std::invalid_argument("a triangle names a vertex out of range");
    indices.insert(indices.end(), {t.x, t.y, t.z});
  }
  int material;
  if (m.base_color) {
    MaterialMaps maps;
    maps.base_color = m.base_color;
    maps.roughness_value = 0.6f;
    material = add_pbr_material(b, maps, m.name + "_uv_layout");
  } else {
    material = add_plain_material(b, m.name + "_uv_layout", 0.8f, 0.6f, 0.0f);
  }
  json primitive = {{"attributes", attributes}, {"indices", b.add_indices(indices)}, {"material", material}};
  if (!m.uv_name.empty()) primitive["extras"] = {{"texcoord_0", m.uv_name}};
  const int mesh = b.add("meshes", {{"name", m.name}, {"primitives", json::array({primitive})}});
  json node = {{"name", m.name}, {"mesh", mesh}};
  if (m.matrix != glm::dmat4(1.0)) {
    json mat = json::array();
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) mat.push_back(m.matrix[c][r]);
    node["matrix"] = mat;
  }
  b.add("nodes", std::move(node));
  b.doc()["scenes"] = json::array({{{"nodes", {0}}}});
  b.doc()["scene"] = 0;
  return b.glb();
}

}  // namespace gltf
TEXGRAPH_END_NAMESPACE  // namespace texgraph
