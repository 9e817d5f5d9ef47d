#!/usr/bin/env python3
"""Several graphrun processes at once on one --cache folder: correct results and an intact cache.

Round 1: four processes, same graph and values, own --out each, empty shared cache (they race to
compute and store the same entries). Round 2: four processes, two variants interleaved. Every run must
exit 0 with outputs byte-equal to an uninterrupted reference run on a private cache, and cache_check
must load every entry. Round 3: a run on a fresh --out must find every cacheable node in the cache.
Usage: processes_test.py GRAPHRUN CACHE_CHECK
"""
import json
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from interrupt_test import VALUES, files_in, graph  # noqa: E402


def main():
    graphrun, cache_check = sys.argv[1], sys.argv[2]
    tmp = Path(tempfile.mkdtemp(prefix="tg-processes-"))
    failures = []
    try:
        graph_file = tmp / "processes.json"
        graph_file.write_text(json.dumps(graph(), indent=1))

        def cmd(v, out, cache, *extra):
            return [graphrun, str(graph_file), "--out", str(out), "--cache", str(cache), "-q", "--threads", "1",
                    "--set", f"value={VALUES[v]}", *extra]

        ref = {}
        for v in (0, 1):
            subprocess.run(cmd(v, tmp / f"ref{v}", tmp / f"refcache{v}"), check=True, capture_output=True)
            ref[v] = files_in(tmp / f"ref{v}")

        cache = tmp / "shared-cache"
        for rnd, variants in ((1, [0, 0, 0, 0]), (2, [0, 1, 0, 1])):
            procs = [(v, tmp / f"r{rnd}-p{i}", subprocess.Popen(cmd(v, tmp / f"r{rnd}-p{i}", cache),
                                                                 stdout=subprocess.PIPE, stderr=subprocess.PIPE))
                     for i, v in enumerate(variants)]
            for i, (v, out, p) in enumerate(procs):
                _, err = p.communicate(timeout=120)
                if p.returncode != 0:
                    failures.append(f"round {rnd} process {i}: exit {p.returncode}: {err.decode()[-500:]}")
                elif files_in(out) != ref[v]:
                    failures.append(f"round {rnd} process {i}: outputs differ from the reference")
            r = subprocess.run([cache_check, str(cache)], capture_output=True, text=True)
            print(f"round {rnd}: {len(procs)} processes at once; {r.stdout.strip()}")
            if r.returncode != 0:
                failures.append(f"round {rnd}: {r.stdout.strip()}")

        stats = tmp / "stats.json"
        subprocess.run(cmd(1, tmp / "r3", cache, "--stats-json", str(stats)), check=True, capture_output=True)
        nodes = json.loads(stats.read_text())["nodes"]
        computed = sorted(n["id"] for n in nodes if n["cache"] == "computed")
        # A fresh --out: the writers must write again, and const.number (memory-only policy) feeds one;
        # everything else comes from the shared cache.
        writers = sorted(n for n, spec in graph()["nodes"].items()
                         if spec["type"] in ("image.write", "util.write_number", "const.number"))
        print(f"round 3: computed {computed}")
        if computed != writers:
            failures.append(f"round 3: expected only the writers {writers} to compute, got {computed}")
        if files_in(tmp / "r3") != ref[1]:
            failures.append("round 3: outputs differ from the reference")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    for f in failures:
        print("FAIL", f)
    print("processes: FAILED" if failures else "processes: results correct, cache intact")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
