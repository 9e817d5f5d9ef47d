#include "texgraph/errors.h"

#include <fmt/format.h>

TEXGRAPH_BEGIN_NAMESPACE

std::string json_pointer_token(const std::string& key) {
  std::string out;
  out.reserve(key.size());
  for (char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

std::string Diagnostic::format() const {
  std::string s = file.empty() ? std::string("<graph>") : file;
  s += ": ";
  if (!node.empty()) s += fmt::format("node '{}' ", node);
  if (!param.empty()) s += fmt::format("param '{}' ", param);
  if (!pointer.empty()) s += fmt::format("({}) ", pointer);
  if (s.back() == ' ') s.pop_back();
  if (s.back() != ':') s += ":";
  return s + " " + message;
}

static std::string join(const std::vector<Diagnostic>& d) {
  std::string s;
  for (size_t i = 0; i < d.size(); ++i) s += (i ? "\n" : "") + d[i].format();
  return s;
}

GraphError::GraphError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(join(diagnostics)), diagnostics_(std::move(diagnostics)) {}

ComputeError::ComputeError(std::string node, std::string param, const std::string& message)
    : std::runtime_error(message), node_(std::move(node)), param_(std::move(param)) {}

TEXGRAPH_END_NAMESPACE  // namespace texgraph
