#pragma once
// Flattening one chart of a generated UV layout: a least-squares conformal map (Lévy et al. 2002,
// "Least Squares Conformal Maps for Automatic Texture Atlas Generation") computed by CGAL's
// Surface_mesh_parameterization. This is the only file that includes CGAL: its headers take long to
// compile and its kernel flags stay out of the rest of the build.
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

// Maps a connected, consistently oriented, edge-manifold triangle patch with at least one border to
// the plane. `triangles` index `positions`. On success `uv` has one entry per position (scale and
// rotation arbitrary, orientation preserved) and the result is true; false when the patch is not a
// valid surface for CGAL (non-manifold, closed) or the solver fails. The caller checks injectivity.
bool flatten_lscm(const std::vector<glm::dvec3>& positions, const std::vector<glm::uvec3>& triangles,
                  std::vector<glm::dvec2>& uv);

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
