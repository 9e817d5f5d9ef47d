#include "support.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

#include "texgraph/cache.h"
#include "texgraph/json.h"

extern char** environ;

namespace tgtest {

TempDir::TempDir() {
  static std::atomic<int> counter{0};
  path_ = fs::temp_directory_path() /
          ("texgraph-fw-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  fs::remove_all(path_);
  fs::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string id(const char* prefix, long i) {
  std::string s(prefix);
  s.append(std::to_string(i));
  return s;
}

json graph_doc(json nodes, std::vector<std::string> outputs) {
  json doc = {{"texgraph", 1}, {"nodes", std::move(nodes)}};
  if (!outputs.empty()) doc["outputs"] = outputs;
  return doc;
}

texgraph::Graph load(const json& doc, const fs::path& dir) {
  return texgraph::Graph::load_string(doc.dump(2), dir, "test.json");
}

std::vector<texgraph::Diagnostic> graph_errors(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const texgraph::GraphError& e) {
    return e.diagnostics();
  }
  ADD_FAILURE() << "expected a GraphError";
  return {};
}

double number(const texgraph::EvalResult& r, const std::string& node) {
  auto n = std::dynamic_pointer_cast<const texgraph::Number>(r.value(node));
  return n ? n->value : std::nan("");
}

const texgraph::NodeStats* stats_of(const texgraph::EvalResult& r, const std::string& id) {
  for (auto& s : r.nodes)
    if (s.id == id) return &s;
  return nullptr;
}

std::vector<std::string> computed_ids(const texgraph::EvalResult& r) {
  std::vector<std::string> ids;
  for (auto& s : r.nodes)
    if (s.computed) ids.push_back(s.id);
  std::sort(ids.begin(), ids.end());
  return ids;
}

Child::Child(const std::vector<std::string>& args, const fs::path& dir) {
  static std::atomic<int> counter{0};
  int n = counter++;
  out_ = dir / ("graphrun-" + std::to_string(n) + ".out");
  err_ = dir / ("graphrun-" + std::to_string(n) + ".err");
  std::vector<std::string> argv_s{TEXGRAPH_GRAPHRUN};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  // The child never touches the user's cache: tests pass --cache or --no-cache, and the default
  // location points into the test folder in case one forgets.
  std::vector<std::string> env_s;
  for (char** e = environ; *e; ++e)
    if (std::string(*e).rfind("XDG_CACHE_HOME=", 0) != 0) env_s.emplace_back(*e);
  env_s.push_back("XDG_CACHE_HOME=" + (dir / "xdg-cache").string());
  std::vector<char*> envp;
  for (auto& e : env_s) envp.push_back(e.data());
  envp.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, out_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  // The test runner may block or ignore signals; graphrun must see them as a shell would give them.
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none, all;
  sigemptyset(&none);
  sigfillset(&all);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &all);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  start_ = std::chrono::steady_clock::now();
  int rc = posix_spawn(&pid_, argv_s[0].c_str(), &actions, &attr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) {
    ADD_FAILURE() << "cannot start " << argv_s[0] << ": " << std::strerror(rc);
    pid_ = -1;
  }
}

Child::~Child() {
  if (pid_ > 0 && !reaped_) {
    ::kill(pid_, SIGKILL);
    int status = 0;
    ::waitpid(pid_, &status, 0);
  }
}

void Child::send(int sig) const {
  if (pid_ > 0 && !reaped_) ::kill(pid_, sig);
}

RunResult Child::wait() {
  RunResult r;
  if (pid_ <= 0) return r;
  int status = 0;
  ::waitpid(pid_, &status, 0);
  reaped_ = true;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  r.out = read_text(out_);
  r.err = read_text(err_);
  return r;
}

bool Child::wait_for_stderr(const std::string& text, std::chrono::milliseconds timeout) const {
  auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until) {
    if (read_text(err_).find(text) != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

RunResult graphrun(const std::vector<std::string>& args, const fs::path& dir) {
  return Child(args, dir).wait();
}

std::map<std::string, std::string> stats_cache_column(const fs::path& stats_json) {
  std::map<std::string, std::string> out;
  json j = json::parse(read_text(stats_json));
  for (auto& n : j.at("nodes")) out[n.at("id").get<std::string>()] = n.at("cache").get<std::string>();
  return out;
}

std::vector<std::string> computed_in(const fs::path& stats_json) {
  std::vector<std::string> ids;
  for (auto& [id, c] : stats_cache_column(stats_json))
    if (c == "computed") ids.push_back(id);
  return ids;  // std::map keeps them sorted
}

std::vector<fs::path> cache_entries(const fs::path& cache_dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  if (!fs::exists(cache_dir, ec)) return out;
  for (auto& e : fs::recursive_directory_iterator(cache_dir))
    if (e.is_regular_file() && e.path().extension() == ".tgc" && e.path().filename().string()[0] != '.')
      out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> broken_cache_entries(const fs::path& cache_dir) {
  texgraph::CacheOptions o;
  o.disk_dir = cache_dir;
  texgraph::Cache cache(o);
  std::vector<std::string> broken;
  for (auto& p : cache_entries(cache_dir)) {
    texgraph::Hash128 key;
    if (!texgraph::Hash128::from_hex(p.stem().string(), key)) {
      broken.push_back(p.string() + ": name is not a key");
      continue;
    }
    if (cache.entry_path(key) != p) {
      broken.push_back(p.string() + ": not where its key puts it");
      continue;
    }
    std::string problem;
    if (!cache.disk_load(key, &problem)) broken.push_back(p.string() + ": " + problem);
  }
  return broken;
}

}  // namespace tgtest
