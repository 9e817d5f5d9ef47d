#include "texgraph/registry.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>

#include "texgraph/json.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {
struct NodeRegistry {
  std::mutex mutex;
  std::map<std::string, std::unique_ptr<NodeType>> types;
  std::vector<std::unique_ptr<NodeType>> replaced;
  std::set<std::string> port_types;  // declared by hosts
};
NodeRegistry& node_registry() {
  static NodeRegistry r;
  return r;
}

std::string format_default(const ParamSpec& p) {
  if (p.default_value.is_null()) return "required";
  return p.default_value.dump();
}

json param_schema(const ParamSpec& p) {
  json s;
  auto bounds = [&](json& t) {
    if (p.min) t["minimum"] = *p.min;
    if (p.max) t["maximum"] = *p.max;
  };
  switch (p.type) {
    case ParamType::Bool:
      s["type"] = "boolean";
      break;
    case ParamType::Int:
      s["type"] = "integer";
      bounds(s);
      break;
    case ParamType::Float:
      s["type"] = "number";
      bounds(s);
      break;
    case ParamType::String:
    case ParamType::InputPath:
    case ParamType::OutputPath:
      s["type"] = "string";
      break;
    case ParamType::Enum:
      s["enum"] = p.choices;
      break;
    case ParamType::IntPair: {
      json item = {{"type", "integer"}};
      bounds(item);
      s = {{"type", "array"}, {"items", item}, {"minItems", 2}, {"maxItems", 2}};
      break;
    }
    case ParamType::FloatList: {
      json item = {{"type", "number"}};
      bounds(item);
      s = {{"type", "array"}, {"items", item}};
      if (p.size) s["minItems"] = s["maxItems"] = p.size;
      break;
    }
    case ParamType::StringList:
      s["anyOf"] = json::array({{{"type", "string"}}, {{"type", "array"}, {"items", {{"type", "string"}}}}});
      break;
    case ParamType::Json:
      break;
  }
  s["description"] = p.doc;
  if (!p.default_value.is_null()) s["default"] = to_json(p.default_value);
  return s;
}
}  // namespace

namespace {
// Port type names: every built-in's, "any", and those a host declared with register_port_type.
std::set<std::string> known_port_types(const NodeRegistry& r) {
  std::set<std::string> names = r.port_types;
  // The framework's own value types, known even before the built-ins register (static initialisation).
  names.insert({"any", "image", "number", "contacts", "uvlayout", "files", "json", "parts"});
  for (auto& [_, t] : r.types)
    if (t->builtin)
      for (auto* ports : {&t->spec.inputs, &t->spec.outputs})
        for (auto& p : *ports) names.insert(p.type);
  return names;
}

void check_port_types(const NodeRegistry& r, const NodeSpec& spec) {
  const std::set<std::string> known = known_port_types(r);
  for (auto* ports : {&spec.inputs, &spec.outputs})
    for (auto& p : *ports)
      if (!known.count(p.type) && !find_value_reader(p.type)) {
        std::string hint = did_you_mean(p.type, {known.begin(), known.end()});
        throw std::invalid_argument(fmt::format(
            "node type {} port '{}': unknown port type '{}'{}; types: {} (register_port_type declares "
            "a new one)",
            spec.type, p.name, p.type, hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint),
            fmt::join(known, ", ")));
      }
}

void add_type(NodeRegistry& r, std::unique_ptr<NodeType> type, bool replace) {
  const std::string name = type->spec.type;
  if (type->spec.outputs.empty()) throw std::invalid_argument("node type " + name + " declares no output");
  auto old = r.types.find(name);
  if (old != r.types.end() && !replace)
    throw std::invalid_argument(
        fmt::format("node type {} is already registered{}; pass replace to override it", name,
                    old->second->builtin ? " (a built-in)" : ""));
  // Graphs resolved earlier still point at the old type, so it is kept alive, never destroyed.
  if (old != r.types.end()) r.replaced.push_back(std::move(old->second));
  r.types[name] = std::move(type);
}
}  // namespace

void register_builtin_node_type(NodeSpec spec, ComputeFn fn) {
  auto& r = node_registry();
  std::lock_guard lock(r.mutex);
  auto type = std::make_unique<NodeType>(NodeType{std::move(spec), std::move(fn)});
  type->identity = std::string("builtin:") + build_id();
  type->builtin = true;
  add_type(r, std::move(type), false);
}

void register_node_type(NodeSpec spec, ComputeFn fn, const HostTypeOptions& options) {
  auto& r = node_registry();
  std::lock_guard lock(r.mutex);
  if (options.persist && options.salt.empty())
    throw std::invalid_argument("node type " + spec.type +
                                ": persist (disk caching) needs a salt that changes with the implementation");
  check_port_types(r, spec);
  if (!options.persist && spec.cache == CachePolicy::Disk) spec.cache = CachePolicy::Memory;
  auto type = std::make_unique<NodeType>(NodeType{std::move(spec), std::move(fn)});
  type->identity = "host:" + options.salt;
  add_type(r, std::move(type), options.replace);
}

void register_port_type(const std::string& name) {
  auto& r = node_registry();
  std::lock_guard lock(r.mutex);
  r.port_types.insert(name);
}

const NodeType* find_node_type(const std::string& type) {
  auto& r = node_registry();
  std::lock_guard lock(r.mutex);
  auto it = r.types.find(type);
  return it == r.types.end() ? nullptr : it->second.get();
}

std::vector<const NodeType*> all_node_types() {
  auto& r = node_registry();
  std::lock_guard lock(r.mutex);
  std::vector<const NodeType*> out;
  for (auto& [_, t] : r.types) out.push_back(t.get());
  return out;
}

std::string describe_node_type(const NodeType& t) {
  const NodeSpec& s = t.spec;
  std::string out = fmt::format("{} (version {})\n  {}\n", s.type, s.version, s.doc);
  auto ports = [&](const char* title, const std::vector<PortSpec>& ps, bool in) {
    if (ps.empty()) return;
    out += fmt::format("{}:\n", title);
    for (auto& p : ps)
      out += fmt::format("  {:<14} {:<10}{} {}\n", p.name, p.type + (p.multi ? "[]" : ""),
                         in ? (p.required ? "" : " (optional)") : "", p.doc);
  };
  ports("inputs", s.inputs, true);
  ports("outputs", s.outputs, false);
  if (!s.params.empty()) {
    out += "params:\n";
    for (auto& p : s.params) {
      std::string range;
      if (p.min || p.max)
        range = fmt::format(" range [{}, {}]", p.min ? fmt::format("{}", *p.min) : "-inf",
                            p.max ? fmt::format("{}", *p.max) : "inf");
      if (!p.choices.empty()) range = fmt::format(" one of {}", fmt::join(p.choices, "|"));
      out += fmt::format("  {:<16} {:<24} default {}{}\n      {}\n", p.name, param_type_name(p.type),
                         format_default(p), range, p.doc);
    }
  }
  return out;
}

ParamValue graph_json_schema() {
  json node_variants = json::array();
  for (const NodeType* t : all_node_types()) {
    const NodeSpec& s = t->spec;
    json props = json::object();
    json required = json::array();
    for (auto& p : s.params) {
      props[p.name] = param_schema(p);
      if (p.default_value.is_null()) required.push_back(p.name);
    }
    json inputs = json::object();
    for (auto& p : s.inputs) {
      json src = {{"type", "string"}, {"pattern", "^[A-Za-z_][A-Za-z0-9_]*(\\.[A-Za-z_][A-Za-z0-9_]*)?$"}};
      inputs[p.name] = p.multi ? json{{"type", "array"}, {"items", src}} : src;
      inputs[p.name]["description"] = p.doc;
    }
    json params = {{"type", "object"},
                   {"properties", props},
                   {"additionalProperties", false},
                   {"patternProperties", {{"^_", json::object()}}}};
    if (!required.empty()) params["required"] = required;
    node_variants.push_back(
        {{"if", {{"properties", {{"type", {{"const", s.type}}}}}}},
         {"then",
          {{"properties",
            {{"params", params},
             {"inputs", {{"type", "object"}, {"properties", inputs}, {"additionalProperties", false}}}}}}},
         {"description", s.doc}});
  }
  std::vector<std::string> names;
  for (const NodeType* t : all_node_types()) names.push_back(t->spec.type);
  json node = {{"type", "object"},
               {"required", {"type"}},
               {"properties",
                {{"type", {{"enum", names}}},
                 {"params", {{"type", "object"}}},
                 {"inputs", {{"type", "object"}}},
                 {"doc", {{"type", "string"}}}}},
               {"patternProperties", {{"^_", json::object()}}},
               {"additionalProperties", false},
               {"allOf", node_variants}};
  json parameter = {{"type", "object"},
                    {"required", {"default"}},
                    {"properties",
                     {{"default", json::object()},
                      {"bind", {{"type", "array"}, {"items", {{"type", "string"}}}}},
                      {"doc", {{"type", "string"}}},
                      {"min", {{"type", "number"}}},
                      {"max", {{"type", "number"}}},
                      {"enum", {{"type", "array"}}}}},
                    {"patternProperties", {{"^_", json::object()}}},
                    {"additionalProperties", false}};
  const json schema = {{"$schema", "https://json-schema.org/draft/2020-12/schema"},
                       {"title", "texgraph graph file (format 1)"},
                       {"type", "object"},
                       {"required", {"texgraph", "nodes"}},
                       {"properties",
                        {{"texgraph", {{"const", 1}}},
                         {"description", {{"type", "string"}}},
                         {"parameters", {{"type", "object"}, {"additionalProperties", parameter}}},
                         {"nodes",
                          {{"type", "object"},
                           {"propertyNames", {{"pattern", "^[A-Za-z_][A-Za-z0-9_]*$"}}},
                           {"additionalProperties", node}}},
                         {"outputs", {{"type", "array"}, {"items", {{"type", "string"}}}}}}},
                       {"patternProperties", {{"^_", json::object()}}},
                       {"additionalProperties", false}};
  return to_param_value(schema);
}

std::string first_sentence(const std::string& doc) {
  static const char* const kAbbreviations[] = {"e.g", "i.e", "etc", "cf", "vs", "approx", "Rec", "Fig", "No"};
  int depth = 0;
  for (size_t i = 0; i < doc.size(); ++i) {
    const char c = doc[i];
    if (c == '(' || c == '[') ++depth;
    if ((c == ')' || c == ']') && depth > 0) --depth;
    if (c != '.' || depth > 0) continue;
    if (i + 1 < doc.size() && doc[i + 1] != ' ') continue;                       // "1.5", "name.####.obj"
    if (i + 2 < doc.size() && doc[i + 2] >= '0' && doc[i + 2] <= '9') continue;  // "Rec. 709"
    size_t w = i;
    while (w > 0 && doc[w - 1] != ' ' && doc[w - 1] != '(') --w;
    const std::string word = doc.substr(w, i - w);
    if (std::find(std::begin(kAbbreviations), std::end(kAbbreviations), word) != std::end(kAbbreviations))
      continue;
    return doc.substr(0, i + 1);
  }
  return doc;
}

std::string node_types_markdown_table() {
  std::string out = "| type | inputs | outputs | params | what it does |\n|---|---|---|---|---|\n";
  for (const NodeType* t : all_node_types()) {
    const NodeSpec& s = t->spec;
    std::vector<std::string> in, outp, params;
    for (auto& p : s.inputs) in.push_back(fmt::format("`{}`{}", p.name, p.required ? "" : "?"));
    for (auto& p : s.outputs) outp.push_back(fmt::format("`{}`", p.name));
    for (auto& p : s.params) params.push_back(fmt::format("`{}`", p.name));
    const std::string doc = first_sentence(s.doc);
    out += fmt::format("| `{}` | {} | {} | {} | {} |\n", s.type, fmt::join(in, ", "), fmt::join(outp, ", "),
                       fmt::join(params, ", "), doc);
  }
  return out;
}

static size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  size_t best_d = std::max<size_t>(2, word.size() / 3) + 1;
  for (auto& c : candidates) {
    size_t d = edit_distance(word, c);
    if (d < best_d) best_d = d, best = c;
  }
  return best;
}

TEXGRAPH_END_NAMESPACE  // namespace texgraph
