#pragma once
// Contact weights summed exactly, per texel: what a histogram accumulates and what a contact stream
// that sums its own contacts per UV (proximity.texels) hands it instead of the contacts. Both sides
// round each contribution the same way (to_fixed), so the sums, and the bytes the histogram makes of
// them, are the same whichever side summed.
//
// Each contribution is rounded once to a fixed-point number (a multiple of 2^-48) and the sums are
// 128-bit integers: integer sums do not depend on the order of additions, so they are the same for any
// thread count, chunking or split of the contacts into parts summed apart and merged.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>

#include "texgraph/choice.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_PUBLIC_NAMESPACE

// What one contact weighs: 1, its depth (Contacts::depth) or its wear (Contacts::wear).
enum class HistWeight { Count, Depth, Wear };
inline constexpr Choice<HistWeight> kHistWeights[] = {
    {"count", HistWeight::Count}, {"depth", HistWeight::Depth}, {"wear", HistWeight::Wear}};

__extension__ typedef __int128 FixedSum;  // a sum of contributions in units of 2^-48

// A contribution rounded to the nearest multiple of 2^-48 (ties to even): a function of the value
// alone, so sums of these are exact and the same in any order. Weights of 2^14 and more take the
// wider path, rounded to multiples of 2^-16 (relative error still below 2^-30).
// (Scaling by a power of two is exact: a multiply, not ldexp, which is a libm call.)
inline FixedSum to_fixed(double w) {
  constexpr double kFixedScale = 0x1p48;
  const double scaled = w * kFixedScale;
  if (std::abs(scaled) < 0x1p62) return FixedSum(std::llrint(scaled));
  const double coarse = std::clamp(w * (kFixedScale * 0x1p-32), -0x1p62, 0x1p62);
  return FixedSum(std::llrint(coarse)) * (FixedSum(1) << 32);
}

// What one contact adds to the texel that contains it, as the histogram rounds it: its weight and,
// when it has a direction, the weight times (cos 2t, sin 2t). `any` is false for a weight that is
// zero or not finite (the contact adds nothing).
struct FixedContribution {
  bool any = false, has_direction = false;
  FixedSum weight = 0, cos2 = 0, sin2 = 0;
};
// (cos 2t, sin 2t) of a UV direction; false for a zero or non-finite one.
inline bool axial_direction(double dx, double dy, double& c2, double& s2) {
  const double len2 = dx * dx + dy * dy;
  if (!(len2 > 0.0 && std::isfinite(len2))) return false;
  c2 = (dx * dx - dy * dy) / len2;
  s2 = 2.0 * dx * dy / len2;
  return true;
}
inline FixedContribution fixed_contribution(double w, float dx, float dy, bool use_direction) {
  FixedContribution f;
  if (!std::isfinite(w) || w == 0.0) return f;
  f.any = true;
  f.weight = to_fixed(w);
  double c2 = 0.0, s2 = 0.0;
  if (use_direction && axial_direction(dx, dy, c2, s2)) {
    f.has_direction = true;
    f.cos2 = to_fixed(w * c2);
    f.sin2 = to_fixed(w * s2);
  }
  return f;
}

// The sums of contacts that share one UV (all of a texel's contacts in texel mode, over many sampled
// times), as a histogram with nearest splatting adds them: contributions already rounded (above).
struct UvSums {
  float u = 0, v = 0;
  uint64_t contacts = 0;  // how many contacts (each in the extremes)
  FixedSum weight = 0, cos2 = 0, sin2 = 0;
  float min_distance = 0, max_depth = 0;
};

// A contact stream that can sum its own contacts per UV without listing them (proximity.texels): a
// histogram with nearest splatting asks for the sums instead of the contacts, and gets the same bytes.
class UvSumSource {
 public:
  virtual ~UvSumSource() = default;
  using Sink = std::function<void(std::span<const UvSums>)>;
  // Sums of sampled times [t_begin, t_end) for `weight` (and the direction sums when `direction`), to
  // `sink` in batches, from this thread. progress may throw to cancel.
  virtual void uv_sums(size_t t_begin, size_t t_end, HistWeight weight, bool direction, const Sink& sink,
                       const std::function<void(double)>& progress) const = 0;
};

TEXGRAPH_END_PUBLIC_NAMESPACE  // namespace texgraph
