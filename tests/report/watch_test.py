#!/usr/bin/env python3
"""graphrun --watch against a running process: a graph that reads a number from a file, adds a value
from a --set-file and writes the sum. Each change (the read file, the set file, the graph itself, a save
by rename, a broken graph and its fix) must be followed by one re-evaluation that recomputes what the
change touches and nothing else, and rewrites the output; Ctrl-C ends the session with exit code 130.
Usage: watch_test.py GRAPHRUN"""
import json
import os
import queue
import signal
import subprocess
import sys
import tempfile
import threading
import time

GRAPHRUN = sys.argv[1]
failures = []


def check(ok, what):
    print(("ok" if ok else "FAIL") + ": " + what, flush=True)
    if not ok:
        failures.append(what)


def graph(offset_node_value):
    return {
        "texgraph": 1,
        "parameters": {"offset": {"default": 0, "bind": ["extra.value"]}},
        "nodes": {
            "x": {"type": "util.read_number", "params": {"path": "x.txt"}},
            "extra": {"type": "const.number", "params": {"value": 0}},
            "k": {"type": "const.number", "params": {"value": offset_node_value}},
            "sum": {"type": "math.add", "inputs": {"values": ["x", "extra", "k"]}},
            "write": {"type": "util.write_number", "inputs": {"in": "sum"}, "params": {"path": "sum.txt"}},
        },
        "outputs": ["write"],
    }


def write(path, text, by_rename=False):
    tmp = path + ".tmp" if by_rename else path
    with open(tmp, "w") as f:
        f.write(text)
    if by_rename:
        os.replace(tmp, path)


with tempfile.TemporaryDirectory() as d:
    g, x, params, out = (os.path.join(d, n) for n in ("g.json", "x.txt", "params.json", "out"))
    write(g, json.dumps(graph(100)))
    write(x, "1")
    write(params, json.dumps({"offset": 10}))
    proc = subprocess.Popen([GRAPHRUN, g, "--watch", "--set-file", params, "--out", out, "--no-cache", "--report"],
                            stderr=subprocess.PIPE, text=True)
    lines = queue.Queue()
    threading.Thread(target=lambda: [lines.put(l.rstrip("\n")) for l in proc.stderr], daemon=True).start()

    def next_evaluation(timeout=60):
        """The lines up to the next 'watching' line; the 'recomputed' (or error) lines among them."""
        got = []
        deadline = time.time() + timeout
        while time.time() < deadline:
            try:
                line = lines.get(timeout=0.5)
            except queue.Empty:
                continue
            print("  | " + line, flush=True)
            if "watching for changes" in line:
                return got
            got.append(line)
        raise SystemExit("FAIL: no evaluation within %d s" % timeout)

    def result():
        with open(os.path.join(out, "sum.txt")) as f:
            return float(f.read())

    def recomputed(got):
        for line in got:
            if "recomputed" in line:
                tail = line.split(": ")[-1] if line.count(":") >= 3 else ""
                return set(t.strip() for t in tail.split(",") if t.strip())
        return None

    def token():
        with open(os.path.join(out, "report", "version.js")) as f:
            return f.read()

    first = next_evaluation()
    check(result() == 1 + 10 + 100, "first evaluation: 1 + 10 + 100 = %g" % result())
    check(recomputed(first) == {"x", "extra", "k", "sum", "write"}, "first evaluation computes every node")
    token0 = token()

    time.sleep(0.05)  # the fingerprint of x.txt is size and mtime: let the clock move
    write(x, "25")
    got = next_evaluation()
    check(result() == 25 + 10 + 100, "after x.txt changed: %g" % result())
    check(any("x.txt changed" in l for l in got), "the message names the changed file")
    check(recomputed(got) == {"x", "sum", "write"}, "only x and what reads it recomputed: %s" % recomputed(got))
    check(token() != token0, "the report was rewritten (its version token changed)")

    write(params, json.dumps({"offset": 20}))
    got = next_evaluation()
    check(result() == 25 + 20 + 100, "after the --set-file changed: %g" % result())
    check(recomputed(got) == {"extra", "sum", "write"}, "the set file's node and what follows: %s" % recomputed(got))

    write(g, json.dumps(graph(200)), by_rename=True)  # an editor's save: a new file renamed over the old
    got = next_evaluation()
    check(result() == 25 + 20 + 200, "after the graph was saved by rename: %g" % result())
    check(recomputed(got) == {"k", "sum", "write"}, "the edited node and what follows: %s" % recomputed(got))

    write(g, "{ this is not json")
    got = next_evaluation()
    check(any("error" in l for l in got), "a broken graph is reported and the session goes on")
    check(result() == 25 + 20 + 200, "a broken graph leaves the outputs as they were")
    write(g, json.dumps(graph(300)))
    next_evaluation()
    check(result() == 25 + 20 + 300, "the fixed graph is evaluated: %g" % result())

    os.remove(x)
    got = next_evaluation()
    check(any("error" in l for l in got), "a read file that disappears is an error, not the end: %s" % got)
    write(x, "2")
    next_evaluation()
    check(result() == 2 + 20 + 300, "and its return is picked up: %g" % result())

    write(os.path.join(d, "unrelated.txt"), "5")  # a file in a watched folder that the graph does not read
    time.sleep(0.5)
    check(lines.empty(), "a file the graph does not read changes nothing")

    proc.send_signal(signal.SIGINT)
    check(proc.wait(timeout=30) == 130, "Ctrl-C ends the session with exit code 130")


# An image graph through a session with a disk cache: images large enough for the reused blocks (freed by
# the values a change supersedes), outputs written without an fsync, the cache written while waiting.
# Each evaluation's files must be the bytes a new process writes for the same values, and after Ctrl-C a
# new process finds every value in the disk cache.
def image_graph():
    return {
        "texgraph": 1,
        "parameters": {"radius": {"default": 2, "bind": ["blur.radius"]}},
        "nodes": {
            "base": {"type": "image.read", "params": {"path": "builtin:painted_metal", "resolution": [512, 512]}},
            "blur": {"type": "filter.box", "inputs": {"image": "base"}},
            "write_png": {"type": "image.write", "inputs": {"image": "blur"}, "params": {"path": "blur.png"}},
            "write_exr": {"type": "image.write", "inputs": {"image": "blur"}, "params": {"path": "blur.exr"}},
        },
        "outputs": ["write_png", "write_exr"],
    }


def read_bytes(path):
    with open(path, "rb") as f:
        return f.read()


with tempfile.TemporaryDirectory() as d:
    g, params, out, cache = (os.path.join(d, n) for n in ("g.json", "params.json", "out", "cache"))
    write(g, json.dumps(image_graph()))
    write(params, json.dumps({"radius": 1}))
    proc = subprocess.Popen([GRAPHRUN, g, "--watch", "--set-file", params, "--out", out, "--cache", cache,
                             "--threads", "2"], stderr=subprocess.PIPE, text=True)
    lines = queue.Queue()
    threading.Thread(target=lambda: [lines.put(l.rstrip("\n")) for l in proc.stderr], daemon=True).start()
    next_evaluation()
    for radius in (3, 5, 3, 7):
        write(params, json.dumps({"radius": radius}))
        next_evaluation()
        fresh = os.path.join(d, "fresh-%d" % radius)
        subprocess.run([GRAPHRUN, g, "--set", "radius=%d" % radius, "--out", fresh, "--no-cache", "-q",
                        "--threads", "1"], check=True)
        same = all(read_bytes(os.path.join(out, n)) == read_bytes(os.path.join(fresh, n)) for n in ("blur.png", "blur.exr"))
        check(same, "radius %d in the session: the bytes a new process writes" % radius)
    proc.send_signal(signal.SIGINT)
    check(proc.wait(timeout=30) == 130, "Ctrl-C ends the image session with exit code 130")
    stats = os.path.join(d, "stats.json")
    subprocess.run([GRAPHRUN, g, "--set-file", params, "--out", out, "--cache", cache, "-q", "--stats-json", stats],
                   check=True)
    with open(stats) as f:
        computed = [n["id"] for n in json.load(f)["nodes"] if n["cache"] == "computed"]
    check(computed == [], "after the session a new process finds every value cached: computed %s" % computed)
    check(not any(n.startswith(".") for n in os.listdir(out)), "no temporary file is left in --out")

print("%d failed" % len(failures) if failures else "watch checks passed")
sys.exit(1 if failures else 0)
