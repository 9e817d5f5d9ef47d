#pragma once
// Streams sampled times in fixed chunks through a TBB pipeline: chunks are computed in parallel and
// merged in time order by a serial stage, with at most `chunks_in_flight` chunks alive at once
// (bounded memory) and their buffers recycled (no fresh pages per chunk). Chunk boundaries depend
// only on the chunk size, never on the thread count, so results are identical for any number of
// threads.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <span>
#include <string>
#include <vector>

#include "proximity/node_errors.h"
#include "texgraph/domain/contacts.h"
#include "texgraph/huge_page_allocator.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace proximity {

// One contact as a compute stage writes it: a cache line, so a chunk fills one write stream with one
// capacity check per contact; the in-order merge transposes records into Contacts' arrays.
struct alignas(64) ContactRecord {
  glm::vec2 uv;
  glm::vec3 position;
  uint32_t triangle;
  float distance;
  float time;
  uint32_t point_id;
  uint32_t pair;
  float depth;
  float wear;
  glm::vec2 direction;
  int32_t previous;  // index in the chunk, or -1
};
static_assert(sizeof(ContactRecord) == 64);

struct ChunkContacts {
  size_t first_time = 0;
  HugePageVector<ContactRecord> records;
  std::vector<size_t> run_begin;  // contacts of time first_time + k are [run_begin[k], run_begin[k+1])
  size_t size() const { return records.size(); }
  void clear();  // keeps capacity
};

// Called from the serial merge stage (one call at a time, any thread); may throw to cancel.
using ProgressFn = std::function<void(double)>;

// compute(t0, t1, chunk): fill the (cleared) chunk with the contacts of times [t0, t1).
// merge(chunk): called in time order; the chunk's buffers go back to the pool after it returns.
// chunks_in_flight: 0 means twice the thread count, plus two. Chunks start at t_begin.
void stream_time_chunks(size_t t_begin, size_t t_end, size_t chunk_times, size_t chunks_in_flight,
                        const std::function<void(size_t, size_t, ChunkContacts&)>& compute,
                        const std::function<void(ChunkContacts&)>& merge, const ProgressFn& progress);
inline void stream_time_chunks(size_t time_count, size_t chunk_times, size_t chunks_in_flight,
                               const std::function<void(size_t, size_t, ChunkContacts&)>& compute,
                               const std::function<void(ChunkContacts&)>& merge, const ProgressFn& progress) {
  stream_time_chunks(0, time_count, chunk_times, chunks_in_flight, compute, merge, progress);
}

// Refuses, before it is reserved, a contact list projected to outgrow the memory budget.
struct MemoryCheck {
  uint64_t budget = UINT64_MAX;
  std::string node_type = "proximity";  // for the message
  ProximityInput input = ProximityInput::Threshold;
  std::string lower = "'threshold' or the sampled frames";
};

// A prepared proximity computation (scratchee models built, settings checked): the contacts of any
// run of sampled times on demand, computed in chunks of times that depend on the input only.
class ChunkSource {
 public:
  virtual ~ChunkSource() = default;
  virtual size_t time_count() const = 0;
  virtual float threshold() const = 0;
  // Fills the cleared chunk with the contacts of times [t0, t1), runs linked within the chunk.
  virtual void compute(size_t t0, size_t t1, ChunkContacts& out) const = 0;
  size_t chunk_times = 1, chunks_in_flight = 0;
  const std::vector<uint32_t>* island = nullptr;  // UV island per scratchee triangle: strokes; null: none
  MemoryCheck memory;
};

// All contacts of every sampled time in one list (the whole list is refused by `memory` first).
std::shared_ptr<Contacts> collect_contacts(const ChunkSource& source, const ProgressFn& progress);
// The contacts of times [t_begin, t_end) to `sink`, a self-contained chunk at a time (see
// ContactStream::Sink): a stroke's link into the time before a chunk (or before t_begin) resolves
// against that time's contacts, carried at the chunk's front.
void stream_contacts(const ChunkSource& source, size_t t_begin, size_t t_end, const ContactStream::Sink& sink,
                     const ProgressFn& progress);

// No contacts over `time_count` sampled times (no pairs to test).
class EmptyStream final : public ContactStream {
 public:
  EmptyStream(float threshold, size_t time_count) : threshold_(threshold), time_count_(time_count) {}
  size_t time_count() const override { return time_count_; }
  float threshold() const override { return threshold_; }
  void stream(size_t, size_t, const Sink&, const Progress&) const override {}

 protected:
  std::shared_ptr<const Contacts> compute_all() const override {
    auto c = std::make_shared<Contacts>();
    c->threshold = threshold_;
    return c;
  }

 private:
  float threshold_;
  size_t time_count_;
};

// Links each contact of run `cur` to the contact of the same (pair, point_id) in run `prev` when
// both lie on the same UV island: previous[j] = i. Runs are sorted by (pair, point_id). Indices
// are positions in `c` (the output) or in `records` (a chunk).
void link_runs(Contacts& c, size_t prev_begin, size_t prev_end, size_t cur_begin, size_t cur_end,
               const std::vector<uint32_t>& island);
void link_runs(std::span<ContactRecord> records, size_t prev_begin, size_t prev_end, size_t cur_begin,
               size_t cur_end, const std::vector<uint32_t>& island);

// Merges chunks into one Contacts, linking the first run of each chunk to the last run of the one
// before it (runs inside a chunk are linked by the chunk itself).
class ChunkMerger {
 public:
  // time_count: all sampled times, to reserve the output once from the contacts per time so far.
  ChunkMerger(Contacts& out, const std::vector<uint32_t>* island, size_t time_count, MemoryCheck memory = {})
      : out_(out), island_(island), time_count_(time_count), memory_(std::move(memory)) {}
  void operator()(ChunkContacts& chunk);

 private:
  Contacts& out_;
  const std::vector<uint32_t>* island_;  // nullptr: no linking
  size_t time_count_;
  MemoryCheck memory_;
  size_t last_begin_ = 0, last_end_ = 0, last_time_ = SIZE_MAX;
};

// Sampled times per chunk for `queries_per_time` queries at each time: about 64k queries per chunk, so
// a chunk's contacts stay in cache for the merge and there are chunks enough to keep threads busy.
// Depends only on the input, never on the thread count.
size_t auto_chunk_times(size_t queries_per_time);

// Reserves a chunk's records up front for at most `queries` contacts (capped at 2^20 records, 64 MiB):
// on huge pages, capacity that is never written costs address space only, so below the cap the chunk
// never regrows.
void reserve_chunk_records(ChunkContacts& chunk, size_t queries);

// Reserves a chunk's records for its projected size after `done` of its `total` times, so they grow
// once or twice instead of doubling from empty (capacity only: never changes results).
void reserve_for_chunk(ChunkContacts& chunk, size_t done, size_t total);

}  // namespace proximity
TEXGRAPH_END_NAMESPACE  // namespace texgraph
