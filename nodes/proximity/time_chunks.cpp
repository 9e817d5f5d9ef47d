#include "proximity/time_chunks.h"

#include <sys/mman.h>
#include <tbb/parallel_pipeline.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>

#include "texgraph/node.h"

namespace texgraph::proximity {

namespace {

// Contact arrays reach hundreds of MB (texel mode: 6.9M contacts, 414 MB), and the kernel's first-touch
// faults on 4 KiB pages were a tenth of the run (perf). Asking for transparent huge pages on the
// untouched capacity cuts the faults 512-fold where the kernel allows it (THP "madvise" or "always");
// elsewhere the hint is ignored. Results never depend on it.
void advise_huge_pages(const void* data, size_t bytes) {
  constexpr uintptr_t kHuge = uintptr_t(2) << 20;
  if (bytes < 2 * kHuge) return;
  const uintptr_t begin = (reinterpret_cast<uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
  const uintptr_t end = (reinterpret_cast<uintptr_t>(data) + bytes) & ~(kHuge - 1);
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

template <class T>
void grow(std::vector<T>& v, size_t n) {
  if (n <= v.capacity()) return;
  std::vector<T> bigger;
  bigger.reserve(n);
  advise_huge_pages(bigger.data(), n * sizeof(T));
  bigger.insert(bigger.end(), v.begin(), v.end());
  v.swap(bigger);
}

// The output's fresh pages were faulted in one trap at a time by the merge's copy (a fifth of the run
// on a 20k-triangle plate, most of it the hypervisor's trap cost). Populating the range about to be
// written in one call per array batches those faults in the kernel. Older kernels reject the advice
// (EINVAL) and the pages fault in as before: results never depend on it.
template <class T>
void populate_tail(std::vector<T>& v, size_t extra) {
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

void grow(Contacts& c, size_t n) {
  grow(c.uv, n), grow(c.position, n), grow(c.triangle, n), grow(c.distance, n), grow(c.time, n);
  grow(c.point_id, n), grow(c.pair, n), grow(c.depth, n), grow(c.wear, n), grow(c.direction, n);
  grow(c.previous, n);
}

}  // namespace

void ChunkContacts::clear() {
  first_time = 0;
  run_begin.clear();
  Contacts& c = contacts;
  c.uv.clear(), c.position.clear(), c.triangle.clear(), c.distance.clear(), c.time.clear();
  c.point_id.clear(), c.pair.clear(), c.depth.clear(), c.wear.clear(), c.direction.clear(),
      c.previous.clear();
}

void stream_time_chunks(size_t time_count, size_t chunk_times, size_t chunks_in_flight,
                        const std::function<void(size_t, size_t, ChunkContacts&)>& compute,
                        const std::function<void(ChunkContacts&)>& merge, const ProgressFn& progress) {
  chunk_times = std::max<size_t>(chunk_times, 1);
  const size_t chunks = (time_count + chunk_times - 1) / chunk_times;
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
        const size_t t0 = c * chunk_times;
        const size_t t1 = std::min(time_count, t0 + chunk_times);
        compute(t0, t1, *buf);
        buf->first_time = t0;
        return buf;
      }) & tbb::make_filter<ChunkContacts*, void>(tbb::filter_mode::serial_in_order, [&](ChunkContacts* buf) {
        const size_t done = buf->first_time / chunk_times + 1;
        merge(*buf);
        {
          std::lock_guard lock(pool_mutex);
          pool.push_back(buf);
        }
        if (progress) progress(double(done) / double(chunks));
      }));
}

void reserve_for_chunk(ChunkContacts& chunk, size_t done, size_t total) {
  const size_t n = chunk.contacts.size();
  if (n == 0 || done >= total) return;
  const size_t projected = n / done * total + n / 4 + 16;
  if (chunk.contacts.uv.capacity() < projected) grow(chunk.contacts, projected);
}

void link_runs(Contacts& c, size_t prev_begin, size_t prev_end, size_t cur_begin, size_t cur_end,
               const std::vector<uint32_t>& island) {
  auto key = [&](size_t i) { return (uint64_t(c.pair[i]) << 32) | c.point_id[i]; };
  size_t i = prev_begin;
  for (size_t j = cur_begin; j < cur_end; ++j) {
    const uint64_t kj = key(j);
    while (i < prev_end && key(i) < kj) ++i;
    if (i == prev_end) break;
    if (key(i) == kj && island[c.triangle[i]] == island[c.triangle[j]]) c.previous[j] = int32_t(i);
  }
}

void ChunkMerger::operator()(ChunkContacts& chunk) {
  if (chunk.run_begin.size() < 2) return;
  const size_t base = out_.size();
  if (base + chunk.contacts.size() > size_t(std::numeric_limits<int32_t>::max()))
    throw NodeError("threshold",
                    "more than 2^31 contacts (Contacts::previous is 32-bit): lower the threshold or "
                    "sample fewer points or times");
  if (base == 0) {
    const float threshold = out_.threshold;
    out_ = std::move(chunk.contacts);
    out_.threshold = threshold;
  } else {
    const size_t need = base + chunk.contacts.size();
    if (need > out_.uv.capacity()) {
      // Grow to well beyond the projected total: each regrowth copies everything, while capacity
      // that is never written costs address space only.
      const size_t times_done = chunk.first_time + chunk.run_begin.size() - 1;
      const double per_time = double(need) / double(std::max<size_t>(times_done, 1));
      const size_t projected = size_t(per_time * double(time_count_) * 1.5) + 1024;
      grow(out_, std::max({2 * need, projected, 2 * out_.uv.capacity()}));
    }
    populate_tail(out_, chunk.contacts.size());
    out_.append(chunk.contacts);
  }
  const size_t runs = chunk.run_begin.size() - 1;
  if (island_ && last_time_ != SIZE_MAX && last_time_ + 1 == chunk.first_time)
    link_runs(out_, last_begin_, last_end_, base + chunk.run_begin[0], base + chunk.run_begin[1], *island_);
  last_begin_ = base + chunk.run_begin[runs - 1];
  last_end_ = base + chunk.run_begin[runs];
  last_time_ = chunk.first_time + runs - 1;
}

}  // namespace texgraph::proximity
