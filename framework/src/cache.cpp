#include "texgraph/cache.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/uio.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <istream>
#include <memory>
#include <ostream>
#include <vector>

#include "texgraph/atomic_file.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {
constexpr char kMagic[8] = {'T', 'G', 'C', 'A', 'C', 'H', 'E', '1'};

// Streams straight into a std::string / out of a byte span, avoiding stringstream's extra copies.
class StringSink : public std::streambuf {
 public:
  explicit StringSink(std::string& s) : s_(s) {}

 protected:
  std::streamsize xsputn(const char* p, std::streamsize n) override {
    s_.append(p, size_t(n));
    return n;
  }
  int_type overflow(int_type c) override {
    if (c != traits_type::eof()) s_.push_back(char(c));
    return c;
  }

 private:
  std::string& s_;
};

class SpanSource : public std::streambuf {
 public:
  SpanSource(char* p, size_t n) { setg(p, p, p + n); }
};

uint64_t physical_memory() {
  long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? uint64_t(pages) * uint64_t(page) : (8ull << 30);
}
}  // namespace

std::filesystem::path default_cache_dir() {
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return std::filesystem::path(x) / "texgraph";
  if (const char* h = std::getenv("HOME"); h && *h) return std::filesystem::path(h) / ".cache" / "texgraph";
  return std::filesystem::temp_directory_path() / "texgraph-cache";
}

Cache::Cache(CacheOptions options) : options_(std::move(options)) {
  if (options_.memory_budget_bytes == 0) options_.memory_budget_bytes = physical_memory() / 4;
  if (options_.disk_dir.empty()) options_.disk_dir = default_cache_dir();
}

ValuePtr Cache::memory_get(const Hash128& key) {
  std::lock_guard lock(mutex_);
  auto it = index_.find(key);
  if (it == index_.end()) return nullptr;
  lru_.splice(lru_.begin(), lru_, it->second);
  it->second->use = ++use_count_;
  return it->second->value;
}

void Cache::memory_put(const Hash128& key, ValuePtr value) {
  std::lock_guard lock(mutex_);
  size_t bytes = value->byte_size();
  if (auto it = index_.find(key); it != index_.end()) {
    memory_bytes_ -= it->second->bytes;
    lru_.erase(it->second);
    index_.erase(it);
  }
  if (bytes > options_.memory_budget_bytes) return;
  lru_.push_front({key, std::move(value), bytes, ++use_count_});
  index_[key] = lru_.begin();
  memory_bytes_ += bytes;
  while (memory_bytes_ > options_.memory_budget_bytes && !lru_.empty()) {
    memory_bytes_ -= lru_.back().bytes;
    index_.erase(lru_.back().key);
    lru_.pop_back();
  }
}

void Cache::memory_erase(const Hash128& key) {
  std::lock_guard lock(mutex_);
  auto it = index_.find(key);
  if (it == index_.end()) return;
  memory_bytes_ -= it->second->bytes;
  lru_.erase(it->second);
  index_.erase(it);
}

uint64_t Cache::memory_bytes() const {
  std::lock_guard lock(mutex_);
  return memory_bytes_;
}

uint64_t Cache::memory_use_mark() const {
  std::lock_guard lock(mutex_);
  return use_count_;
}

void Cache::memory_drop_unused_since(uint64_t mark) {
  std::list<Entry> dropped;  // released after the lock: freeing large values takes a while
  {
    std::lock_guard lock(mutex_);
    // Most recent first, so the unused ones are a tail of the list.
    while (!lru_.empty() && lru_.back().use <= mark) {
      memory_bytes_ -= lru_.back().bytes;
      index_.erase(lru_.back().key);
      dropped.splice(dropped.begin(), lru_, std::prev(lru_.end()));
    }
  }
}

void Cache::set_defer_disk_stores(bool defer) {
  std::lock_guard lock(mutex_);
  defer_ = defer;
}

bool Cache::deferring_disk_stores() const {
  std::lock_guard lock(mutex_);
  return defer_;
}

void Cache::disk_store_later(const Hash128& key, ValuePtr value) {
  {
    std::lock_guard lock(mutex_);
    if (defer_) {
      if (options_.use_disk) deferred_.emplace_back(key, std::move(value));
      return;
    }
  }
  disk_store(key, *value);
}

bool Cache::write_one_deferred() {
  std::pair<Hash128, ValuePtr> next;
  bool last = false;
  {
    std::lock_guard lock(mutex_);
    if (deferred_.empty()) return false;
    next = std::move(deferred_.front());
    deferred_.pop_front();
    last = deferred_.empty();
  }
  disk_store(next.first, *next.second);
  if (last) disk_evict();
  return true;
}

size_t Cache::deferred_count() const {
  std::lock_guard lock(mutex_);
  return deferred_.size();
}

void Cache::drop_deferred() {
  std::list<std::pair<Hash128, ValuePtr>> dropped;
  std::lock_guard lock(mutex_);
  dropped.swap(deferred_);
}

std::filesystem::path Cache::entry_path(const Hash128& key) const {
  std::string hex = key.hex();
  return options_.disk_dir / "v1" / hex.substr(0, 2) / (hex + ".tgc");
}

bool Cache::disk_contains(const Hash128& key) const {
  if (!options_.use_disk) return false;
  struct stat st {};
  return ::stat(entry_path(key).c_str(), &st) == 0 && st.st_size > 0;
}

ValuePtr Cache::disk_load(const Hash128& key, std::string* problem) {
  if (!options_.use_disk) return nullptr;
  auto path = entry_path(key);
  int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return nullptr;
  struct stat st {};
  ::fstat(fd, &st);
  // Left uninitialised (make_unique_for_overwrite): zero-filling a 64 MiB entry before reading over it
  // costs about as much as its checksum.
  struct {
    std::unique_ptr<char[]> bytes;
    size_t n;
    char* data() const { return bytes.get(); }
    size_t size() const { return n; }
  } buf{std::make_unique_for_overwrite<char[]>(size_t(std::max<off_t>(st.st_size, 0))),
        size_t(std::max<off_t>(st.st_size, 0))};
  size_t got = 0;
  while (got < buf.size()) {
    ssize_t r = ::read(fd, buf.data() + got, buf.size() - got);
    if (r <= 0) break;
    got += size_t(r);
  }
  ::close(fd);
  auto corrupt = [&](const char* why) -> ValuePtr {
    if (problem) *problem = std::string(why) + ": " + path.string();
    std::filesystem::remove(path);
    return nullptr;
  };
  if (got != buf.size()) return corrupt("short read");
  // Header: magic, type name length, type name, payload size, checksum (lo, hi).
  size_t pos = 0;
  auto take = [&](void* out, size_t n) {
    if (pos + n > buf.size()) return false;
    std::memcpy(out, buf.data() + pos, n);
    pos += n;
    return true;
  };
  char magic[8];
  uint64_t name_len = 0, payload = 0;
  Hash128 sum;
  if (!take(magic, 8) || std::memcmp(magic, kMagic, 8) != 0) return corrupt("not a texgraph cache entry");
  if (!take(&name_len, 8) || name_len > 256 || pos + name_len > buf.size()) return corrupt("truncated entry");
  std::string type(buf.data() + pos, name_len);
  pos += name_len;
  if (!take(&payload, 8) || !take(&sum.lo, 8) || !take(&sum.hi, 8)) return corrupt("truncated entry");
  if (payload != buf.size() - pos) return corrupt("truncated entry");
  if (!(hash_bytes(buf.data() + pos, payload) == sum)) return corrupt("checksum mismatch");
  const ValueReader* reader = find_value_reader(type);
  if (!reader) return corrupt("unknown value type");
  try {
    SpanSource src(buf.data() + pos, payload);
    std::istream in(&src);
    ValuePtr v = (*reader)(in);
    ::utimensat(AT_FDCWD, path.c_str(), nullptr, 0);  // mark as recently used for LRU eviction
    return v;
  } catch (const std::exception& e) {
    return corrupt("undecodable entry");
  }
}

bool Cache::disk_store(const Hash128& key, const Value& value) {
  if (!options_.use_disk) return false;
  std::string payload;
  {
    StringSink sink(payload);
    std::ostream out(&sink);
    if (!value.serialize(out)) return false;
  }
  std::string type = value.type_name();
  Hash128 sum = hash_bytes(payload.data(), payload.size());
  uint64_t name_len = type.size(), size = payload.size();
  std::string header(kMagic, 8);
  header.append(reinterpret_cast<const char*>(&name_len), 8).append(type);
  header.append(reinterpret_cast<const char*>(&size), 8);
  header.append(reinterpret_cast<const char*>(&sum.lo), 8).append(reinterpret_cast<const char*>(&sum.hi), 8);
  auto path = entry_path(key);
  std::error_code ec;
  std::filesystem::create_directories(path.parent_path(), ec);
  try {
    AtomicFile f(path);
    int fd = ::open(f.temp_path().c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) return false;
    iovec iov[2] = {{header.data(), header.size()}, {payload.data(), payload.size()}};
    size_t want = header.size() + payload.size(), done = 0;
    bool ok = true;
    while (done < want) {
      // writev may write partially; advance through the two buffers.
      ssize_t w;
      if (done < header.size()) {
        iovec part[2] = {{header.data() + done, header.size() - done}, iov[1]};
        w = ::writev(fd, part, 2);
      } else {
        w = ::write(fd, payload.data() + (done - header.size()), want - done);
      }
      if (w <= 0) {
        ok = false;
        break;
      }
      done += size_t(w);
    }
    ::close(fd);
    if (!ok) return false;
    f.commit();
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

void Cache::disk_evict() {
  if (!options_.use_disk) return;
  struct Item {
    std::filesystem::path path;
    uint64_t size;
    int64_t mtime;
  };
  std::vector<Item> items;
  uint64_t total = 0;
  std::error_code ec;
  auto now = std::chrono::system_clock::now().time_since_epoch();
  int64_t now_s = std::chrono::duration_cast<std::chrono::seconds>(now).count();
  for (auto it = std::filesystem::recursive_directory_iterator(options_.disk_dir / "v1", ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
    if (!it->is_regular_file(ec)) continue;
    struct stat st {};
    if (::stat(it->path().c_str(), &st) != 0) continue;
    std::string name = it->path().filename().string();
    if (name.rfind(".", 0) == 0) {
      // A temporary file left by a killed process: remove it once it is clearly stale.
      if (now_s - st.st_mtim.tv_sec > 3600) std::filesystem::remove(it->path(), ec);
      continue;
    }
    items.push_back({it->path(), uint64_t(st.st_size), int64_t(st.st_mtim.tv_sec)});
    total += uint64_t(st.st_size);
  }
  if (total <= options_.disk_budget_bytes) return;
  std::sort(items.begin(), items.end(), [](auto& a, auto& b) { return a.mtime < b.mtime; });
  uint64_t target = options_.disk_budget_bytes / 10 * 9;
  for (auto& i : items) {
    if (total <= target) break;
    std::filesystem::remove(i.path, ec);
    total -= i.size;
  }
}

TEXGRAPH_END_NAMESPACE  // namespace texgraph
