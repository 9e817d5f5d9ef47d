// json.write: writes a JSON value to a file, atomically.
#include "texgraph/json_value.h"
#include "texgraph/node.h"
#include "texgraph/output_file.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {
NodeSpec spec() {
  return {
      .type = "json.write",
      .doc =
          "Writes a JSON value (a report) to a file under --out, atomically (temporary file, then rename).",
      .inputs = {{.name = "value", .type = "json", .doc = "the document"}},
      .outputs = {{.name = "files", .type = "files", .doc = "the file written"}},
      .params = {{.name = "path",
                  .type = ParamType::OutputPath,
                  .default_value = nullptr,
                  .doc = "file to write, relative to --out"},
                 {.name = "indent",
                  .type = ParamType::Int,
                  .default_value = 2,
                  .doc = "spaces of indentation (-1 = one line)",
                  .min = -1.0,
                  .max = 8.0}},
      .writes_files = true,
  };
}

void compute(ComputeContext& ctx) {
  auto v = ctx.input_as<JsonValue>("value");
  write_output_file(ctx, "path", [&] { return v->doc.dump(int(ctx.params().get_int("indent"))) + "\n"; });
}
}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
TEXGRAPH_END_NAMESPACE  // namespace texgraph
