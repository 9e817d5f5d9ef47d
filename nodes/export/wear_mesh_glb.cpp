#include "export/wear_mesh_glb.h"

#include <cmath>
#include <stdexcept>

#include "export/gltf_builder.h"
#include "export/scene_export.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace gltf {

std::string wear_mesh_glb(const WearMesh& m, const std::string& generator) {
  const size_t n = m.positions.size();
  if (n == 0 || m.triangles.empty()) throw std::invalid_argument("the wear mesh is empty");
  if (m.wear.contacts.size() != n || m.wear.depth.size() != n || m.wear.wear.size() != n ||
      m.colors.size() != n || (!m.normals.empty() && m.normals.size() != n) ||
      (!m.uvs.empty() && m.uvs.size() != n))
    throw std::invalid_argument("per-vertex arrays of the wear mesh differ in size");
  Builder b(generator);
  json attributes;
  attributes["POSITION"] = b.add_floats(&m.positions[0].x, n, 3);
  if (!m.normals.empty()) {
    std::vector<glm::vec3> unit(n);
    bool ok = true;
    for (size_t v = 0; v < n && ok; ++v) {
      const double len =
          std::sqrt(double(m.normals[v].x) * m.normals[v].x + double(m.normals[v].y) * m.normals[v].y +
                    double(m.normals[v].z) * m.normals[v].z);
      ok = len > 1e-20 && std::isfinite(len);
      if (ok) unit[v] = glm::vec3(glm::dvec3(m.normals[v]) / len);
    }
    if (ok) attributes["NORMAL"] = b.add_floats(&unit[0].x, n, 3);
  }
  if (!m.uvs.empty()) {
    std::vector<glm::vec2> uv(n);
    for (size_t v = 0; v < n; ++v) uv[v] = gltf_uv(m.uvs[v]);
    attributes["TEXCOORD_0"] = b.add_floats(&uv[0].x, n, 2);
  }
  attributes["COLOR_0"] = b.add_floats(&m.colors[0].x, n, 3);
  attributes["_CONTACTS"] = b.add_floats(m.wear.contacts.data(), n, 1);
  attributes["_DEPTH"] = b.add_floats(m.wear.depth.data(), n, 1);
  attributes["_WEAR"] = b.add_floats(m.wear.wear.data(), n, 1);
  std::vector<uint32_t> indices;
  for (const auto& t : m.triangles) {
    if (t.x >= n || t.y >= n || t.z >= n)
      throw std::invalid_argument("a triangle names a vertex out of range");
    indices.insert(indices.end(), {t.x, t.y, t.z});
  }
  const int material = b.add(
      "materials",
      {{"name", "wear"},
       {"pbrMetallicRoughness",
        {{"baseColorFactor", {1.0, 1.0, 1.0, 1.0}}, {"roughnessFactor", 0.8}, {"metallicFactor", 0.0}}}});
  const int mesh = b.add("meshes", {{"name", m.name},
                                    {"primitives", json::array({{{"attributes", attributes},
                                                                 {"indices", b.add_indices(indices)},
                                                                 {"material", material}}})}});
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
