// json.write: writes a JSON value to a file, atomically.
#include "texgraph/json_value.h"
#include "texgraph/node.h"
#include "texgraph/output_file.h"

TEXGRAPH_BEGIN_NAMESPACE
namespace {
NodeSpec spec() {
  NodeSpec s;
  s.type = "json.write";
  s.doc = "Writes a JSON value (a report) to a file under --out, atomically (temporary file, then rename).";
  s.inputs = {{"value", "json", "the document"}};
  s.outputs = {{"files", "files", "the file written"}};
  s.params = {{"path", ParamType::OutputPath, nullptr, "file to write, relative to --out"},
              {"indent", ParamType::Int, 2, "spaces of indentation (-1 = one line)", -1.0, 8.0}};
  s.writes_files = true;
  return s;
}

void compute(ComputeContext& ctx) {
  auto v = ctx.input_as<JsonValue>("value");
  write_output_file(ctx, "path", [&] { return v->doc.dump(int(ctx.params().get_int("indent"))) + "\n"; });
}
}  // namespace
TEXGRAPH_REGISTER_NODE(spec(), compute);
TEXGRAPH_END_NAMESPACE  // namespace texgraph
