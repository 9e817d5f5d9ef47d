#pragma once
// Generated UV layouts kept per process, keyed on the mesh's content (positions, triangles, weld
// groups and options), so a change that rebuilds animation.sample without changing the scratchee's
// rest mesh (frames, substeps, threshold, the scratcher) reuses the layout instead of recomputing it:
// a 50k-triangle part takes seconds to chart and flatten. A few recent layouts are kept, least
// recently used dropped first.
#include <cstdint>
#include <memory>

#include "scene/uv_generate.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

// generate_uvs(), or the layout it gave before for the same content (then `*reused` is set).
// Thread-safe; throws as generate_uvs does (nothing is kept then).
std::shared_ptr<const GeneratedUvs> generate_uvs_cached(const std::vector<glm::vec3>& positions,
                                                        const std::vector<glm::uvec3>& triangles,
                                                        const std::vector<uint32_t>& weld_group = {},
                                                        const UvGenerateOptions& options = {},
                                                        bool* reused = nullptr);

struct UvLayoutCacheStats {
  uint64_t computed = 0;  // layouts generate_uvs_cached computed
  uint64_t reused = 0;    // calls answered from the kept layouts
};
UvLayoutCacheStats uv_layout_cache_stats();

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
