#pragma once
// The exact closest scratcher triangle for each texel of a group, among the group's candidates (every
// triangle that can be within the radius of one of its texels, sorted by distance to the group's
// centre). The answer for texel x is the least (squared distance, triangle index) over the candidates
// within the radius, with the squared distance as closest_on_prepared computes it: the same answer
// TriangleBvh::closest gives, whatever order the candidates are tried in. The order only decides how
// soon the scan may stop:
// - candidates are tried eight at a time (closest_on_pack), the previous texel's closest first, so the
//   bound is tight from the start;
// - a pack is skipped when a lower bound of its candidates' distances to x exceeds the bound: the
//   centre's distance less |x - centre| (the packs are in that order, so the scan stops there), or the
//   least distance measured at an earlier texel of the group less how far the texels have moved since
//   (neighbouring texels are a texel apart, much closer than the centre is).
#include <cstddef>
#include <cstdint>
#include <glm/vec3.hpp>
#include <utility>
#include <vector>

#include "proximity/closest_point_pack.h"
#include "proximity/triangle_bvh.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace proximity {

class CandidateScan {
 public:
  using Candidates = std::vector<std::pair<float, uint32_t>>;  // (distance to the centre, triangle)

  // A new group: `candidates` sorted, `prepared` indexed by triangle (both outlive the scan until the
  // next reset), `seed` the triangle tried first for the first texel (any value: a hint only).
  void reset(const Candidates& candidates, const PreparedTriangle* prepared, uint32_t seed);

  // The closest candidate within `radius` of x (e = |x - centre|), into `best`; false if none.
  bool closest(const glm::vec3& x, float e, float radius, ClosestHit& best);

 private:
  const Candidates* candidates_ = nullptr;
  const PreparedTriangle* prepared_ = nullptr;
  std::vector<TrianglePack> packs_;  // candidate k in lane k % 4 of pack k / 4
  // Per pack, a lower bound of its distances at the texel where it was measured, plus travel_ then:
  // less travel_ now, a bound at the current texel.
  std::vector<double> lower_;
  double travel_ = 0.0;  // summed (padded) distances between consecutive texels of the group
  glm::vec3 previous_{0.f};
  bool has_previous_ = false;
  size_t seed_ = 0;  // candidate tried first
};

}  // namespace proximity
TEXGRAPH_END_NAMESPACE  // namespace texgraph
