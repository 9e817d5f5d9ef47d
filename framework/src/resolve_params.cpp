// Node params: merged from the graph file, its parameters and --set; then checked and resolved.
#include <fmt/format.h>

#include <cmath>

#include "resolve_steps.h"
#include "texgraph/builtin_source.h"
#include "texgraph/registry.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {

bool inside(const std::filesystem::path& path, const std::filesystem::path& dir) {
  auto p = std::filesystem::weakly_canonical(path), d = std::filesystem::weakly_canonical(dir);
  auto pi = p.begin(), di = d.begin();
  for (; di != d.end(); ++di, ++pi) {
    if (di->empty()) continue;  // trailing separator
    if (pi == p.end() || *pi != *di) return false;
  }
  return true;
}

// A graph parameter's value against its range and choices.
void check_parameter(const std::string& name, const GraphParameter& gp, const std::string& pfile,
                     const std::string& pptr, std::vector<Diagnostic>& diags) {
  const json value = to_json(gp.value);
  if ((gp.min || gp.max) && value.is_number()) {
    double x = value.get<double>();
    if (!std::isfinite(x) || (gp.min && x < *gp.min) || (gp.max && x > *gp.max))
      diags.push_back({pfile, pptr, "", name,
                       fmt::format("parameter '{}' = {} is outside [{}, {}]", name, short_dump(value),
                                   gp.min ? fmt::format("{}", *gp.min) : "-inf",
                                   gp.max ? fmt::format("{}", *gp.max) : "inf")});
  }
  if (!gp.choices.empty() && std::find(gp.choices.begin(), gp.choices.end(), gp.value) == gp.choices.end())
    diags.push_back({pfile, pptr, "", name,
                     fmt::format("parameter '{}' must be one of {}, got {}", name,
                                 ParamValue(gp.choices).dump(), short_dump(value))});
}

}  // namespace

MergedParams merge_params(const ResolveInput& in, const std::map<std::string, GraphParameter>& parameters,
                          const ParamValue& set_node_params,
                          const std::map<std::string, std::string>& set_origins,
                          std::vector<Diagnostic>& diags) {
  MergedParams m;
  for (auto& [id, n] : in.nodes) {
    m.params[id] = to_json(n.params);
    for (auto& [k, _] : n.params.items())
      m.origin[id][k] = {in.file, "/nodes/" + id + "/params/" + json_pointer_token(k)};
  }
  for (auto& [name, gp] : parameters) {
    const bool from_set = gp.value != gp.default_value;
    const auto set_by = set_origins.find(name);
    const std::string pfile = !from_set ? in.file : set_by != set_origins.end() ? set_by->second : in.file;
    const std::string pptr = from_set ? "" : "/parameters/" + json_pointer_token(name) + "/default";
    const size_t problems_before = diags.size();
    check_parameter(name, gp, pfile, pptr, diags);
    // A value refused here is not bound as well: the node params it drives would report it a second time.
    const bool refused = diags.size() > problems_before;
    for (size_t i = 0; i < gp.bind.size(); ++i) {
      const std::string& b = gp.bind[i];
      auto dot = b.find('.');
      std::string node = b.substr(0, dot), param = b.substr(dot + 1);
      if (!in.nodes.count(node)) {
        diags.push_back({in.file, fmt::format("/parameters/{}/bind/{}", json_pointer_token(name), i), node,
                         param, fmt::format("parameter '{}' binds to a missing node '{}'", name, node),
                         node});
        continue;
      }
      if (refused) continue;
      m.params[node][param] = to_json(gp.value);
      m.origin[node][param] = {pfile, from_set ? "" : fmt::format("/parameters/{}", json_pointer_token(name)),
                               from_set};
    }
  }
  for (auto& [node, ps] : set_node_params.items())
    for (auto& [param, v] : ps.items()) {
      m.params[node][param] = to_json(v);
      const auto set_by = set_origins.find(node + "." + param);
      m.origin[node][param] = {set_by != set_origins.end() ? set_by->second : in.file, "", true};
    }
  return m;
}

void resolve_node_params(const ResolveInput& in, const NodeInstance& n, const MergedParams& merged,
                         const ResolvedGraph& rg, ResolvedNode& rn, std::vector<Diagnostic>& diags) {
  const std::string& id = rn.id;
  const NodeSpec& spec = rn.type->spec;
  const size_t node_problems_before = diags.size();
  static const json kNone = json::object();
  static const std::map<std::string, Origin> kNoOrigins;
  auto pit = merged.params.find(id);
  const json& given = pit == merged.params.end() ? kNone : pit->second;
  auto oit = merged.origin.find(id);
  const std::map<std::string, Origin>& origins = oit == merged.origin.end() ? kNoOrigins : oit->second;
  auto origin_of = [&](const std::string& param, Origin fallback) {
    auto it = origins.find(param);
    return it == origins.end() ? fallback : it->second;
  };

  std::vector<std::string> pnames;
  for (auto& p : spec.params) pnames.push_back(p.name);
  json resolved = json::object();
  for (auto& [k, v] : given.items()) {
    if (!k.empty() && k[0] == '_') continue;
    auto it = std::find_if(spec.params.begin(), spec.params.end(), [&k = k](auto& p) { return p.name == k; });
    const Origin o = origin_of(k, Origin{});
    if (it == spec.params.end()) {
      std::string hint = did_you_mean(k, pnames);
      diags.push_back({o.file, o.pointer, id, k,
                       fmt::format("{} has no param '{}'{}", spec.type, k,
                                   hint.empty() ? fmt::format("; params: {}", fmt::join(pnames, ", "))
                                                : fmt::format(" (did you mean '{}'?)", hint))});
      continue;
    }
    json value = v;
    if (auto msg = check_param(*it, value); !msg.empty()) {
      diags.push_back({o.file, o.pointer, id, k, msg});
      continue;
    }
    resolved[k] = value;
  }
  for (auto& p : spec.params) {
    if (resolved.contains(p.name) || given.contains(p.name)) continue;
    if (p.default_value.is_null())
      diags.push_back({in.file, "/nodes/" + id + "/params", id, p.name,
                       fmt::format("required param '{}' is missing", p.name)});
    else
      resolved[p.name] = to_json(p.default_value);
  }
  // Paths: inputs against the graph's folder, outputs against --out (and kept inside it).
  for (auto& p : spec.params) {
    if (!resolved.contains(p.name) || !resolved[p.name].is_string()) continue;
    std::string s = resolved[p.name];
    const Origin o = origin_of(p.name, Origin{in.file, ""});
    if (p.type == ParamType::InputPath && !is_runtime_source(s)) {
      // Paths written in the graph are relative to the graph's folder; paths given with --set (or
      // Graph::set) are relative to the working folder, where the user typed them.
      std::filesystem::path fp(s);
      if (fp.is_relative()) fp = (o.set ? std::filesystem::current_path() : in.base_dir) / fp;
      fp = fp.lexically_normal();
      resolved[p.name] = fp.string();
      if (!(p.is_pattern && p.is_pattern(s))) {  // a pattern's files are the node's to check
        std::error_code ec;
        if (!std::filesystem::exists(fp, ec))
          diags.push_back({o.file, o.pointer, id, p.name, fmt::format("file not found: {}", fp.string())});
        else if (std::filesystem::is_directory(fp, ec))
          diags.push_back(
              {o.file, o.pointer, id, p.name, fmt::format("is a folder, not a file: {}", fp.string())});
        else
          rn.input_files.push_back(fp.string());
      }
    } else if (p.type == ParamType::OutputPath) {
      std::filesystem::path fp(s);
      if (fp.is_relative()) fp = rg.out_dir / fp;
      fp = fp.lexically_normal();
      resolved[p.name] = fp.string();
      if (!rg.allow_outside_out && !inside(fp, rg.out_dir))
        diags.push_back(
            {o.file, o.pointer, id, p.name,
             fmt::format("writes outside the output folder {} ({}); use --allow-outside-out to permit it",
                         rg.out_dir.string(), fp.string())});
    }
  }
  rn.params = to_param_value(resolved);
  if (spec.check_params && diags.size() == node_problems_before) {
    try {
      spec.check_params(ParamView(rn.params, spec, id));
    } catch (const NodeError& e) {
      const Origin o = origin_of(e.param(), Origin{in.file, "/nodes/" + id + "/params"});
      diags.push_back({o.file, o.pointer, id, e.param(), e.what()});
    }
  }
}

TEXGRAPH_END_NAMESPACE  // namespace texgraph
