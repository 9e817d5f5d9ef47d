#include "texgraph/node.h"

#include <fmt/format.h>
#include <sys/stat.h>

#include <filesystem>
#include <istream>
#include <ostream>

#include "texgraph/part_set.h"

namespace texgraph {

const char* param_type_name(ParamType t) {
  switch (t) {
    case ParamType::Bool:
      return "bool";
    case ParamType::Int:
      return "int";
    case ParamType::Float:
      return "float";
    case ParamType::String:
      return "string";
    case ParamType::Enum:
      return "enum";
    case ParamType::InputPath:
      return "input path";
    case ParamType::OutputPath:
      return "output path";
    case ParamType::IntPair:
      return "[int, int]";
    case ParamType::FloatList:
      return "[float, ...]";
    case ParamType::StringList:
      return "string or [string, ...]";
    case ParamType::Json:
      return "json";
  }
  return "?";
}

const json& ParamView::raw(const std::string& name) const {
  auto it = params_.find(name);
  if (it == params_.end()) throw NodeError(name, "param is not set (node type declares no default)");
  return *it;
}

std::pair<int64_t, int64_t> ParamView::get_int_pair(const std::string& name) const {
  const json& v = raw(name);
  return {v.at(0).get<int64_t>(), v.at(1).get<int64_t>()};
}

std::vector<double> ParamView::get_floats(const std::string& name) const {
  const json& v = raw(name);
  std::vector<double> out;
  if (v.is_number()) return {v.get<double>()};
  for (auto& e : v) out.push_back(e.get<double>());
  return out;
}

std::vector<std::string> ParamView::get_strings(const std::string& name) const {
  const json& v = raw(name);
  if (v.is_string()) return {v.get<std::string>()};
  std::vector<std::string> out;
  for (auto& e : v) out.push_back(e.get<std::string>());
  return out;
}

std::string format_bytes(double b) {
  const double kib = 1024.0, mib = kib * 1024.0, gib = mib * 1024.0;
  if (b >= gib) return fmt::format("{:.1f} GiB", b / gib);
  if (b >= mib) return fmt::format("{:.1f} MiB", b / mib);
  return fmt::format("{:.1f} KiB", b / kib);
}

void check_memory_budget(uint64_t budget, double bytes, const std::string& node_type,
                         const std::string& param, const std::string& what, const std::string& lower) {
  if (!(bytes > double(budget))) return;
  throw NodeError(
      param, fmt::format("{} would need {} for {}; lower {}, or raise --max-memory (budget {})", node_type,
                         format_bytes(bytes), what, lower, format_bytes(double(budget))));
}

void ComputeContext::check_memory(const std::string& param, double bytes, const std::string& what,
                                  const std::string& lower) const {
  check_memory_budget(memory_budget(), bytes, params().spec().type, param, what, lower);
}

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

}  // namespace texgraph
