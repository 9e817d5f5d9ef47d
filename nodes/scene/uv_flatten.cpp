#include "scene/uv_flatten.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

#include <cmath>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

namespace {
using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using VertexIndex = Mesh::Vertex_index;
namespace SMP = CGAL::Surface_mesh_parameterization;
}  // namespace

bool flatten_lscm(const std::vector<glm::dvec3>& positions, const std::vector<glm::uvec3>& triangles,
                  std::vector<glm::dvec2>& uv) {
  Mesh mesh;
  mesh.reserve(Mesh::size_type(positions.size()), Mesh::size_type(3 * triangles.size()),
               Mesh::size_type(triangles.size()));
  std::vector<VertexIndex> vertex(positions.size());
  for (size_t i = 0; i < positions.size(); ++i)
    vertex[i] = mesh.add_vertex(Kernel::Point_3(positions[i].x, positions[i].y, positions[i].z));
  for (const glm::uvec3& t : triangles)
    if (mesh.add_face(vertex[t.x], vertex[t.y], vertex[t.z]) == Mesh::null_face()) return false;

  Mesh::Halfedge_index border = Mesh::null_halfedge();
  for (Mesh::Halfedge_index h : mesh.halfedges())
    if (mesh.is_border(h)) {
      border = h;
      break;
    }
  if (border == Mesh::null_halfedge()) return false;  // closed: LSCM needs a free border

  auto map = mesh.add_property_map<VertexIndex, Kernel::Point_2>("v:uv").first;
  SMP::LSCM_parameterizer_3<Mesh> lscm;
  if (SMP::parameterize(mesh, lscm, border, map) != SMP::OK) return false;
  uv.resize(positions.size());
  for (size_t i = 0; i < positions.size(); ++i) {
    const Kernel::Point_2& p = map[vertex[i]];
    uv[i] = {p.x(), p.y()};
    if (!std::isfinite(uv[i].x) || !std::isfinite(uv[i].y)) return false;
  }
  return true;
}

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
