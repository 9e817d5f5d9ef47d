#include "texgraph/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <fstream>
#include <random>
#include <stdexcept>

namespace texgraph {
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
  temp_ = (dir / ("." + destination_.stem().string() + ".tmp-" + unique_suffix() + destination_.extension().string()))
              .string();
}

AtomicFile::~AtomicFile() {
  if (!committed_) std::remove(temp_.c_str());
}

void AtomicFile::commit() {
  int fd = ::open(temp_.c_str(), O_RDONLY);
  if (fd < 0) throw std::runtime_error("cannot open temporary file " + temp_);
  ::fsync(fd);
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

}  // namespace texgraph
