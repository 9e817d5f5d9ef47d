#include "texgraph/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <fstream>
#include <random>
#include <stdexcept>

TEXGRAPH_BEGIN_NAMESPACE
namespace {
std::string unique_suffix() {
  static std::atomic<uint64_t> counter{0};
  static const uint64_t salt = std::random_device{}();
  return std::to_string(::getpid()) + "-" + std::to_string(salt % 100000) + "-" + std::to_string(counter++);
}
}  // namespace

AtomicFile::AtomicFile(std::filesystem::path destination) : destination_(std::move(destination)) {
  auto dir = destination_.parent_path();
  // ".name.tmp-<pid>-<n>.ext": hidden, unique per process and call, same extension for format detection.
  temp_ = (dir / ("." + destination_.stem().string() + ".tmp-" + unique_suffix() +
                  destination_.extension().string()))
              .string();
}

AtomicFile::~AtomicFile() {
  if (!committed_) std::remove(temp_.c_str());
}

namespace {
std::atomic<bool> g_sync{true};
}  // namespace

void set_atomic_file_sync(bool sync) { g_sync.store(sync, std::memory_order_relaxed); }
bool atomic_file_sync() { return g_sync.load(std::memory_order_relaxed); }

void AtomicFile::commit() {
  int fd = ::open(temp_.c_str(), O_RDONLY);
  if (fd < 0) throw std::runtime_error("cannot open temporary file " + temp_);
  if (atomic_file_sync()) ::fsync(fd);
  ::close(fd);
  if (std::rename(temp_.c_str(), destination_.c_str()) != 0)
    throw std::runtime_error("cannot rename " + temp_ + " to " + destination_.string());
  committed_ = true;
}

void write_file_atomically(const std::filesystem::path& path, const std::string& bytes) {
  AtomicFile f(path);
  {
    std::ofstream out(f.temp_path(), std::ios::binary);
    out.write(bytes.data(), std::streamsize(bytes.size()));
    if (!out) throw std::runtime_error("cannot write " + path.string());
  }
  f.commit();
}

namespace {
// The pid in ".<stem>.tmp-<pid>-<salt>-<n><ext>", or 0 if `name` is not an AtomicFile temporary.
pid_t temporary_owner(const std::string& name) {
  if (name.size() < 2 || name[0] != '.') return 0;
  const size_t at = name.rfind(".tmp-");
  if (at == std::string::npos || at == 0) return 0;
  size_t i = at + 5, digits = 0;
  long long pid = 0;
  for (; i < name.size() && name[i] >= '0' && name[i] <= '9' && digits < 10; ++i, ++digits)
    pid = pid * 10 + (name[i] - '0');
  if (digits == 0 || i >= name.size() || name[i] != '-' || pid <= 0) return 0;
  // Then "<salt>-<n>": digits, a dash, digits.
  size_t salt = 0, n = 0;
  for (++i; i < name.size() && name[i] >= '0' && name[i] <= '9'; ++i) ++salt;
  if (salt == 0 || i >= name.size() || name[i] != '-') return 0;
  for (++i; i < name.size() && name[i] >= '0' && name[i] <= '9'; ++i) ++n;
  if (n == 0 || (i < name.size() && name[i] != '.')) return 0;
  return pid_t(pid);
}
}  // namespace

size_t remove_orphaned_temporaries(const std::filesystem::path& dir) {
  size_t removed = 0;
  std::error_code ec;
  for (auto it = std::filesystem::recursive_directory_iterator(
           dir, std::filesystem::directory_options::skip_permission_denied, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
    if (it->is_symlink(ec) || !it->is_regular_file(ec)) continue;
    const pid_t owner = temporary_owner(it->path().filename().string());
    if (owner == 0 || owner == ::getpid()) continue;
    if (::kill(owner, 0) == 0 || errno != ESRCH) continue;  // alive, or not ours to judge (EPERM)
    std::error_code rm;
    if (std::filesystem::remove(it->path(), rm)) ++removed;
  }
  return removed;
}

TEXGRAPH_END_NAMESPACE  // namespace texgraph
