// Cycles and topological order, by an iterative depth-first search: graphs of 10,000 nodes must not
// recurse deeply.
#include <fmt/format.h>

#include <algorithm>

#include "resolve_steps.h"
#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE

std::vector<std::string> topological_order(const ResolveInput& in, const std::vector<std::string>& outputs,
                                           std::vector<Diagnostic>& diags) {
  std::vector<std::string> order;
  std::map<std::string, int> state;  // 0 new, 1 on stack, 2 done
  bool cycle_reported = false;
  std::vector<std::string> starts;
  for (auto& o : outputs)
    if (in.nodes.count(o)) starts.push_back(o);
  for (auto& [id, _] : in.nodes) starts.push_back(id);
  // Each node's dependencies, listed once: rebuilding them at every step is quadratic for a node
  // with 10,000 inputs.
  std::map<std::string, std::vector<std::string>> deps_of;
  for (auto& [id, n] : in.nodes) {
    auto& deps = deps_of[id];
    for (auto& [__, srcs] : n.inputs)
      for (auto& s : srcs)
        if (in.nodes.count(s.node)) deps.push_back(s.node);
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
          diags.push_back(
              {in.file, "/nodes/" + d + "/inputs", d, "",
               fmt::format("cycle: {} (a node cannot depend on its own output)", fmt::join(path, " -> "))});
          cycle_reported = true;
        }
      } else {
        state[id] = 2;
        order.push_back(id);
        stack.pop_back();
      }
    }
  }
  return order;
}

TEXGRAPH_END_NAMESPACE  // namespace texgraph
