#pragma once
// Streams sampled times in fixed chunks: a wave of chunks runs in parallel (tbb::parallel_for), then
// the wave's results are merged in time order on the calling thread before the next wave starts.
// Chunk boundaries depend only on the chunk size, never on the thread count, so results are
// identical for any number of threads; only one wave's results exist beside the output (bounded memory).
#include <cstddef>
#include <functional>
#include <vector>

#include "texgraph/contacts.h"

namespace texgraph::proximity {

struct ChunkContacts {
  size_t first_time = 0;
  Contacts contacts;
  std::vector<size_t> run_begin;  // contacts of time first_time + k are [run_begin[k], run_begin[k+1])
};

using ProgressFn = std::function<void(double)>;  // called on the calling thread between waves; may throw

// compute(t0, t1) -> contacts of times [t0, t1); merge(chunk) called in time order.
void stream_time_chunks(size_t time_count, size_t chunk_times, size_t chunks_per_wave,
                        const std::function<ChunkContacts(size_t, size_t)>& compute,
                        const std::function<void(ChunkContacts&&)>& merge, const ProgressFn& progress);

// Links each contact of run `cur` to the contact of the same (pair, point_id) in run `prev` when
// both lie on the same UV island: previous[j] = i. Runs are sorted by (pair, point_id). Indices
// are positions in `c`.
void link_runs(Contacts& c, size_t prev_begin, size_t prev_end, size_t cur_begin, size_t cur_end,
               const std::vector<uint32_t>& island);

// Merges chunks into one Contacts, linking the first run of each chunk to the last run of the one
// before it (runs inside a chunk are linked by the chunk itself).
class ChunkMerger {
 public:
  ChunkMerger(Contacts& out, const std::vector<uint32_t>* island) : out_(out), island_(island) {}
  void operator()(ChunkContacts&& chunk);

 private:
  Contacts& out_;
  const std::vector<uint32_t>* island_;  // nullptr: no linking
  size_t last_begin_ = 0, last_end_ = 0, last_time_ = SIZE_MAX;
};

}  // namespace texgraph::proximity
