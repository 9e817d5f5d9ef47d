// The value types node.h declares: Number, and WrittenFiles with the fingerprints of files on disk.
#include <fmt/format.h>
#include <sys/stat.h>

#include <istream>
#include <ostream>

#include "texgraph/node.h"
#include "texgraph/part_set.h"

TEXGRAPH_BEGIN_NAMESPACE

bool Number::serialize(std::ostream& out) const {
  io::write_f64(out, value);
  return true;
}
ValuePtr Number::read(std::istream& in) { return std::make_shared<Number>(io::read_f64(in)); }
std::string Number::summary() const { return fmt::format("{}", value); }

bool WrittenFiles::serialize(std::ostream& out) const {
  io::write_u64(out, files.size());
  for (auto& f : files) {
    io::write_string(out, f.path);
    io::write_u64(out, f.size);
    io::write_u64(out, uint64_t(f.mtime_ns));
  }
  return true;
}

ValuePtr WrittenFiles::read(std::istream& in) {
  auto w = std::make_shared<WrittenFiles>();
  uint64_t n = io::read_u64(in);
  if (n > 100000) throw std::runtime_error("implausible file count");
  for (uint64_t i = 0; i < n; ++i) {
    File f;
    f.path = io::read_string(in, 1 << 16);
    f.size = io::read_u64(in);
    f.mtime_ns = int64_t(io::read_u64(in));
    w->files.push_back(std::move(f));
  }
  return w;
}

std::string WrittenFiles::summary() const {
  if (files.size() == 1) return files[0].path;
  return fmt::format("{} files", files.size());
}

bool WrittenFiles::still_on_disk() const {
  for (auto& f : files) {
    struct stat st {};
    if (::stat(f.path.c_str(), &st) != 0) return false;
    int64_t mtime = int64_t(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec;
    if (uint64_t(st.st_size) != f.size || mtime != f.mtime_ns) return false;
  }
  return true;
}

std::vector<WrittenFiles::File> written_files(const ValuePtr& value) {
  if (auto* f = dynamic_cast<const WrittenFiles*>(value.get())) return f->files;
  std::vector<WrittenFiles::File> out;
  if (auto* set = dynamic_cast<const PartSet*>(value.get()))
    for (const auto& part : set->parts) {
      auto files = written_files(part.value);
      out.insert(out.end(), files.begin(), files.end());
    }
  return out;
}

WrittenFiles::File fingerprint_file(const std::string& path) {
  struct stat st {};
  WrittenFiles::File f;
  f.path = path;
  if (::stat(path.c_str(), &st) == 0) {
    f.size = uint64_t(st.st_size);
    f.mtime_ns = int64_t(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec;
  }
  return f;
}

TEXGRAPH_REGISTER_VALUE("number", &Number::read);
TEXGRAPH_REGISTER_VALUE("files", &WrittenFiles::read);

TEXGRAPH_END_NAMESPACE  // namespace texgraph
