// util.write_number: writes its input as text. The smallest file-writing node, for tests of
// "file-writing nodes re-run when their file is missing or changed" and of atomic outputs.
#include <fmt/format.h>

#include <memory>

#include "texgraph/node.h"
#include "texgraph/output_file.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {
NodeSpec spec() {
  NodeSpec s;
  s.type = "util.write_number";
  s.doc =
      "Writes the number on `in` to a text file (shortest round-trip form, then a newline), atomically. "
      "Utility node for tests of file outputs.";
  s.inputs = {{"in", "number", "the number to write"}};
  s.outputs = {{"files", "files", "the file written"}};
  s.params = {{"path", ParamType::OutputPath, "number.txt", "file to write, relative to --out"}};
  s.writes_files = true;
  return s;
}
void compute(ComputeContext& ctx) {
  auto in = ctx.input_as<Number>("in");
  if (!in) throw NodeError("in", "expects a number");
  write_output_file(ctx, "path", [&] { return fmt::format("{}\n", in->value); });
}
}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
TEXGRAPH_END_NAMESPACE  // namespace texgraph
