#pragma once
// World length per UV length of a UV layout, per texel: the scale that turns a stroke's size in scene
// units into its size on the texture.
//
// Per chart (UV island), sqrt(world area / UV area) summed over the island's triangles: one number per
// island, so a stroke keeps one size within an island whatever the small stretch of single triangles,
// and islands packed at different texel densities get strokes of the same world size. Texels outside
// every island are 0. The texels are those rasterize_islands claims (conservative), so a texel on an
// island's border carries that island's scale.
#include <glm/vec3.hpp>
#include <vector>

#include "texgraph/domain/uv_layout.h"
#include "texgraph/image.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

// sqrt(world area / UV area) of each island of `layout` (indexed by island id; 0 for an id without
// triangles of positive UV area). `positions` are world-space points indexed by `mesh_triangles`,
// which has one triangle per layout triangle, in the same order. Throws std::invalid_argument on
// mismatched sizes or out-of-range indices.
std::vector<double> island_world_per_uv(const std::vector<glm::vec3>& positions,
                                        const std::vector<glm::uvec3>& mesh_triangles,
                                        const UvLayout& layout);

// The per-island scale rasterized into a W x H texel grid of UDIM tile `udim`: 1 channel, 0 outside.
ImageBuffer world_per_uv_map(const std::vector<glm::vec3>& positions,
                             const std::vector<glm::uvec3>& mesh_triangles, const UvLayout& layout, int width,
                             int height, int udim = 1001, int threads = 0);

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
