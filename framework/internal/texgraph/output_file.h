#pragma once
// The end of a file-writing node: its bytes written atomically (temporary file, then rename) to the
// file its OutputPath param names, and its output set to that file's fingerprint (WrittenFiles), which
// the cache compares to know the file is still there unchanged.
#include <string>
#include <utility>

#include "texgraph/atomic_file.h"
#include "texgraph/node.h"

TEXGRAPH_BEGIN_NAMESPACE

// Sets the node's "files" output to the file at `path` as it is now.
void set_written_file(ComputeContext& ctx, const std::string& path);

// Writes what `make_bytes()` returns to the path of param `param` and sets the "files" output. A
// failure, making the bytes or writing them, is a NodeError naming the param.
template <class MakeBytes>
void write_output_file(ComputeContext& ctx, const std::string& param, MakeBytes&& make_bytes) {
  const std::string path = ctx.params().get_path(param);
  try {
    write_file_atomically(path, std::forward<MakeBytes>(make_bytes)());
  } catch (const std::exception& e) {
    throw NodeError(param, e.what());
  }
  set_written_file(ctx, path);
}

TEXGRAPH_END_NAMESPACE  // namespace texgraph
