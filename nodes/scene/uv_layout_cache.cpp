#include "scene/uv_layout_cache.h"

#include <list>
#include <mutex>
#include <utility>

#include "texgraph/hash.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace scene {

namespace {

constexpr size_t kKept = 8;

struct Kept {
  std::mutex mutex;
  std::list<std::pair<Hash128, std::shared_ptr<const GeneratedUvs>>> recent;  // front: most recent
  UvLayoutCacheStats stats;
};

Kept& kept() {
  static Kept k;
  return k;
}

Hash128 content_key(const std::vector<glm::vec3>& positions, const std::vector<glm::uvec3>& triangles,
                    const std::vector<uint32_t>& weld_group, const UvGenerateOptions& o) {
  Hasher h;
  h.str("generate_uvs 1");
  h.u64(positions.size()).bytes(positions.data(), positions.size() * sizeof(glm::vec3));
  h.u64(triangles.size()).bytes(triangles.data(), triangles.size() * sizeof(glm::uvec3));
  h.u64(weld_group.size()).bytes(weld_group.data(), weld_group.size() * sizeof(uint32_t));
  h.bytes(&o.sharp_angle, sizeof o.sharp_angle).bytes(&o.chart_angle, sizeof o.chart_angle);
  h.bytes(&o.padding, sizeof o.padding).u64(o.max_chart_triangles);
  return h.finish();
}

}  // namespace

std::shared_ptr<const GeneratedUvs> generate_uvs_cached(const std::vector<glm::vec3>& positions,
                                                        const std::vector<glm::uvec3>& triangles,
                                                        const std::vector<uint32_t>& weld_group,
                                                        const UvGenerateOptions& options, bool* reused) {
  const Hash128 key = content_key(positions, triangles, weld_group, options);
  Kept& k = kept();
  if (reused) *reused = false;
  {
    std::lock_guard<std::mutex> lock(k.mutex);
    for (auto it = k.recent.begin(); it != k.recent.end(); ++it)
      if (it->first == key) {
        k.recent.splice(k.recent.begin(), k.recent, it);
        ++k.stats.reused;
        if (reused) *reused = true;
        return k.recent.front().second;
      }
  }
  // Computed outside the lock: two threads asking for one new layout may both compute it (the same
  // bytes), which is cheaper than serialising every layout behind one mutex.
  auto g = std::make_shared<const GeneratedUvs>(generate_uvs(positions, triangles, weld_group, options));
  std::lock_guard<std::mutex> lock(k.mutex);
  ++k.stats.computed;
  k.recent.emplace_front(key, g);
  if (k.recent.size() > kKept) k.recent.pop_back();
  return g;
}

UvLayoutCacheStats uv_layout_cache_stats() {
  std::lock_guard<std::mutex> lock(kept().mutex);
  return kept().stats;
}

}  // namespace scene
TEXGRAPH_END_NAMESPACE  // namespace texgraph
