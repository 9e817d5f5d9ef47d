#pragma once
// Helpers shared by the framework tests: temporary folders, small graph documents, running the
// graphrun binary as a child process, and reading the persistent cache folder.
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "texgraph/json.h"
#include "texgraph/texgraph.h"

namespace tgtest {

namespace fs = std::filesystem;
using texgraph::json;

// A fresh folder under the system temp folder, removed with everything in it at scope exit.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

void write_text(const fs::path& path, const std::string& text);
std::string read_text(const fs::path& path);  // "" if the file is missing

// prefix followed by the decimal digits of i ("n", 12 -> "n12").
std::string id(const char* prefix, long i);

// A graph document with format version 1 and these nodes (and outputs, if given).
json graph_doc(json nodes, std::vector<std::string> outputs = {});
// Loads `doc` as if it were the file `dir`/test.json (messages name "test.json").
texgraph::Graph load(const json& doc, const fs::path& dir);
// The diagnostics of the GraphError thrown by `fn`; fails the test if none is thrown.
std::vector<texgraph::Diagnostic> graph_errors(const std::function<void()>& fn);

// The value of output `node` as a number (NaN if absent or not a number).
double number(const texgraph::EvalResult& r, const std::string& node);
const texgraph::NodeStats* stats_of(const texgraph::EvalResult& r, const std::string& id);
// Ids of the nodes computed in this evaluation, sorted.
std::vector<std::string> computed_ids(const texgraph::EvalResult& r);

// graphrun as a child process. Its stdout and stderr go to files in `dir`.
struct RunResult {
  int exit_code = -1;  // -1: killed by a signal
  int signal = 0;
  std::string out, err;
  double seconds = 0;
};
class Child {
 public:
  Child(const std::vector<std::string>& args, const fs::path& dir);
  ~Child();  // kills and reaps the child if it is still running
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  pid_t pid() const { return pid_; }
  void send(int signal) const;
  RunResult wait();
  // True once the child's stderr contains `text`; false if it does not within `timeout`.
  bool wait_for_stderr(const std::string& text, std::chrono::milliseconds timeout) const;
  std::string err_so_far() const { return read_text(err_); }

 private:
  pid_t pid_ = -1;
  fs::path out_, err_;
  std::chrono::steady_clock::time_point start_;
  bool reaped_ = false;
};
// Runs graphrun to completion. `dir` holds the captured output files.
RunResult graphrun(const std::vector<std::string>& args, const fs::path& dir);
// Parsed --stats-json: node id -> "hit" or "computed".
std::map<std::string, std::string> stats_cache_column(const fs::path& stats_json);
std::vector<std::string> computed_in(const fs::path& stats_json);

// Every entry file in a persistent cache folder (not the hidden temporaries of interrupted writes).
std::vector<fs::path> cache_entries(const fs::path& cache_dir);
// Entries that fail to load (corrupt, truncated, undecodable), with the reason; empty = intact.
std::vector<std::string> broken_cache_entries(const fs::path& cache_dir);

}  // namespace tgtest
