#pragma once
// Values that flow along graph edges. Every value type can report its size (for the cache budget)
// and can serialize itself so the on-disk cache can hold it; deserializers are found by type name.
#include <cstddef>
#include <functional>
#include <iosfwd>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_PUBLIC_NAMESPACE

class Value {
 public:
  virtual ~Value() = default;
  // Stable name of the value type, used as the port type and in cache files ("image", "contacts").
  virtual std::string type_name() const = 0;
  // Approximate bytes held, for cache budgets and --stats.
  virtual size_t byte_size() const = 0;
  // Write the value; return false if this value cannot be stored on disk (it is then cached in memory only).
  virtual bool serialize(std::ostream& out) const = 0;
  // One-line human summary for --stats and logs ("1024x1024x1 float", "18234 contacts").
  virtual std::string summary() const { return type_name(); }
};

using ValuePtr = std::shared_ptr<const Value>;

// A value that stands for another one it can produce on demand (a stream of contacts that consumers
// which only sum them read chunk by chunk). ComputeContext::input() hands nodes the produced value,
// so a node that does not know the lazy form never sees it; ComputeContext::input_lazy() gives the
// lazy value itself to nodes that can consume it without producing it whole.
class LazyValue : public Value {
 public:
  // The value this one stands for; computed on first use and kept (thread-safe).
  virtual ValuePtr materialize() const = 0;
  // Warnings about `made` (what materialize() gave) that only making it could tell, such as a stream
  // that turns out to be empty: whoever materialized it reports them for the producing node.
  virtual std::vector<std::string> warnings_about(const Value& made) const { return {}; }
};

// Reads a value written by serialize(); throws std::runtime_error on malformed data.
using ValueReader = std::function<ValuePtr(std::istream& in)>;

void register_value_type(const std::string& type_name, ValueReader reader);
// nullptr if the type is unknown.
const ValueReader* find_value_reader(const std::string& type_name);

// Registers a value type at static-initialisation time: `TEXGRAPH_REGISTER_VALUE(Image, "image",
// read_image);`
struct ValueTypeRegistrar {
  ValueTypeRegistrar(const std::string& type_name, ValueReader reader) {
    register_value_type(type_name, std::move(reader));
  }
};
#define TEXGRAPH_CONCAT2(a, b) a##b
#define TEXGRAPH_CONCAT(a, b) TEXGRAPH_CONCAT2(a, b)
#define TEXGRAPH_REGISTER_VALUE(name, reader) \
  static ::texgraph::ValueTypeRegistrar TEXGRAPH_CONCAT(texgraph_value_reg_, __LINE__)(name, reader)

// Binary helpers used by serializers (little-endian host assumed; the cache is machine-local).
namespace io {
void write_u64(std::ostream& o, uint64_t v);
uint64_t read_u64(std::istream& i);
void write_f64(std::ostream& o, double v);
double read_f64(std::istream& i);
void write_string(std::ostream& o, const std::string& s);
std::string read_string(std::istream& i, size_t max_len = size_t(1) << 30);
void write_bytes(std::ostream& o, const void* p, size_t n);
void read_bytes(std::istream& i, void* p, size_t n);  // throws on short read

// A vector of trivially copyable elements: count, then the raw bytes.
template <class T, class A>
void write_pod_vector(std::ostream& o, const std::vector<T, A>& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  write_u64(o, v.size());
  write_bytes(o, v.data(), v.size() * sizeof(T));
}
template <class T, class A>
void read_pod_vector(std::istream& i, std::vector<T, A>& v, size_t max_count = size_t(1) << 34) {
  static_assert(std::is_trivially_copyable_v<T>);
  uint64_t n = read_u64(i);
  if (n > max_count) throw std::runtime_error("implausible element count in value data");
  v.resize(n);
  read_bytes(i, v.data(), n * sizeof(T));
}
template <class T>
std::vector<T> read_pod_vector(std::istream& i, size_t max_count = size_t(1) << 34) {
  std::vector<T> v;
  read_pod_vector(i, v, max_count);
  return v;
}
}  // namespace io

TEXGRAPH_END_PUBLIC_NAMESPACE  // namespace texgraph
