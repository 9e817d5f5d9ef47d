#pragma once
// Two cache levels keyed by content hash: an in-process LRU of values under a byte budget, and a
// persistent folder shared by runs and processes. Disk entries are written atomically and checksummed;
// a corrupt or truncated entry is deleted and reported as a miss, never trusted.
#include <filesystem>
#include <list>
#include <mutex>
#include <string>
#include <unordered_map>

#include "texgraph/cache_options.h"
#include "texgraph/hash.h"
#include "texgraph/value.h"

TEXGRAPH_BEGIN_NAMESPACE

// Exported (TEXGRAPH_API) for texgraph's tools (tests/reliability/cache_check); not installed.
class TEXGRAPH_API Cache {
 public:
  explicit Cache(CacheOptions options);

  ValuePtr memory_get(const Hash128& key);
  void memory_put(const Hash128& key, ValuePtr value);
  void memory_erase(const Hash128& key);
  uint64_t memory_bytes() const;
  // A mark of the memory cache's use so far: memory_drop_unused_since(mark) then drops every value not
  // got or put after it (a watch session keeps the values of its latest evaluation, not of every one).
  uint64_t memory_use_mark() const;
  void memory_drop_unused_since(uint64_t mark);

  bool disk_enabled() const { return options_.use_disk; }
  bool disk_contains(const Hash128& key) const;
  // nullptr if absent; if corrupt, the entry is removed and `problem` says why.
  ValuePtr disk_load(const Hash128& key, std::string* problem = nullptr);
  // Returns false if the value type cannot be serialized or the write failed (the run goes on).
  bool disk_store(const Hash128& key, const Value& value);
  // Removes least-recently-used entries until the folder is under its budget.
  void disk_evict();

  // Held-back disk stores, for a watch session whose outputs should not wait for the disk cache. While
  // deferring, disk_store_later() keeps the value in a queue instead of writing it (and evaluations do
  // not evict), write_one_deferred() writes the oldest held value and evicts once the queue is empty, and
  // drop_deferred() forgets what is held. Otherwise disk_store_later() is disk_store().
  void set_defer_disk_stores(bool defer);
  bool deferring_disk_stores() const;
  void disk_store_later(const Hash128& key, ValuePtr value);
  bool write_one_deferred();  // false when nothing was held
  size_t deferred_count() const;
  void drop_deferred();
  std::filesystem::path entry_path(const Hash128& key) const;
  const CacheOptions& options() const { return options_; }

 private:
  CacheOptions options_;
  mutable std::mutex mutex_;
  struct Entry {
    Hash128 key;
    ValuePtr value;
    size_t bytes;
    uint64_t use;  // use_count_ when last got or put
  };
  struct KeyHash {
    size_t operator()(const Hash128& h) const { return size_t(h.lo ^ (h.hi * 31)); }
  };
  std::list<Entry> lru_;  // front = most recent
  std::unordered_map<Hash128, std::list<Entry>::iterator, KeyHash> index_;
  uint64_t memory_bytes_ = 0;
  uint64_t use_count_ = 0;
  bool defer_ = false;
  std::list<std::pair<Hash128, ValuePtr>> deferred_;  // guarded by mutex_, oldest first
};

TEXGRAPH_END_NAMESPACE  // namespace texgraph
