#include "proximity/contact_extract.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "proximity/contact_memo.h"
#include "proximity/proximity_error.h"
#include "proximity/query_order.h"
#include "proximity/scratchee_model.h"
#include "proximity/uv_islands.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace proximity {

float effective_penetration(const ProximitySettings& s) {
  return s.penetration < 0.f ? 0.5f * s.threshold : s.penetration;
}

void validate(const ProximitySettings& s) {
  if (!std::isfinite(s.threshold)) throw ProximityError(ProximityInput::Threshold, "must be a finite number");
  if (s.threshold < 0.f) throw ProximityError(ProximityInput::Threshold, "must be >= 0");
  if (!std::isfinite(s.penetration))
    throw ProximityError(ProximityInput::Penetration, "must be a finite number");
}

namespace {

constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();
constexpr size_t kBlock = size_t(1) << 16;

class FilterSource final : public ChunkSource {
 public:
  FilterSource(const Samples& s, std::shared_ptr<const Samples> owner, const ProximitySettings& settings,
               ScratcheeSetup setup)
      : owner_(std::move(owner)),
        samples(s),
        cfg(settings),
        setup_(std::move(setup)),
        scratchees(setup_.scratchees),
        island(setup_.layout->island) {
    penetration = effective_penetration(cfg);
    radius = cfg.side == Side::Outer ? std::max(cfg.threshold, penetration) : cfg.threshold;
    for (size_t p = 0; p < samples.pair_count(); ++p) queries_per_time += samples.point_count(p);
    chunk_times = cfg.chunk_times > 0 ? cfg.chunk_times : auto_chunk_times(queries_per_time);
    chunks_in_flight = cfg.chunks_in_flight;
    ChunkSource::island = &island;
    memory.budget = cfg.memory_budget;
    memory.node_type = "proximity.filter";
  }
  size_t time_count() const override { return samples.times().size(); }
  float threshold() const override { return cfg.threshold; }
  void compute(size_t t0, size_t t1, ChunkContacts& out) const override { run(t0, t1, out); }
  const std::shared_ptr<UvLayout>& layout() const { return setup_.layout; }

 private:
  std::shared_ptr<const Samples> owner_;  // may be null: the caller keeps `samples` alive

 public:
  const Samples& samples;
  const ProximitySettings cfg;

 private:
  ScratcheeSetup setup_;

 public:
  const PairScratchees& scratchees;
  const std::vector<uint32_t>& island;
  float penetration = 0;
  float radius = 0;
  size_t queries_per_time = 0;  // scratcher points of every pair

  // Contacts of points [first, first + pos.size()) of pair p at one time, appended to c in point order.
  // Queries go in spatial order, so neighbours share BVH nodes and triangles in cache; points and
  // velocities are read in that order a few queries ahead of use (each would otherwise be a cache miss
  // the traversal waits for), and kept records are put back in point order.
  void query_block(const ScratcheeCursor& cur, uint32_t p, float time, float dt, uint32_t first,
                   std::span<const glm::vec3> pos, std::span<const glm::vec3> vel,
                   HugePageVector<ContactRecord>& c) const {
    thread_local SpatialOrder order;
    thread_local std::vector<uint32_t> slot;             // point -> its record in `visited`, or kNone
    thread_local HugePageVector<ContactRecord> visited;  // kept contacts in visiting order
    const std::span<const uint32_t> visit = order(pos);
    const bool scatter = !order.identity();
    HugePageVector<ContactRecord>& out_records = scatter ? visited : c;
    if (scatter) visited.clear(), slot.assign(pos.size(), kNone);
    constexpr size_t kAhead = 8;
    for (size_t k = 0; k < visit.size(); ++k) {
      const uint32_t i = visit[k];
      if (k + kAhead < visit.size()) {
        __builtin_prefetch(&pos[visit[k + kAhead]]);
        __builtin_prefetch(&vel[visit[k + kAhead]]);
      }
      SurfaceHit hit;
      if (!cur.closest(pos[i], radius, hit)) continue;
      // The triangle's frame gives the side (outer), the tangent plane and the UV Jacobian.
      float d = hit.distance;
      if (cfg.side == Side::Both && !(d <= cfg.threshold)) continue;
      const TriangleFrame frame = cur.frame(hit.triangle);
      const glm::vec3& gn = frame.normal;
      if (cfg.side == Side::Outer) {
        const glm::vec3 n =
            cfg.normal == NormalSource::Shading ? cur.shading_normal(hit.triangle, hit.b1, hit.b2) : gn;
        d = signed_distance(d, pos[i] - hit.point, n);
      }
      if (!within(d, cfg.side, cfg.threshold, penetration)) continue;

      const glm::vec2 uv = frame.uv_at(hit.b1, hit.b2);
      const glm::vec3 v_rel = vel[i] - cur.velocity(hit.triangle, hit.b1, hit.b2, hit.point);
      const glm::vec3 v_tan = tangential(v_rel, gn);
      if (cfg.min_speed > 0.f && !(glm::length(v_tan) >= cfg.min_speed)) continue;
      const float depth = cfg.threshold - d;
      if (scatter) slot[i] = uint32_t(visited.size());
      out_records.push_back({uv, hit.point, hit.triangle, d, time, first + i, p, depth,
                             depth * glm::length(v_tan) * dt, uv_direction(frame.jacobian, v_rel, v_tan),
                             -1});
    }
    if (scatter) {
      // The kept points' records in point order, compacted in place; read that way they are
      // scattered over `visited` (megabytes: past L2), so each is prefetched well ahead.
      size_t m = 0;
      for (const uint32_t k : slot)
        if (k != kNone) slot[m++] = k;
      static constexpr size_t kAheadRecords = 32;
      const ContactRecord* v = visited.data();
      const uint32_t* from = slot.data();
      for (size_t j = 0; j < m; ++j) {
        if (j + kAheadRecords < m) __builtin_prefetch(v + from[j + kAheadRecords]);
        c.push_back(v[from[j]]);
      }
    }
  }

  void run(size_t t0, size_t t1, ChunkContacts& out) const {
    HugePageVector<ContactRecord>& c = out.records;
    reserve_chunk_records(out, queries_per_time * (t1 - t0));
    std::vector<ScratcheeCursor> cursors;
    cursors.reserve(scratchees.models.size());
    for (const auto& m : scratchees.models) cursors.emplace_back(*m, cfg.normal == NormalSource::Shading);
    // Per-thread scratch: fresh megabytes per chunk would be faulted in page by page.
    thread_local std::vector<glm::vec3> pos, vel;
    const auto& times = samples.times();
    const size_t pairs = samples.pair_count();
    for (size_t t = t0; t < t1; ++t) {
      out.run_begin.push_back(c.size());
      for (ScratcheeCursor& cur : cursors) cur.seek(t);
      const float time = float(times[t]);
      const float dt = float(sample_interval(times, t));
      for (size_t p = 0; p < pairs; ++p) {
        const ScratcheeCursor& cur = cursors[scratchees.model_of_pair[p]];
        samples.scratcher_points(p, t, pos, vel);
        if (vel.size() != pos.size())
          throw ProximityError(ProximityInput::Samples, "scratcher '" + samples.pair(p).scratcher + "': " +
                                                            std::to_string(pos.size()) + " points but " +
                                                            std::to_string(vel.size()) + " velocities");
        // Blocks of at most kBlock points: a block's points, velocities and records stay within a few
        // megabytes while they are read out of order.
        for (size_t b0 = 0; b0 < pos.size(); b0 += kBlock) {
          const size_t n = std::min(kBlock, pos.size() - b0);
          query_block(cur, uint32_t(p), time, dt, uint32_t(b0), std::span(pos).subspan(b0, n),
                      std::span(vel).subspan(b0, n), c);
        }
      }
      reserve_for_chunk(out, t - t0 + 1, t1 - t0);
      if (t > t0) {
        const size_t k = t - t0;
        link_runs(c, out.run_begin[k - 1], out.run_begin[k], out.run_begin[k], c.size(), island);
      }
    }
    out.run_begin.push_back(c.size());
  }
};

}  // namespace

namespace {

std::shared_ptr<FilterSource> make_filter_source(const Samples& samples, std::shared_ptr<const Samples> owner,
                                                 const ProximitySettings& cfg) {
  validate(cfg);
  return std::make_shared<FilterSource>(samples, std::move(owner), cfg, make_scratchee_setup(samples));
}

}  // namespace

ProximityResult filter_contacts(const Samples& samples, const ProximitySettings& cfg,
                                const ProgressFn& progress) {
  validate(cfg);
  ProximityResult result;
  if (samples.pair_count() == 0) {
    result.contacts = std::make_shared<Contacts>();
    result.contacts->threshold = cfg.threshold;
    result.layout = std::make_shared<UvLayout>();
    return result;
  }
  auto source = make_filter_source(samples, nullptr, cfg);
  result.layout = source->layout();
  result.contacts = collect_contacts(*source, progress);
  return result;
}

StreamResult filter_contact_stream(std::shared_ptr<const Samples> samples, const ProximitySettings& cfg) {
  validate(cfg);
  StreamResult result;
  if (samples->pair_count() == 0) {
    result.contacts = std::make_shared<EmptyStream>(cfg.threshold, samples->times().size());
    result.layout = std::make_shared<UvLayout>();
    return result;
  }
  const Samples& s = *samples;
  auto source = make_filter_source(s, std::move(samples), cfg);
  result.layout = source->layout();
  result.contacts = std::make_shared<SourceStream>(std::move(source));
  return result;
}

}  // namespace proximity
TEXGRAPH_END_NAMESPACE  // namespace texgraph
