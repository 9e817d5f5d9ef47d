#include "texgraph/output_file.h"

#include <memory>

TEXGRAPH_BEGIN_NAMESPACE

void set_written_file(ComputeContext& ctx, const std::string& path) {
  auto files = std::make_shared<WrittenFiles>();
  files->files.push_back(fingerprint_file(path));
  ctx.set_output("files", files);
}

TEXGRAPH_END_NAMESPACE  // namespace texgraph
