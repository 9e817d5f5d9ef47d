#include "proximity/contact_memo.h"

#include <tbb/task_arena.h>

#include <algorithm>
#include <exception>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace proximity {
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
  constexpr uint64_t kMax = uint64_t(64) << 20;
  return size_t(std::min(kMax, memory_budget / 8));
}

void ContactMemo::stream_all(const ChunkSource& source, const ContactStream::Sink& sink,
                             const ProgressFn& progress) const {
  bool computed_here = false;
  std::exception_ptr error;
  tbb::collaborative_call_once(once_, [&] {
    computed_here = true;
    chunks_.clear();
    size_t bytes = 0;
    bool keep = max_bytes_ > 0;
    // Isolated: while it waits for its chunks this thread must not take up another consumer's task,
    // which would wait on once_ from inside it.
    // A failure (the search's, or this consumer's sink's) ends the once normally, with nothing kept: an
    // exception leaving collaborative_call_once crashes oneTBB 2021.8 while it cancels the waiters.
    // The others then stream on their own, and meet the same error if it is the search's.
    try {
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
    } catch (...) {
      error = std::current_exception();
      keep = false;
      std::vector<Chunk>().swap(chunks_);
    }
    complete_.store(keep, std::memory_order_release);
    kept_bytes_.store(keep ? bytes : 0, std::memory_order_relaxed);
  });
  if (error) std::rethrow_exception(error);
  if (computed_here) return;
  if (!complete_.load(std::memory_order_acquire)) {
    stream_contacts(source, 0, source.time_count(), sink, progress);
    return;
  }
  for (size_t i = 0; i < chunks_.size(); ++i) {
    if (progress) progress(double(i) / double(chunks_.size()));
    sink(chunks_[i].contacts, chunks_[i].first);
  }
  if (progress) progress(1.0);
}

std::shared_ptr<Contacts> ContactMemo::joined(float threshold) const {
  if (!complete_.load(std::memory_order_acquire)) return nullptr;
  auto all = std::make_shared<Contacts>();
  all->threshold = threshold;
  size_t n = 0;
  for (const Chunk& c : chunks_) n += c.contacts.size() - c.first;
  all->reserve(n);
  // A chunk's entries before `first` are the last entries already joined (the previous chunk's last
  // sampled time, or none), so chunk index j is output index size - first + j for every j: its own
  // entries go to the end and its links, into the carried entries too, shift by the same amount.
  for (const Chunk& c : chunks_) {
    const Contacts& k = c.contacts;
    const size_t base = all->size(), first = c.first, m = k.size();
    const int64_t shift = int64_t(base) - int64_t(first);
    auto cat = [&](auto& a, const auto& b) {
      a.insert(a.end(), b.begin() + int64_t(first), b.begin() + int64_t(m));
    };
    cat(all->uv, k.uv), cat(all->position, k.position), cat(all->triangle, k.triangle);
    cat(all->distance, k.distance), cat(all->time, k.time), cat(all->point_id, k.point_id);
    cat(all->pair, k.pair), cat(all->depth, k.depth), cat(all->wear, k.wear),
        cat(all->direction, k.direction);
    for (size_t j = first; j < m; ++j) {
      const int32_t p = k.previous[j];
      all->previous.push_back(p < 0 ? -1 : int32_t(int64_t(p) + shift));
    }
  }
  return all;
}

}  // namespace proximity
TEXGRAPH_END_NAMESPACE  // namespace texgraph
