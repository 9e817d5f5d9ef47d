#include "proximity/time_chunks.h"

#include <tbb/parallel_for.h>

#include <algorithm>

namespace texgraph::proximity {

void stream_time_chunks(size_t time_count, size_t chunk_times, size_t chunks_per_wave,
                        const std::function<ChunkContacts(size_t, size_t)>& compute,
                        const std::function<void(ChunkContacts&&)>& merge, const ProgressFn& progress) {
  chunk_times = std::max<size_t>(chunk_times, 1);
  chunks_per_wave = std::max<size_t>(chunks_per_wave, 1);
  const size_t chunks = (time_count + chunk_times - 1) / chunk_times;
  for (size_t w0 = 0; w0 < chunks; w0 += chunks_per_wave) {
    const size_t w1 = std::min(chunks, w0 + chunks_per_wave);
    std::vector<ChunkContacts> wave(w1 - w0);
    tbb::parallel_for(size_t(0), w1 - w0, [&](size_t k) {
      const size_t t0 = (w0 + k) * chunk_times, t1 = std::min(time_count, t0 + chunk_times);
      wave[k] = compute(t0, t1);
      wave[k].first_time = t0;
    });
    for (ChunkContacts& c : wave) {
      merge(std::move(c));
      c = ChunkContacts{};  // free as we go
    }
    if (progress) progress(double(w1) / double(chunks));
  }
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

void ChunkMerger::operator()(ChunkContacts&& chunk) {
  if (chunk.run_begin.size() < 2) return;
  const size_t base = out_.size();
  if (base == 0) {
    const float threshold = out_.threshold;
    out_ = std::move(chunk.contacts);
    out_.threshold = threshold;
  } else {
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
