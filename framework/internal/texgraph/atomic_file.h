#pragma once
// Writes a file atomically: the content goes to a temporary file in the same folder, which is
// renamed over the destination on commit(). An interrupted or failed write leaves the old file as it was.
#include <filesystem>
#include <string>

#include "texgraph/export.h"

TEXGRAPH_BEGIN_NAMESPACE

// Exported (TEXGRAPH_API) for graphrun; like every header here it is not installed: no ABI promise.
class TEXGRAPH_API AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path destination);
  ~AtomicFile();  // removes the temporary file unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // Where to write. Its extension is the destination's, so format-by-extension writers work.
  const std::string& temp_path() const { return temp_; }
  // fsyncs (unless set_atomic_file_sync(false)) and renames the temporary file over the destination.
  // Throws std::runtime_error on failure.
  void commit();

 private:
  std::filesystem::path destination_;
  std::string temp_;
  bool committed_ = false;
};

// Whether commit() syncs the content to the disk before the rename (the default, for the whole process).
// Without it the rename still never shows a half-written file to a reader, but after a power cut the
// file may be empty or old: a watch session trades that for latency, as each save rewrites the outputs.
TEXGRAPH_API void set_atomic_file_sync(bool sync);
TEXGRAPH_API bool atomic_file_sync();

// Writes `bytes` to `path` atomically.
TEXGRAPH_API void write_file_atomically(const std::filesystem::path& path, const std::string& bytes);

// Removes temporary files under `dir` (recursively) that AtomicFile created in a process that no longer
// exists: a SIGKILL or power cut leaves them behind. A temporary whose process is alive (another
// graphrun writing into the same folder) is left alone. Returns how many were removed; never throws.
// Assumes the folder is not shared with processes on other machines (their pids mean nothing here).
TEXGRAPH_API size_t remove_orphaned_temporaries(const std::filesystem::path& dir);

TEXGRAPH_END_NAMESPACE  // namespace texgraph
