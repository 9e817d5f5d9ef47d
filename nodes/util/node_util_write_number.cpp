// util.write_number: writes its input as text. The smallest file-writing node, for tests of
// "file-writing nodes re-run when their file is missing or changed" and of atomic outputs.
#include <fmt/format.h>

#include <memory>

#include "texgraph/node.h"
#include "texgraph/output_file.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {
NodeSpec spec() {
  return {
      .type = "util.write_number",
      .doc =
          "Writes the number on `in` to a text file (shortest round-trip form, then a newline), atomically. "
          "Utility node for tests of file outputs.",
      .inputs = {{.name = "in", .type = "number", .doc = "the number to write"}},
      .outputs = {{.name = "files", .type = "files", .doc = "the file written"}},
      .params = {{.name = "path",
                  .type = ParamType::OutputPath,
                  .default_value = "number.txt",
                  .doc = "file to write, relative to --out"}},
      .writes_files = true,
  };
}
void compute(ComputeContext& ctx) {
  auto in = ctx.input_as<Number>("in");
  if (!in) throw NodeError("in", "expects a number");
  write_output_file(ctx, "path", [&] { return fmt::format("{}\n", in->value); });
}
}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
TEXGRAPH_END_NAMESPACE  // namespace texgraph
