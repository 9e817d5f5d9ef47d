#!/usr/bin/env python3
"""Watch-mode latency and start-up, each beside a baseline in the same run (ratios: the machine is shared).

  tools/bench/watch_latency.py [--graphrun build/release/bin/graphrun] [--repeats 7] [--threads 2]

Tables:
  1. re-evaluation after a change of `padding` / `threshold` in a --set-file: a running `graphrun --watch`
     (time from the file's write to graphrun's line saying the outputs are rewritten) against a new
     `graphrun` process given the same change (wall time; every unchanged node a disk-cache hit);
  2. start-up: `graphrun --version`, a fully cached run of the default graph, beside `oiiotool --version`.
Medians and ranges over the repeats."""
import argparse
import json
import os
import queue
import shutil
import statistics
import subprocess
import tempfile
import threading
import time

p = argparse.ArgumentParser()
p.add_argument("--graphrun", default="build/release/bin/graphrun")
p.add_argument("--repeats", type=int, default=7)
p.add_argument("--threads", type=int, default=2)
a = p.parse_args()
G = os.path.abspath(a.graphrun)
T = tempfile.mkdtemp(prefix="texgraph-watch-bench-")
cache, params = os.path.join(T, "cache"), os.path.join(T, "params.json")
env = dict(os.environ, XDG_CACHE_HOME=os.path.join(T, "xdg"))


def write_params(values):
    with open(params, "w") as f:
        json.dump(values, f)


def wall(cmd):
    t = time.perf_counter()
    subprocess.run(cmd, check=True, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - t


def fmt(xs):
    return "%8.1f ms  (%.1f-%.1f)" % (1000 * statistics.median(xs), 1000 * min(xs), 1000 * max(xs))


run = [G, "scratch_default.json", "--set-file", params, "--cache", cache, "--threads", str(a.threads), "-q"]
changes = {
    "padding": [0.3, 0.4, 0.5, 0.6],
    "threshold": [1.4, 1.6, 1.3, 1.7],
}
print("graphrun %s, %d threads, %d cores, load %s" % (G, a.threads, os.cpu_count(), open("/proc/loadavg").read().split()[0]))
write_params({})
wall(run + ["--out", os.path.join(T, "cold")])  # fills the disk cache

rows = []
for name, values in changes.items():
    # A fresh process per change: what re-running from the command line costs.
    fresh = []
    for i in range(a.repeats):
        write_params({name: values[i % len(values)]})
        fresh.append(wall(run + ["--out", os.path.join(T, "fresh")]))
    # One watching process: the same changes.
    write_params({})
    proc = subprocess.Popen([G, "scratch_default.json", "--watch", "--set-file", params, "--cache", cache,
                             "--threads", str(a.threads), "--out", os.path.join(T, "watch")],
                            stderr=subprocess.PIPE, text=True, env=env)
    lines = queue.Queue()
    threading.Thread(target=lambda: [lines.put((time.perf_counter(), l)) for l in proc.stderr], daemon=True).start()

    def until_watching():
        while True:
            t, line = lines.get(timeout=120)
            if "recomputed" in line:
                done = t
            if "watching for changes" in line:
                return done, line

    until_watching()
    watch, recomputed = [], ""
    for i in range(a.repeats):
        write_params({name: values[i % len(values)]})
        t0 = time.perf_counter()
        done, _ = until_watching()
        watch.append(done - t0)
    proc.terminate()
    proc.wait()
    rows.append((name, watch, fresh))

print("\nre-evaluation after a change in the --set-file (median and range of %d)" % a.repeats)
print("%-10s %-28s %-28s %s" % ("change", "graphrun --watch", "new graphrun process", "ratio"))
for name, watch, fresh in rows:
    print("%-10s %-28s %-28s %.1fx" % (name, fmt(watch), fmt(fresh), statistics.median(fresh) / statistics.median(watch)))

write_params({})
wall(run + ["--out", os.path.join(T, "cached")])
startup = {
    "oiiotool --version": lambda: wall(["oiiotool", "--version"]),
    "graphrun --version": lambda: wall([G, "--version"]),
    "graphrun, fully cached run": lambda: wall(run + ["--out", os.path.join(T, "cached")]),
}
res = {k: [] for k in startup}
for _ in range(a.repeats):
    for k, f in startup.items():  # interleaved, so load changes hit every row alike
        res[k].append(f())
print("\nstart-up (wall, median and range of %d)" % a.repeats)
base = statistics.median(res["oiiotool --version"])
for k, xs in res.items():
    print("%-28s %-28s %.2fx oiiotool --version" % (k, fmt(xs), statistics.median(xs) / base))
shutil.rmtree(T, ignore_errors=True)
