#include "texgraph/huge_page_allocator.h"

#include <sys/mman.h>

#include <cstdint>
#include <deque>
#include <mutex>

TEXGRAPH_BEGIN_NAMESPACE
namespace huge_pages {

namespace {
constexpr size_t kHuge = size_t(2) << 20;
size_t rounded(size_t bytes) { return (bytes + kHuge - 1) & ~(kHuge - 1); }

// Freed blocks kept for reuse, oldest first. A block handed out again has its pages already faulted
// in, so the kernel does not zero them a second time; its contents are whatever its last user left.
struct Pool {
  std::mutex mutex;
  size_t limit = 0, bytes = 0;
  std::deque<std::pair<void*, size_t>> blocks;  // start, rounded size

  // Unmaps the oldest blocks until at most `keep` bytes remain. Called with the mutex held.
  void trim(size_t keep) {
    while (bytes > keep && !blocks.empty()) {
      ::munmap(blocks.front().first, blocks.front().second);
      bytes -= blocks.front().second;
      blocks.pop_front();
    }
  }
};
Pool& pool() {
  static Pool p;
  return p;
}

void* take_from_pool(size_t size) {
  Pool& p = pool();
  std::lock_guard lock(p.mutex);
  for (auto it = p.blocks.rbegin(); it != p.blocks.rend(); ++it)  // the most recently freed first
    if (it->second == size) {
      void* block = it->first;
      p.bytes -= size;
      p.blocks.erase(std::next(it).base());
      return block;
    }
  return nullptr;
}
}  // namespace

bool enabled() {
#if defined(__SANITIZE_ADDRESS__)
  return false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  return false;
#else
  return true;
#endif
#else
  return true;
#endif
}

void* map(size_t bytes) {
  const size_t size = rounded(bytes);
  if (size < bytes) throw std::bad_alloc();
  if (void* reused = take_from_pool(size)) return reused;
  // Over-map by one huge page and trim both ends, so the block starts on a 2 MiB boundary whatever
  // alignment the kernel picks for the mapping.
  void* raw = ::mmap(nullptr, size + kHuge, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) throw std::bad_alloc();
  const uintptr_t begin = reinterpret_cast<uintptr_t>(raw);
  const uintptr_t aligned = (begin + kHuge - 1) & ~(kHuge - 1);
  if (aligned > begin) ::munmap(raw, aligned - begin);
  const uintptr_t tail = aligned + size, end = begin + size + kHuge;
  if (end > tail) ::munmap(reinterpret_cast<void*>(tail), end - tail);
  // A hint: where THP is off ("never") the block is ordinary 4 KiB pages.
  ::madvise(reinterpret_cast<void*>(aligned), size, MADV_HUGEPAGE);
  return reinterpret_cast<void*>(aligned);
}

void unmap(void* p, size_t bytes) {
  const size_t size = rounded(bytes);
  Pool& pl = pool();
  {
    std::lock_guard lock(pl.mutex);
    if (size <= pl.limit) {
      try {
        pl.blocks.emplace_back(p, size);
      } catch (const std::bad_alloc&) {  // no room to note it: unmapped after all (deallocate is noexcept)
        ::munmap(p, size);
        return;
      }
      pl.bytes += size;
      pl.trim(pl.limit);
      return;
    }
  }
  ::munmap(p, size);
}

void keep_freed_blocks(size_t max_bytes) {
  Pool& p = pool();
  std::lock_guard lock(p.mutex);
  p.limit = max_bytes;
  p.trim(max_bytes);
}

size_t kept_bytes() {
  Pool& p = pool();
  std::lock_guard lock(p.mutex);
  return p.bytes;
}

}  // namespace huge_pages
TEXGRAPH_END_NAMESPACE  // namespace texgraph
