// util.read_number: a number read from a text file. The smallest file-reading node, so tests can
// check that an input file's content is part of the cache key.
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>

#include "texgraph/node.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {
NodeSpec spec() {
  return {
      .type = "util.read_number",
      .doc =
          "Reads one number from a text file (surrounding whitespace allowed). Utility node for tests of "
          "file-dependent caching.",
      .outputs = {{.name = "value", .type = "number", .doc = "the number in the file"}},
      .params = {{.name = "path",
                  .type = ParamType::InputPath,
                  .default_value = ParamValue(),
                  .doc = "text file holding one number"}},
  };
}
void compute(ComputeContext& ctx) {
  std::string path = ctx.params().get_path("path");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw NodeError("path", "cannot read " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  double v = std::strtod(begin, &end);
  while (end && (*end == ' ' || *end == '\n' || *end == '\r' || *end == '\t')) ++end;
  if (end == begin || errno != 0 || *end != '\0' || !std::isfinite(v))
    throw NodeError("path", path + " does not hold a single finite number");
  ctx.set_output("value", std::make_shared<Number>(v));
}
}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
TEXGRAPH_END_NAMESPACE  // namespace texgraph
