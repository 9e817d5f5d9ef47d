#!/usr/bin/env python3
"""Scaling of a graph split into shards on a Slurm cluster: for each shard count, the wall time from
submission to merged outputs, the time of each task, and what every task pays whatever its share of the
frames (process start-up, scene load, sampling and proximity set-up, writing its sums), so N can be chosen.

  bench_scaling.py [--graph scratch_default.json] [--shards 1,2,4] [--set NAME=VALUE]... [--work DIR]
                   [--cpus-per-task C] [--partition P]

Needs a working cluster (sbatch on PATH, SLURM_CONF if not the system's). Computes everything (--no-cache).
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.realpath(__file__))
# Nodes whose time does not depend on a task's share of the frames (the base texture is read by every task).
SETUP_TYPES = {"scene.load", "animation.sample", "proximity.filter", "proximity.texels", "image.read"}


def run(cmd):
    start = time.monotonic()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.monotonic() - start


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--graph", default="scratch_default.json")
    ap.add_argument("--shards", default="1,2,4")
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--work", default="/tmp/texgraph-slurm-bench")
    ap.add_argument("--tool", default=os.path.join(HERE, "texgraph-slurm"))
    ap.add_argument("--graphrun", default=None)
    ap.add_argument("--cpus-per-task", default="1")
    ap.add_argument("--partition")
    o = ap.parse_args()
    graphrun = o.graphrun or os.path.join(HERE, "..", "..", "build", "release", "bin", "graphrun")
    if not os.access(graphrun, os.X_OK):
        graphrun = os.path.join(HERE, "graphrun")
    startup = statistics.median(run([graphrun, "--version"]) for _ in range(5))
    sets = [a for s in o.set for a in ("--set", s)]
    rows = []
    for n in [int(x) for x in o.shards.split(",")]:
        out = os.path.join(o.work, f"n{n}")
        cmd = [o.tool, "graph", o.graph, "--shards", str(n), *sets, "--out", out, "--no-cache", "--force",
               "--graphrun", graphrun, "--cpus-per-task", o.cpus_per_task, "--wait", "--poll", "0.2", "--retries", "0"]
        if o.partition:
            cmd += ["--partition", o.partition]
        wall = run(cmd)
        job = os.path.join(out, "_slurm")
        task_s, eval_s, fixed_s = [], [], []
        for k in range(n):
            status = json.load(open(os.path.join(job, "status", f"task-{k}.json")))
            stats = json.load(open(os.path.join(job, "stats", f"task-{k}.json")))
            task_s.append(status["seconds"])
            eval_s.append(stats["total_seconds"])
            # What does not depend on the task's share of the frames: everything but the sums (and, in a
            # task that is a whole run, the nodes after them).
            variable = sum(x["seconds"] for x in stats["nodes"] if x["type"] not in SETUP_TYPES)
            fixed_s.append(status["seconds"] - variable)
        row = os.path.splitext(os.path.basename(o.graph))[0]
        merge_file = os.path.join(job, "status", f"merge-{row}.json")
        merge = json.load(open(merge_file)) if os.path.exists(merge_file) else {"seconds": 0.0}
        rows.append((n, wall, statistics.mean(task_s), max(task_s), statistics.mean(fixed_s), merge["seconds"]))
    print(f"graph {o.graph} {' '.join(o.set)}; graphrun start-up (--version, median of 5): {startup:.2f} s")
    print("| shards | wall s (submit to merged) | task s (mean) | task s (max) | fixed per task s | merge s |")
    print("|---:|---:|---:|---:|---:|---:|")
    for n, wall, mean, mx, fixed, merge in rows:
        print(f"| {n} | {wall:.2f} | {mean:.2f} | {mx:.2f} | {fixed:.2f} | {merge:.2f} |")
    print("1 shard is one plain graphrun task (no merge). fixed per task: the task's wall time minus the time of "
          "its sums (and of the nodes after them in a plain run): process start-up, scene and texture load, sampling "
          "and proximity set-up, writing the shard's sums")


if __name__ == "__main__":
    sys.exit(main())
