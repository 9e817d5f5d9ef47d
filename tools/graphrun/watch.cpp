#include "watch.h"

#include <poll.h>
#include <sys/inotify.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <map>
#include <set>

#include "report.h"
#include "texgraph/atomic_file.h"
#include "texgraph/cache.h"
#include "texgraph/huge_page_allocator.h"

namespace graphrun {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

fs::path absolute_normal(const fs::path& p) {
  std::error_code ec;
  auto a = fs::absolute(p, ec);
  return (ec ? p : a).lexically_normal();
}

// Watches files through their folders: editors save by writing a new file and renaming it over the
// old one, which a watch on the file itself would lose.
class FileWatch {
 public:
  FileWatch() : fd_(inotify_init1(IN_NONBLOCK | IN_CLOEXEC)) {
    if (fd_ < 0) throw std::runtime_error("inotify is not available: --watch needs Linux inotify");
  }
  ~FileWatch() { close(fd_); }
  FileWatch(const FileWatch&) = delete;
  FileWatch& operator=(const FileWatch&) = delete;

  void set_files(const std::set<fs::path>& files) {
    files_ = files;
    for (auto& f : files_) {
      auto dir = f.parent_path();
      if (dirs_.count(dir)) continue;
      int wd = inotify_add_watch(fd_, dir.c_str(), IN_CLOSE_WRITE | IN_MOVED_TO | IN_DELETE | IN_ATTRIB);
      if (wd >= 0) dirs_[dir] = wd, by_wd_[wd] = dir;
    }
  }

  // Blocks until a watched file changes (returns the names that changed) or `cancel` is set (returns {}).
  // Meanwhile it calls `idle` (a small piece of work; false when there is none left) whenever no change
  // is waiting, so that work never delays a change by more than one piece.
  std::set<std::string> wait(const texgraph::CancelToken& cancel, const std::function<bool()>& idle) {
    std::set<std::string> changed;
    bool idle_work = true;
    while (changed.empty()) {
      if (cancel.cancelled()) return {};
      pollfd p{fd_, POLLIN, 0};
      if (poll(&p, 1, idle_work ? 0 : 200) <= 0) {
        if (idle_work) idle_work = idle();
        continue;
      }
      drain(changed);
    }
    drain(changed);  // whatever else one save made (a rename and its attribute change)
    return changed;
  }

 private:
  void drain(std::set<std::string>& changed) {
    alignas(inotify_event) char buf[16384];
    for (;;) {
      ssize_t n = read(fd_, buf, sizeof buf);
      if (n <= 0) return;
      for (ssize_t off = 0; off < n;) {
        auto* e = reinterpret_cast<const inotify_event*>(buf + off);
        off += ssize_t(sizeof(inotify_event) + e->len);
        if (!e->len) continue;
        auto dir = by_wd_.find(e->wd);
        if (dir == by_wd_.end()) continue;
        auto file = dir->second / e->name;
        if (files_.count(file)) changed.insert(file.filename().string());
      }
    }
  }

  int fd_;
  std::set<fs::path> files_;
  std::map<fs::path, int> dirs_;
  std::map<int, fs::path> by_wd_;
};

std::set<fs::path> files_read(const LoadedGraph& l, const GraphRequest& r) {
  std::set<fs::path> files{absolute_normal(l.path)};
  if (!r.set_file.empty()) files.insert(absolute_normal(r.set_file));
  for (auto& [_, node] : l.resolved.nodes)
    for (auto& f : node.input_files) files.insert(absolute_normal(f));
  return files;
}

// Processor time of this process (all threads), user and system: what an evaluation costs on a machine
// whose wall clock is shared with other work.
double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

std::string join(const std::set<std::string>& names) {
  std::string s;
  for (auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// Freed large blocks a session keeps for the next evaluation's images and histograms: an eighth of what a
// node may allocate, at most 1 GiB.
size_t pool_bytes(const texgraph::EvalOptions& options) {
  const uint64_t budget =
      options.max_memory_bytes ? options.max_memory_bytes : texgraph::default_max_memory();
  return size_t(std::min<uint64_t>(budget / 8, uint64_t(1) << 30));
}

// What a session changes for the latency of its re-evaluations, undone when it ends:
// - outputs are renamed into place without an fsync first (a reader never sees half a file; a power cut
//   may leave an empty or an old one, which the next save rewrites),
// - computed values go to the disk cache while the session waits for a change, not on the way to the
//   outputs (a change that comes first drops those of the superseded evaluation),
// - the memory cache keeps the values of the latest evaluation only, and the large blocks they free are
//   reused by the next one instead of fresh zeroed pages.
class WatchSettings {
 public:
  WatchSettings(texgraph::Cache& cache, const texgraph::EvalOptions& options) : cache_(cache) {
    texgraph::set_atomic_file_sync(false);
    cache_.set_defer_disk_stores(true);
    texgraph::huge_pages::keep_freed_blocks(pool_bytes(options));
  }
  ~WatchSettings() {
    while (cache_.write_one_deferred()) {
    }
    cache_.set_defer_disk_stores(false);
    texgraph::set_atomic_file_sync(true);
    texgraph::huge_pages::keep_freed_blocks(0);
  }
  WatchSettings(const WatchSettings&) = delete;
  WatchSettings& operator=(const WatchSettings&) = delete;

 private:
  texgraph::Cache& cache_;
};

}  // namespace

int run_watch(const GraphRequest& request, texgraph::Evaluator& evaluator,
              const texgraph::EvalOptions& options, const WatchOutput& output,
              texgraph::CancelToken& cancel) {
  FileWatch watch;
  texgraph::Cache& cache = evaluator.cache();
  WatchSettings settings(cache, options);
  std::unique_ptr<ReportWriter> report;
  std::string report_dir;
  std::set<std::string> changed;
  for (int generation = 0;; ++generation) {
    const auto start = Clock::now();
    const double cpu_start = cpu_seconds();
    try {
      // Until the graph has loaded once, its own file is all there is to watch.
      if (generation == 0) {
        std::set<fs::path> graph_file{absolute_normal(texgraph::find_graph_file(request.graph))};
        if (!request.set_file.empty()) graph_file.insert(absolute_normal(request.set_file));
        watch.set_files(graph_file);
      }
      LoadedGraph l = load_graph(request);
      watch.set_files(files_read(l, request));  // before evaluating: a change from now on is seen
      // Every value the outputs depend on stays in hand, so the next change recomputes only what it touches.
      l.resolved.outputs = nodes_needed_by_outputs(l.resolved);
      cache.drop_deferred();
      const uint64_t mark = cache.memory_use_mark();
      auto result = evaluator.evaluate(l.resolved, options);
      cache.memory_drop_unused_since(mark);
      const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
      const double cpu = cpu_seconds() - cpu_start;
      if (!output.quiet) {
        std::string what;
        for (auto& n : result.nodes)
          if (n.computed) what += (what.empty() ? "" : ", ") + n.id;
        std::fprintf(stderr, "graphrun: watch: %s%zu of %zu nodes recomputed in %.3f s (cpu %.3f s)%s%s\n",
                     changed.empty() ? "" : (join(changed) + " changed: ").c_str(), result.computed_count(),
                     result.nodes.size(), seconds, cpu, what.empty() ? "" : ": ", what.c_str());
      }
      if (output.on_result) output.on_result(result);
      if (output.report) {
        if (!report || report_dir != l.resolved.out_dir.string()) {
          report = std::make_unique<ReportWriter>(l.resolved.out_dir);
          report_dir = l.resolved.out_dir.string();
        }
        RunInfo info;
        info.graph_file = l.path.string();
        info.sets = request.sets;
        if (!request.set_file.empty()) info.sets.push_back("--set-file " + request.set_file);
        info.threads = options.threads;
        info.watch = true;
        auto page = report->write(l.graph, l.resolved, result, info);
        if (generation == 0 && !output.quiet) std::fprintf(stderr, "graphrun: report: %s\n", page.c_str());
      }
    } catch (const texgraph::GraphError& e) {
      for (auto& d : e.diagnostics()) std::fprintf(stderr, "graphrun: error: %s\n", d.format().c_str());
    } catch (const texgraph::CancelledError&) {
      break;
    } catch (const std::exception& e) {  // a node failed (ComputeError) or a report could not be written
      std::fprintf(stderr, "graphrun: error: %s\n", e.what());
    }
    if (!output.quiet) std::fprintf(stderr, "graphrun: watch: watching for changes (Ctrl-C ends)\n");
    std::fflush(stderr);
    changed = watch.wait(cancel, [&] { return cache.write_one_deferred(); });
    if (changed.empty()) break;
  }
  std::fprintf(stderr, "graphrun: watch ended; outputs and the cache are intact\n");
  return 130;
}

}  // namespace graphrun
