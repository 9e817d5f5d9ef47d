#include "proximity/time_chunks.h"

#include <fmt/format.h>
#include <sys/mman.h>
#include <tbb/parallel_pipeline.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>

#include "texgraph/node.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace proximity {

namespace {

// The output's fresh pages would be faulted in one trap at a time by the merge's writes (most of the
// cost the hypervisor's, on VMs with software-managed page tables). Populating the range about to be
// written in one call per array batches those faults in the kernel (2 MiB at a time on huge pages).
// Older kernels reject the advice (EINVAL) and the pages fault in as before: results never depend on it.
template <class T, class A>
void populate_tail(std::vector<T, A>& v, size_t extra) {
  constexpr uintptr_t kPage = 4096;
  const uintptr_t begin = (reinterpret_cast<uintptr_t>(v.data() + v.size()) + kPage - 1) & ~(kPage - 1);
  const uintptr_t end =
      reinterpret_cast<uintptr_t>(v.data() + std::min(v.capacity(), v.size() + extra)) & ~(kPage - 1);
#ifdef MADV_POPULATE_WRITE
  if (end > begin + 16 * kPage) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_POPULATE_WRITE);
#endif
}

void populate_tail(Contacts& c, size_t n) {
  populate_tail(c.uv, n), populate_tail(c.position, n), populate_tail(c.triangle, n);
  populate_tail(c.distance, n), populate_tail(c.time, n), populate_tail(c.point_id, n);
  populate_tail(c.pair, n), populate_tail(c.depth, n), populate_tail(c.wear, n);
  populate_tail(c.direction, n), populate_tail(c.previous, n);
}

}  // namespace

void ChunkContacts::clear() {
  first_time = 0;
  run_begin.clear();
  records.clear();
}

void stream_time_chunks(size_t t_begin, size_t t_end, size_t chunk_times, size_t chunks_in_flight,
                        const std::function<void(size_t, size_t, ChunkContacts&)>& compute,
                        const std::function<void(ChunkContacts&)>& merge, const ProgressFn& progress) {
  chunk_times = std::max<size_t>(chunk_times, 1);
  const size_t span = t_end > t_begin ? t_end - t_begin : 0;
  const size_t chunks = (span + chunk_times - 1) / chunk_times;
  if (chunks == 0) return;
  if (chunks_in_flight == 0) chunks_in_flight = 2 * size_t(tbb::this_task_arena::max_concurrency()) + 2;
  // Buffers go back to the pool after merging, so their pages are reused by later chunks. They are owned
  // here, not by the tokens in flight: a cancelled pipeline (an exception in compute, merge or progress)
  // drops its tokens without running the later stages.
  std::mutex pool_mutex;
  std::vector<std::unique_ptr<ChunkContacts>> owned;
  std::vector<ChunkContacts*> pool;
  size_t next = 0;
  tbb::parallel_pipeline(
      chunks_in_flight,
      tbb::make_filter<void, size_t>(tbb::filter_mode::serial_in_order, [&](tbb::flow_control& fc) -> size_t {
        if (next == chunks) {
          fc.stop();
          return 0;
        }
        return next++;
      }) & tbb::make_filter<size_t, ChunkContacts*>(tbb::filter_mode::parallel, [&](size_t c) {
        ChunkContacts* buf = nullptr;
        {
          std::lock_guard lock(pool_mutex);
          if (!pool.empty()) {
            buf = pool.back();
            pool.pop_back();
          } else {
            owned.push_back(std::make_unique<ChunkContacts>());
            buf = owned.back().get();
          }
        }
        buf->clear();
        const size_t t0 = t_begin + c * chunk_times;
        const size_t t1 = std::min(t_end, t0 + chunk_times);
        compute(t0, t1, *buf);
        buf->first_time = t0;
        return buf;
      }) & tbb::make_filter<ChunkContacts*, void>(tbb::filter_mode::serial_in_order, [&](ChunkContacts* buf) {
        const size_t done = (buf->first_time - t_begin) / chunk_times + 1;
        merge(*buf);
        {
          std::lock_guard lock(pool_mutex);
          pool.push_back(buf);
        }
        if (progress) progress(double(done) / double(chunks));
      }));
}

size_t auto_chunk_times(size_t queries_per_time) {
  constexpr size_t kQueriesPerChunk = size_t(1) << 16;
  return std::clamp<size_t>(kQueriesPerChunk / std::max<size_t>(queries_per_time, 1), 1, 64);
}

void reserve_chunk_records(ChunkContacts& chunk, size_t queries) {
  constexpr size_t kMaxRecords = size_t(1) << 20;  // 64 MiB of address space
  const size_t n = std::min(queries, kMaxRecords);
  if (chunk.records.capacity() < n) chunk.records.reserve(n);
}

void reserve_for_chunk(ChunkContacts& chunk, size_t done, size_t total) {
  const size_t n = chunk.size();
  if (n == 0 || done >= total) return;
  const size_t projected = n / done * total + n / 4 + 16;
  // Geometric growth: the projection rises as the chunk's contacts do, and each regrowth copies them all.
  const size_t capacity = chunk.records.capacity();
  if (capacity < projected)
    chunk.records.reserve(std::max(projected + projected / 4, capacity + capacity / 2));
}

namespace {

// key(i) for the previous run and key(j) for the current one are (pair << 32 | point_id), ascending.
template <class Key, class SameIsland, class Link>
void link_sorted_runs(size_t prev_begin, size_t prev_end, size_t cur_begin, size_t cur_end, Key key,
                      SameIsland same_island, Link link) {
  size_t i = prev_begin;
  for (size_t j = cur_begin; j < cur_end; ++j) {
    const uint64_t kj = key(j);
    while (i < prev_end && key(i) < kj) ++i;
    if (i == prev_end) break;
    if (key(i) == kj && same_island(i, j)) link(i, j);
  }
}

}  // namespace

void link_runs(Contacts& c, size_t prev_begin, size_t prev_end, size_t cur_begin, size_t cur_end,
               const std::vector<uint32_t>& island) {
  link_sorted_runs(
      prev_begin, prev_end, cur_begin, cur_end,
      [&](size_t i) { return (uint64_t(c.pair[i]) << 32) | c.point_id[i]; },
      [&](size_t i, size_t j) { return island[c.triangle[i]] == island[c.triangle[j]]; },
      [&](size_t i, size_t j) { c.previous[j] = int32_t(i); });
}

void link_runs(std::span<ContactRecord> r, size_t prev_begin, size_t prev_end, size_t cur_begin,
               size_t cur_end, const std::vector<uint32_t>& island) {
  link_sorted_runs(
      prev_begin, prev_end, cur_begin, cur_end,
      [&](size_t i) { return (uint64_t(r[i].pair) << 32) | r[i].point_id; },
      [&](size_t i, size_t j) { return island[r[i].triangle] == island[r[j].triangle]; },
      [&](size_t i, size_t j) { r[j].previous = int32_t(i); });
}

void ChunkMerger::operator()(ChunkContacts& chunk) {
  if (chunk.run_begin.size() < 2) return;
  const size_t base = out_.size();
  const size_t n = chunk.size();
  if (base + n > size_t(std::numeric_limits<int32_t>::max()))
    throw ProximityError(ProximityInput::Threshold,
                         "more than 2^31 contacts (Contacts::previous is 32-bit): lower the threshold or "
                         "sample fewer points or times");
  const size_t need = base + n;
  if (need > out_.uv.capacity()) {
    // Grow to well beyond the projected total: each regrowth copies everything, while capacity
    // that is never written costs address space only.
    const size_t times_done = chunk.first_time + chunk.run_begin.size() - 1;
    const double per_time = double(need) / double(std::max<size_t>(times_done, 1));
    const size_t projected = size_t(per_time * double(time_count_) * 1.5) + 1024;
    constexpr double kBytesPerContact = sizeof(glm::vec2) * 2 + sizeof(glm::vec3) + sizeof(float) * 5 +
                                        sizeof(uint32_t) * 3 + sizeof(int32_t);
    const double expected = per_time * double(time_count_);
    refuse_over_budget(memory_.budget, expected * kBytesPerContact, memory_.input, memory_.node_type,
                       fmt::format("about {:.3g} contacts (projected from {:.3g} per sampled time over {} "
                                   "times)",
                                   expected, per_time, time_count_),
                       memory_.lower);
    out_.reserve(std::max({2 * need, projected, 2 * out_.uv.capacity()}));
  }
  populate_tail(out_, n);
  out_.resize(need);
  // Transpose the chunk's records into the arrays; chunk-local links become output indices.
  Contacts& c = out_;
  const ContactRecord* r = chunk.records.data();
  for (size_t k = 0; k < n; ++k) {
    const size_t i = base + k;
    c.uv[i] = r[k].uv, c.position[i] = r[k].position, c.triangle[i] = r[k].triangle;
    c.distance[i] = r[k].distance, c.time[i] = r[k].time, c.point_id[i] = r[k].point_id;
    c.pair[i] = r[k].pair, c.depth[i] = r[k].depth, c.wear[i] = r[k].wear, c.direction[i] = r[k].direction;
    c.previous[i] = r[k].previous < 0 ? -1 : r[k].previous + int32_t(base);
  }
  const size_t runs = chunk.run_begin.size() - 1;
  if (island_ && last_time_ != SIZE_MAX && last_time_ + 1 == chunk.first_time)
    link_runs(out_, last_begin_, last_end_, base + chunk.run_begin[0], base + chunk.run_begin[1], *island_);
  last_begin_ = base + chunk.run_begin[runs - 1];
  last_end_ = base + chunk.run_begin[runs];
  last_time_ = chunk.first_time + runs - 1;
}

std::shared_ptr<Contacts> collect_contacts(const ChunkSource& source, const ProgressFn& progress) {
  auto out = std::make_shared<Contacts>();
  out->threshold = source.threshold();
  ChunkMerger merge(*out, source.island, source.time_count(), source.memory);
  stream_time_chunks(
      0, source.time_count(), source.chunk_times, source.chunks_in_flight,
      [&](size_t t0, size_t t1, ChunkContacts& c) { source.compute(t0, t1, c); },
      [&](ChunkContacts& c) { merge(c); }, progress);
  return out;
}

namespace {

void append_records(Contacts& c, const ContactRecord* r, size_t n) {
  const size_t base = c.size();
  c.resize(base + n);
  for (size_t k = 0; k < n; ++k) {
    const size_t i = base + k;
    c.uv[i] = r[k].uv, c.position[i] = r[k].position, c.triangle[i] = r[k].triangle;
    c.distance[i] = r[k].distance, c.time[i] = r[k].time, c.point_id[i] = r[k].point_id;
    c.pair[i] = r[k].pair, c.depth[i] = r[k].depth, c.wear[i] = r[k].wear, c.direction[i] = r[k].direction;
    c.previous[i] = r[k].previous < 0 ? -1 : r[k].previous + int32_t(base);
  }
}

// Copies entries [b, e) of `from` to `to` (cleared), without their links: they only start strokes.
void copy_run(const Contacts& from, size_t b, size_t e, Contacts& to) {
  to.resize(0);
  to.resize(e - b);
  std::copy(from.uv.begin() + std::ptrdiff_t(b), from.uv.begin() + std::ptrdiff_t(e), to.uv.begin());
  std::copy(from.position.begin() + std::ptrdiff_t(b), from.position.begin() + std::ptrdiff_t(e),
            to.position.begin());
  std::copy(from.triangle.begin() + std::ptrdiff_t(b), from.triangle.begin() + std::ptrdiff_t(e),
            to.triangle.begin());
  std::copy(from.distance.begin() + std::ptrdiff_t(b), from.distance.begin() + std::ptrdiff_t(e),
            to.distance.begin());
  std::copy(from.time.begin() + std::ptrdiff_t(b), from.time.begin() + std::ptrdiff_t(e), to.time.begin());
  std::copy(from.point_id.begin() + std::ptrdiff_t(b), from.point_id.begin() + std::ptrdiff_t(e),
            to.point_id.begin());
  std::copy(from.pair.begin() + std::ptrdiff_t(b), from.pair.begin() + std::ptrdiff_t(e), to.pair.begin());
  std::copy(from.depth.begin() + std::ptrdiff_t(b), from.depth.begin() + std::ptrdiff_t(e), to.depth.begin());
  std::copy(from.wear.begin() + std::ptrdiff_t(b), from.wear.begin() + std::ptrdiff_t(e), to.wear.begin());
  std::copy(from.direction.begin() + std::ptrdiff_t(b), from.direction.begin() + std::ptrdiff_t(e),
            to.direction.begin());
  std::fill(to.previous.begin(), to.previous.end(), -1);
}

}  // namespace

void stream_contacts(const ChunkSource& source, size_t t_begin, size_t t_end, const ContactStream::Sink& sink,
                     const ProgressFn& progress) {
  t_end = std::min(t_end, source.time_count());
  if (t_begin >= t_end) return;
  // With strokes, the time before t_begin is computed too: its contacts start the strokes of t_begin.
  const size_t first_time = source.island && t_begin > 0 ? t_begin - 1 : t_begin;
  Contacts chunk, before;  // reused: their pages stay mapped from chunk to chunk
  chunk.threshold = before.threshold = source.threshold();
  size_t before_time = SIZE_MAX;  // the sampled time of `before`'s contacts
  stream_time_chunks(
      first_time, t_end, source.chunk_times, source.chunks_in_flight,
      [&](size_t t0, size_t t1, ChunkContacts& c) { source.compute(t0, t1, c); },
      [&](ChunkContacts& c) {
        const size_t runs = c.run_begin.size() - 1;
        if (runs == 0) return;
        const bool linked = source.island && before_time != SIZE_MAX && before_time + 1 == c.first_time;
        const size_t carried = linked ? before.size() : 0;
        chunk.resize(0);
        if (carried > 0) chunk.append(before);
        append_records(chunk, c.records.data(), c.size());
        if (linked)
          link_runs(chunk, 0, carried, carried + c.run_begin[0], carried + c.run_begin[1], *source.island);
        // Times before t_begin are context only.
        const size_t context_runs = c.first_time < t_begin ? std::min(runs, t_begin - c.first_time) : 0;
        const size_t first = carried + c.run_begin[context_runs];
        if (first < chunk.size()) sink(chunk, first);
        if (source.island) {
          copy_run(chunk, carried + c.run_begin[runs - 1], carried + c.run_begin[runs], before);
          before_time = c.first_time + runs - 1;
        }
      },
      progress);
}

}  // namespace proximity
TEXGRAPH_END_NAMESPACE  // namespace texgraph
