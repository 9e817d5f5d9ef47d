// Reading and running a graph never runs code or shell commands: strings that a shell, a format
// string or a pipe-opening reader would act on are only ever data.
#include <gtest/gtest.h>
#include <unistd.h>

#include "test_support.h"
#include "texgraph/json.h"

namespace {

using namespace reltest;
using texgraph::json;

const char* kPayloads[] = {"$(touch pwned_dollar)", "`touch pwned_backtick`", "; touch pwned_semicolon",
                           "| touch pwned_pipe",    "%n%n%s%s{}{0}",          "${HOME}"};

// True if any file named pwned_* exists under `root`.
bool pwned(const fs::path& root) {
  for (auto& e : fs::recursive_directory_iterator(root))
    if (e.path().filename().string().rfind("pwned", 0) == 0) return true;
  return false;
}

class WorkingFolder {  // runs the test inside `dir`, so a relative `touch` would land there
 public:
  explicit WorkingFolder(const fs::path& dir) : old_(fs::current_path()) { fs::current_path(dir); }
  ~WorkingFolder() { fs::current_path(old_); }

 private:
  fs::path old_;
};

TEST(NoCodeExecution, ShellMetacharactersInEveryStringAreData) {
  TempDir dir;
  WorkingFolder cwd(dir.path());
  json nodes = json::object();
  json outputs = json::array();
  int i = 0;
  for (const char* p : kPayloads) {
    std::string k = "k", w = "w";  // not "k" + to_string(i): GCC 12 warns falsely (-Wrestrict) on that
    k += std::to_string(i);
    w += std::to_string(i);
    nodes[k] = {{"type", "const.number"}, {"params", {{"value", i}}}, {"doc", p}};
    // The payload becomes a file name inside --out, written literally.
    nodes[w] = {{"type", "util.write_number"},
                {"inputs", {{"in", k}}},
                {"params", {{"path", std::string(p) + ".txt"}}}};
    outputs.push_back(w);
    ++i;
  }
  json doc = {{"texgraph", 1},
              {"description", kPayloads[0]},
              {"_comment", kPayloads[1]},
              {"nodes", nodes},
              {"outputs", outputs}};
  auto graph = load(doc, dir.path());
  texgraph::CacheOptions cache;
  cache.disk_dir = dir / "cache";
  texgraph::Evaluator evaluator(cache);
  evaluator.evaluate(graph.resolve(dir / "out"));
  i = 0;
  for (const char* p : kPayloads)
    EXPECT_EQ(read_text(dir / "out" / (std::string(p) + ".txt")), std::to_string(i++) + "\n") << p;
  EXPECT_FALSE(pwned(dir.path()));
}

TEST(NoCodeExecution, PayloadsInSetValuesAndInputPathsAreRefusedOrLiteral) {
  TempDir dir;
  WorkingFolder cwd(dir.path());
  json doc = {{"texgraph", 1},
              {"parameters", {{"file", {{"default", "number.txt"}, {"bind", {"r.path"}}}}}},
              {"nodes", {{"r", {{"type", "util.read_number"}}}}}};
  { std::ofstream(dir / "number.txt") << "3\n"; }
  for (const char* p : kPayloads) {
    auto graph = load(doc, dir.path());
    graph.set_assignment(std::string("file=") + p);  // a bare string: taken literally
    try {
      graph.resolve(dir / "out");
      ADD_FAILURE() << "a path named " << p << " does not exist and must be refused";
    } catch (const texgraph::GraphError& e) {
      EXPECT_NE(std::string(e.what()).find("file not found"), std::string::npos) << e.what();
    }
  }
  EXPECT_FALSE(pwned(dir.path()));
}

}  // namespace
