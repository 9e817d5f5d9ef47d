#include "proximity/candidate_scan.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

TEXGRAPH_BEGIN_NAMESPACE
namespace proximity {

void CandidateScan::reset(const Candidates& candidates, const PreparedTriangle* prepared, uint32_t seed) {
  candidates_ = &candidates;
  prepared_ = prepared;
  const size_t n = candidates.size();
  packs_.assign((n + kPackWidth - 1) / kPackWidth, empty_pack());
  seed_ = n;
  for (size_t k = 0; k < n; ++k) {
    set_lane(packs_[k / kPackWidth], k % kPackWidth, prepared[candidates[k].second]);
    if (candidates[k].second == seed && seed_ == n) seed_ = k;
  }
  lower_.assign(packs_.size(), -std::numeric_limits<double>::infinity());
  travel_ = 0.0;
  has_previous_ = false;
}

namespace {

// The least lane of v (NaN lanes as +inf).
[[gnu::always_inline]] inline float least_lane(const PackFloat& v) {
  PackFloat m = v == v ? v : PackFloat{} + std::numeric_limits<float>::infinity();
  for (size_t l = 1; l < kPackWidth; ++l) m[0] = m[l] < m[0] ? m[l] : m[0];
  return m[0];
}

}  // namespace

// Built for AVX2 as well where the processor has it (one register per eight lanes, and a select is one
// instruction); AVX2 brings no fused multiply-add, so the lanes round as in the baseline build.
TEXGRAPH_PACK_CLONES bool CandidateScan::closest(const glm::vec3& x, float e, float radius,
                                                 ClosestHit& best) {
  const Candidates& candidates = *candidates_;
  best = ClosestHit{};
  const float mag = std::max({std::abs(x.x), std::abs(x.y), std::abs(x.z)});
  if (has_previous_)  // padded for the rounding of the length and of x's coordinates
    travel_ += double(glm::length(x - previous_)) * (1.0 + 1e-5) + 1e-6 * double(mag);
  previous_ = x, has_previous_ = true;
  // Beyond the radius nothing is wanted: the scan stops there too (ties within rounding kept).
  const float limit = radius * (1.f + 1e-5f) + 1e-30f;
  const float limit2 = limit * limit;
  float bound = limit + 1e-5f * (radius + e);
  const size_t n = candidates.size();
  size_t best_k = seed_;
  auto consider = [&](size_t j) __attribute__((always_inline)) {
    const TrianglePack& pack = packs_[j];
    PackPoint r = closest_on_pack(x, pack);
    const size_t k0 = j * kPackWidth;
    for (uint32_t s = pack.slivers; s != 0; s &= s - 1) {
      const size_t l = size_t(__builtin_ctz(s));
      const TrianglePoint cp = closest_on_prepared(x, prepared_[candidates[k0 + l].second]);
      const glm::vec3 d = cp.point - x;
      r.x[l] = cp.point.x, r.y[l] = cp.point.y, r.z[l] = cp.point.z;
      r.b1[l] = cp.b1, r.b2[l] = cp.b2, r.distance2[l] = glm::dot(d, d);
    }
    const float least2 = least_lane(r.distance2);  // empty lanes (NaN) left out
    // The true distances are at least the computed ones less their rounding (relative to the
    // coordinates' magnitude).
    const double least = std::sqrt(double(least2));
    lower_[j] = least * (1.0 - 1e-5) - 1e-6 * (double(mag) + least) + travel_;
    if (!(least2 <= limit2) || least2 > best.distance2) return;
    // The lanes at the least distance: the lowest triangle among them, against the best so far.
    for (size_t l = 0; l < kPackWidth; ++l) {
      if (!(r.distance2[l] == least2)) continue;
      const uint32_t tri = candidates[k0 + l].second;
      if (least2 < best.distance2 || tri < best.triangle) {
        best = {tri, r.b1[l], r.b2[l], glm::vec3(r.x[l], r.y[l], r.z[l]), least2};
        best_k = k0 + l;
      }
    }
    // rounding in the centre distance and e
    bound = std::sqrt(best.distance2) * (1.f + 1e-5f) + 1e-5f * (candidates[best_k].first + e) + 1e-30f;
  };
  auto out_of_reach = [&](size_t j) { return lower_[j] - travel_ > double(bound); };
  const size_t seed_pack = seed_ < n ? seed_ / kPackWidth : SIZE_MAX;
  if (seed_pack != SIZE_MAX && !out_of_reach(seed_pack)) consider(seed_pack);
  for (size_t j = 0; j * kPackWidth < n; ++j) {
    if (candidates[j * kPackWidth].first - e > bound) break;
    if (j != seed_pack && !out_of_reach(j)) consider(j);
  }
  seed_ = best_k;
  return best.found();
}

}  // namespace proximity
TEXGRAPH_END_NAMESPACE  // namespace texgraph
