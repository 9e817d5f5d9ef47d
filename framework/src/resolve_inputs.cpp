// A node's inputs: every port it names exists, every required port is connected, every source is a
// node's output of the port's type.
#include <fmt/format.h>

#include "resolve_steps.h"
#include "texgraph/registry.h"

TEXGRAPH_BEGIN_NAMESPACE

void resolve_node_inputs(const ResolveInput& in, const NodeInstance& n, ResolvedNode& rn,
                         std::vector<Diagnostic>& diags) {
  const std::string& id = rn.id;
  const NodeSpec& spec = rn.type->spec;
  std::vector<std::string> port_names;
  for (auto& p : spec.inputs) port_names.push_back(p.name);
  for (auto& [port, srcs] : n.inputs) {
    if (std::find(port_names.begin(), port_names.end(), port) != port_names.end()) continue;
    std::string hint = did_you_mean(port, port_names);
    diags.push_back(
        {in.file, "/nodes/" + id + "/inputs/" + json_pointer_token(port), id, port,
         fmt::format(
             "{} has no input '{}'{}", spec.type, port,
             hint.empty()
                 ? fmt::format("; inputs: {}",
                               port_names.empty() ? "none" : fmt::format("{}", fmt::join(port_names, ", ")))
                 : fmt::format(" (did you mean '{}'?)", hint))});
  }
  for (auto& p : spec.inputs) {
    std::string ptr = "/nodes/" + id + "/inputs/" + p.name;
    auto it = n.inputs.find(p.name);
    if (it == n.inputs.end() || it->second.empty()) {
      if (p.required)
        diags.push_back({in.file, ptr, id, p.name,
                         fmt::format("required input '{}' ({}) is not connected", p.name, p.type)});
      continue;
    }
    if (!p.multi && it->second.size() > 1)
      diags.push_back({in.file, ptr, id, p.name,
                       fmt::format("input '{}' takes one source, got {}", p.name, it->second.size())});
    std::vector<Source> checked;
    for (auto src : it->second) {
      auto sn = in.nodes.find(src.node);
      if (sn == in.nodes.end()) {
        std::vector<std::string> ids;
        for (auto& [k, _] : in.nodes) ids.push_back(k);
        std::string hint = did_you_mean(src.node, ids);
        diags.push_back({in.file, ptr, id, p.name,
                         fmt::format("input '{}' names a missing node '{}'{}", p.name, src.node,
                                     hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint)),
                         src.node});
        continue;
      }
      const NodeType* st = find_node_type(sn->second.type);
      if (!st) continue;  // reported with that node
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
          diags.push_back({in.file, ptr, id, p.name,
                           fmt::format("node '{}' ({}) has no output '{}'; outputs: {}", src.node,
                                       st->spec.type, src.port, fmt::join(outs, ", ")),
                           src.node});
          continue;
        }
      }
      if (p.type != "any" && out->type != "any" && out->type != p.type)
        diags.push_back({in.file, ptr, id, p.name,
                         fmt::format("input '{}' expects {}, but '{}.{}' gives {}", p.name, p.type, src.node,
                                     out->name, out->type),
                         src.node});
      checked.push_back(src);
    }
    rn.inputs.emplace_back(p.name, std::move(checked));
  }
}

TEXGRAPH_END_NAMESPACE  // namespace texgraph
