#pragma once
// UV islands: connected pieces of the scratchee's surface in UV space. Two triangles are in the same
// island when they share an edge whose two corners have the same position and the same UV (exact
// bits), so vertices split only for normals still connect, while UV seams and stacked shells
// (same UVs, different places) separate. Ids are numbered by each island's lowest triangle.
#include <cstdint>
#include <memory>
#include <vector>

#include "texgraph/domain/samples.h"
#include "texgraph/domain/uv_layout.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace proximity {

// Island id per triangle. Triangles with out-of-range indices must have been rejected before.
std::vector<uint32_t> uv_islands(const TriMesh& mesh, int uv_set);

// The scratchee's layout on `uv_set`: per-vertex UVs, the mesh triangles (same indices, so a
// contact's triangle indexes layout.triangles too) and island ids.
std::shared_ptr<UvLayout> make_uv_layout(const TriMesh& mesh, int uv_set);

}  // namespace proximity
TEXGRAPH_END_NAMESPACE  // namespace texgraph
