#include "proximity/texel_bake.h"

#include <fmt/format.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "proximity/candidate_scan.h"
#include "proximity/closest_point.h"
#include "proximity/proximity_error.h"
#include "proximity/scratchee_model.h"
#include "proximity/texel_raster.h"
#include "proximity/triangle_bvh.h"
#include "proximity/uv_islands.h"
#include "texgraph/domain/contact_sums.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace proximity {
namespace {

struct Box {
  glm::vec3 lo{std::numeric_limits<float>::infinity()}, hi{-std::numeric_limits<float>::infinity()};
  void add(const glm::vec3& p) { lo = glm::min(lo, p), hi = glm::max(hi, p); }
  bool overlaps(const Box& o) const {
    return lo.x <= o.hi.x && o.lo.x <= hi.x && lo.y <= o.hi.y && o.lo.y <= hi.y && lo.z <= o.hi.z &&
           o.lo.z <= hi.z;
  }
};

[[gnu::always_inline]] inline glm::vec3 at(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c,
                                           float b1, float b2) {
  return a + b1 * (b - a) + b2 * (c - a);
}

// Conservative boxes of the texel groups for vertex positions `v`: a group's barycentrics lie in a
// rectangle whose image under the triangle's affine map is a parallelogram; its box holds them.
void group_boxes(const TexelSet& set, const std::vector<glm::uvec3>& tris, const glm::vec3* v,
                 std::vector<Box>& out) {
  out.resize(set.groups.size());
  for (size_t g = 0; g < set.groups.size(); ++g) {
    const TexelGroup& gr = set.groups[g];
    const glm::uvec3 t = tris[gr.triangle];
    const glm::vec3 a = v[t.x], b = v[t.y], c = v[t.z];
    Box box;
    box.add(at(a, b, c, gr.b1_min, gr.b2_min)), box.add(at(a, b, c, gr.b1_max, gr.b2_min));
    box.add(at(a, b, c, gr.b1_min, gr.b2_max)), box.add(at(a, b, c, gr.b1_max, gr.b2_max));
    const glm::vec3 pad = 1e-6f * (glm::abs(box.lo) + glm::abs(box.hi)) + 1e-30f;  // float rounding
    box.lo -= pad, box.hi += pad;
    out[g] = box;
  }
}

// The scratcher's surface of one pair over time, as a BVH in the scratchee's query space.
class ScratcherCursor {
 public:
  ScratcherCursor(const Samples& s, size_t pair) : s_(s), pair_(pair), tris_(s.scratcher_triangles(pair)) {}

  void seek(size_t t, const glm::mat4& to_space, bool identity) {
    const auto& times = s_.times();
    const size_t last = times.size() - 1;
    const size_t tp = t > 0 ? t - 1 : t, tn = t < last ? t + 1 : t;
    const bool consecutive = t_ != SIZE_MAX && t == t_ + 1;
    if (consecutive) {
      std::swap(prev_, world_);
      std::swap(world_, next_);
    } else {
      fetch(t, world_);
      if (tp != t) fetch(tp, prev_);
    }
    if (tp == t) prev_ = world_;
    if (tn != t)
      fetch(tn, next_);
    else
      next_ = world_;
    dt_span_ = float(times[tn] - times[tp]);
    t_ = t;
    std::swap(space_, space_before_);
    space_.resize(world_.size());
    for (size_t i = 0; i < world_.size(); ++i)
      space_[i] = identity ? world_[i] : glm::vec3(to_space * glm::vec4(world_[i], 1.f));
    box_ = Box{};
    for (const glm::vec3& p : space_) box_.add(p);
    // Every point of the surface (fixed barycentrics) moves no farther than its farthest vertex.
    if (consecutive && space_before_.size() == space_.size()) {
      float step2 = 0.f;
      for (size_t i = 0; i < space_.size(); ++i) {
        const glm::vec3 d = space_[i] - space_before_[i];
        step2 = std::max(step2, glm::dot(d, d));
      }
      const float mag = std::max({std::abs(box_.lo.x), std::abs(box_.lo.y), std::abs(box_.lo.z),
                                  std::abs(box_.hi.x), std::abs(box_.hi.y), std::abs(box_.hi.z), 1.f});
      moved_ += std::sqrt(step2) * (1.f + 1e-4f) + 1e-5f * mag;  // rounding of the coordinates
    } else {
      moved_ = 0.f, ++epoch_;
    }
    if (!built_) {
      for (const glm::uvec3& tri : tris_)
        if (tri.x >= space_.size() || tri.y >= space_.size() || tri.z >= space_.size())
          throw ProximityError(ProximityInput::Samples, "scratcher '" + s_.pair(pair_).scratcher +
                                                            "' has a triangle index out of range");
      bvh_.build(space_, tris_, TriangleBvh::Usage::Dynamic);
      built_ = true;
      vertex_count_ = space_.size();
    } else {
      bvh_.update(space_);
    }
  }

  bool empty() const { return tris_.empty(); }
  const TriangleBvh& bvh() const { return bvh_; }
  const Box& box() const { return box_; }
  // Path length, in query space, the farthest-moving vertex has covered since the epoch began (a new
  // epoch when the times sought are not consecutive).
  float moved() const { return moved_; }
  uint64_t epoch() const { return epoch_; }
  glm::vec3 world_point(const ClosestHit& h) const {
    const glm::uvec3 t = tris_[h.triangle];
    return at(world_[t.x], world_[t.y], world_[t.z], h.b1, h.b2);
  }
  glm::vec3 velocity(const ClosestHit& h) const {
    if (!(dt_span_ > 0.f)) return glm::vec3(0.f);
    const glm::uvec3 t = tris_[h.triangle];
    const glm::vec3 d =
        at(next_[t.x] - prev_[t.x], next_[t.y] - prev_[t.y], next_[t.z] - prev_[t.z], h.b1, h.b2);
    return d / dt_span_;
  }

 private:
  void fetch(size_t t, std::vector<glm::vec3>& out) const {
    s_.scratcher_surface_positions(pair_, t, out);
    if (built_ && out.size() != vertex_count_)
      throw ProximityError(ProximityInput::Samples,
                           "scratcher '" + s_.pair(pair_).scratcher + "' changes its vertex count over time");
  }

  const Samples& s_;
  size_t pair_;
  const std::vector<glm::uvec3>& tris_;
  size_t t_ = SIZE_MAX, vertex_count_ = 0;
  std::vector<glm::vec3> world_, prev_, next_, space_, space_before_;
  float dt_span_ = 0.f, moved_ = 0.f;
  uint64_t epoch_ = 0;
  TriangleBvh bvh_;
  bool built_ = false;
  Box box_;
};

using Candidates = CandidateScan::Candidates;

// Per pair and texel group, a lower bound of every texel's distance to the scratcher, offset by the
// scratcher's moved() when it was measured: the bound now is lower[g] - moved(), since no surface point
// moved farther than that since. Valid within one epoch of the scratcher's cursor.
struct GroupBounds {
  std::vector<float> lower;
  uint64_t epoch = UINT64_MAX;
  // Per group, the centre's closest triangle when last queried (any epoch: a hint only, see run_pair).
  std::vector<uint32_t> hint;
};  // (distance to group centre, triangle)

// Which of a contact's fields the consumer reads: without motion, wear is 0 and the direction (0, 0)
// (velocities are not computed); without direction only the direction is (0, 0).
struct Fields {
  bool motion = true, direction = true;
};

struct TexelJob {
  const Samples& samples;
  const TexelSettings& cfg;
  const PairScratchees& scratchees;
  const TexelSet& texels;
  const std::vector<std::vector<Box>>& reference_boxes;  // per model (rigid), else empty
  float penetration, radius;

  void run(size_t t0, size_t t1, ChunkContacts& out) const {
    HugePageVector<ContactRecord>& c = out.records;
    each_time(
        t0, t1,
        [&](size_t t) {
          out.run_begin.push_back(c.size());
          if (t > t0) reserve_for_chunk(out, t - t0, t1 - t0);
        },
        [&](const ContactRecord& r) { c.push_back(r); });
    out.run_begin.push_back(c.size());
  }

  // Calls begin_time(t) at each sampled time of [t0, t1), then emit(record) for each of its contacts
  // (ordered by pair, texel).
  template <class BeginTime, class Emit>
  void each_time(size_t t0, size_t t1, BeginTime&& begin_time, Emit&& emit, Fields fields = {}) const {
    if (cfg.min_speed > 0.f) fields.motion = true;  // the speed filter needs it whatever is read
    std::vector<ScratcheeCursor> cursors;
    cursors.reserve(scratchees.models.size());
    for (const auto& m : scratchees.models) cursors.emplace_back(*m, cfg.normal == NormalSource::Shading);
    std::vector<ScratcherCursor> scratchers;
    const size_t pairs = samples.pair_count();
    scratchers.reserve(pairs);
    for (size_t p = 0; p < pairs; ++p) scratchers.emplace_back(samples, p);
    std::vector<Box> world_boxes;
    std::vector<GroupBounds> bounds(pairs);
    const bool track = t1 - t0 > 1;  // bounds carried over frames: worth their farther probes
    Candidates candidates;
    CandidateScan scan;
    const auto& times = samples.times();
    for (size_t t = t0; t < t1; ++t) {
      begin_time(t);
      for (ScratcheeCursor& cur : cursors) cur.seek(t);
      const float time = float(times[t]);
      const float dt = float(sample_interval(times, t));
      for (size_t p = 0; p < pairs; ++p) {
        const size_t mi = scratchees.model_of_pair[p];
        const ScratcheeCursor& cur = cursors[mi];
        ScratcherCursor& sc = scratchers[p];
        if (sc.empty()) continue;
        const bool identity = cur.in_reference_space() && cur.to_space() == glm::mat4(1.f);
        sc.seek(t, cur.to_space(), identity);
        const std::vector<Box>* boxes = &reference_boxes[mi];
        GroupBounds& gb = bounds[p];
        if (gb.epoch != sc.epoch() || gb.lower.size() != texels.groups.size()) {
          gb.lower.assign(texels.groups.size(), -std::numeric_limits<float>::infinity());
          gb.epoch = sc.epoch();
        }
        if (gb.hint.size() != texels.groups.size()) gb.hint.assign(texels.groups.size(), UINT32_MAX);
        if (!cur.in_reference_space()) {
          group_boxes(texels, cur.model().mesh().triangles, cur.space_vertices(), world_boxes);
          boxes = &world_boxes;
        }
        // The groups' bounds hold while the texels stay put in the query space (a rigid scratchee).
        run_pair(cur, sc, *boxes, p, time, dt, identity, fields, candidates, scan,
                 track && cur.in_reference_space() ? gb.lower.data() : nullptr, gb.hint.data(), emit);
      }
    }
  }

  template <class Emit>
  void run_pair(const ScratcheeCursor& cur, const ScratcherCursor& sc, const std::vector<Box>& boxes,
                size_t p, float time, float dt, bool identity, Fields fields, Candidates& candidates,
                CandidateScan& scan, float* lower, uint32_t* hint, Emit& emit) const {
    const float scale = cur.space_scale();
    const float r_space = radius / scale;
    Box reach = sc.box();
    reach.lo -= glm::vec3(r_space), reach.hi += glm::vec3(r_space);
    const auto& tris = cur.model().mesh().triangles;
    const glm::vec3* v = cur.space_vertices();
    ClosestHit h;
    const PreparedTriangle* prepared = sc.bvh().prepared();
    // A group is skipped while its texels' distance bound, less how far the scratcher has moved
    // since it was measured, stays beyond the radius (lower[g] - moved: see GroupBounds).
    const float moved = sc.moved();
    const float skip_beyond = r_space * (1.f + 1e-4f) + 1e-30f;
    for (size_t g = 0; g < texels.groups.size(); ++g) {
      if (!boxes[g].overlaps(reach)) continue;
      if (lower && lower[g] - moved > skip_beyond) continue;
      const Box& b = boxes[g];
      const glm::vec3 centre = 0.5f * (b.lo + b.hi);
      const float half = 0.5f * glm::length(b.hi - b.lo);
      // Every texel's closest scratcher triangle is within d_c + 2 half of the centre (d_c: the
      // centre's distance), and only texels within the radius are kept, whose closest triangle is
      // within radius + half of it: the centre's closest and those candidates come from one query per
      // group, then each texel scans the candidates (CandidateScan).
      const float reach_limit = r_space * (1.f + 1e-5f) + 1e-30f;  // CandidateScan's limit
      // The centre's closest within `probe`. The hint (the centre's closest at an earlier frame) is
      // within its own distance d, so the closest is too when d < probe: a query bounded by d finds
      // the same triangle (the least over every triangle within the bound) and visits fewer.
      auto closest = [&](float probe) {
        float bound = probe;
        if (hint[g] < sc.bvh().triangle_count()) {
          const glm::vec3 d = closest_on_prepared(centre, prepared[hint[g]]).point - centre;
          bound = std::min(bound, std::sqrt(glm::dot(d, d)));
        }
        candidates.clear();
        const bool found = sc.bvh().closest_and_collect(centre, bound, half, reach_limit, h, candidates);
        if (found) hint[g] = h.triangle;
        return found;
      };
      if (!lower) {
        if (!closest(r_space + half)) continue;
      } else {
        // Probed a quarter of the radius farther than needed, so that a group out of reach learns
        // by how much and can be skipped for the frames the scratcher needs to cover that.
        const float probe = r_space * 1.25f + half;
        const bool found = closest(probe);
        const float d_c = found ? std::sqrt(h.distance2) : probe;
        lower[g] = d_c * (1.f - 1e-4f) - half * (1.f + 1e-4f) + moved;
        if (!found || d_c > (r_space + half) * (1.f + 1e-4f)) continue;
      }
      std::sort(candidates.begin(), candidates.end());
      // The centre's closest first, then each texel's: neighbouring texels mostly share it.
      scan.reset(candidates, prepared, h.triangle);
      const TexelGroup& gr = texels.groups[g];
      const glm::uvec3 tri = tris[gr.triangle];
      // at(a, b, c, b1, b2) with the edges formed once per group (the same float operations).
      const glm::vec3 a = v[tri.x], ab = v[tri.y] - a, ac = v[tri.z] - a;
      const TriangleFrame frame = cur.frame(gr.triangle);
      const glm::vec3& gn = frame.normal;
      const UvJacobian& jac = frame.jacobian;
      for (uint32_t k = gr.begin; k < gr.end; ++k) {
        const Texel& tx = texels.texels[k];
        const glm::vec3 x_space = a + tx.b1 * ab + tx.b2 * ac;
        if (!scan.closest(x_space, glm::length(x_space - centre), r_space, h)) continue;
        const float dist = std::sqrt(h.distance2) * scale;
        if (!(dist <= radius)) continue;
        const glm::vec3 x_world = identity ? x_space : glm::vec3(cur.from_space() * glm::vec4(x_space, 1.f));
        const glm::vec3 s_world = sc.world_point(h);
        float d = dist;
        if (cfg.side == Side::Outer) {
          const glm::vec3 n =
              cfg.normal == NormalSource::Shading ? cur.shading_normal(gr.triangle, tx.b1, tx.b2) : gn;
          d = signed_distance(dist, s_world - x_world, n);
        }
        if (!within(d, cfg.side, cfg.threshold, penetration)) continue;
        if (cfg.side == Side::Outer && d < 0.f && blocked(cur, x_world, s_world, dist)) continue;
        const float depth = cfg.threshold - d;
        if (!fields.motion) {
          emit(ContactRecord{tx.uv, x_world, gr.triangle, d, time, k, uint32_t(p), depth, 0.f, glm::vec2(0.f),
                             -1});
          continue;
        }
        const glm::vec3 v_rel = sc.velocity(h) - cur.velocity(gr.triangle, tx.b1, tx.b2, x_world);
        const glm::vec3 v_tan = tangential(v_rel, gn);
        if (cfg.min_speed > 0.f && !(glm::length(v_tan) >= cfg.min_speed)) continue;
        emit(ContactRecord{tx.uv, x_world, gr.triangle, d, time, k, uint32_t(p), depth,
                           depth * glm::length(v_tan) * dt,
                           fields.direction ? uv_direction(jac, v_rel, v_tan) : glm::vec2(0.f), -1});
      }
    }
  }

  // Does the line from the texel to a scratcher point behind it pass through the scratchee? The ends
  // are trimmed by the float resolution at the texel so the texel's own triangle is not a hit.
  static bool blocked(const ScratcheeCursor& cur, const glm::vec3& x, const glm::vec3& s, float len) {
    const float mag = std::max({std::abs(x.x), std::abs(x.y), std::abs(x.z), 1.f});
    const float skip = 1e-5f * mag;
    if (!(len > 4.f * skip)) return false;  // too close to tell: inside the tolerance anyway
    return cur.segment_blocked(x, s, skip / len);
  }
};

class TexelSource final : public ChunkSource {
 public:
  TexelSource(std::shared_ptr<const Samples> owner, const Samples& samples, const TexelSettings& cfg,
              ScratcheeSetup setup, TexelSet texels, std::vector<std::vector<Box>> ref_boxes,
              float penetration, float radius)
      : owner_(std::move(owner)),
        cfg_(cfg),
        setup_(std::move(setup)),
        texels_(std::move(texels)),
        ref_boxes_(std::move(ref_boxes)),
        job_{samples, cfg_, setup_.scratchees, texels_, ref_boxes_, penetration, radius},
        time_count_(samples.times().size()) {
    // About 64k texel queries per chunk: a chunk of a megatexel map is one sampled time, so the chunks
    // in flight hold a few times' contacts, never the whole bake's.
    chunk_times = cfg.chunk_times > 0 ? cfg.chunk_times : auto_chunk_times(texels_.texels.size());
    // A megatexel time's contacts are megabytes: one chunk per thread plus the one being merged.
    chunks_in_flight =
        cfg.chunks_in_flight > 0 ? cfg.chunks_in_flight : size_t(tbb::this_task_arena::max_concurrency()) + 1;
    memory.budget = cfg.memory_budget;
    memory.node_type = "proximity.texels";
    memory.lower = "'threshold', 'resolution' or the sampled frames";
  }
  size_t time_count() const override { return time_count_; }
  float threshold() const override { return cfg_.threshold; }
  void compute(size_t t0, size_t t1, ChunkContacts& out) const override { job_.run(t0, t1, out); }
  const std::shared_ptr<UvLayout>& layout() const { return setup_.layout; }

  // The contacts of times [t0, t1) summed per texel (see UvSumSource): each worker sums the
  // chunks it computes into its own per-texel totals, exactly (fixed-point sums, minima), so the
  // totals merged in any order are the same and so are the bytes the histogram makes of them.
  void uv_sums(size_t t0, size_t t1, HistWeight weight, bool direction, const UvSumSource::Sink& sink,
               const ProgressFn& progress) const {
    t1 = std::min(t1, time_count_);
    if (t0 >= t1) return;
    const size_t n = texels_.texels.size();
    const bool weighted = weight != HistWeight::Count;
    const size_t per_texel =
        2 * sizeof(float) + (weighted ? sizeof(FixedSum) : 0) + (direction ? 2 * sizeof(FixedSum) : 0);
    const size_t workers = size_t(std::max(1, tbb::this_task_arena::max_concurrency()));
    // Raised while the consumer (a histogram) computes: the line names the bake's node and params, which
    // are not the consumer's, so it carries no param of its own.
    check_memory_budget(cfg_.memory_budget, double(workers) * double(n) * double(per_texel),
                        fmt::format("proximity.texels (node '{}')", cfg_.node_id), "",
                        fmt::format("per-texel sums of {} texels ('{}.resolution' {}x{}) x {} thread(s) "
                                    "(--threads)",
                                    n, cfg_.node_id, cfg_.width, cfg_.height, workers),
                        fmt::format("'{}.resolution' or --threads", cfg_.node_id));
    struct Totals {
      std::vector<uint32_t> count;
      std::vector<float> min_distance;
      std::vector<FixedSum> weight, cos2, sin2;
    };
    tbb::enumerable_thread_specific<Totals> local;
    auto totals = [&]() -> Totals& {
      Totals& t = local.local();
      if (t.count.empty() && n > 0) {
        t.count.assign(n, 0);
        t.min_distance.assign(n, std::numeric_limits<float>::infinity());
        if (weighted) t.weight.assign(n, 0);
        if (direction) t.cos2.assign(n, 0), t.sin2.assign(n, 0);
      }
      return t;
    };
    // No records are kept here: chunks of several times let a group out of reach skip frames
    // (GroupBounds), about eight chunks per worker keep the workers evenly loaded.
    const size_t sum_chunk = std::max(chunk_times, (t1 - t0 + 8 * workers - 1) / (8 * workers));
    stream_time_chunks(
        t0, t1, sum_chunk, chunks_in_flight,
        [&](size_t a, size_t b, ChunkContacts&) {
          Totals& t = totals();
          job_.each_time(
              a, b, [](size_t) {},
              [&](const ContactRecord& r) {
                const size_t k = r.point_id;
                ++t.count[k];
                t.min_distance[k] = std::min(t.min_distance[k], r.distance);
                if (!weighted && !direction) return;
                const double w = weight == HistWeight::Depth  ? double(r.depth)
                                 : weight == HistWeight::Wear ? double(r.wear)
                                                              : 1.0;
                const FixedContribution f = fixed_contribution(w, r.direction.x, r.direction.y, direction);
                if (!f.any) return;
                if (weighted) t.weight[k] += f.weight;
                if (f.has_direction) t.cos2[k] += f.cos2, t.sin2[k] += f.sin2;
              },
              // Count and depth read neither the wear nor (without direction sums) the direction.
              Fields{weight == HistWeight::Wear || direction, direction});
        },
        [](ChunkContacts&) {}, progress);
    // Merged into the first worker's totals (integer sums and minima: any order gives the same).
    Totals* all = nullptr;
    for (Totals& t : local) {
      if (t.count.empty()) continue;
      if (!all) {
        all = &t;
        continue;
      }
      for (size_t k = 0; k < n; ++k) {
        all->count[k] += t.count[k];
        all->min_distance[k] = std::min(all->min_distance[k], t.min_distance[k]);
      }
      for (size_t k = 0; k < t.weight.size(); ++k) all->weight[k] += t.weight[k];
      for (size_t k = 0; k < t.cos2.size(); ++k) all->cos2[k] += t.cos2[k], all->sin2[k] += t.sin2[k];
      std::vector<uint32_t>().swap(t.count);
      std::vector<float>().swap(t.min_distance);
      std::vector<FixedSum>().swap(t.weight), std::vector<FixedSum>().swap(t.cos2),
          std::vector<FixedSum>().swap(t.sin2);
    }
    if (!all) return;
    const FixedSum one = to_fixed(1.0);
    std::vector<UvSums> batch;
    batch.reserve(size_t(1) << 14);
    for (size_t k = 0; k < n; ++k) {
      if (all->count[k] == 0) continue;
      UvSums e;
      e.u = texels_.texels[k].uv.x, e.v = texels_.texels[k].uv.y;
      e.contacts = all->count[k];
      e.weight = weighted ? all->weight[k] : one * FixedSum(all->count[k]);
      if (direction) e.cos2 = all->cos2[k], e.sin2 = all->sin2[k];
      e.min_distance = all->min_distance[k];
      // depth = threshold - distance, rounded: the greatest depth is that of the least distance.
      e.max_depth = cfg_.threshold - e.min_distance;
      batch.push_back(e);
      if (batch.size() == batch.capacity()) {
        sink(batch);
        batch.clear();
      }
    }
    if (!batch.empty()) sink(batch);
  }

 private:
  std::shared_ptr<const Samples> owner_;
  TexelSettings cfg_;
  ScratcheeSetup setup_;
  TexelSet texels_;
  std::vector<std::vector<Box>> ref_boxes_;
  TexelJob job_;
  size_t time_count_;
};

// texel mode's contacts as a graph value: streamed or listed, and summed per texel for a histogram.
// As SourceStream, it maps the errors of the kernels it runs to the node's params.
class TexelStream final : public ContactStream, public UvSumSource {
 public:
  explicit TexelStream(std::shared_ptr<const TexelSource> source) : source_(std::move(source)) {}
  size_t time_count() const override { return source_->time_count(); }
  float threshold() const override { return source_->threshold(); }
  void stream(size_t t_begin, size_t t_end, const ContactStream::Sink& sink,
              const Progress& progress) const override {
    map_proximity_errors([&] { stream_contacts(*source_, t_begin, t_end, sink, progress); });
  }
  void uv_sums(size_t t_begin, size_t t_end, HistWeight weight, bool direction, const UvSumSource::Sink& sink,
               const std::function<void(double)>& progress) const override {
    map_proximity_errors([&] { source_->uv_sums(t_begin, t_end, weight, direction, sink, progress); });
  }

 protected:
  std::shared_ptr<const Contacts> compute_all() const override {
    return map_proximity_errors([&] { return collect_contacts(*source_, {}); });
  }

 private:
  std::shared_ptr<const TexelSource> source_;
};

// Null when there is nothing to test (no pairs); the layout is then empty.
std::shared_ptr<TexelSource> make_texel_source(const Samples& samples, std::shared_ptr<const Samples> owner,
                                               const TexelSettings& cfg) {
  validate(cfg);
  if (cfg.width < 1 || cfg.height < 1 || cfg.width > 65535 || cfg.height > 65535)
    throw ProximityError(ProximityInput::Resolution, "must be between 1 and 65535 texels on each side");
  if (samples.pair_count() == 0) return nullptr;
  if (!samples.has_scratcher_surface())
    throw ProximityError(
        ProximityInput::Samples,
        "proximity.texels needs the scratcher's surface (triangles), which this samples value does "
        "not provide (Samples::has_scratcher_surface)");
  // The texel list is at most one entry per texel of each UDIM tile the layout spans.
  {
    const TriMesh& mesh = samples.scratchee_mesh(0);
    const int set = samples.scratchee_uv_set(0);
    std::vector<char> tiles(1000, 0);
    size_t tile_count = 0;
    const auto* uvs = set >= 0 && size_t(set) < mesh.uv_sets.size() ? &mesh.uv_sets[size_t(set)] : nullptr;
    if (uvs)
      for (const glm::uvec3& t : mesh.triangles) {
        if (t.x >= uvs->size() || t.y >= uvs->size() || t.z >= uvs->size()) continue;  // checked later
        const glm::vec2 c = ((*uvs)[t.x] + (*uvs)[t.y] + (*uvs)[t.z]) / 3.f;
        const int tu = int(std::floor(c.x)), tv = int(std::floor(c.y));
        if (tu < 0 || tu >= 10 || tv < 0 || tv >= 100) continue;
        char& seen = tiles[size_t(tu + 10 * tv)];
        tile_count += seen == 0;
        seen = 1;
      }
    tile_count = std::max<size_t>(tile_count, 1);
    const double bytes = double(tile_count) * double(cfg.width) * double(cfg.height) * double(sizeof(Texel));
    refuse_over_budget(
        cfg.memory_budget, bytes, ProximityInput::Resolution, "proximity.texels",
        fmt::format("the texels of resolution {}x{} x {} UDIM tile(s)", cfg.width, cfg.height, tile_count),
        "'resolution'");
  }
  ScratcheeSetup setup = make_scratchee_setup(samples);
  const PairScratchees& scratchees = setup.scratchees;
  const ScratcheeModel& first = *scratchees.models[0];
  for (const auto& m : scratchees.models)
    if (m->mesh().triangles.size() != first.mesh().triangles.size())
      throw ProximityError(ProximityInput::Samples, "pairs give the scratchee '" + samples.pair(0).scratchee +
                                                        "' with different triangle counts");
  TexelSet texels = rasterize_texels(setup.layout->uv, setup.layout->triangles, cfg.width, cfg.height);

  std::vector<std::vector<Box>> ref_boxes(scratchees.models.size());
  for (size_t m = 0; m < scratchees.models.size(); ++m)
    if (scratchees.models[m]->rigid() && !scratchees.models[m]->reference_positions().empty())
      group_boxes(texels, scratchees.models[m]->mesh().triangles,
                  scratchees.models[m]->reference_positions().data(), ref_boxes[m]);

  const float penetration = effective_penetration(cfg);
  const float radius = cfg.side == Side::Outer ? std::max(cfg.threshold, penetration) : cfg.threshold;
  return std::make_shared<TexelSource>(std::move(owner), samples, cfg, std::move(setup), std::move(texels),
                                       std::move(ref_boxes), penetration, radius);
}

}  // namespace

ProximityResult bake_texel_contacts(const Samples& samples, const TexelSettings& cfg,
                                    const ProgressFn& progress) {
  ProximityResult result;
  auto source = make_texel_source(samples, nullptr, cfg);
  if (!source) {
    result.contacts = std::make_shared<Contacts>();
    result.contacts->threshold = cfg.threshold;
    result.layout = std::make_shared<UvLayout>();
    return result;
  }
  result.layout = source->layout();
  result.contacts = collect_contacts(*source, progress);
  return result;
}

StreamResult texel_contact_stream(std::shared_ptr<const Samples> samples, const TexelSettings& cfg) {
  StreamResult result;
  const Samples& s = *samples;
  auto source = make_texel_source(s, std::move(samples), cfg);
  if (!source) {
    result.contacts = std::make_shared<EmptyStream>(cfg.threshold, s.times().size());
    result.layout = std::make_shared<UvLayout>();
    return result;
  }
  result.layout = source->layout();
  result.contacts = std::make_shared<TexelStream>(std::move(source));
  return result;
}

}  // namespace proximity
TEXGRAPH_END_NAMESPACE  // namespace texgraph
