// graphrun: runs a texgraph graph file from the command line (docs/graphrun.md).
#include <fmt/format.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "info.h"
#include "load.h"
#include "out_check.h"
#include "progress.h"
#include "report.h"
#include "shard.h"
#include "texgraph/atomic_file.h"
#include "texgraph/json.h"
#include "texgraph/texgraph.h"
#include "watch.h"
#include "wedge.h"

namespace {

texgraph::CancelToken g_cancel;
std::atomic<int> g_signals{0};  // lock-free, so safe in a signal handler

extern "C" void on_signal(int) {
  if (++g_signals > 1) _exit(130);  // a second Ctrl-C: leave now (atomic writes keep outputs intact)
  g_cancel.cancel();
}

constexpr int kExitInvalid = 2, kExitNodeFailed = 3, kExitInterrupted = 130;

void print_graph_error(const texgraph::GraphError& e) {
  for (auto& d : e.diagnostics()) std::fprintf(stderr, "graphrun: error: %s\n", d.format().c_str());
}

std::string dot_of(const texgraph::Graph& g) {
  std::string out =
      "digraph texgraph {\n  rankdir=LR;\n  node [shape=box, style=rounded, fontname=\"Helvetica\"];\n";
  std::set<std::string> outputs(g.outputs().begin(), g.outputs().end());
  for (auto& [id, n] : g.nodes())
    out += fmt::format("  \"{}\" [label=\"{}\\n{}\"{}];\n", id, id, n.type,
                       outputs.count(id) ? ", penwidth=2" : "");
  for (auto& [id, n] : g.nodes())
    for (auto& [port, srcs] : n.inputs)
      for (auto& s : srcs)
        out += fmt::format("  \"{}\" -> \"{}\" [label=\"{}\", fontsize=10];\n", s.node, id,
                           s.port.empty() ? port : s.port + " → " + port);
  return out + "}\n";
}

void write_stats_json(const std::string& path, const texgraph::EvalResult& r) {
  texgraph::json j;
  j["nodes"] = texgraph::json::array();
  for (auto& n : r.nodes)
    j["nodes"].push_back({{"id", n.id},
                          {"type", n.type},
                          {"seconds", n.seconds},
                          {"cache", n.computed ? "computed" : "hit"},
                          {"source", n.source},
                          {"bytes", n.bytes},
                          {"summary", n.summary}});
  j["warnings"] = texgraph::json::array();
  for (auto& w : r.warnings)
    j["warnings"].push_back({{"node", w.node}, {"type", w.type}, {"message", w.message}});
  j["total_seconds"] = r.total_seconds;
  texgraph::write_file_atomically(path, j.dump(2) + "\n");
}

// Even with -q: a warning says the outputs are probably not what was meant.
void print_warnings(const texgraph::EvalResult& r) {
  for (auto& w : r.warnings)
    std::fprintf(stderr, "warning: %s (%s): %s\n", w.node.c_str(), w.type.c_str(), w.message.c_str());
}

void print_stats(const texgraph::EvalResult& r) {
  std::fprintf(stderr, "%-18s %-26s %9s  %-9s %-7s %s\n", "node", "type", "seconds", "cache", "from",
               "value");
  for (auto& n : r.nodes)
    std::fprintf(stderr, "%-18s %-26s %9.4f  %-9s %-7s %s\n", n.id.c_str(), n.type.c_str(), n.seconds,
                 n.computed ? "computed" : "hit", n.source.c_str(), n.summary.c_str());
  std::fprintf(stderr, "total %.3f s, %zu of %zu nodes computed\n", r.total_seconds, r.computed_count(),
               r.nodes.size());
}

}  // namespace

int main(int argc, char** argv) {
  // First thing: a signal that arrives while the graph loads must also end in exit 130, not in death
  // by the default action (the evaluation that follows sees the token and stops at once).
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  CLI::App app{"graphrun: evaluate a texgraph graph file (docs/graphrun.md)", "graphrun"};
  std::string graph_arg, out_dir, cache_dir, stats_json, describe, set_file;
  std::vector<std::string> sets, wedges, only;
  int threads = 0;
  bool no_cache = false, stats = false, dry_run = false, dot = false, allow_outside = false, quiet = false,
       verbose = false, list_nodes = false, schema = false, version = false, node_table = false,
       report = false, watch = false;
  int64_t max_pixels = int64_t(1) << 28;
  double cache_gib = 20;
  std::string wedge_image = "heatmap.png";
  app.add_option("graph", graph_arg, "graph file, or a bare name of a shipped graph (scratch_default.json)");
  app.add_option("--set", sets,
                 "NAME=VALUE for a graph parameter, or node.param=VALUE (VALUE is JSON or a bare string)");
  app.add_option(
      "--set-file", set_file,
      "JSON object of values as --set takes them ({\"threshold\": 2}); --set wins; --watch follows it");
  app.add_flag("--report", report, "also write report/index.html under --out (opens from file://)");
  app.add_flag("--watch", watch,
               "stay running; re-evaluate when the graph, a file it reads or --set-file changes");
  app.add_option("--out", out_dir, "folder for written files (default ./out/<graph stem>/)");
  app.add_option("--threads", threads, "worker threads (default: all cores)")->check(CLI::Range(0, 1024));
  auto* cache_opt =
      app.add_option("--cache", cache_dir, "persistent cache folder (default $XDG_CACHE_HOME/texgraph)");
  app.add_flag("--no-cache", no_cache, "do not read or write the persistent cache")->excludes(cache_opt);
  app.add_option("--cache-size", cache_gib,
                 "persistent cache budget in GiB (least recently used entries go first)");
  app.add_flag("--stats", stats, "print a table of nodes: time, cache hit or computed, value");
  app.add_option("--stats-json", stats_json, "write the stats as JSON to FILE");
  app.add_flag("--dry-run", dry_run,
               "validate and print the plan (what would be a cache hit); compute nothing");
  app.add_flag("--dot", dot, "print the graph in Graphviz dot and exit");
  app.add_flag("--allow-outside-out", allow_outside, "let the graph write outside --out");
  app.add_option("--max-pixels", max_pixels, "ceiling on pixels per image, checked before allocation");
  uint64_t max_memory = 0;
  app.add_option("--max-memory", max_memory,
                 "SIZE (8G, 512M, bytes): most a node may allocate, checked before allocation (default 3/4 "
                 "of physical memory)")
      ->transform(CLI::AsSizeValue(false));
  app.add_option("--only", only, "evaluate these nodes instead of the graph's outputs");
  app.add_option("--wedge", wedges, "NAME=V1,V2,... run the graph for every combination (repeatable)");
  app.add_option("--wedge-image", wedge_image, "file of each wedge variant to tile into the contact sheet");
  auto* q = app.add_flag("-q,--quiet", quiet, "only errors");
  app.add_flag("-v,--verbose", verbose, "more detail")->excludes(q);
  app.add_flag("--list-nodes", list_nodes, "list node types");
  app.add_option("--describe", describe, "document one node type");
  app.add_flag("--schema", schema, "print a JSON Schema of graph files");
  app.add_flag("--node-table", node_table, "print the node types as a Markdown table");
  app.add_flag("--version", version, "print the version");
  std::string info_scene;
  bool info_json = false;
  app.add_option("--info", info_scene,
                 "list what a scene file has (objects, materials, joints, ...) and exit");
  app.add_flag("--info-json", info_json, "with --info: print it as JSON");
  std::string shard_arg, merge_dir;
  auto* shard_opt =
      app.add_option("--shard", shard_arg,
                     "K/N: evaluate shard K (0-based) of N of the frame range up to the histograms and "
                     "write their partial sums to --out (merge with --merge-shards)");
  app.add_option("--merge-shards", merge_dir,
                 "DIR: merge the partial sums of all shards in DIR and write the outputs of one whole run")
      ->excludes(shard_opt);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? 0 : kExitInvalid;
  }
  // Messages go to stderr: stdout carries --dot, --schema and the other printed results.
  spdlog::set_default_logger(spdlog::stderr_logger_mt("graphrun"));
  spdlog::set_pattern("graphrun: %l: %v");
  spdlog::set_level(quiet ? spdlog::level::err : verbose ? spdlog::level::debug : spdlog::level::info);
  // The library logs through its own logger: its messages join graphrun's, at graphrun's level.
  texgraph::set_log_callback([](texgraph::LogLevel l, const std::string& message) {
    spdlog::log(l == texgraph::LogLevel::Error     ? spdlog::level::err
                : l == texgraph::LogLevel::Warning ? spdlog::level::warn
                : l == texgraph::LogLevel::Info    ? spdlog::level::info
                                                   : spdlog::level::debug,
                "{}", message);
  });
  texgraph::set_log_level(quiet     ? texgraph::LogLevel::Error
                          : verbose ? texgraph::LogLevel::Debug
                                    : texgraph::LogLevel::Info);

  if (version) return std::printf("graphrun (texgraph) %s\n", texgraph::version()), 0;
  if (!info_scene.empty()) return graphrun::print_scene_info(info_scene, info_json);
  if (list_nodes) {
    for (auto* t : texgraph::all_node_types()) {
      const std::string doc = texgraph::first_sentence(t->spec.doc);
      std::printf("%-26s %s\n", t->spec.type.c_str(), doc.c_str());
    }
    return 0;
  }
  if (!describe.empty()) {
    auto* t = texgraph::find_node_type(describe);
    if (!t) {
      std::vector<std::string> names;
      for (auto* n : texgraph::all_node_types()) names.push_back(n->spec.type);
      std::string hint = texgraph::did_you_mean(describe, names);
      std::fprintf(stderr, "graphrun: error: unknown node type '%s'%s\n", describe.c_str(),
                   hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint).c_str());
      return kExitInvalid;
    }
    return std::printf("%s", texgraph::describe_node_type(*t).c_str()), 0;
  }
  if (schema) return std::printf("%s\n", texgraph::graph_json_schema().dump(2).c_str()), 0;
  if (node_table) return std::printf("%s", texgraph::node_types_markdown_table().c_str()), 0;
  if (graph_arg.empty()) {
    std::fprintf(stderr, "%s", app.help().c_str());
    return kExitInvalid;
  }

  std::optional<graphrun::ShardSpec> shard;
  if (!shard_arg.empty() || !merge_dir.empty()) {
    std::string why;
    if (!shard_arg.empty() && !(shard = graphrun::parse_shard_spec(shard_arg, why)))
      return std::fprintf(stderr, "graphrun: error: %s\n", why.c_str()), kExitInvalid;
    if (watch || !wedges.empty() || dot || (report && shard))
      return std::fprintf(stderr,
                          "graphrun: error: --shard and --merge-shards run once: no --watch, --wedge, "
                          "--dot or (with --shard) --report\n"),
             kExitInvalid;
  }

  try {
    graphrun::GraphRequest request{.graph = graph_arg,
                                   .set_file = set_file,
                                   .sets = sets,
                                   .only = only,
                                   .out_dir = out_dir,
                                   .allow_outside_out = allow_outside,
                                   .rewrite = {},
                                   .removed_nodes = {}};
    auto [path, graph, resolved, resolved_out] =
        merge_dir.empty() ? graphrun::load_graph(request) : graphrun::load_merged_graph(request, merge_dir);
    out_dir = resolved_out;
    if (dot) return std::printf("%s", dot_of(graph).c_str()), 0;
    if (auto why = graphrun::out_dir_problem(resolved.out_dir); !why.empty()) {
      std::fprintf(stderr, "graphrun: error: --out %s: %s\n", resolved.out_dir.string().c_str(), why.c_str());
      return kExitInvalid;
    }
    if (!dry_run) {
      std::error_code ec;
      if (std::filesystem::is_directory(resolved.out_dir, ec))
        if (size_t n = texgraph::remove_orphaned_temporaries(resolved.out_dir))
          spdlog::info("removed {} temporary file(s) left in {} by an interrupted run", n,
                       resolved.out_dir.string());
    }

    texgraph::CacheOptions cache;
    cache.use_disk = !no_cache;
    cache.disk_dir = cache_dir;
    cache.disk_budget_bytes = uint64_t(cache_gib * double(1ull << 30));
    texgraph::Evaluator evaluator(cache);
    graphrun::ProgressReporter progress(isatty(STDERR_FILENO) != 0, quiet);
    texgraph::EvalOptions opt;
    opt.threads = threads;
    opt.cancel = &g_cancel;
    opt.max_image_pixels = max_pixels;
    opt.max_memory_bytes = max_memory;
    opt.dry_run = dry_run;
    opt.progress = [&](const std::string& node, double f) { progress.update(node, f); };

    // A graph may carry its own wedge, axes in order (the first varies along the contact sheet's rows):
    // "_wedge": [{"threshold": [0.5, 1]}, {"frames": [[1, 64], [1, 128]]}]
    if (wedges.empty() && graph.tool_keys().contains("_wedge") && graph.tool_keys()["_wedge"].is_array())
      for (auto& axis : graph.tool_keys()["_wedge"])
        for (auto& [name, values] : axis.items()) {
          std::string list;
          for (auto& v : values) list += (list.empty() ? "" : ",") + v.dump();
          wedges.push_back(name + "=" + list);
        }
    if (shard && !dry_run) {
      auto result = graphrun::run_shard(request, *shard, evaluator, opt, quiet);
      progress.finish();
      print_warnings(result);
      if (stats) print_stats(result);
      if (!stats_json.empty()) write_stats_json(stats_json, result);
      return 0;
    }
    if (!wedges.empty())
      return graphrun::run_wedges(graph, wedges, out_dir, allow_outside, evaluator, opt, wedge_image, quiet);

    if (watch) {
      graphrun::WatchOutput w{report, {}, quiet, verbose};
      w.on_result = [&](const texgraph::EvalResult& r) {
        print_warnings(r);
        if (stats) print_stats(r);
        if (!stats_json.empty()) write_stats_json(stats_json, r);
      };
      return graphrun::run_watch(request, evaluator, opt, w, g_cancel);
    }
    // A report shows every value the outputs depend on, so it asks for them all.
    if (report && !dry_run) resolved.outputs = graphrun::nodes_needed_by_outputs(resolved);
    auto result = evaluator.evaluate(resolved, opt);
    progress.finish();
    if (dry_run) {
      std::printf("plan for %s (nothing computed):\n", path.string().c_str());
      for (auto& n : result.nodes)
        std::printf("  %-18s %-26s %s\n", n.id.c_str(), n.type.c_str(), n.source.c_str());
      return 0;
    }
    print_warnings(result);
    if (stats) print_stats(result);
    if (!stats_json.empty()) write_stats_json(stats_json, result);
    if (report) {
      graphrun::RunInfo info{path.string(), sets, threads, false};
      if (!set_file.empty()) info.sets.push_back("--set-file " + set_file);
      auto page = graphrun::ReportWriter(resolved.out_dir).write(graph, resolved, result, info);
      if (!quiet) std::fprintf(stderr, "graphrun: report: %s\n", page.c_str());
    }
    if (!quiet) {
      std::vector<std::string> written;
      for (auto& [id, ports] : result.values)
        for (auto& [_, v] : ports)
          for (auto& file : texgraph::written_files(v)) written.push_back(file.path);
      std::fprintf(stderr, "graphrun: %zu of %zu nodes computed in %.2f s; outputs in %s\n",
                   result.computed_count(), result.nodes.size(), result.total_seconds,
                   resolved.out_dir.string().c_str());
      if (verbose)
        for (auto& w : written) std::fprintf(stderr, "  %s\n", w.c_str());
    }
    return 0;
  } catch (const texgraph::GraphError& e) {
    print_graph_error(e);
    return kExitInvalid;
  } catch (const texgraph::ComputeError& e) {
    std::fprintf(stderr, "graphrun: error: %s\n", e.what());
    return kExitNodeFailed;
  } catch (const texgraph::CancelledError&) {
    std::fprintf(stderr, "graphrun: interrupted; earlier outputs and the cache are intact\n");
    return kExitInterrupted;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr,
                 "graphrun: error: out of memory outside any node; lower --max-memory or free memory\n");
    return kExitNodeFailed;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "graphrun: error: %s\n", e.what());
    return kExitNodeFailed;
  }
}
