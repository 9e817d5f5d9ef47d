#pragma once
// A visiting order for closest-point queries: by cell of a grid of cubic cells over the points'
// bounding box, about 16 points per cell, cells in raster order. Consecutive queries are then
// neighbours, so they descend the same BVH nodes and read the same triangles while those are in
// cache. Scratcher points come in the order a sampler made them (random, for random surface samples),
// and on a scratchee larger than the cache every query in that order pays misses.
// The order never changes a query's answer; callers that need results in point order scatter them.
#include <cstdint>
#include <glm/vec3.hpp>
#include <span>
#include <vector>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace proximity {

class SpatialOrder {
 public:
  // A permutation of [0, points.size()): points of one cell in index order (a stable counting sort:
  // deterministic, linear), non-finite points first. Below kMinPoints, the identity.
  // The span stays valid until the next call.
  std::span<const uint32_t> operator()(std::span<const glm::vec3> points);
  // Whether the last call returned the identity.
  bool identity() const { return identity_; }

  static constexpr size_t kMinPoints = 256;

 private:
  std::vector<uint32_t> key_, start_, order_;
  bool identity_ = true;
};

}  // namespace proximity
TEXGRAPH_END_NAMESPACE  // namespace texgraph
