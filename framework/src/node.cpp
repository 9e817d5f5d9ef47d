#include "texgraph/node.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <filesystem>

TEXGRAPH_BEGIN_NAMESPACE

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

const ParamValue& ParamView::raw(const std::string& name) const {
  const ParamValue* v = params_.find(name);
  if (!v) throw NodeError(name, "param is not set (node type declares no default)");
  return *v;
}

void ParamView::throw_unknown_choice(const std::string& name, const std::string& value) const {
  std::vector<std::string> listed;
  for (const ParamSpec& p : spec_.params)
    if (p.name == name) listed = p.choices;
  throw NodeError(name, fmt::format("unknown choice '{}': the node type's compute does not know it (its spec "
                                    "lists {})",
                                    value, fmt::join(listed, ", ")));
}

std::pair<int64_t, int64_t> ParamView::get_int_pair(const std::string& name) const {
  const ParamValue& v = raw(name);
  return {v.at(0).get<int64_t>(), v.at(1).get<int64_t>()};
}

std::vector<double> ParamView::get_floats(const std::string& name) const {
  const ParamValue& v = raw(name);
  std::vector<double> out;
  if (v.is_number()) return {v.get<double>()};
  for (auto& e : v) out.push_back(e.get<double>());
  return out;
}

std::vector<std::string> ParamView::get_strings(const std::string& name) const {
  const ParamValue& v = raw(name);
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

std::string memory_refusal(uint64_t budget, double bytes, const std::string& node_type,
                           const std::string& what, const std::string& lower) {
  if (!(bytes > double(budget))) return "";
  return fmt::format("{} would need {} for {}; lower {}, or raise --max-memory (budget {})", node_type,
                     format_bytes(bytes), what, lower, format_bytes(double(budget)));
}

void check_memory_budget(uint64_t budget, double bytes, const std::string& node_type,
                         const std::string& param, const std::string& what, const std::string& lower) {
  std::string refusal = memory_refusal(budget, bytes, node_type, what, lower);
  if (!refusal.empty()) throw NodeError(param, refusal);
}

void ComputeContext::check_memory(const std::string& param, double bytes, const std::string& what,
                                  const std::string& lower) const {
  check_memory_budget(memory_budget(), bytes, params().spec().type, param, what, lower);
}

TEXGRAPH_END_NAMESPACE  // namespace texgraph
