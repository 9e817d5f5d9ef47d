#include "image/png_memo.h"

#include <tbb/collaborative_call_once.h>
#include <tbb/task_arena.h>

#include <list>
#include <mutex>
#include <vector>

#include "image/parallel.h"
#include "texgraph/export.h"
#include "texgraph/hash.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace imaging {
namespace {

// Chunks hashed in parallel and combined in order: the key does not depend on the thread count.
constexpr size_t kHashChunkFloats = size_t(1) << 18;

Hash128 content_key(const ImageBuffer& src, const PngEncodeOptions& o, int threads) {
  const size_t n = src.pixels.size();
  std::vector<Hash128> parts((n + kHashChunkFloats - 1) / kHashChunkFloats);
  parallel_chunks(n, kHashChunkFloats, threads, [&](size_t i, size_t lo, size_t hi) {
    parts[i] = hash_bytes(src.pixels.data() + lo, (hi - lo) * sizeof(float));
  });
  Hasher h;
  h.str("png").u64(uint64_t(src.width)).u64(uint64_t(src.height)).u64(uint64_t(src.channels));
  h.u64(uint64_t(o.bits)).u64(uint64_t(o.level)).u64(uint64_t(o.filter));
  h.u64(uint64_t(o.strategy)).u64(o.srgb ? 1 : 0);
  for (const Hash128& p : parts) h.hash(p);
  return h.finish();
}

struct Entry {
  Hash128 key;
  tbb::collaborative_once_flag once;
  PngBytes bytes;  // set once encoded
};

class Memo {
 public:
  PngBytes get(const ImageBuffer& src, const PngEncodeOptions& o, int threads) {
    const Hash128 key = content_key(src, o, threads);
    std::shared_ptr<Entry> e;
    {
      std::lock_guard lock(mutex_);
      for (auto it = entries_.begin(); it != entries_.end(); ++it)
        if ((*it)->key == key) {
          e = *it;
          entries_.splice(entries_.begin(), entries_, it);  // most recently used first
          break;
        }
      if (e) {
        ++stats_.hits;
      } else {
        ++stats_.misses;
        e = std::make_shared<Entry>();
        e->key = key;
        entries_.push_front(e);
      }
    }
    // Isolated: while this thread waits inside the encoder's parallel loop it must not pick up another
    // node's task, which could ask for this same entry and wait on itself.
    try {
      tbb::collaborative_call_once(e->once, [&] {
        auto bytes = tbb::this_task_arena::isolate(
            [&] { return std::make_shared<const std::string>(encode_png(src, o, threads)); });
        std::lock_guard lock(mutex_);
        e->bytes = std::move(bytes);
        trim();
      });
    } catch (...) {
      std::lock_guard lock(mutex_);
      entries_.remove(e);
      throw;
    }
    return e->bytes;
  }

  PngMemoStats stats() {
    std::lock_guard lock(mutex_);
    PngMemoStats s = stats_;
    s.entries = entries_.size();
    for (auto& e : entries_) s.bytes += e->bytes ? e->bytes->size() : 0;
    return s;
  }

 private:
  // Drops the least recently used encoded entries past the budget (entries being encoded stay).
  void trim() {
    size_t total = 0;
    for (auto it = entries_.begin(); it != entries_.end();) {
      const size_t size = (*it)->bytes ? (*it)->bytes->size() : 0;
      if (size && total + size > kPngMemoBytes) {
        it = entries_.erase(it);
        continue;
      }
      total += size;
      ++it;
    }
  }

  std::mutex mutex_;
  std::list<std::shared_ptr<Entry>> entries_;
  PngMemoStats stats_;
};

Memo& memo() {
  static Memo m;
  return m;
}

}  // namespace

PngBytes encode_png_shared(const ImageBuffer& src, const PngEncodeOptions& options, int threads) {
  return memo().get(src, options, threads);
}

PngMemoStats png_memo_stats() { return memo().stats(); }

}  // namespace imaging
TEXGRAPH_END_NAMESPACE  // namespace texgraph
