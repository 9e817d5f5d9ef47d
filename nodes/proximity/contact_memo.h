#pragma once
// The streamed contacts of every sampled time, kept for the next consumer while they fit in a bound.
// Two histograms of the same contacts (counts and depths) would otherwise run the proximity search
// twice: the first consumer computes the chunks and keeps copies, the others replay them. Beyond the
// bound the copies are dropped and every consumer streams on its own, so memory stays bounded
// whatever the frame count. A replay hands the same chunks in the same order, so results are the same
// bytes for any thread count and any order the consumers run in.
#include <tbb/collaborative_call_once.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "proximity/time_chunks.h"
#include "texgraph/domain/contacts.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace proximity {

class ContactMemo {
 public:
  explicit ContactMemo(size_t max_bytes) : max_bytes_(max_bytes) {}
  // All of `source`'s sampled times to `sink`, as stream_contacts(source, 0, time_count) gives them.
  // Concurrent callers wait for the first, helping it compute (no thread idles, none deadlocks).
  void stream_all(const ChunkSource& source, const ContactStream::Sink& sink,
                  const ProgressFn& progress) const;
  // The whole list, as collect_contacts(source) gives it, joined from the kept chunks; null until a
  // stream of every time has completed within the bound.
  std::shared_ptr<Contacts> joined(float threshold) const;
  // Bytes the kept chunks hold (0 before the first stream, and when they did not fit).
  size_t byte_size() const { return kept_bytes_.load(std::memory_order_relaxed); }
  // 64 MiB, or an eighth of the budget when that is less: the default graph's contacts (about 10 MB)
  // fit, and a long animation's stream adds at most this much to its peak memory.
  static size_t bound_for_budget(uint64_t memory_budget);

 private:
  struct Chunk {
    Contacts contacts;
    size_t first = 0;
  };
  size_t max_bytes_;
  mutable tbb::collaborative_once_flag once_;
  mutable std::vector<Chunk> chunks_;  // written once, under once_; read-only afterwards
  mutable std::atomic<bool> complete_{false};
  mutable std::atomic<size_t> kept_bytes_{0};
};

// A ChunkSource as a graph value: consumers stream it or materialize it. Streams of every sampled time
// share one computation through a ContactMemo bounded by a share of the source's memory budget.
class SourceStream final : public ContactStream {
 public:
  explicit SourceStream(std::shared_ptr<const ChunkSource> source)
      : source_(std::move(source)), memo_(ContactMemo::bound_for_budget(source_->memory.budget)) {}
  size_t time_count() const override { return source_->time_count(); }
  float threshold() const override { return source_->threshold(); }
  void stream(size_t t_begin, size_t t_end, const Sink& sink, const Progress& progress) const override {
    map_proximity_errors([&] {
      if (t_begin == 0 && t_end >= time_count())
        memo_.stream_all(*source_, sink, progress);
      else
        stream_contacts(*source_, t_begin, t_end, sink, progress);
    });
  }
  size_t byte_size() const override { return ContactStream::byte_size() + memo_.byte_size(); }

 protected:
  // A list wanted after the consumers streamed (a watch keeps every value) is joined from their chunks.
  std::shared_ptr<const Contacts> compute_all() const override {
    if (auto all = memo_.joined(source_->threshold())) return all;
    return map_proximity_errors([&] { return collect_contacts(*source_, {}); });
  }

 private:
  std::shared_ptr<const ChunkSource> source_;
  ContactMemo memo_;
};

}  // namespace proximity
TEXGRAPH_END_NAMESPACE  // namespace texgraph
