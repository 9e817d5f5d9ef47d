#include "image/histogram.h"

#include <fmt/format.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <istream>
#include <limits>
#include <ostream>
#include <stdexcept>
#include <string>

#include "image/buffer.h"
#include "image/parallel.h"
#include "texgraph/node.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

namespace {

// Longest stroke drawn between two consecutive samples, in UV units (see segment_start).
constexpr double kMaxSegmentUv = 0.8;

constexpr size_t kChunk = size_t(1) << 16;  // contacts per counting chunk
constexpr int kBandRows = 64;               // rows per accumulation band
constexpr int kMaxTiles = 1000;             // u in [0,10) x v in [0,100)
constexpr uint32_t kDropped = 0xffffffffu;
constexpr int kFixedBits = 48;  // FixedSum unit: 2^-48

constexpr double kFixedUnit = 0x1p-48;
static_assert(0x1p48 == double(uint64_t(1) << kFixedBits));

inline float from_fixed(FixedSum s) { return float(double(s) * kFixedUnit); }

// Coordinates are checked non-negative first, so int() truncation is floor() (without a libm call).
inline bool tile_of(double u, double v, int& tu, int& tv) {
  if (!(u >= 0.0 && u < 10.0 && v >= 0.0 && v < 100.0)) return false;
  tu = int(u);
  tv = int(v);
  return true;
}

// Where one contact lands, in tile-local texel space: px = u_local * W to the right, qy = v_local * H upwards
// (texel column floor(px), "v-row" floor(qy), image row H - 1 - floor(qy)).
struct Footprint {
  int slot = -1;               // tile slot, -1 if dropped
  int row_lo = 0, row_hi = 0;  // image rows touched (inclusive)
};

class Binner {
 public:
  Binner(const Contacts& c, const HistogramParams& p, const std::array<int, kMaxTiles>& slot_of)
      : c_(c), p_(p), slot_of_(slot_of), W_(p.width), H_(p.height) {
    if (p.weight == HistWeight::Depth) weights_ = c.depth.data();
    if (p.weight == HistWeight::Wear) weights_ = c.wear.data();
    use_dir_ = p.direction && c.direction.size() == c.size();
    use_prev_ = p.splat == Splat::Segment && c.previous.size() == c.size();
    extremes_ = p.extremes;
  }

  // Local coordinates of contact i; false if dropped.
  bool local(size_t i, int& slot, int& tu, int& tv, double& px, double& qy) const {
    const double u = c_.uv[i].x, v = c_.uv[i].y;
    if (!tile_of(u, v, tu, tv)) return false;
    slot = slot_of_[size_t(tu + 10 * tv)];
    px = (u - tu) * W_;
    qy = (v - tv) * H_;
    return true;
  }

  // px, qy >= 0 here.
  int col(double px) const { return std::min(int(px), W_ - 1); }
  int row(double qy) const { return H_ - 1 - std::min(int(qy), H_ - 1); }
  // Nearest texel as y * W + x, or kDropped.
  uint32_t nearest_key(size_t i, int& slot) const {
    int tu, tv;
    double px, qy;
    if (!local(i, slot, tu, tv, px, qy)) return kDropped;
    return uint32_t(row(qy)) * uint32_t(W_) + uint32_t(col(px));
  }

  // Segment start for contact i (in i's tile), or false if i has no usable predecessor.
  bool segment_start(size_t i, int tu, int tv, double& px0, double& qy0) const {
    if (!use_prev_) return false;
    const int32_t j = c_.previous[i];
    if (j < 0 || size_t(j) >= c_.size() || size_t(j) == i) return false;
    const double u = c_.uv[size_t(j)].x, v = c_.uv[size_t(j)].y;
    // A UV island can wrap (a cylinder's strip): consecutive samples on either side of its seam are on the
    // same island but at opposite ends of the texture. A stroke between two samples spanning most of the
    // texture is such a wrap, so the contact is splatted as a dot.
    const double du = u - c_.uv[i].x, dv = v - c_.uv[i].y;
    if (du * du + dv * dv > kMaxSegmentUv * kMaxSegmentUv) return false;
    int ju, jv;
    if (!tile_of(u, v, ju, jv) || ju != tu || jv != tv) return false;
    px0 = (u - tu) * W_;
    qy0 = (v - tv) * H_;
    return true;
  }

  Footprint footprint(size_t i) const {
    Footprint f;
    int tu, tv;
    double px, qy;
    if (!local(i, f.slot, tu, tv, px, qy)) {
      f.slot = -1;
      return f;
    }
    switch (p_.splat) {
      case Splat::Nearest:
        f.row_lo = f.row_hi = row(qy);
        break;
      case Splat::Bilinear: {
        const double fy = (H_ - qy) - 0.5;  // row-space coordinate of texel centres, > -1
        const int y0 = int(fy + 1.0) - 1;
        f.row_lo = std::clamp(y0, 0, H_ - 1);
        f.row_hi = std::clamp(y0 + 1, 0, H_ - 1);
        break;
      }
      case Splat::Segment: {
        double px0, qy0;
        if (segment_start(i, tu, tv, px0, qy0)) {
          f.row_lo = std::min(row(qy), row(qy0));
          f.row_hi = std::max(row(qy), row(qy0));
        } else {
          f.row_lo = f.row_hi = row(qy);
        }
        break;
      }
    }
    return f;
  }

  // Adds contact i's contributions to the rows [y0, y1) of tile sums img (1 ch) and dir (2 ch, or null),
  // and its distance and depth to the extremes lo, hi (or null) of the texel containing it.
  // `key`: the nearest texel if already known (kDropped otherwise).
  void splat(size_t i, uint32_t key, FixedSum* img, FixedSum* dir, float* lo, float* hi, int y0,
             int y1) const {
    if (lo) {
      uint32_t k = key;
      if (k == kDropped) {
        int slot;
        k = nearest_key(i, slot);
      }
      const int y = k == kDropped ? -1 : int(k / uint32_t(W_));
      if (y >= y0 && y < y1) {
        lo[k] = std::min(lo[k], c_.distance[i]);
        hi[k] = std::max(hi[k], c_.depth[i]);
      }
    }
    double w = weights_ ? double(weights_[i]) : 1.0;
    if (!std::isfinite(w) || w == 0.0) return;
    double c2 = 0.0, s2 = 0.0;
    const bool has_dir = use_dir_ && axial_direction(c_.direction[i].x, c_.direction[i].y, c2, s2);
    auto add = [&](int x, int y, double wt) {
      if (y < y0 || y >= y1 || wt == 0.0) return;
      const size_t k = size_t(y) * size_t(W_) + size_t(x);
      img[k] += to_fixed(wt);
      if (dir && has_dir) {
        dir[2 * k] += to_fixed(wt * c2);
        dir[2 * k + 1] += to_fixed(wt * s2);
      }
    };
    if (key != kDropped) {
      add(int(key % uint32_t(W_)), int(key / uint32_t(W_)), w);
      return;
    }
    int slot, tu, tv;
    double px, qy;
    if (!local(i, slot, tu, tv, px, qy)) return;
    if (p_.splat == Splat::Bilinear) {
      const double fx = px - 0.5, fy = (H_ - qy) - 0.5;  // both > -1
      const double x0 = double(int(fx + 1.0) - 1), yy0 = double(int(fy + 1.0) - 1);
      const double ax = fx - x0, ay = fy - yy0;
      const int xa = std::clamp(int(x0), 0, W_ - 1), xb = std::clamp(int(x0) + 1, 0, W_ - 1);
      const int ya = std::clamp(int(yy0), 0, H_ - 1), yb = std::clamp(int(yy0) + 1, 0, H_ - 1);
      add(xa, ya, w * (1 - ax) * (1 - ay));
      add(xb, ya, w * ax * (1 - ay));
      add(xa, yb, w * (1 - ax) * ay);
      add(xb, yb, w * ax * ay);
      return;
    }
    double px0, qy0;
    if (p_.splat == Splat::Segment && segment_start(i, tu, tv, px0, qy0)) {
      const double dx = px - px0, dy = qy - qy0;
      if (std::abs(dx) + std::abs(dy) > 1e-9) {
        trace(px0, qy0, dx, dy, [&](int x, int vrow, double frac) { add(x, H_ - 1 - vrow, w * frac); });
        return;
      }
    }
    add(col(px), row(qy), w);
  }

 private:
  // Walks the texels the segment (px0,qy0) + t (dx,dy), t in [0,1], passes through (Amanatides & Woo),
  // calling f(column, v-row, fraction of the segment's length inside that texel).
  template <class F>
  void trace(double px0, double qy0, double dx, double dy, F&& f) const {
    int x = int(px0), j = int(qy0);  // px0, qy0 >= 0
    const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
    const double inf = std::numeric_limits<double>::infinity();
    const double tdx = dx != 0 ? 1.0 / std::abs(dx) : inf, tdy = dy != 0 ? 1.0 / std::abs(dy) : inf;
    double tx = dx > 0 ? (x + 1 - px0) * tdx : dx < 0 ? (px0 - x) * tdx : inf;
    double ty = dy > 0 ? (j + 1 - qy0) * tdy : dy < 0 ? (qy0 - j) * tdy : inf;
    double t = 0;
    const int max_steps = int(std::abs(dx) + std::abs(dy)) + 4;
    for (int step = 0; step < max_steps; ++step) {
      const double tn = std::min({tx, ty, 1.0});
      if (tn > t) f(std::clamp(x, 0, W_ - 1), std::clamp(j, 0, H_ - 1), tn - t);
      if (tn >= 1.0) return;
      if (tx < ty) {
        x += sx;
        tx += tdx;
      } else {
        j += sy;
        ty += tdy;
      }
      t = tn;
    }
    if (t < 1.0) f(std::clamp(x, 0, W_ - 1), std::clamp(j, 0, H_ - 1), 1.0 - t);
  }

  const Contacts& c_;
  const HistogramParams& p_;
  const std::array<int, kMaxTiles>& slot_of_;
  int W_, H_;
  const float* weights_ = nullptr;
  bool use_dir_ = false, use_prev_ = false, extremes_ = false;
};

}  // namespace

HistogramAccumulator::HistogramAccumulator(const HistogramParams& p, uint64_t memory_budget)
    : params_(p), memory_budget_(memory_budget) {
  if (p.width <= 0 || p.height <= 0) throw std::invalid_argument("resolution must be positive");
  if (uint64_t(p.width) * uint64_t(p.height) >= uint64_t(kDropped))
    throw std::invalid_argument("resolution too large");
  slot_of_.fill(-1);
  slot(0);  // tile 1001 is always in the result
}

size_t HistogramAccumulator::tile_bytes() const {
  const size_t texels = size_t(params_.width) * size_t(params_.height);
  // The sums, and the float images result() makes from them.
  return texels * ((sizeof(FixedSum) + sizeof(float)) * (params_.direction ? 3 : 1) +
                   (params_.extremes ? 4 * sizeof(float) : 0));
}

int HistogramAccumulator::slot(int tile_index) {
  int& s = slot_of_[size_t(tile_index)];
  if (s >= 0) return s;
  const double need = double(tiles_.size() + 1) * double(tile_bytes());
  check_memory_budget(
      memory_budget_, need, "histogram", "resolution",
      fmt::format("{} UDIM tile(s) at resolution {}x{}", tiles_.size() + 1, params_.width, params_.height),
      "'resolution'");
  Tile t;
  t.udim = 1001 + tile_index;
  const size_t texels = size_t(params_.width) * size_t(params_.height);
  reserve_large(t.sum, texels), t.sum.resize(texels);
  if (params_.direction) reserve_large(t.dir, 2 * texels), t.dir.resize(2 * texels);
  if (params_.extremes) {
    reserve_large(t.lo, texels), t.lo.resize(texels, std::numeric_limits<float>::infinity());
    reserve_large(t.hi, texels), t.hi.resize(texels, -std::numeric_limits<float>::infinity());
  }
  tiles_.push_back(std::move(t));
  s = int(tiles_.size()) - 1;
  return s;
}

void HistogramAccumulator::add(const Contacts& c, size_t first, int threads) {
  const HistogramParams& p = params_;
  const int W = p.width, H = p.height;
  const size_t n = c.size();
  if (first >= n) return;
  const size_t m = n - first;  // contacts added; index i of this call is contact first + i
  if (n >= size_t(std::numeric_limits<uint32_t>::max()))
    throw std::invalid_argument("too many contacts in one chunk (" + std::to_string(n) + ")");
  if (p.weight != HistWeight::Count) {
    const auto& w = p.weight == HistWeight::Depth ? c.depth : c.wear;
    if (w.size() != n)
      throw std::invalid_argument(std::string("contacts carry no ") +
                                  (p.weight == HistWeight::Depth ? "depth" : "wear") + " values");
  }
  if (p.extremes && (c.distance.size() != n || c.depth.size() != n))
    throw std::invalid_argument("contacts carry no distance or depth values");
  const Binner binner(c, p, slot_of_);
  // Nearest splatting touches one texel: find it once and keep it.
  const bool keyed = p.splat == Splat::Nearest || (p.splat == Splat::Segment && c.previous.size() != n);
  std::vector<uint32_t> keys;
  if (keyed) reserve_large(keys, m), keys.resize(m);

  // Pass 1: which tiles are present, how many contacts are dropped (and the nearest texels).
  const size_t nchunks = chunk_count(m, kChunk);
  std::vector<std::array<uint8_t, kMaxTiles>> seen(nchunks);
  std::vector<size_t> dropped(nchunks, 0);
  parallel_chunks(m, kChunk, threads, [&](size_t ci, size_t lo, size_t hi) {
    auto& sn = seen[ci];
    sn.fill(0);
    for (size_t k = lo; k < hi; ++k) {
      const size_t i = first + k;
      int tu, tv;
      if (tile_of(c.uv[i].x, c.uv[i].y, tu, tv)) {
        sn[size_t(tu + 10 * tv)] = 1;
        if (keyed) {
          int unused;
          keys[k] = binner.nearest_key(i, unused);
        }
      } else {
        ++dropped[ci];
        if (keyed) keys[k] = kDropped;
      }
    }
  });
  {
    std::array<uint8_t, kMaxTiles> any{};
    for (size_t ci = 0; ci < nchunks; ++ci) {
      for (size_t t = 0; t < size_t(kMaxTiles); ++t) any[t] |= seen[ci][t];
      dropped_ += dropped[ci];
    }
    for (int t = 0; t < kMaxTiles; ++t)
      if (any[size_t(t)]) slot(t);
  }
  seen.clear();
  auto sums = [&](size_t s) { return tiles_[s].sum.data(); };
  auto dirs = [&](size_t s) { return p.direction ? tiles_[s].dir.data() : nullptr; };
  auto los = [&](size_t s) { return p.extremes ? tiles_[s].lo.data() : nullptr; };
  auto his = [&](size_t s) { return p.extremes ? tiles_[s].hi.data() : nullptr; };

  // Nearest splatting, one tile: tasks own groups of rows and scan the keys, adding the contacts that fall
  // in their rows (no sorting, no index lists). Groups are balanced by contact count.
  if (keyed && tiles_.size() == 1) {
    const int nb = (H + kBandRows - 1) / kBandRows;
    std::vector<std::vector<uint32_t>> part(nchunks);
    parallel_chunks(m, kChunk, threads, [&](size_t ci, size_t lo, size_t hi) {
      std::vector<uint32_t> cnt(static_cast<size_t>(nb), 0);
      for (size_t k = lo; k < hi; ++k)
        if (keys[k] != kDropped) ++cnt[keys[k] / uint32_t(W) / kBandRows];
      part[ci] = std::move(cnt);
    });
    std::vector<uint64_t> per_band(static_cast<size_t>(nb), 0);
    uint64_t total = 0;
    for (const auto& cnt : part)
      for (int b = 0; b < nb; ++b) per_band[size_t(b)] += cnt[size_t(b)];
    for (uint64_t v : per_band) total += v;
    const int groups = std::min(nb, 2 * std::max(1, tbb::this_task_arena::max_concurrency()));
    std::vector<int> first_row = {0};
    uint64_t acc = 0;
    for (int b = 0; b < nb; ++b) {
      acc += per_band[size_t(b)];
      if (int(first_row.size()) < groups && acc * uint64_t(groups) >= total * uint64_t(first_row.size()) &&
          b + 1 < nb)
        first_row.push_back((b + 1) * kBandRows);
    }
    first_row.push_back(H);
    FixedSum* img = sums(0);
    FixedSum* dir = dirs(0);
    float *lo_ext = los(0), *hi_ext = his(0);
    parallel_ranges(0, int64_t(first_row.size()) - 1, threads, 1, [&](int64_t g0, int64_t g1) {
      for (int64_t g = g0; g < g1; ++g) {
        const uint32_t lo = uint32_t(first_row[size_t(g)]) * uint32_t(W),
                       hi = uint32_t(first_row[size_t(g) + 1]) * uint32_t(W);
        if (lo == hi) continue;
        for (size_t k = 0; k < m; ++k) {
          const uint32_t key = keys[k];
          if (key >= lo && key < hi) binner.splat(first + k, key, img, dir, lo_ext, hi_ext, 0, H);
        }
      }
    });
    return;
  }

  // Pass 2: a counting sort of contact indices into (tile, row band) buckets, so each band is
  // accumulated by one task.
  const int bands_per_tile = (H + kBandRows - 1) / kBandRows;
  const size_t nbands = tiles_.size() * size_t(bands_per_tile);
  // Bands [b0, b1] of contact k (global band ids), false if dropped.
  auto bands_of = [&](size_t k, size_t& b0, size_t& b1) {
    const size_t i = first + k;
    int tu, tv;
    if (!tile_of(c.uv[i].x, c.uv[i].y, tu, tv)) return false;
    const size_t base = size_t(slot_of_[size_t(tu + 10 * tv)]) * size_t(bands_per_tile);
    if (keyed) {
      b0 = b1 = base + size_t(keys[k] / uint32_t(W)) / kBandRows;
      return true;
    }
    const Footprint f = binner.footprint(i);
    b0 = base + size_t(f.row_lo / kBandRows);
    b1 = base + size_t(f.row_hi / kBandRows);
    return true;
  };
  std::vector<uint32_t> counts(nchunks * nbands, 0);  // [chunk][band]
  parallel_chunks(m, kChunk, threads, [&](size_t ci, size_t lo, size_t hi) {
    uint32_t* cnt = counts.data() + ci * nbands;
    size_t b0, b1;
    for (size_t k = lo; k < hi; ++k)
      if (bands_of(k, b0, b1))
        for (size_t b = b0; b <= b1; ++b) ++cnt[b];
  });
  std::vector<size_t> band_begin(nbands + 1, 0);
  std::vector<size_t> offsets(nchunks * nbands, 0);
  {
    size_t total = 0;
    for (size_t b = 0; b < nbands; ++b) {
      band_begin[b] = total;
      for (size_t ci = 0; ci < nchunks; ++ci) {
        offsets[ci * nbands + b] = total;
        total += counts[ci * nbands + b];
      }
    }
    band_begin[nbands] = total;
  }
  std::vector<uint32_t> entries;
  reserve_large(entries, band_begin[nbands]);
  entries.resize(band_begin[nbands]);
  parallel_chunks(m, kChunk, threads, [&](size_t ci, size_t lo, size_t hi) {
    size_t* off = offsets.data() + ci * nbands;
    size_t b0, b1;
    for (size_t k = lo; k < hi; ++k)
      if (bands_of(k, b0, b1))
        for (size_t b = b0; b <= b1; ++b) entries[off[b]++] = uint32_t(k);
  });
  counts.clear();
  offsets.clear();

  // Pass 3: accumulate band by band.
  parallel_ranges(0, int64_t(nbands), threads, 1, [&](int64_t b0, int64_t b1) {
    for (int64_t b = b0; b < b1; ++b) {
      const size_t s = size_t(b) / size_t(bands_per_tile);
      const int band = int(size_t(b) % size_t(bands_per_tile));
      const int y0 = band * kBandRows, y1 = std::min(H, y0 + kBandRows);
      FixedSum* img = sums(s);
      FixedSum* dir = dirs(s);
      float *lo = los(s), *hi = his(s);
      for (size_t e = band_begin[size_t(b)]; e < band_begin[size_t(b) + 1]; ++e) {
        const uint32_t k = entries[e];
        binner.splat(first + k, keyed ? keys[k] : kDropped, img, dir, lo, hi, y0, y1);
      }
    }
  });
}

void HistogramAccumulator::add(std::span<const UvSums> sums) {
  const HistogramParams& p = params_;
  if (p.splat == Splat::Bilinear) throw std::logic_error("pre-summed contacts cannot be splatted bilinearly");
  const int W = p.width, H = p.height;
  for (const UvSums& e : sums) {
    int tu, tv;
    if (!tile_of(e.u, e.v, tu, tv)) {
      dropped_ += e.contacts;
      continue;
    }
    Tile& t = tiles_[size_t(slot(tu + 10 * tv))];
    const double px = (double(e.u) - tu) * W, qy = (double(e.v) - tv) * H;
    const size_t k = size_t(H - 1 - std::min(int(qy), H - 1)) * size_t(W) + size_t(std::min(int(px), W - 1));
    t.sum[k] += e.weight;
    if (p.direction) t.dir[2 * k] += e.cos2, t.dir[2 * k + 1] += e.sin2;
    if (p.extremes && e.contacts > 0) {
      t.lo[k] = std::min(t.lo[k], e.min_distance);
      t.hi[k] = std::max(t.hi[k], e.max_depth);
    }
  }
}

void HistogramAccumulator::merge(const HistogramAccumulator& o) {
  const HistogramParams &a = params_, &b = o.params_;
  if (a.width != b.width || a.height != b.height || a.weight != b.weight || a.splat != b.splat ||
      a.direction != b.direction || a.extremes != b.extremes)
    throw std::invalid_argument("histogram accumulations with different params cannot be merged");
  for (const Tile& t : o.tiles_) {
    Tile& mine = tiles_[size_t(slot(t.udim - 1001))];
    for (size_t k = 0; k < t.sum.size(); ++k) mine.sum[k] += t.sum[k];
    for (size_t k = 0; k < t.dir.size(); ++k) mine.dir[k] += t.dir[k];
    for (size_t k = 0; k < t.lo.size(); ++k) mine.lo[k] = std::min(mine.lo[k], t.lo[k]);
    for (size_t k = 0; k < t.hi.size(); ++k) mine.hi[k] = std::max(mine.hi[k], t.hi[k]);
  }
  dropped_ += o.dropped_;
}

HistogramResult HistogramAccumulator::result(int threads) const {
  HistogramResult res;
  res.dropped = dropped_;
  std::vector<const Tile*> order;
  for (const Tile& t : tiles_) order.push_back(&t);
  std::sort(order.begin(), order.end(), [](const Tile* x, const Tile* y) { return x->udim < y->udim; });
  const int W = params_.width, H = params_.height;
  for (const Tile* t : order) {
    res.image.push_back({t->udim, make_buffer(W, H, 1)});
    if (params_.direction) res.direction.push_back({t->udim, make_buffer(W, H, 2)});
    if (params_.extremes) res.extremes.push_back({t->udim, make_buffer(W, H, 2)});
  }
  const size_t texels = size_t(W) * size_t(H);
  for (size_t s = 0; s < order.size(); ++s) {
    float* img = res.image[s].buffer.pixels.data();
    float* dir = params_.direction ? res.direction[s].buffer.pixels.data() : nullptr;
    float* ext = params_.extremes ? res.extremes[s].buffer.pixels.data() : nullptr;
    const Tile& t = *order[s];
    parallel_chunks(texels, kChunk, threads, [&](size_t, size_t lo, size_t hi) {
      for (size_t k = lo; k < hi; ++k) img[k] = from_fixed(t.sum[k]);
      if (dir)
        for (size_t k = 2 * lo; k < 2 * hi; ++k) dir[k] = from_fixed(t.dir[k]);
      if (ext)
        for (size_t k = lo; k < hi; ++k) {
          const bool none = t.lo[k] == std::numeric_limits<float>::infinity();
          ext[2 * k] = t.lo[k];
          ext[2 * k + 1] = none ? 0.f : t.hi[k];
        }
    });
  }
  return res;
}

namespace {
constexpr uint64_t kAccumulatorMagic = 0x32434341'54534948ull;  // "HISTACC2"
}

void HistogramAccumulator::serialize(std::ostream& out) const {
  io::write_u64(out, kAccumulatorMagic);
  io::write_u64(out, uint64_t(params_.width)), io::write_u64(out, uint64_t(params_.height));
  io::write_u64(out, uint64_t(params_.weight)), io::write_u64(out, uint64_t(params_.splat));
  io::write_u64(out, params_.direction ? 1 : 0);
  io::write_u64(out, params_.extremes ? 1 : 0);
  io::write_u64(out, dropped_);
  io::write_u64(out, tiles_.size());
  for (const Tile& t : tiles_) {
    io::write_u64(out, uint64_t(t.udim));
    io::write_pod_vector(out, t.sum);
    io::write_pod_vector(out, t.dir);
    io::write_pod_vector(out, t.lo);
    io::write_pod_vector(out, t.hi);
  }
}

HistogramAccumulator HistogramAccumulator::read(std::istream& in, uint64_t memory_budget) {
  if (io::read_u64(in) != kAccumulatorMagic) throw std::runtime_error("not a histogram accumulation");
  HistogramParams p;
  const uint64_t w = io::read_u64(in), h = io::read_u64(in), weight = io::read_u64(in),
                 splat = io::read_u64(in), direction = io::read_u64(in), extremes = io::read_u64(in);
  if (w == 0 || h == 0 || w > 65536 || h > 65536 || weight > 2 || splat > 2 || direction > 1 || extremes > 1)
    throw std::runtime_error("malformed histogram accumulation header");
  p.width = int(w), p.height = int(h), p.weight = HistWeight(weight), p.splat = Splat(splat);
  p.direction = direction == 1;
  p.extremes = extremes == 1;
  HistogramAccumulator acc(p, memory_budget);
  acc.dropped_ = io::read_u64(in);
  const uint64_t tiles = io::read_u64(in);
  if (tiles > uint64_t(kMaxTiles)) throw std::runtime_error("malformed histogram accumulation: tile count");
  const size_t texels = size_t(w) * size_t(h);
  for (uint64_t k = 0; k < tiles; ++k) {
    const uint64_t udim = io::read_u64(in);
    if (udim < 1001 || udim >= 1001 + uint64_t(kMaxTiles))
      throw std::runtime_error("malformed histogram accumulation: UDIM tile");
    Tile& t = acc.tiles_[size_t(acc.slot(int(udim) - 1001))];
    io::read_pod_vector(in, t.sum, texels);
    io::read_pod_vector(in, t.dir, 2 * texels);
    io::read_pod_vector(in, t.lo, texels);
    io::read_pod_vector(in, t.hi, texels);
    const size_t ext = p.extremes ? texels : 0;
    if (t.sum.size() != texels || t.dir.size() != (p.direction ? 2 * texels : 0) || t.lo.size() != ext ||
        t.hi.size() != ext)
      throw std::runtime_error("malformed histogram accumulation: tile size");
  }
  return acc;
}

HistogramResult histogram(const Contacts& c, const HistogramParams& p, int threads) {
  HistogramAccumulator acc(p);
  acc.add(c, 0, threads);
  return acc.result(threads);
}

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
