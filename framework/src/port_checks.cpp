#include "port_checks.h"

#include <fmt/format.h>

#include "texgraph/part_set.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {
std::string port_names(const std::vector<PortSpec>& ports) {
  std::vector<std::string> names;
  for (auto& p : ports) names.push_back(p.name);
  return names.empty() ? "none" : fmt::format("{}", fmt::join(names, ", "));
}

[[noreturn]] void unknown_port(const NodeType& type, const std::string& port, const char* kind,
                               const std::vector<PortSpec>& ports) {
  std::vector<std::string> names;
  for (auto& p : ports) names.push_back(p.name);
  const std::string hint = did_you_mean(port, names);
  throw NodeError(fmt::format("{} has no {} port '{}'{}; {}s: {}", type.spec.type, kind, port,
                              hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint), kind,
                              port_names(ports)));
}
}  // namespace

void check_input_port(const NodeType& type, const std::string& port) {
  for (auto& p : type.spec.inputs)
    if (p.name == port) return;
  unknown_port(type, port, "input", type.spec.inputs);
}

void check_output_value(const NodeType& type, const std::string& port, const Value* value) {
  const PortSpec* spec = nullptr;
  for (auto& p : type.spec.outputs)
    if (p.name == port) spec = &p;
  if (!spec) unknown_port(type, port, "output", type.spec.outputs);
  if (!value) throw NodeError(fmt::format("{} set output port '{}' to no value", type.spec.type, port));
  // Built-ins are held to their ports by their tests; a PartSet carries one value of the port's type per
  // part.
  if (type.builtin || spec->type == "any" || dynamic_cast<const PartSet*>(value)) return;
  const std::string given = value->type_name();
  if (given != spec->type)
    throw NodeError(fmt::format("{} set output port '{}' (type {}) to a value of type {}", type.spec.type,
                                port, spec->type, given));
}

TEXGRAPH_END_NAMESPACE  // namespace texgraph
