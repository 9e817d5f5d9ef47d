#pragma once
// Procedural meshes for the built-in scenes, welded (one vertex per surface point, no seams unless a
// UV layout needs them), triangles wound counter-clockwise seen from outside.
#include <glm/vec3.hpp>

#include "scene/scene_model.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

// Square grid in the XZ plane at y = 0, centred at the origin, normal +Y, `segments` quads a side.
// UV set "map1": u = 0.5 + x / size, v = 0.5 - z / size (seen from above with -Z up, U right, V up).
SceneMesh make_plate(const std::string& name, double size, int segments);

// Box surface [lo, hi] with nx * ny * nz grid cells: only the surface lattice points are vertices,
// (nx+1)(ny+1)(nz+1) - (nx-1)(ny-1)(nz-1) of them. No UVs.
SceneMesh make_box_grid(const std::string& name, glm::dvec3 lo, glm::dvec3 hi, int nx, int ny, int nz);

// Area-weighted vertex normals from the triangles.
void compute_normals(SceneMesh& mesh);

// Open cylinder around +Y, radius r, from y0 to y1, `around` x `along` quads, normals outward.
// UV set "map1" fills the unit square: u = angle / 2 pi (angle from +X toward -Z, counter-clockwise
// seen from above), v = (y - y0) / (y1 - y0). The u = 0/1 seam has duplicated vertices.
SceneMesh make_cylinder(const std::string& name, double r, double y0, double y1, int around, int along);

// Box [lo, hi] with `along` segments in y, each face its own UV island: a 3 x 2 grid of islands
// in the unit square (faces -X, +X, -Y / +Y, -Z, +Z), each island inset by a small margin.
SceneMesh make_uv_box(const std::string& name, glm::dvec3 lo, glm::dvec3 hi, int along);

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
