#!/usr/bin/env python3
"""Compile time of a file that includes only <texgraph/texgraph.h>, beside <vector> and
<nlohmann/json.hpp> measured in the same run (the ratios are what to compare between machines).

    tests/bench/include_time.py                       # this source tree + build/release/include
    tests/bench/include_time.py --root /other/tree --build /other/tree/build/release
    tests/bench/include_time.py --prefix /opt/texgraph  # an installed package's include/

Each header: median of --runs compilations of `#include <H>` with g++ -std=c++20 -O0 -fsyntax-only, in
CPU seconds of the compiler (user + system: steadier than wall time on a loaded machine), and the lines
it preprocesses to. --compare OTHER_ROOT measures another tree's texgraph.h in the same run (e.g. main).
"""
import argparse
import os
import resource
import statistics
import subprocess
import sys
import tempfile

HEADERS = ["vector", "nlohmann/json.hpp", "texgraph/texgraph.h"]


def compile_seconds(cxx, header, include_dirs, runs):
    with tempfile.TemporaryDirectory() as tmp:
        src = os.path.join(tmp, "include_only.cpp")
        with open(src, "w") as f:
            f.write(f"#include <{header}>\nint main() {{ return 0; }}\n")
        cmd = [cxx, "-std=c++20", "-O0", "-fsyntax-only"] + [f"-I{d}" for d in include_dirs] + [src]
        times = []
        for _ in range(runs):
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            done = subprocess.run(cmd, capture_output=True, text=True)
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            times.append(after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime)
            if done.returncode != 0:
                sys.exit(f"include_time: {header} does not compile:\n{done.stderr}")
        pre = subprocess.run([cxx, "-std=c++20", "-E", "-P"] + [f"-I{d}" for d in include_dirs] + [src],
                             capture_output=True, text=True)
        return statistics.median(times), pre.stdout.count("\n")


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--root", default=os.path.normpath(os.path.join(here, "..", "..")), help="source tree")
    ap.add_argument("--build", help="build tree holding include/texgraph/version.h (default ROOT/build/release)")
    ap.add_argument("--prefix", help="an installed texgraph: use PREFIX/include instead of a source tree")
    ap.add_argument("--compare", help="another source tree (with ROOT/build/release) to measure beside")
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--cxx", default=os.environ.get("CXX", "g++"))
    args = ap.parse_args()
    def tree_dirs(root, build):
        build = build or os.path.join(root, "build", "release")
        return [os.path.join(root, "framework", "include"), os.path.join(build, "include"),
                os.path.join(root, "domain", "include")]

    dirs = [os.path.join(args.prefix, "include")] if args.prefix else tree_dirs(args.root, args.build)
    rows = [(f"<{h}>", compile_seconds(args.cxx, h, dirs, args.runs)) for h in HEADERS]
    if args.compare:
        rows.append((f"<texgraph/texgraph.h> of {args.compare}",
                     compile_seconds(args.cxx, "texgraph/texgraph.h", tree_dirs(args.compare, None), args.runs)))
    base = rows[0][1][0]
    print(f"include time, median of {args.runs} ({args.cxx} -std=c++20 -O0 -fsyntax-only, CPU seconds)")
    for name, (seconds, lines) in rows:
        print(f"  {name:<40}{seconds:6.2f} s  {seconds / base:5.1f} x <vector>  {lines:7d} lines")


if __name__ == "__main__":
    main()
