#pragma once
// Procedural meshes for the built-in scenes, welded (one vertex per surface point, no seams unless a
// UV layout needs them), triangles wound counter-clockwise seen from outside.
#include <glm/vec3.hpp>

#include "scene/scene_model.h"

namespace texgraph::scene {

// Square grid in the XZ plane at y = 0, centred at the origin, normal +Y, `segments` quads a side.
// UV set "map1": u = 0.5 + x / size, v = 0.5 - z / size (seen from above with -Z up, U right, V up).
SceneMesh make_plate(const std::string& name, double size, int segments);

// Box surface [lo, hi] with nx * ny * nz grid cells: only the surface lattice points are vertices,
// (nx+1)(ny+1)(nz+1) - (nx-1)(ny-1)(nz-1) of them. No UVs.
SceneMesh make_box_grid(const std::string& name, glm::dvec3 lo, glm::dvec3 hi, int nx, int ny, int nz);

// Area-weighted vertex normals from the triangles.
void compute_normals(SceneMesh& mesh);

}  // namespace texgraph::scene
