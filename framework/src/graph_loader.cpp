// Parsing graph documents into the Graph model, with every structural problem collected.
#include <fmt/format.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "texgraph/graph.h"
#include "texgraph/json.h"
#include "texgraph/registry.h"

TEXGRAPH_BEGIN_NAMESPACE

class GraphLoader {
 public:
  GraphLoader(Graph& g, std::vector<Diagnostic>& diags) : g_(g), diags_(diags) {}

  void error(std::string pointer, std::string node, std::string param, std::string message) {
    diags_.push_back({g_.file_, std::move(pointer), std::move(node), std::move(param), std::move(message)});
  }

  // Reports keys of `obj` not in `allowed` (keys starting with '_' are free for comments).
  void check_keys(const json& obj, const std::vector<std::string>& allowed, const std::string& pointer,
                  const std::string& node, const char* what) {
    for (auto& [k, _] : obj.items()) {
      if (!k.empty() && k[0] == '_') continue;
      if (std::find(allowed.begin(), allowed.end(), k) != allowed.end()) continue;
      std::string hint = did_you_mean(k, allowed);
      error(pointer + "/" + json_pointer_token(k), node, "",
            fmt::format("unknown {} key '{}'{}", what, k,
                        hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint)));
    }
  }

  static bool parse_source(const std::string& s, Source& out) {
    static const std::regex re(R"(^([A-Za-z_][A-Za-z0-9_]*)(?:\.([A-Za-z_][A-Za-z0-9_]*))?$)");
    std::smatch m;
    if (!std::regex_match(s, m, re)) return false;
    out.node = m[1];
    out.port = m[2];
    return true;
  }

  void load(const json& doc) {
    if (!doc.is_object()) {
      error("", "", "", "a graph file must be a JSON object");
      return;
    }
    check_keys(doc, {"texgraph", "description", "parameters", "nodes", "outputs"}, "", "", "top-level");
    for (auto& [k, v] : doc.items())
      if (!k.empty() && k[0] == '_') g_.tool_keys_[k] = to_param_value(v);
    if (!doc.contains("texgraph")) {
      error("/texgraph", "", "", "missing \"texgraph\": 1 (the format version)");
    } else if (!doc["texgraph"].is_number_integer()) {
      error("/texgraph", "", "", "the format version must be an integer");
    } else if (doc["texgraph"].get<int64_t>() > kGraphFormatVersion) {
      error("/texgraph", "", "",
            fmt::format("format version {} is newer than this runtime supports ({}); update texgraph",
                        doc["texgraph"].get<int64_t>(), kGraphFormatVersion));
    } else if (doc["texgraph"].get<int64_t>() < 1) {
      error("/texgraph", "", "", "the format version must be 1");
    }
    if (doc.contains("description")) {
      if (doc["description"].is_string())
        g_.description_ = doc["description"];
      else
        error("/description", "", "", "description must be a string");
    }
    load_nodes(doc);
    load_parameters(doc);
    load_outputs(doc);
  }

  void load_nodes(const json& doc) {
    if (!doc.contains("nodes")) {
      error("/nodes", "", "", "missing \"nodes\"");
      return;
    }
    const json& nodes = doc["nodes"];
    if (!nodes.is_object()) {
      error("/nodes", "", "", "\"nodes\" must be an object mapping node ids to nodes");
      return;
    }
    static const std::regex id_re("^[A-Za-z_][A-Za-z0-9_]*$");
    for (auto& [id, n] : nodes.items()) {
      std::string ptr = "/nodes/" + json_pointer_token(id);
      if (!std::regex_match(id, id_re)) {
        error(ptr, id, "", "node ids must match [A-Za-z_][A-Za-z0-9_]*");
        continue;
      }
      if (!n.is_object()) {
        error(ptr, id, "", "a node must be an object with \"type\"");
        continue;
      }
      check_keys(n, {"type", "params", "inputs", "doc"}, ptr, id, "node");
      NodeInstance inst;
      inst.id = id;
      if (!n.contains("type") || !n["type"].is_string()) {
        error(ptr + "/type", id, "", "missing or non-string \"type\"");
      } else {
        inst.type = n["type"];
      }
      if (n.contains("params")) {
        if (n["params"].is_object())
          inst.params = to_param_value(n["params"]);
        else
          error(ptr + "/params", id, "", "\"params\" must be an object");
      }
      if (n.contains("doc") && n["doc"].is_string()) inst.doc = n["doc"];
      if (n.contains("inputs")) {
        if (!n["inputs"].is_object()) {
          error(ptr + "/inputs", id, "", "\"inputs\" must be an object mapping ports to sources");
        } else {
          for (auto& [port, src] : n["inputs"].items()) {
            if (!port.empty() && port[0] == '_') continue;
            std::string pptr = ptr + "/inputs/" + json_pointer_token(port);
            auto& list = inst.inputs[port];
            // Structured bindings are captured through init-captures: clang 14 (the fuzz build) cannot
            // capture them directly.
            auto add = [&, &id = id, &port = port](const json& s, const std::string& sp) {
              Source so;
              if (!s.is_string() || !parse_source(s.get<std::string>(), so))
                error(sp, id, port, "a source must be \"node\" or \"node.port\"");
              else
                list.push_back(so);
            };
            if (src.is_array()) {
              for (size_t i = 0; i < src.size(); ++i) add(src[i], pptr + "/" + std::to_string(i));
            } else {
              add(src, pptr);
            }
          }
        }
      }
      g_.nodes_[id] = std::move(inst);
    }
  }

  void load_parameters(const json& doc) {
    if (!doc.contains("parameters")) return;
    const json& ps = doc["parameters"];
    if (!ps.is_object()) {
      error("/parameters", "", "", "\"parameters\" must be an object");
      return;
    }
    for (auto& [name, p] : ps.items()) {
      if (!name.empty() && name[0] == '_') continue;
      std::string ptr = "/parameters/" + json_pointer_token(name);
      if (!p.is_object()) {
        error(ptr, "", name, "a parameter must be an object with \"default\"");
        continue;
      }
      check_keys(p, {"default", "bind", "doc", "min", "max", "enum"}, ptr, "", "parameter");
      GraphParameter gp;
      gp.name = name;
      if (!p.contains("default"))
        error(ptr + "/default", "", name, "a parameter needs a \"default\"");
      else
        gp.default_value = gp.value = to_param_value(p["default"]);
      if (p.contains("bind")) {
        const json& b = p["bind"];
        auto add = [&, &name = name](const json& e) {
          if (e.is_string() && e.get<std::string>().find('.') != std::string::npos)
            gp.bind.push_back(e);
          else
            error(ptr + "/bind", "", name, "bind entries must be \"node.param\" strings");
        };
        if (b.is_array())
          for (auto& e : b) add(e);
        else
          add(b);
      }
      if (p.contains("doc") && p["doc"].is_string()) gp.doc = p["doc"];
      for (const char* k : {"min", "max"}) {
        if (!p.contains(k)) continue;
        if (!p[k].is_number()) {
          error(ptr + "/" + k, "", name, fmt::format("\"{}\" must be a number", k));
          continue;
        }
        (std::string(k) == "min" ? gp.min : gp.max) = p[k].get<double>();
      }
      if (p.contains("enum")) {
        if (p["enum"].is_array())
          for (auto& e : p["enum"]) gp.choices.push_back(to_param_value(e));
        else
          error(ptr + "/enum", "", name, "\"enum\" must be an array");
      }
      g_.parameters_[name] = std::move(gp);
    }
  }

  void load_outputs(const json& doc) {
    if (!doc.contains("outputs")) return;
    const json& o = doc["outputs"];
    if (!o.is_array()) {
      error("/outputs", "", "", "\"outputs\" must be an array of node ids");
      return;
    }
    g_.outputs_explicit_ = true;
    for (size_t i = 0; i < o.size(); ++i) {
      if (!o[i].is_string()) {
        error("/outputs/" + std::to_string(i), "", "", "outputs must be node ids (strings)");
        continue;
      }
      std::string id = o[i];
      if (!g_.nodes_.count(id) && doc.contains("nodes") && doc["nodes"].is_object()) {
        std::vector<std::string> ids;
        for (auto& [k, _] : g_.nodes_) ids.push_back(k);
        std::string hint = did_you_mean(id, ids);
        error("/outputs/" + std::to_string(i), id, "",
              "output names no node" +
                  (hint.empty() ? std::string() : fmt::format(" (did you mean '{}'?)", hint)));
        continue;
      }
      g_.outputs_.push_back(id);
    }
  }

  void default_outputs() {
    if (g_.outputs_explicit_) return;
    std::set<std::string> consumed;
    for (auto& [_, n] : g_.nodes_)
      for (auto& [__, srcs] : n.inputs)
        for (auto& s : srcs) consumed.insert(s.node);
    for (auto& [id, _] : g_.nodes_)
      if (!consumed.count(id)) g_.outputs_.push_back(id);
  }

 private:
  Graph& g_;
  std::vector<Diagnostic>& diags_;
};

// Deeper documents are refused before parsing: copying and printing a json value recurse once per
// level, so a file (or --set value) of a million '[' would exhaust the stack. Graphs need a handful.
constexpr size_t kMaxJsonDepth = 256;

// Byte offset where nesting first exceeds kMaxJsonDepth, or npos. Brackets inside strings don't count.
static size_t excessive_nesting_at(const std::string& text) {
  size_t depth = 0;
  bool in_string = false;
  for (size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) return i;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return std::string::npos;
}

// nlohmann reports a number too large for a double ("number overflow parsing '1e999'") as
// out_of_range, not parse_error; this is the literal it quotes.
static std::string overflow_literal(const std::string& what) {
  auto a = what.find('\''), b = what.rfind('\'');
  return a == std::string::npos || b <= a ? std::string() : what.substr(a + 1, b - a - 1);
}

static std::pair<size_t, size_t> line_and_column(const std::string& text, size_t byte) {
  size_t line = 1, col = 1;
  for (size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n')
      ++line, col = 1;
    else
      ++col;
  }
  return {line, col};
}

// A graph with structural problems (a misspelt key, a node that is not an object) is not returned, but
// what could be loaded is still resolved, so one run reports every problem instead of one kind per fix.
// Left out: problems of nodes already reported, and references to nodes that could not be loaded.
static void add_semantic_problems(const Graph& g, const json& doc, std::vector<Diagnostic>& diags) {
  // "/nodes/x/params/y" -> "/nodes/x": the object a diagnostic is about.
  auto owner = [](const std::string& pointer) {
    size_t second = pointer.find('/', 1);
    if (second == std::string::npos) return pointer;
    size_t third = pointer.find('/', second + 1);
    return third == std::string::npos ? pointer : pointer.substr(0, third);
  };
  std::set<std::string> reported, reported_owners, dropped;
  for (const Diagnostic& d : diags) {
    if (!d.node.empty()) reported.insert(d.node);
    if (!d.pointer.empty()) reported_owners.insert(owner(d.pointer));
  }
  if (doc.is_object() && doc.contains("nodes") && doc["nodes"].is_object())
    for (auto& [id, _] : doc["nodes"].items())
      if (!g.nodes().count(id)) dropped.insert(id);
  try {
    (void)g.resolve(g.base_dir() / "out", /*allow_outside_out=*/true);  // --out is not known yet
  } catch (const GraphError& e) {
    for (const Diagnostic& d : e.diagnostics()) {
      if (reported.count(d.node) || reported_owners.count(owner(d.pointer)) || d.pointer == "/outputs")
        continue;
      if (!dropped.count(d.node) && !dropped.count(d.refers_to)) diags.push_back(d);
    }
  } catch (const std::exception&) {
    // Whatever resolve() could not make of a broken graph: the structural problems already say enough.
  }
}

Graph Graph::load_string(const std::string& text, const std::filesystem::path& base_dir,
                         const std::string& name) {
  Graph g;
  g.file_ = name;
  g.base_dir_ = std::filesystem::absolute(base_dir).lexically_normal();
  std::vector<Diagnostic> diags;
  json doc;
  if (size_t at = excessive_nesting_at(text); at != std::string::npos) {
    auto [line, col] = line_and_column(text, at);
    throw GraphError({{name, "", "", "",
                       fmt::format("malformed JSON at line {}, column {}: nested more than {} levels", line,
                                   col, kMaxJsonDepth)}});
  }
  try {
    doc = json::parse(text);
  } catch (const json::out_of_range& e) {
    std::string literal = overflow_literal(e.what());
    auto [line, col] = line_and_column(text, literal.empty() ? 0 : text.find(literal));
    throw GraphError(
        {{name, "", "", "",
          fmt::format("malformed JSON at line {}, column {}: number {} is out of range (numbers must "
                      "be finite)",
                      line, col, literal)}});
  } catch (const json::parse_error& e) {
    auto [line, col] = line_and_column(text, e.byte == 0 ? 0 : e.byte - 1);
    // nlohmann's text is "[json.exception.parse_error.101] parse error at line L, column C: <what>".
    std::string what = e.what();
    auto pos = what.find(": ", what.find("parse error"));
    diags.push_back({name, "", "", "",
                     fmt::format("malformed JSON at line {}, column {}: {}", line, col,
                                 pos == std::string::npos ? what : what.substr(pos + 2))});
    throw GraphError(diags);
  }
  GraphLoader loader(g, diags);
  loader.load(doc);
  loader.default_outputs();
  if (!diags.empty()) {
    add_semantic_problems(g, doc, diags);
    throw GraphError(diags);
  }
  return g;
}

Graph Graph::load_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in || std::filesystem::is_directory(path))
    throw GraphError({{path.string(), "", "", "", "cannot read the graph file (missing or unreadable)"}});
  std::stringstream ss;
  ss << in.rdbuf();
  auto abs = std::filesystem::absolute(path);
  return load_string(ss.str(), abs.parent_path(), path.string());
}

ParamValue Graph::parse_set_value(const std::string& text) {
  if (excessive_nesting_at(text) != std::string::npos)
    throw GraphError({{"--set", "", "", "", fmt::format("value nested more than {} levels", kMaxJsonDepth)}});
  try {
    return to_param_value(json::parse(text));
  } catch (const json::out_of_range& e) {
    throw GraphError(
        {{"--set", "", "", "",
          fmt::format("number {} is out of range (numbers must be finite)", overflow_literal(e.what()))}});
  } catch (const json::parse_error&) {
    json bare(text);  // a bare string: --set scene=robot.glb
    try {
      (void)bare.dump();  // cache keys and messages print it: it must be UTF-8 like a graph file
    } catch (const json::type_error&) {
      throw GraphError({{"--set", "", "", "", "the value is not valid UTF-8 text"}});
    }
    return to_param_value(bare);
  }
}

void Graph::set(const std::string& name, const ParamValue& value) { set(name, value, file_); }

void Graph::set(const std::string& name, const ParamValue& value, const std::string& origin) {
  auto dot = name.find('.');
  if (dot == std::string::npos) {
    auto it = parameters_.find(name);
    if (it == parameters_.end()) {
      std::vector<std::string> names;
      for (auto& [k, _] : parameters_) names.push_back(k);
      std::string hint = did_you_mean(name, names);
      throw GraphError(
          {{origin, "", "", name,
            fmt::format("'{}' is not a parameter of {}{}; parameters: {}; use node.param for node params",
                        name, file_, hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint),
                        names.empty() ? "none" : fmt::format("{}", fmt::join(names, ", ")))}});
    }
    it->second.value = value;
    set_origins_[name] = origin;
    return;
  }
  std::string node = name.substr(0, dot), param = name.substr(dot + 1);
  if (!nodes_.count(node)) {
    std::vector<std::string> ids;
    for (auto& [k, _] : nodes_) ids.push_back(k);
    std::string hint = did_you_mean(node, ids);
    throw GraphError({{origin, "", node, param,
                       fmt::format("{} has no node '{}'{}", file_, node,
                                   hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint))}});
  }
  set_node_params_[node][param] = value;
  set_origins_[name] = origin;
}

void Graph::set_assignment(const std::string& assignment) {
  auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw GraphError({{"--set", "", "", "", fmt::format("'{}' is not NAME=VALUE", assignment)}});
  std::string name = assignment.substr(0, eq);
  ParamValue value;
  try {
    value = parse_set_value(assignment.substr(eq + 1));
  } catch (const GraphError& e) {
    std::vector<Diagnostic> diags = e.diagnostics();
    auto dot = name.find('.');
    for (auto& d : diags) {
      d.node = dot == std::string::npos ? "" : name.substr(0, dot);
      d.param = dot == std::string::npos ? name : name.substr(dot + 1);
    }
    throw GraphError(diags);
  }
  set(name, value, "--set");
}

void Graph::set_outputs(std::vector<std::string> outputs) {
  std::vector<Diagnostic> diags;
  for (auto& o : outputs)
    if (!nodes_.count(o)) diags.push_back({file_, "", o, "", "requested output names no node"});
  if (!diags.empty()) throw GraphError(diags);
  outputs_ = std::move(outputs);
}

std::vector<std::filesystem::path> shipped_graph_dirs();  // resources.cpp

std::filesystem::path find_graph_file(const std::string& name) {
  std::filesystem::path p(name);
  if (std::filesystem::exists(p)) return p;
  if (p.has_parent_path()) return p;
  for (auto& dir : shipped_graph_dirs())
    if (std::filesystem::exists(dir / p)) return dir / p;
  return p;
}

TEXGRAPH_END_NAMESPACE  // namespace texgraph
