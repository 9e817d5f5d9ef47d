#include "texgraph/huge_page_allocator.h"

#include <sys/mman.h>

#include <cstdint>

TEXGRAPH_BEGIN_NAMESPACE
namespace huge_pages {

namespace {
constexpr size_t kHuge = size_t(2) << 20;
size_t rounded(size_t bytes) { return (bytes + kHuge - 1) & ~(kHuge - 1); }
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

void unmap(void* p, size_t bytes) { ::munmap(p, rounded(bytes)); }

}  // namespace huge_pages
TEXGRAPH_END_NAMESPACE  // namespace texgraph
