#include "proximity/uv_islands.h"

#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cstring>
#include <numeric>
#include <stdexcept>

#include "texgraph/huge_page_allocator.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace proximity {
// Scratch arrays on huge pages: a 1M-triangle scratchee needs 100 MB of them, faulted in once per run.
namespace {

struct UnionFind {
  HugePageVector<uint32_t> parent;
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  uint32_t find(uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(uint32_t a, uint32_t b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);  // the root is the lowest triangle
  }
};

// Vertices are welded on (position, uv) bits, so an edge is a pair of weld ids.
HugePageVector<uint32_t> weld_ids(const std::vector<glm::vec3>& pos, const std::vector<glm::vec2>& uv) {
  struct Key {
    uint32_t w[5];
    uint32_t vertex;
  };
  HugePageVector<Key> keys(pos.size());
  for (size_t i = 0; i < pos.size(); ++i) {
    float f[5] = {pos[i].x, pos[i].y, pos[i].z, uv[i].x, uv[i].y};
    for (float& x : f)
      if (x == 0.f) x = 0.f;  // -0 and +0 weld
    std::memcpy(keys[i].w, f, sizeof f);
    keys[i].vertex = uint32_t(i);
  }
  auto less = [](const Key& a, const Key& b) {
    return std::lexicographical_compare(a.w, a.w + 5, b.w, b.w + 5);
  };
  // A total order (the vertex breaks ties), so the parallel sort's result is the same for any thread count.
  tbb::parallel_sort(keys.begin(), keys.end(), [&](const Key& a, const Key& b) {
    return less(a, b) || (!less(b, a) && a.vertex < b.vertex);
  });
  HugePageVector<uint32_t> id(pos.size());
  uint32_t next = 0;
  for (size_t i = 0; i < keys.size(); ++i) {
    if (i > 0 && less(keys[i - 1], keys[i])) ++next;
    id[keys[i].vertex] = next;
  }
  return id;
}

}  // namespace

std::vector<uint32_t> uv_islands(const TriMesh& mesh, int uv_set) {
  if (uv_set < 0 || size_t(uv_set) >= mesh.uv_sets.size())
    throw std::invalid_argument("uv set " + std::to_string(uv_set) + " does not exist");
  const auto& uv = mesh.uv_sets[size_t(uv_set)];
  if (uv.size() != mesh.positions.size())
    throw std::invalid_argument("uv set size differs from vertex count");
  const HugePageVector<uint32_t> weld = weld_ids(mesh.positions, uv);

  // Triangles around each welded vertex (counting sort: linear, no comparison sort of 3 edges per
  // triangle, which was two fifths of the fixed cost on a 1M-triangle scratchee). Two triangles share
  // an edge when one holds both of the other's edge ends.
  const size_t nt = mesh.triangles.size();
  const size_t nw = weld.empty() ? 0 : size_t(*std::max_element(weld.begin(), weld.end())) + 1;
  HugePageVector<glm::uvec3> corners(nt);
  HugePageVector<uint32_t> first(nw + 1, 0), around(3 * nt);
  for (size_t t = 0; t < nt; ++t) {
    const glm::uvec3 tri = mesh.triangles[t];
    corners[t] = {weld[tri.x], weld[tri.y], weld[tri.z]};
    ++first[corners[t].x + 1], ++first[corners[t].y + 1], ++first[corners[t].z + 1];
  }
  std::partial_sum(first.begin(), first.end(), first.begin());
  {
    HugePageVector<uint32_t> fill(first.begin(), first.end() - 1);
    for (size_t t = 0; t < nt; ++t)
      for (int k = 0; k < 3; ++k) around[fill[corners[t][k]]++] = uint32_t(t);
  }
  UnionFind uf(nt);
  for (size_t t = 0; t < nt; ++t) {
    const glm::uvec3 w = corners[t];
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = w[k], b = w[(k + 1) % 3];
      if (a == b) continue;  // collapsed edge: connects nothing
      for (uint32_t i = first[a]; i < first[a + 1]; ++i) {
        const uint32_t u = around[i];
        if (u <= t) continue;  // each pair once, from its lower triangle
        const glm::uvec3 wu = corners[u];
        if (wu.x == b || wu.y == b || wu.z == b) uf.unite(uint32_t(t), u);
      }
    }
  }

  std::vector<uint32_t> island(nt);
  HugePageVector<uint32_t> root_id(nt, UINT32_MAX);
  uint32_t next = 0;
  for (size_t t = 0; t < nt; ++t) {
    const uint32_t r = uf.find(uint32_t(t));
    if (root_id[r] == UINT32_MAX) root_id[r] = next++;
    island[t] = root_id[r];
  }
  return island;
}

std::shared_ptr<UvLayout> make_uv_layout(const TriMesh& mesh, int uv_set) {
  auto layout = std::make_shared<UvLayout>();
  layout->island = uv_islands(mesh, uv_set);
  layout->uv = mesh.uv_sets[size_t(uv_set)];
  layout->triangles = mesh.triangles;
  return layout;
}

}  // namespace proximity
TEXGRAPH_END_NAMESPACE  // namespace texgraph
