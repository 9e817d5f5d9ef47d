#pragma once
// Row-parallel loops with an explicit thread count, like OIIO's `nthreads` argument: 0 = TBB's default
// concurrency, 1 = run on the calling thread (handy in tests), N = an arena of N threads.
// Kernels split work into chunks whose layout depends only on the image, never on the thread count, so
// results are byte-identical for any `threads`.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cstddef>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {

template <class F>
void run_with_threads(int threads, F&& f) {
  if (threads > 0) {
    tbb::task_arena arena(threads);
    arena.execute(f);
  } else {
    f();
  }
}

// Calls f(begin, end) on disjoint sub-ranges of [begin, end), at most `grain` items each.
template <class F>
void parallel_ranges(int64_t begin, int64_t end, int threads, int64_t grain, F&& f) {
  if (end <= begin) return;
  grain = std::max<int64_t>(grain, 1);
  if (threads == 1 || end - begin <= grain) {
    for (int64_t b = begin; b < end; b += grain) f(b, std::min(end, b + grain));
    return;
  }
  run_with_threads(threads, [&] {
    tbb::parallel_for(
        tbb::blocked_range<int64_t>(begin, end, grain),
        [&](const tbb::blocked_range<int64_t>& r) { f(r.begin(), r.end()); }, tbb::simple_partitioner());
  });
}

// Rows [y0, y1) in chunks of `grain` rows: f(ya, yb).
template <class F>
void parallel_rows(int y0, int y1, int threads, F&& f, int grain = 16) {
  parallel_ranges(y0, y1, threads, grain, [&](int64_t a, int64_t b) { f(int(a), int(b)); });
}

// Fixed chunks [i*chunk, min(n,(i+1)*chunk)) processed in parallel: f(chunk_index, begin, end).
// The chunk layout depends on n and chunk only, so per-chunk partial results combined in chunk order
// give the same answer for any thread count.
template <class F>
void parallel_chunks(size_t n, size_t chunk, int threads, F&& f) {
  if (n == 0) return;
  const size_t count = (n + chunk - 1) / chunk;
  parallel_ranges(0, int64_t(count), threads, 1, [&](int64_t a, int64_t b) {
    for (int64_t i = a; i < b; ++i) {
      const size_t lo = size_t(i) * chunk;
      f(size_t(i), lo, std::min(n, lo + chunk));
    }
  });
}

inline size_t chunk_count(size_t n, size_t chunk) { return (n + chunk - 1) / chunk; }

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
