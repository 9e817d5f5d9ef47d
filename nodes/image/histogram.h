#pragma once
// Contacts binned into texel grids, one grid per UDIM tile (thesis figure 3.6, generalized).
//
// Texel convention (common brief): texel (x, y), row 0 at the top, covers u in [x/W, (x+1)/W) and
// v in [1-(y+1)/H, 1-y/H) of its tile; a contact at (u, v) belongs to tile 1001 + floor(u) + 10 floor(v).
// Contacts with u outside [0, 10), v outside [0, 100) or NaN coordinates are dropped (and counted).
//
// Exact accumulation (texgraph/domain/contact_sums.h): fixed-point contributions in 128-bit integer sums,
// converted to float at the end, so the result is the same for any thread count, any chunking of the
// contacts and any split of them into parts accumulated apart and merged (what a frame range split
// across processes or machines stands on). Counts are exact; a sum of fractional weights is the exact
// sum of the rounded contributions, rounded to float once.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <span>
#include <vector>

#include "texgraph/choice.h"
#include "texgraph/domain/contact_sums.h"
#include "texgraph/domain/contacts.h"
#include "texgraph/image.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

enum class Splat {
  Nearest,   // the thesis: the whole weight into the texel containing the contact
  Bilinear,  // split over the 4 texels around the contact by bilinear weights (texel centres)
  Segment,   // spread along the stroke from Contacts::previous[i] to the contact, by length inside each texel
};
inline constexpr Choice<Splat> kSplats[] = {
    {"nearest", Splat::Nearest}, {"bilinear", Splat::Bilinear}, {"segment", Splat::Segment}};

struct HistogramParams {
  int width = 1024, height = 1024;
  HistWeight weight = HistWeight::Count;
  Splat splat = Splat::Nearest;
  bool direction = true;  // also build the direction map
  bool extremes = false;  // also keep each texel's least distance and greatest depth
};

struct HistogramResult {
  // Sorted by udim, always containing 1001. image: 1 channel (sum of weights).
  std::vector<ImageTile> image;
  // Same tiles, 2 channels: sum of w * (cos 2t, sin 2t) where t is the angle of Contacts::direction from +U
  // towards +V (UV space, V up). The axial mean direction of a texel is 0.5 * atan2(ch1, ch0); its length
  // divided by the weight sum is the coherence (1 = all contacts slid the same way). Contacts without a
  // direction ((0,0)) add nothing. Empty if params.direction is false.
  std::vector<ImageTile> direction;
  // Same tiles, 2 channels, over the contacts in the texel that contains them (whatever the splat): the
  // least Contacts::distance (+infinity where there is none) and the greatest Contacts::depth (0 where
  // there is none). Empty if params.extremes is false.
  std::vector<ImageTile> extremes;
  size_t dropped = 0;  // contacts outside the UDIM range
};

// A histogram being accumulated: contacts go in chunk by chunk (memory is the tiles', whatever the
// number of contacts), accumulations of different contacts merge exactly.
class HistogramAccumulator {
 public:
  // Throws std::invalid_argument if the resolution is not positive. `memory_budget`: bytes the tiles
  // may take; a tile that would exceed it is refused before allocation (NodeError("resolution") naming
  // the estimate, see check_memory_budget).
  explicit HistogramAccumulator(const HistogramParams& params, uint64_t memory_budget = UINT64_MAX);
  // Adds contacts [first, size): the entries before `first` only start strokes for Splat::Segment
  // (Contacts::previous may point at them), they add nothing themselves. Throws std::invalid_argument if
  // a weight array is missing.
  void add(const Contacts& contacts, size_t first = 0, int threads = 0);
  // Adds pre-summed contacts, nearest splatting only: the same sums as adding the contacts themselves
  // with Splat::Nearest or Splat::Segment when they start no strokes (std::logic_error for Bilinear).
  void add(std::span<const UvSums> sums);
  // Adds the sums of another accumulation with the same params (std::invalid_argument otherwise).
  void merge(const HistogramAccumulator& other);
  HistogramResult result(int threads = 0) const;

  const HistogramParams& params() const { return params_; }
  size_t dropped() const { return dropped_; }
  // Bytes the tiles take (and one more tile would add: tile_bytes()).
  size_t byte_size() const { return tiles_.size() * tile_bytes(); }
  size_t tile_bytes() const;
  // Binary form of the sums (a partial result another process can merge); read() throws
  // std::runtime_error on malformed data.
  void serialize(std::ostream& out) const;
  static HistogramAccumulator read(std::istream& in, uint64_t memory_budget = UINT64_MAX);

 private:
  struct Tile {
    int udim = 1001;
    // On the huge-page allocator, as images are: a watch session reuses the blocks (see the allocator).
    HugePageVector<FixedSum> sum;  // W x H
    HugePageVector<FixedSum> dir;  // W x H x 2, empty without direction
    HugePageVector<float> lo, hi;  // W x H least distance, greatest depth; empty without extremes
  };
  int slot(int tile_index);  // adds the tile if new
  HistogramParams params_;
  uint64_t memory_budget_;
  std::vector<Tile> tiles_;        // in the order they were first seen
  std::array<int, 1000> slot_of_;  // tile index (u + 10 v) -> position in tiles_, or -1
  size_t dropped_ = 0;
};

// One accumulation of all of `contacts`. Throws std::invalid_argument if a weight array is missing or
// the resolution is not positive.
HistogramResult histogram(const Contacts& contacts, const HistogramParams& params, int threads = 0);

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
