#!/usr/bin/env python3
"""Start-up, cached runs and watch-mode latency of graphrun, each beside a baseline in the same run.

  /usr/bin/python3 tests/bench/startup_watch.py [--graphrun build/release/bin/graphrun] [--repeats 9]
                                                [--threads 2] [--skip-watch]

From a build folder (`cd build/release`), `python3 ../../tests/bench/startup_watch.py` finds its
bin/graphrun; elsewhere the default is build/release/bin/graphrun of the source tree.

Prints three tables (medians and ranges over the repeats, ratios against the baselines measured in
the same run, since the machine is shared and noisy; the load average before each table; processor time
(user + system, all threads) beside wall time, which load does not inflate as much):
  1. start-up: /bin/true (the process floor), `oiiotool --version`, `graphrun --version`, and a fully
     cached run of graphs/scratch_default.json (the second run with the same cache and --out);
  2. the default graph cold (empty cache) against fully cached;
  3. watch mode: a running `graphrun --watch --set-file params.json` after `padding` / `threshold`
     change in params.json, timed from the moment the file is rewritten to the moment the last output
     file is renamed into place in --out (inotify on the folder), with the processor time the watching
     process reports for the evaluation, beside a new graphrun process given the same change (every
     unchanged node a disk-cache hit) and the goal.
Nothing here is a pass/fail test; goals are shown beside the numbers."""
import argparse
import ctypes
import json
import os
import queue
import re
import resource
import select
import shutil
import statistics
import struct
import subprocess
import tempfile
import threading
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
p = argparse.ArgumentParser()
IN_BUILD = os.path.join(os.getcwd(), "bin", "graphrun")
p.add_argument("--graphrun", default=IN_BUILD if os.path.exists(IN_BUILD) else os.path.join(ROOT, "build/release/bin/graphrun"))
p.add_argument("--graph", default=os.path.join(ROOT, "graphs/scratch_default.json"))
p.add_argument("--repeats", type=int, default=9)
p.add_argument("--threads", type=int, default=2)
p.add_argument("--skip-watch", action="store_true")
a = p.parse_args()
G = os.path.abspath(a.graphrun)
T = tempfile.mkdtemp(prefix="texgraph-startup-bench-")
params = os.path.join(T, "params.json")
env = dict(os.environ, XDG_CACHE_HOME=os.path.join(T, "xdg"))


def write_params(values):
    with open(params, "w") as f:
        json.dump(values, f)


CPU = {}  # command key -> processor times of its runs


def children_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def wall(cmd, key=None):
    c, t = children_cpu(), time.perf_counter()
    subprocess.run(cmd, check=True, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    w = time.perf_counter() - t
    CPU.setdefault(key, []).append(children_cpu() - c)
    return w


def ms(xs):
    return "%8.1f ms (%.1f-%.1f)" % (1000 * statistics.median(xs), 1000 * min(xs), 1000 * max(xs))


def load():
    return "load average %s" % " ".join(open("/proc/loadavg").read().split()[:3])


def run_graph(cache, out, *extra, quiet=True):
    return [G, a.graph, "--cache", cache, "--out", out, "--threads", str(a.threads), *(["-q"] if quiet else []), *extra]


print("graphrun %s\n%d threads, %d cores, %d repeats, medians (range)" % (G, a.threads, os.cpu_count(), a.repeats))

# 1. Start-up, interleaved so that load changes hit every row alike.
cache = os.path.join(T, "cache")
wall(run_graph(cache, os.path.join(T, "cached")))  # fills the cache and the outputs
startup = {
    "/bin/true": ["/bin/true"],
    "oiiotool --version": ["oiiotool", "--version"],
    "graphrun --version": [G, "--version"],
    "graphrun, fully cached run": run_graph(cache, os.path.join(T, "cached")),
}
if not shutil.which("oiiotool"):
    del startup["oiiotool --version"]
res = {k: [] for k in startup}
print("\n1. start-up; %s; goal: graphrun rows under 100 ms wall" % load())
for _ in range(a.repeats):
    for k, cmd in startup.items():
        res[k].append(wall(cmd, k))
print("%-28s %-28s %10s %10s %10s %10s" % ("", "wall", "/ true", "/ oiiotool", "cpu", "/ oiiotool"))
floor = statistics.median(res["/bin/true"])
oiio = statistics.median(res["oiiotool --version"]) if "oiiotool --version" in res else float("nan")
oiio_cpu = statistics.median(CPU["oiiotool --version"]) if "oiiotool --version" in res else float("nan")
for k, xs in res.items():
    m, c = statistics.median(xs), statistics.median(CPU[k])
    print("%-28s %-28s %9.1fx %9.2fx %7.1f ms %9.2fx" % (k, ms(xs), m / floor, m / oiio, 1000 * c, c / oiio_cpu))

# 2. Cold (a new cache each time) against fully cached.
cold, cached = [], []
for i in range(max(3, a.repeats // 3)):
    c = os.path.join(T, "cold-cache-%d" % i)
    cold.append(wall(run_graph(c, os.path.join(T, "cold-%d" % i)), "cold"))
    cached.append(wall(run_graph(c, os.path.join(T, "cold-%d" % i)), "cached"))
    shutil.rmtree(c, ignore_errors=True)
print("\n2. default graph, cold and fully cached (%d each); %s" % (len(cold), load()))
print("%-28s %-28s %10s %10s" % ("", "wall", "cpu", "cold / it"))
for k, xs in (("cold (empty cache)", cold), ("fully cached", cached)):
    key = "cold" if xs is cold else "cached"
    print("%-28s %-28s %7.1f ms %9.1fx" % (k, ms(xs), 1000 * statistics.median(CPU[key]),
                                           statistics.median(cold) / statistics.median(xs)))
if a.skip_watch:
    shutil.rmtree(T, ignore_errors=True)
    raise SystemExit(0)

# 3. Watch latency. Renames into the out folder are timed with inotify (IN_MOVED_TO).
libc = ctypes.CDLL("libc.so.6", use_errno=True)
IN_MOVED_TO = 0x80


class Renames:
    def __init__(self, folder):
        os.makedirs(folder, exist_ok=True)
        self.fd = libc.inotify_init1(os.O_NONBLOCK)
        if self.fd < 0 or libc.inotify_add_watch(self.fd, folder.encode(), IN_MOVED_TO) < 0:
            raise OSError(ctypes.get_errno(), "inotify")
        self.events = queue.Queue()
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self):
        while True:
            select.select([self.fd], [], [])
            t = time.perf_counter()
            try:
                buf = os.read(self.fd, 65536)
            except BlockingIOError:
                continue
            off = 0
            while off < len(buf):
                _, _, _, n = struct.unpack_from("iIII", buf, off)
                name = buf[off + 16:off + 16 + n].rstrip(b"\0").decode()
                off += 16 + n
                if not name.startswith("."):  # AtomicFile's temporaries are hidden
                    self.events.put((t, name))

    def drain(self):
        got = []
        while not self.events.empty():
            got.append(self.events.get())
        return got


# Values the graph has not evaluated yet (never the defaults 0.2 and 1.5), so every change recomputes.
changes = {"padding": (lambda i: 0.25 + 0.013 * i, 0.050), "threshold": (lambda i: 1.5 + 0.013 * (i + 1), 0.300)}
rows = []
for name, (value, goal) in changes.items():
    cache = os.path.join(T, "watch-cache-" + name)
    write_params({})
    wall(run_graph(cache, os.path.join(T, "fresh")))  # the disk cache a new process would find
    # A new process per change: what re-running from the command line costs.
    fresh = []
    for i in range(a.repeats):
        write_params({name: value(i)})
        fresh.append(wall(run_graph(cache, os.path.join(T, "fresh"), "--set-file", params), "fresh-" + name))
    # One watching process, the same kind of change (values it has not seen).
    write_params({})
    out = os.path.join(T, "watch-" + name)
    renames = Renames(out)
    proc = subprocess.Popen(run_graph(cache, out, "--watch", "--set-file", params, quiet=False),
                            stderr=subprocess.PIPE, text=True, env=env)
    lines = queue.Queue()
    threading.Thread(target=lambda: [lines.put((time.perf_counter(), l)) for l in proc.stderr], daemon=True).start()

    cpu_of = []

    def until_watching():
        done = None
        while True:
            t, line = lines.get(timeout=300)
            if "recomputed" in line:
                done = t
                m = re.search(r"\(cpu ([0-9.]+) s\)", line)
                cpu_of.append(float(m.group(1)) if m else float("nan"))
            if "watching for changes" in line:
                return done

    until_watching()
    cpu_of.clear()
    renamed, evaluated, files = [], [], 0
    for i in range(a.repeats):
        time.sleep(0.3)  # the previous evaluation's events are in
        renames.drain()
        write_params({name: value(a.repeats + i)})
        t0 = time.perf_counter()
        done = until_watching()
        time.sleep(0.05)
        ev = [t for t, _ in renames.drain() if t >= t0]
        files = max(files, len(ev))
        evaluated.append(done - t0)
        renamed.append((max(ev) if ev else done) - t0)
    proc.terminate()
    proc.wait()
    rows.append((name, renamed, evaluated, fresh, goal, files, list(cpu_of), CPU["fresh-" + name]))

print("\n3. re-evaluation after a change in the --set-file (from the file's write); %s" % load())
print("%-10s %-27s %-27s %-27s %8s %7s %9s %9s %6s" % (
    "change", "watch: last output renamed", "watch: evaluation done", "new graphrun process", "ratio",
    "goal", "watch cpu", "new cpu", "files"))
for name, renamed, evaluated, fresh, goal, files, wcpu, fcpu in rows:
    print("%-10s %-27s %-27s %-27s %7.1fx %4.0f ms %6.1f ms %6.1f ms %6d" %
          (name, ms(renamed), ms(evaluated), ms(fresh), statistics.median(fresh) / statistics.median(renamed),
           1000 * goal, 1000 * statistics.median(wcpu), 1000 * statistics.median(fcpu), files))
print("(watch cpu: what the watching process reports for the evaluation, all threads; new cpu: the whole\n"
      " new process. The ratio is the new process's wall time over the watch's.)")
shutil.rmtree(T, ignore_errors=True)
