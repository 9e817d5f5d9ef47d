#include "texgraph/value.h"

#include <istream>
#include <map>
#include <mutex>
#include <ostream>
#include <stdexcept>

TEXGRAPH_BEGIN_NAMESPACE
namespace {
struct ValueRegistry {
  std::mutex mutex;
  std::map<std::string, ValueReader> readers;
};
ValueRegistry& value_registry() {
  static ValueRegistry r;
  return r;
}
}  // namespace

void register_value_type(const std::string& type_name, ValueReader reader) {
  auto& r = value_registry();
  std::lock_guard lock(r.mutex);
  r.readers[type_name] = std::move(reader);
}

const ValueReader* find_value_reader(const std::string& type_name) {
  auto& r = value_registry();
  std::lock_guard lock(r.mutex);
  auto it = r.readers.find(type_name);
  return it == r.readers.end() ? nullptr : &it->second;
}

namespace io {
void write_bytes(std::ostream& o, const void* p, size_t n) {
  o.write(static_cast<const char*>(p), std::streamsize(n));
}
void read_bytes(std::istream& i, void* p, size_t n) {
  i.read(static_cast<char*>(p), std::streamsize(n));
  if (size_t(i.gcount()) != n) throw std::runtime_error("truncated value data");
}
void write_u64(std::ostream& o, uint64_t v) { write_bytes(o, &v, sizeof v); }
uint64_t read_u64(std::istream& i) {
  uint64_t v;
  read_bytes(i, &v, sizeof v);
  return v;
}
void write_f64(std::ostream& o, double v) { write_bytes(o, &v, sizeof v); }
double read_f64(std::istream& i) {
  double v;
  read_bytes(i, &v, sizeof v);
  return v;
}
void write_string(std::ostream& o, const std::string& s) {
  write_u64(o, s.size());
  write_bytes(o, s.data(), s.size());
}
std::string read_string(std::istream& i, size_t max_len) {
  uint64_t n = read_u64(i);
  if (n > max_len) throw std::runtime_error("implausible string length in value data");
  std::string s(n, '\0');
  read_bytes(i, s.data(), n);
  return s;
}
}  // namespace io

TEXGRAPH_END_NAMESPACE  // namespace texgraph
