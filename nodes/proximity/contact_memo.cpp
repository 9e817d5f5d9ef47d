#include "proximity/contact_memo.h"

#include <tbb/task_arena.h>

#include <algorithm>

namespace texgraph::proximity {
namespace {

// What a copy of the chunk occupies: each array is allocated to its size, and one of 1 MiB or more is
// mapped in 2 MiB pages.
size_t copy_bytes(const Contacts& c) {
  const size_t n = c.size();
  size_t total = sizeof(Contacts);
  for (size_t element : {8, 12, 4, 4, 4, 4, 4, 4, 4, 8, 4}) {
    size_t bytes = n * element;
    if (bytes >= huge_pages::kMinBytes && huge_pages::enabled())
      bytes = (bytes + (2u << 20) - 1) & ~size_t((2u << 20) - 1);
    total += bytes;
  }
  return total;
}

}  // namespace

size_t ContactMemo::bound_for_budget(uint64_t memory_budget) {
  constexpr uint64_t kMax = uint64_t(256) << 20;
  return size_t(std::min(kMax, memory_budget / 8));
}

void ContactMemo::stream_all(const ChunkSource& source, const ContactStream::Sink& sink,
                             const ProgressFn& progress) const {
  bool computed_here = false;
  tbb::collaborative_call_once(once_, [&] {
    computed_here = true;
    chunks_.clear();
    size_t bytes = 0;
    bool keep = max_bytes_ > 0;
    // Isolated: while it waits for its chunks this thread must not take up another consumer's task,
    // which would wait on once_ from inside it.
    tbb::this_task_arena::isolate([&] {
      stream_contacts(
          source, 0, source.time_count(),
          [&](const Contacts& chunk, size_t first) {
            if (keep) {
              bytes += copy_bytes(chunk);
              if (bytes > max_bytes_) {
                keep = false;
                std::vector<Chunk>().swap(chunks_);
              } else {
                chunks_.push_back({chunk, first});
              }
            }
            sink(chunk, first);
          },
          progress);
    });
    complete_ = keep;
    kept_bytes_.store(keep ? bytes : 0, std::memory_order_relaxed);
  });
  if (computed_here) return;
  if (!complete_) {
    stream_contacts(source, 0, source.time_count(), sink, progress);
    return;
  }
  for (size_t i = 0; i < chunks_.size(); ++i) {
    if (progress) progress(double(i) / double(chunks_.size()));
    sink(chunks_[i].contacts, chunks_[i].first);
  }
  if (progress) progress(1.0);
}

}  // namespace texgraph::proximity
