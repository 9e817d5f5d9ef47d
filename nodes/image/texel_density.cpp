#include "image/texel_density.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <stdexcept>

#include "image/island_map.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

std::vector<double> island_world_per_uv(const std::vector<glm::vec3>& positions,
                                        const std::vector<glm::uvec3>& mesh_triangles,
                                        const UvLayout& layout) {
  if (mesh_triangles.size() != layout.triangles.size())
    throw std::invalid_argument("the layout has " + std::to_string(layout.triangles.size()) +
                                " triangles, the mesh " + std::to_string(mesh_triangles.size()));
  if (!layout.island.empty() && layout.island.size() != layout.triangles.size())
    throw std::invalid_argument("the layout's island ids do not match its triangles");
  std::vector<double> world, uv;
  for (size_t t = 0; t < layout.triangles.size(); ++t) {
    const glm::uvec3 m = mesh_triangles[t], u = layout.triangles[t];
    for (int k = 0; k < 3; ++k)
      if (m[k] >= positions.size() || u[k] >= layout.uv.size())
        throw std::invalid_argument("a triangle index is out of range");
    const size_t id = layout.island.empty() ? t : size_t(layout.island[t]);
    if (id >= world.size()) world.resize(id + 1, 0.0), uv.resize(id + 1, 0.0);
    const glm::dvec3 a(positions[m.x]), b(positions[m.y]), c(positions[m.z]);
    world[id] += 0.5 * glm::length(glm::cross(b - a, c - a));
    const glm::dvec2 p(layout.uv[u.x]), q(layout.uv[u.y]), r(layout.uv[u.z]);
    uv[id] += 0.5 * std::abs((q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x));
  }
  std::vector<double> out(world.size(), 0.0);
  for (size_t i = 0; i < out.size(); ++i)
    if (uv[i] > 0) out[i] = std::sqrt(world[i] / uv[i]);
  return out;
}

ImageBuffer world_per_uv_map(const std::vector<glm::vec3>& positions,
                             const std::vector<glm::uvec3>& mesh_triangles, const UvLayout& layout, int width,
                             int height, int udim, int threads) {
  const std::vector<double> scale = island_world_per_uv(positions, mesh_triangles, layout);
  const IslandMap map = rasterize_islands(layout, width, height, udim, threads);
  ImageBuffer out(width, height, 1);
  for (size_t i = 0; i < map.id.size(); ++i) {
    const int32_t id = map.id[i];
    out.pixels[i] = id >= 0 && size_t(id) < scale.size() ? float(scale[size_t(id)]) : 0.f;
  }
  return out;
}

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
