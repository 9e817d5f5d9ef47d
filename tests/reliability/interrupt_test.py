#!/usr/bin/env python3
"""Interrupts graphrun at random points, many times, and checks that outputs and cache stay consistent.

One --out and one --cache folder are shared by every run. Run i evaluates variant i % 3 of a graph of
util.sleep chains, number writers and image writers (EXR and PNG), and gets SIGINT, SIGTERM or SIGKILL
after a random delay within the length of an evaluation (counted from when graphrun's main() has
installed its signal handlers, so the signals land while it works, not while the libraries load). After every run:
  - the exit code is 130 (or 0 if the run finished first) for SIGINT/SIGTERM, -9 (or 0) for SIGKILL;
  - every output file is either what it was before the run or the complete new file of this variant
    (byte-equal to an uninterrupted reference run), and none that existed has vanished;
  - --out holds nothing else, except (after SIGKILL only) hidden temporaries of interrupted writes;
  - every cache entry loads (cache_check).
At the end an uninterrupted run of each variant on the shared cache must give the reference files.
Usage: interrupt_test.py GRAPHRUN CACHE_CHECK [--runs N] [--seed S]
"""
import argparse
import json
import os
import random
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import time
from pathlib import Path

VALUES = [0.2, 0.5, 0.8]


def graph():
    return {
        "texgraph": 1,
        "description": "interruption test: sleeps, number writers, image writers",
        "parameters": {"value": {"default": 0.2, "bind": ["k.value", "img.value"]},
                       "delay": {"default": 60, "bind": ["s1.ms", "s2.ms"],
                                 "doc": "changed every run so the chain and its writers are computed again"}},
        "nodes": {
            "k": {"type": "const.number"},
            "s1": {"type": "util.sleep", "inputs": {"in": "k"}, "params": {"ms": 60, "add": 1}},
            "s2": {"type": "util.sleep", "inputs": {"in": "s1"}, "params": {"ms": 60, "add": 1}},
            "w1": {"type": "util.write_number", "inputs": {"in": "k"}, "params": {"path": "a.txt"}},
            "w2": {"type": "util.write_number", "inputs": {"in": "s1"}, "params": {"path": "nested/b.txt"}},
            "w3": {"type": "util.write_number", "inputs": {"in": "s2"}, "params": {"path": "c.txt"}},
            "img": {"type": "util.image", "params": {"width": 384, "height": 384, "channels": 4}},
            "blur": {"type": "filter.box", "inputs": {"image": "img"}, "params": {"radius": 4}},
            "wexr": {"type": "image.write", "inputs": {"image": "img"}, "params": {"path": "img.exr"}},
            "wpng": {"type": "image.write", "inputs": {"image": "img"}, "params": {"path": "img.png"}},
            "wblur": {"type": "image.write", "inputs": {"image": "blur"}, "params": {"path": "blur.exr"}},
        },
        "outputs": ["w1", "w2", "w3", "wexr", "wpng", "wblur"],
    }


def without_timestamp(data):
    """image.write stamps EXR files with the time of writing (attribute capDate); blank its value so
    equal images compare equal. Every other byte, and the length, still has to match."""
    tag = b"capDate\x00string\x00"
    at = data.find(tag)
    if at < 0 or at + len(tag) + 4 > len(data):
        return data
    start = at + len(tag) + 4
    size = struct.unpack("<i", data[start - 4:start])[0]
    return data[:start] + b"\x00" * size + data[start + size:]


def files_in(root):
    out = {}
    for dirpath, _, filenames in os.walk(root):
        for name in filenames:
            p = Path(dirpath) / name
            out[str(p.relative_to(root))] = without_timestamp(p.read_bytes())
    return out


def is_temporary(rel):
    return Path(rel).name.startswith(".") and ".tmp-" in Path(rel).name


def wait_for_handler(pid, timeout=20.0):
    """Waits until the process catches SIGINT (its main() has started); returns the seconds waited.
    Linux shows the caught signals as the SigCgt mask in /proc/PID/status."""
    t0 = time.time()
    while time.time() - t0 < timeout:
        try:
            for line in Path(f"/proc/{pid}/status").read_text().splitlines():
                if line.startswith("SigCgt:") and int(line.split()[1], 16) & (1 << (signal.SIGINT - 1)):
                    return time.time() - t0
        except (FileNotFoundError, ProcessLookupError):
            break
        time.sleep(0.002)
    return time.time() - t0


def cache_ok(cache_check, cache):
    r = subprocess.run([cache_check, str(cache)], capture_output=True, text=True)
    return r.returncode == 0, r.stdout.strip().splitlines()[-1] if r.stdout.strip() else r.stderr


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("graphrun")
    ap.add_argument("cache_check")
    ap.add_argument("--runs", type=int, default=30)
    ap.add_argument("--seed", type=int, default=int(time.time()))
    a = ap.parse_args()
    rng = random.Random(a.seed)
    print(f"seed {a.seed} (rerun with --seed {a.seed})")
    tmp = Path(tempfile.mkdtemp(prefix="tg-interrupt-"))
    failures = []
    try:
        graph_file = tmp / "interrupt.json"
        graph_file.write_text(json.dumps(graph(), indent=1))

        def run(variant, out, cache, delay_ms=60):
            return [a.graphrun, str(graph_file), "--out", str(out), "--cache", str(cache), "-q",
                    "--set", f"value={VALUES[variant]}", "--set", f"delay={delay_ms}"]

        def timed(cmd):
            p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
            wait_for_handler(p.pid)
            t0 = time.time()
            _, err = p.communicate(timeout=120)
            if p.returncode != 0:
                raise SystemExit(f"reference run failed: {err.decode()}")
            return time.time() - t0

        # References: each variant uninterrupted, on its own folders.
        # The random delays are drawn over the evaluation (after start-up), as timed here.
        ref = {}
        for v in range(len(VALUES)):
            timed(run(v, tmp / f"ref{v}", tmp / f"refcache{v}"))
            ref[v] = files_in(tmp / f"ref{v}")
        # A run like the interrupted ones: warm cache, new delay, another variant's files on disk.
        span = timed(run(1, tmp / "warm", tmp / "refcache0", delay_ms=61))
        names = set(ref[0])
        if any(set(ref[v]) != names for v in ref) or any(ref[0][n] == ref[1][n] for n in names):
            raise SystemExit("the variants must write the same files with different content")
        again = tmp / "ref0again"
        subprocess.run(run(0, again, tmp / "refcache0again"), check=True, capture_output=True)
        if files_in(again) != ref[0]:
            raise SystemExit("outputs are not deterministic: the test cannot tell old from new")
        print(f"a warm run evaluates for {span:.2f} s; files: {', '.join(sorted(names))}")

        out, cache = tmp / "out", tmp / "cache"
        out.mkdir()
        sigs = [signal.SIGINT, signal.SIGTERM, signal.SIGKILL]
        stats = {"interrupted": 0, "before main": 0, "finished": 0, "new": 0, "old": 0, "temporaries_after_kill": 0}
        for i in range(a.runs):
            v, sig = i % len(VALUES), sigs[(i // len(VALUES)) % len(sigs)]
            delay = rng.uniform(0.0, span)
            before = files_in(out)
            p = subprocess.Popen(run(v, out, cache, delay_ms=40 + i), stdout=subprocess.PIPE,
                                 stderr=subprocess.PIPE)
            wait_for_handler(p.pid)
            time.sleep(delay)
            p.send_signal(sig)
            try:
                _, err = p.communicate(timeout=30)
            except subprocess.TimeoutExpired:
                p.kill()
                failures.append(f"run {i}: did not stop within 30 s of {sig.name}")
                continue
            rc = p.returncode
            # -SIG for SIGINT/SIGTERM would mean the signal came before main() installed its handler; the
            # wait above rules that out, but should it happen nothing may have changed.
            allowed = {0, 130, -sig} if sig != signal.SIGKILL else {0, -9}
            tag = f"run {i} (variant {v}, {sig.name} after {delay:.3f} s, exit {rc})"
            if rc not in allowed:
                failures.append(f"{tag}: exit code not in {sorted(allowed)}: {err.decode(errors='replace')[-500:]}")
            stats["finished" if rc == 0 else "before main" if rc == -sig and sig != signal.SIGKILL else
                  "interrupted"] += 1
            after = files_in(out)
            if rc == -sig and sig != signal.SIGKILL and after != before:
                failures.append(f"{tag}: died by the signal, yet --out changed")
            for name in sorted(set(before) | set(after)):
                if is_temporary(name):
                    continue
                if name not in names:
                    failures.append(f"{tag}: unexpected file {name}")
                elif name not in after:
                    failures.append(f"{tag}: {name} existed and is gone")
                elif after[name] == ref[v][name]:
                    stats["new" if before.get(name) != after[name] else "old"] += 1
                elif after[name] == before.get(name):
                    stats["old"] += 1
                else:
                    failures.append(f"{tag}: {name} is neither the old file nor the complete new one "
                                    f"({len(after[name])} bytes)")
            temps = sorted(set(n for n in after if is_temporary(n)) - set(before))
            if temps and sig != signal.SIGKILL:
                failures.append(f"{tag}: temporaries left after a graceful stop: {temps}")
            stats["temporaries_after_kill"] += len(temps)
            if rc == 0 and set(n for n in after if not is_temporary(n)) != names:
                failures.append(f"{tag}: exit 0 but outputs missing")
            ok, summary = cache_ok(a.cache_check, cache)
            if not ok:
                failures.append(f"{tag}: cache: {summary}")
            print(f"{tag}: {'ok' if not failures or not failures[-1].startswith(tag) else 'FAILED'}; {summary}",
                  flush=True)

        # The shared cache must now serve correct values: uninterrupted runs give the references.
        for v in range(len(VALUES)):
            r = subprocess.run(run(v, out, cache), capture_output=True, text=True)
            got = {n: b for n, b in files_in(out).items() if not is_temporary(n)}
            if r.returncode != 0 or got != ref[v]:
                failures.append(f"final run of variant {v}: exit {r.returncode}, outputs "
                                f"{'match' if got == ref[v] else 'differ from'} the reference")
        ok, summary = cache_ok(a.cache_check, cache)
        if not ok:
            failures.append(f"final cache: {summary}")
        print(f"interrupt: {a.runs} runs, {stats['interrupted']} interrupted, {stats['before main']} stopped before "
              f"main(), {stats['finished']} finished first; "
              f"outputs seen {stats['new']} new / {stats['old']} old; "
              f"{stats['temporaries_after_kill']} hidden temporaries left by SIGKILL; final {summary}")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    for f in failures:
        print("FAIL", f)
    print("interrupt: FAILED" if failures else "interrupt: all consistent")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
