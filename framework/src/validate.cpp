// Graph::resolve: every check that must pass before anything is computed, each problem collected.
#include <fmt/format.h>

#include <cmath>
#include <set>

#include "texgraph/graph.h"
#include "texgraph/hash.h"
#include "texgraph/registry.h"

namespace texgraph {
namespace {

// Where a node param's value came from, so a message points at what the user wrote.
struct Origin {
  std::string file, pointer;
  bool set = false;  // given through Graph::set (or --set), not written in the graph
};

std::string kind_of(const json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array";
  return "an object";
}

std::string short_dump(const json& v) {
  std::string s = v.dump();
  return s.size() > 40 ? s.substr(0, 37) + "..." : s;
}

// Checks one param value against its spec; returns an error message or "" and normalises `v` (e.g. 3.0 -> 3).
std::string check_param(const ParamSpec& p, json& v) {
  auto in_range = [&](double x) -> std::string {
    if (!std::isfinite(x)) return fmt::format("must be finite, got {}", x);
    if (p.min && x < *p.min) return fmt::format("{} is below the minimum {}", x, *p.min);
    if (p.max && x > *p.max) return fmt::format("{} is above the maximum {}", x, *p.max);
    return "";
  };
  auto as_int = [&](json& e) -> bool {
    if (e.is_number_integer()) return true;
    if (e.is_number_float()) {
      double d = e.get<double>();
      if (std::isfinite(d) && d == std::floor(d) && std::fabs(d) < 9e15) {
        e = int64_t(d);
        return true;
      }
    }
    return false;
  };
  switch (p.type) {
    case ParamType::Bool:
      return v.is_boolean() ? ""
                            : fmt::format("expected true or false, got {} {}", kind_of(v), short_dump(v));
    case ParamType::Int:
      if (!as_int(v)) return fmt::format("expected an integer, got {} {}", kind_of(v), short_dump(v));
      return in_range(double(v.get<int64_t>()));
    case ParamType::Float:
      if (!v.is_number()) return fmt::format("expected a number, got {} {}", kind_of(v), short_dump(v));
      return in_range(v.get<double>());
    case ParamType::String:
      return v.is_string() ? "" : fmt::format("expected a string, got {} {}", kind_of(v), short_dump(v));
    case ParamType::Enum:
      if (!v.is_string() ||
          std::find(p.choices.begin(), p.choices.end(), v.get<std::string>()) == p.choices.end()) {
        std::string hint = v.is_string() ? did_you_mean(v.get<std::string>(), p.choices) : "";
        return fmt::format("expected one of {}, got {}{}", fmt::join(p.choices, ", "), short_dump(v),
                           hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint));
      }
      return "";
    case ParamType::InputPath:
    case ParamType::OutputPath:
      if (!v.is_string() || v.get<std::string>().empty())
        return fmt::format("expected a file path, got {} {}", kind_of(v), short_dump(v));
      if (v.get<std::string>().find('\0') != std::string::npos) return "a path cannot contain NUL";
      return "";
    case ParamType::IntPair:
      if (!v.is_array() || v.size() != 2)
        return fmt::format("expected [a, b] (two integers), got {}", short_dump(v));
      for (auto& e : v) {
        if (!as_int(e)) return fmt::format("expected [a, b] (two integers), got {}", short_dump(v));
        if (auto r = in_range(double(e.get<int64_t>())); !r.empty()) return r;
      }
      return "";
    case ParamType::FloatList:
      if (!v.is_array()) return fmt::format("expected a list of numbers, got {}", short_dump(v));
      if (p.size && v.size() != p.size) return fmt::format("expected {} numbers, got {}", p.size, v.size());
      for (auto& e : v) {
        if (!e.is_number()) return fmt::format("expected a list of numbers, got {}", short_dump(v));
        if (auto r = in_range(e.get<double>()); !r.empty()) return r;
      }
      return "";
    case ParamType::StringList:
      if (v.is_string()) return "";
      if (v.is_array() && !v.empty()) {
        for (auto& e : v)
          if (!e.is_string())
            return fmt::format("expected a string or a list of strings, got {}", short_dump(v));
        return "";
      }
      return fmt::format("expected a string or a non-empty list of strings, got {}", short_dump(v));
    case ParamType::Json:
      return "";
  }
  return "";
}

// Sources the runtime supplies itself: compiled-in resources and scenes a host application registered.
bool is_builtin(const std::string& s) { return s.rfind("builtin:", 0) == 0 || s.rfind("host:", 0) == 0; }

bool inside(const std::filesystem::path& path, const std::filesystem::path& dir) {
  auto p = std::filesystem::weakly_canonical(path), d = std::filesystem::weakly_canonical(dir);
  auto pi = p.begin(), di = d.begin();
  for (; di != d.end(); ++di, ++pi) {
    if (di->empty()) continue;  // trailing separator
    if (pi == p.end() || *pi != *di) return false;
  }
  return true;
}

}  // namespace

ResolvedGraph Graph::resolve(const std::filesystem::path& out_dir_in, bool allow_outside_out) const {
  std::vector<Diagnostic> diags = pending_;
  auto err = [&](const std::string& file, std::string pointer, std::string node, std::string param,
                 std::string msg) {
    diags.push_back({file, std::move(pointer), std::move(node), std::move(param), std::move(msg)});
  };
  ResolvedGraph rg;
  rg.file = file_;
  rg.out_dir = std::filesystem::absolute(out_dir_in).lexically_normal();
  rg.allow_outside_out = allow_outside_out;

  // 1. Node params as written, then graph parameters through their binds, then --set node.param.
  std::map<std::string, json> params;
  std::map<std::string, std::map<std::string, Origin>> origin;
  for (auto& [id, n] : nodes_) {
    params[id] = n.params;
    for (auto& [k, _] : n.params.items())
      origin[id][k] = {file_, "/nodes/" + id + "/params/" + json_pointer_token(k)};
  }
  for (auto& [name, gp] : parameters_) {
    bool from_set = gp.value != gp.default_value;
    const auto set_by = set_origins_.find(name);
    std::string pfile = !from_set ? file_ : set_by != set_origins_.end() ? set_by->second : file_;
    std::string pptr = from_set ? "" : "/parameters/" + json_pointer_token(name) + "/default";
    size_t problems_before = diags.size();
    if (gp.min || gp.max) {
      if (gp.value.is_number()) {
        double x = gp.value.get<double>();
        if (!std::isfinite(x) || (gp.min && x < *gp.min) || (gp.max && x > *gp.max))
          err(pfile, pptr, "", name,
              fmt::format("parameter '{}' = {} is outside [{}, {}]", name, short_dump(gp.value),
                          gp.min ? fmt::format("{}", *gp.min) : "-inf",
                          gp.max ? fmt::format("{}", *gp.max) : "inf"));
      }
    }
    if (!gp.choices.empty() && std::find(gp.choices.begin(), gp.choices.end(), gp.value) == gp.choices.end())
      err(pfile, pptr, "", name,
          fmt::format("parameter '{}' must be one of {}, got {}", name, json(gp.choices).dump(),
                      short_dump(gp.value)));
    // A value refused here is not bound as well: the node params it drives would report it a second time.
    bool refused = diags.size() > problems_before;
    for (size_t i = 0; i < gp.bind.size(); ++i) {
      const std::string& b = gp.bind[i];
      auto dot = b.find('.');
      std::string node = b.substr(0, dot), param = b.substr(dot + 1);
      if (!nodes_.count(node)) {
        err(file_, fmt::format("/parameters/{}/bind/{}", json_pointer_token(name), i), node, param,
            fmt::format("parameter '{}' binds to a missing node '{}'", name, node));
        continue;
      }
      if (refused) continue;
      params[node][param] = gp.value;
      origin[node][param] = {pfile, from_set ? "" : fmt::format("/parameters/{}", json_pointer_token(name)),
                             from_set};
    }
  }
  for (auto& [node, ps] : set_node_params_.items())
    for (auto& [param, v] : ps.items()) {
      params[node][param] = v;
      const auto set_by = set_origins_.find(node + "." + param);
      origin[node][param] = {set_by != set_origins_.end() ? set_by->second : file_, "", true};
    }

  // 2. Each node: its type, params and inputs.
  std::vector<std::string> type_names;
  for (auto* t : all_node_types()) type_names.push_back(t->spec.type);
  for (auto& [id, n] : nodes_) {
    ResolvedNode rn;
    rn.id = id;
    const NodeType* type = find_node_type(n.type);
    if (!type) {
      if (!n.type.empty()) {
        std::string hint = did_you_mean(n.type, type_names);
        err(file_, "/nodes/" + id + "/type", id, "",
            fmt::format("unknown node type '{}'{}; see graphrun --list-nodes", n.type,
                        hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint)));
      } else {
        // The loader reports it too; resolve() must never return a node without a type.
        err(file_, "/nodes/" + id + "/type", id, "", "missing or non-string \"type\"");
      }
      rg.nodes[id] = std::move(rn);
      continue;
    }
    rn.type = type;
    const NodeSpec& spec = type->spec;
    const size_t node_problems_before = diags.size();
    std::vector<std::string> pnames;
    for (auto& p : spec.params) pnames.push_back(p.name);
    json resolved = json::object();
    for (auto& [k, v] : params[id].items()) {
      if (!k.empty() && k[0] == '_') continue;
      auto it =
          std::find_if(spec.params.begin(), spec.params.end(), [&k = k](auto& p) { return p.name == k; });
      const Origin& o = origin[id][k];
      if (it == spec.params.end()) {
        std::string hint = did_you_mean(k, pnames);
        err(o.file, o.pointer, id, k,
            fmt::format("{} has no param '{}'{}", spec.type, k,
                        hint.empty() ? fmt::format("; params: {}", fmt::join(pnames, ", "))
                                     : fmt::format(" (did you mean '{}'?)", hint)));
        continue;
      }
      json value = v;
      if (auto msg = check_param(*it, value); !msg.empty()) {
        err(o.file, o.pointer, id, k, msg);
        continue;
      }
      resolved[k] = value;
    }
    for (auto& p : spec.params) {
      if (resolved.contains(p.name) || params[id].contains(p.name)) continue;
      if (p.default_value.is_null())
        err(file_, "/nodes/" + id + "/params", id, p.name,
            fmt::format("required param '{}' is missing", p.name));
      else
        resolved[p.name] = p.default_value;
    }
    // Paths: inputs against the graph's folder, outputs against --out (and kept inside it).
    for (auto& p : spec.params) {
      if (!resolved.contains(p.name) || !resolved[p.name].is_string()) continue;
      std::string s = resolved[p.name];
      const Origin& o = origin[id].count(p.name) ? origin[id][p.name] : Origin{file_, ""};
      if (p.type == ParamType::InputPath && !is_builtin(s)) {
        // Paths written in the graph are relative to the graph's folder; paths given with --set (or
        // Graph::set) are relative to the working folder, where the user typed them.
        std::filesystem::path fp(s);
        if (fp.is_relative()) fp = (o.set ? std::filesystem::current_path() : base_dir_) / fp;
        fp = fp.lexically_normal();
        resolved[p.name] = fp.string();
        if (s.find('#') == std::string::npos &&
            s.find("<UDIM>") == std::string::npos) {  // patterns: the node checks its files
          std::error_code ec;
          if (!std::filesystem::exists(fp, ec))
            err(o.file, o.pointer, id, p.name, fmt::format("file not found: {}", fp.string()));
          else if (std::filesystem::is_directory(fp, ec))
            err(o.file, o.pointer, id, p.name, fmt::format("is a folder, not a file: {}", fp.string()));
          else
            rn.input_files.push_back(fp.string());
        }
      } else if (p.type == ParamType::OutputPath) {
        std::filesystem::path fp(s);
        if (fp.is_relative()) fp = rg.out_dir / fp;
        fp = fp.lexically_normal();
        resolved[p.name] = fp.string();
        if (!allow_outside_out && !inside(fp, rg.out_dir))
          err(o.file, o.pointer, id, p.name,
              fmt::format("writes outside the output folder {} ({}); use --allow-outside-out to permit it",
                          rg.out_dir.string(), fp.string()));
      }
    }
    rn.params = resolved;
    if (spec.check_params && diags.size() == node_problems_before) {
      try {
        spec.check_params(ParamView(rn.params, spec, id));
      } catch (const NodeError& e) {
        const Origin o =
            origin[id].count(e.param()) ? origin[id][e.param()] : Origin{file_, "/nodes/" + id + "/params"};
        err(o.file, o.pointer, id, e.param(), e.what());
      }
    }

    // Inputs.
    std::vector<std::string> port_names;
    for (auto& p : spec.inputs) port_names.push_back(p.name);
    for (auto& [port, srcs] : n.inputs) {
      if (std::find(port_names.begin(), port_names.end(), port) == port_names.end()) {
        std::string hint = did_you_mean(port, port_names);
        err(file_, "/nodes/" + id + "/inputs/" + json_pointer_token(port), id, port,
            fmt::format("{} has no input '{}'{}", spec.type, port,
                        hint.empty()
                            ? fmt::format("; inputs: {}",
                                          port_names.empty() ? "none"
                                                             : fmt::format("{}", fmt::join(port_names, ", ")))
                            : fmt::format(" (did you mean '{}'?)", hint)));
      }
    }
    for (auto& p : spec.inputs) {
      std::string ptr = "/nodes/" + id + "/inputs/" + p.name;
      auto it = n.inputs.find(p.name);
      if (it == n.inputs.end() || it->second.empty()) {
        if (p.required)
          err(file_, ptr, id, p.name,
              fmt::format("required input '{}' ({}) is not connected", p.name, p.type));
        continue;
      }
      if (!p.multi && it->second.size() > 1)
        err(file_, ptr, id, p.name,
            fmt::format("input '{}' takes one source, got {}", p.name, it->second.size()));
      std::vector<Source> checked;
      for (auto src : it->second) {
        auto sn = nodes_.find(src.node);
        if (sn == nodes_.end()) {
          std::vector<std::string> ids;
          for (auto& [k, _] : nodes_) ids.push_back(k);
          std::string hint = did_you_mean(src.node, ids);
          err(file_, ptr, id, p.name,
              fmt::format("input '{}' names a missing node '{}'{}", p.name, src.node,
                          hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint)));
          continue;
        }
        const NodeType* st = find_node_type(sn->second.type);
        if (!st) continue;  // reported above
        const PortSpec* out = nullptr;
        if (src.port.empty()) {
          out = &st->spec.outputs.front();
          src.port = out->name;
        } else {
          for (auto& o : st->spec.outputs)
            if (o.name == src.port) out = &o;
          if (!out) {
            std::vector<std::string> outs;
            for (auto& o : st->spec.outputs) outs.push_back(o.name);
            err(file_, ptr, id, p.name,
                fmt::format("node '{}' ({}) has no output '{}'; outputs: {}", src.node, st->spec.type,
                            src.port, fmt::join(outs, ", ")));
            continue;
          }
        }
        if (p.type != "any" && out->type != "any" && out->type != p.type)
          err(file_, ptr, id, p.name,
              fmt::format("input '{}' expects {}, but '{}.{}' gives {}", p.name, p.type, src.node, out->name,
                          out->type));
        checked.push_back(src);
      }
      rn.inputs.emplace_back(p.name, std::move(checked));
    }
    rg.nodes[id] = std::move(rn);
  }

  // 3. Cycles (iterative DFS: graphs of 10,000 nodes must not recurse deeply) and topological order.
  {
    std::map<std::string, int> state;  // 0 new, 1 on stack, 2 done
    bool cycle_reported = false;
    // Start from the outputs in the order the graph lists them, so the order (and --stats) follows the file.
    std::vector<std::string> starts;
    for (auto& o : outputs_)
      if (nodes_.count(o)) starts.push_back(o);
    for (auto& [id, _] : nodes_) starts.push_back(id);
    // Each node's dependencies, listed once: rebuilding them at every step is quadratic for a node
    // with 10,000 inputs.
    std::map<std::string, std::vector<std::string>> deps_of;
    for (auto& [id, n] : nodes_) {
      auto& deps = deps_of[id];
      for (auto& [__, srcs] : n.inputs)
        for (auto& s : srcs)
          if (nodes_.count(s.node)) deps.push_back(s.node);
    }
    for (auto& start : starts) {
      if (state[start]) continue;
      std::vector<std::pair<std::string, size_t>> stack{{start, 0}};
      state[start] = 1;
      while (!stack.empty()) {
        auto& [id, next] = stack.back();
        const std::vector<std::string>& deps = deps_of.at(id);
        if (next < deps.size()) {
          std::string d = deps[next++];
          if (state[d] == 0) {
            state[d] = 1;
            stack.push_back({d, 0});
          } else if (state[d] == 1 && !cycle_reported) {
            std::vector<std::string> path;
            size_t i = 0;
            while (stack[i].first != d) ++i;
            for (; i < stack.size(); ++i) path.push_back(stack[i].first);
            // Printed in data-flow order: each node feeds the next.
            std::reverse(path.begin(), path.end());
            path.insert(path.begin(), d);
            if (path.size() > 12) {  // a long cycle: its ends name it, the line stays readable
              size_t hidden = path.size() - 10;
              path.erase(path.begin() + 5, path.end() - 5);
              path.insert(path.begin() + 5, fmt::format("({} more)", hidden));
            }
            err(file_, "/nodes/" + d + "/inputs", d, "",
                fmt::format("cycle: {} (a node cannot depend on its own output)", fmt::join(path, " -> ")));
            cycle_reported = true;
          }
        } else {
          state[id] = 2;
          rg.topo_order.push_back(id);
          stack.pop_back();
        }
      }
    }
  }

  rg.outputs = outputs_;
  if (rg.outputs.empty() && !nodes_.empty() && diags.empty())
    err(file_, "/outputs", "", "", "the graph has no outputs to evaluate");
  if (!diags.empty()) throw GraphError(diags);

  // 4. Local part of each cache key: type, version, implementation identity, resolved params, node-specific
  // extras.
  for (auto& [id, rn] : rg.nodes) {
    Hasher h;
    h.str(rn.type->spec.type)
        .u64(uint64_t(rn.type->spec.version))
        .str(rn.type->identity)
        .str(rn.params.dump());
    if (rn.type->spec.hash_extra) h.str(rn.type->spec.hash_extra(ParamView(rn.params, rn.type->spec, id)));
    Hash128 hh = h.finish();
    rn.local_hash_lo = hh.lo;
    rn.local_hash_hi = hh.hi;
  }
  return rg;
}

}  // namespace texgraph
