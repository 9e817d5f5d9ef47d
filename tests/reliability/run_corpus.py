#!/usr/bin/env python3
"""The bad-input corpus: runs graphrun on every case of corpus/cases.json and checks what graphrun promises for bad input.

For each case, in a fresh work folder (graph copied there, generated inputs beside it):
  - graphrun runs with --out holding a pre-existing sentinel file and a fresh --cache;
  - the exit code is the expected one (docs/graphrun.md: 2 invalid, 3 a node failed);
  - stderr is exactly one line (unless the case says otherwise) matching the case's regex and naming
    the file, the node ('node 'ID'') and the param ('param 'P'') the case lists;
  - nothing new appears in --out, the work folder or the folder outside --out; the sentinel is unchanged;
  - for exit 2 nothing was computed: the cache folder is still empty.
Success cases ("exit": 0) list the files they must write, with their content.

A case with "needs" is skipped (with the reason printed) only when graphrun --list-nodes lacks a type.
Usage: run_corpus.py GRAPHRUN [--only NAME...] [--keep] [-j JOBS]
"""
import argparse
import concurrent.futures
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import gen_inputs  # noqa: E402

CORPUS = HERE / "corpus"
SENTINEL_NAME = "earlier-output.txt"
SENTINEL_TEXT = "an artist's earlier output: must survive every failed run\n"


def snapshot(root):
    """Every path under root (files, folders, symlinks, hidden ones too) -> (kind, size, mtime_ns, bytes)."""
    out = {}
    if not root.exists():
        return out
    for dirpath, dirnames, filenames in os.walk(root, followlinks=False):
        for name in dirnames + filenames:
            p = Path(dirpath) / name
            rel = str(p.relative_to(root))
            st = os.lstat(p)
            if os.path.islink(p):
                out[rel] = ("link", os.readlink(p))
            elif p.is_dir():
                out[rel] = ("dir",)
            else:
                out[rel] = ("file", st.st_size, st.st_mtime_ns, p.read_bytes())
    return out


def diff(before, after):
    problems = []
    for k in sorted(set(after) - set(before)):
        problems.append(f"new: {k}")
    for k in sorted(set(before) - set(after)):
        problems.append(f"removed: {k}")
    for k in sorted(set(before) & set(after)):
        if before[k] != after[k]:
            problems.append(f"changed: {k}")
    return problems


def clip(s, n):
    return s if len(s) <= n else s[:n] + f"... ({len(s)} chars)"


def subst(s, env):
    for k, v in env.items():
        s = s.replace("{" + k + "}", v)
    return s


def list_node_types(graphrun):
    r = subprocess.run([graphrun, "--list-nodes"], capture_output=True, text=True, timeout=60)
    if r.returncode != 0:
        raise SystemExit(f"graphrun --list-nodes failed: {r.stderr}")
    return {line.split()[0] for line in r.stdout.splitlines() if line.strip()}


def run_case(case, graphrun, types, keep):
    name = case["name"]
    missing = [t for t in case.get("needs", []) if t not in types]
    if missing:
        return "skip", f"graphrun lacks node type(s) {', '.join(missing)}"

    tmp = Path(tempfile.mkdtemp(prefix=f"tg-corpus-{name}-"))
    try:
        work, out, cache, outside = tmp / "work", tmp / case.get("out_dir", "out"), tmp / "cache", tmp / "outside"
        for d in (work, out, cache, outside):
            d.mkdir()
        env = {"work": str(work), "out": str(out), "outside": str(outside), "tmp": str(tmp)}

        # The graph, where the case wants it.
        graph_at = work / subst(case.get("graph_at", case.get("graph", name + ".json")), env)
        graph_at.parent.mkdir(parents=True, exist_ok=True)
        if "graph" in case:
            text = (CORPUS / case["graph"]).read_bytes()
            graph_at.write_bytes(subst(text.decode("utf-8"), env).encode("utf-8") if case.get("graph_subst") else text)
        elif "generate_graph" in case:
            graph_at.write_bytes(gen_inputs.GENERATORS[case["generate_graph"]]())
        for rel, text in case.get("files", {}).items():
            p = work / subst(rel, env)
            p.parent.mkdir(parents=True, exist_ok=True)
            p.write_text(text, encoding="utf-8")
        for rel, kind in case.get("generate", {}).items():
            p = work / subst(rel, env)
            p.parent.mkdir(parents=True, exist_ok=True)
            p.write_bytes(gen_inputs.GENERATORS[kind]())
        for rel, target in case.get("symlinks", {}).items():
            os.symlink(subst(target, env), tmp / subst(rel, env))
        sentinel = out / SENTINEL_NAME
        sentinel.write_text(SENTINEL_TEXT)
        old = time.time() - 3600
        os.utime(sentinel, (old, old))

        graph_arg = subst(case["graph_arg"], env) if "graph_arg" in case else str(graph_at)
        args = [graphrun, graph_arg, "--out", str(out), "--cache", str(cache), "--threads", "2"]
        args += [subst(a, env) for a in case.get("args", [])]
        if "args_generated" in case:
            args += gen_inputs.ARG_GENERATORS[case["args_generated"]]()
        before = {"out": snapshot(out), "work": snapshot(work), "outside": snapshot(outside)}
        t0 = time.time()
        try:
            r = subprocess.run(args, cwd=work, capture_output=True, timeout=case.get("timeout", 60))
        except subprocess.TimeoutExpired:
            return "fail", "graphrun did not finish within the time limit"
        seconds = time.time() - t0
        stderr = r.stderr.decode("utf-8", "replace")
        lines = [l for l in stderr.splitlines() if l.strip()]
        problems = []

        want_exits = case["exit"] if isinstance(case["exit"], list) else [case["exit"]]
        want_exit = r.returncode if r.returncode in want_exits else want_exits[0]
        if r.returncode not in want_exits:
            problems.append(f"exit code {r.returncode}, expected {' or '.join(map(str, want_exits))}")
        if r.returncode < 0:
            problems.append(f"graphrun died from signal {-r.returncode} (a crash)")
        if want_exit != 0:
            want_lines = case.get("lines", 1)
            if len(lines) != want_lines:
                problems.append(f"{len(lines)} stderr lines, expected {want_lines}")
            error_lines = [l for l in lines if l.startswith("graphrun: error: ")]
            if not error_lines:
                problems.append("no 'graphrun: error:' line")
            msg = error_lines[0] if error_lines else (lines[0] if lines else "")
            if "message" in case and not re.search(case["message"], msg):
                problems.append(f"message does not match /{case['message']}/")
            file_ref = case.get("file", graph_arg)
            if file_ref and file_ref not in msg:
                problems.append(f"message does not name the file {file_ref!r}")
            if "node" in case and f"node '{case['node']}'" not in msg:
                problems.append(f"message does not name node '{case['node']}'")
            if "param" in case and f"param '{case['param']}'" not in msg:
                problems.append(f"message does not name param '{case['param']}'")
            for label, key, root in (("--out", "out", out), ("work folder", "work", work),
                                     ("outside folder", "outside", outside)):
                problems += [f"{label}: {d}" for d in diff(before[key], snapshot(root))]
            if want_exit == 2 and snapshot(cache):
                problems.append("exit 2 but the cache folder is not empty (something was computed)")
        else:
            after = snapshot(out)
            expected_new = {subst(k, env): v for k, v in case.get("writes", {}).items()}
            for rel, content in expected_new.items():
                p = out / rel
                if not p.is_file():
                    problems.append(f"did not write {rel}")
                elif content is not None and p.read_text(encoding="utf-8") != content:
                    problems.append(f"{rel} holds {p.read_text(encoding='utf-8')!r}, expected {content!r}")
            allowed = set(expected_new)
            for rel in expected_new:  # the folders leading to a written file
                parts = Path(rel).parts
                allowed |= {str(Path(*parts[:i])) for i in range(1, len(parts))}
            for d in diff(before["out"], after):
                if not (d.startswith("new: ") and d[5:] in allowed):
                    problems.append(f"--out: {d}")
            problems += [f"outside folder: {d}" for d in diff(before["outside"], snapshot(outside))]
            problems += [f"work folder: {d}" for d in diff(before["work"], snapshot(work))]
        if problems:
            detail = "; ".join(problems)
            shown = [os.fsdecode(a) for a in args]
            command = " ".join(a if len(a) < 200 else a[:60] + f"...({len(a)} chars)" for a in shown)
            return "fail", f"{detail}\n    command: {command}\n    stderr: {clip(stderr.strip(), 1500)}"
        return "pass", f"{seconds:.2f} s: {clip(lines[0], 300) if lines else 'exit 0'}"
    finally:
        if keep:
            print(f"    kept {tmp}")
        else:
            shutil.rmtree(tmp, ignore_errors=True)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("graphrun")
    ap.add_argument("--only", nargs="*")
    ap.add_argument("--keep", action="store_true")
    ap.add_argument("-j", "--jobs", type=int, default=4)
    a = ap.parse_args()
    cases = json.loads((CORPUS / "cases.json").read_text(encoding="utf-8"))["cases"]
    names = [c["name"] for c in cases]
    dup = {n for n in names if names.count(n) > 1}
    if dup:
        raise SystemExit(f"duplicate case names: {dup}")
    if a.only:
        cases = [c for c in cases if c["name"] in a.only]
    types = list_node_types(a.graphrun)
    counts = {"pass": 0, "fail": 0, "skip": 0, "xfail": 0}
    # Cases are independent (own folders); most of a run is process start-up, so run a few at once.
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        results = list(pool.map(lambda c: run_case(c, a.graphrun, types, a.keep), cases))
    for case, (status, detail) in zip(cases, results):
        if "known_bug" in case:  # reported, not hidden: XFAIL while the bug is there, a note once fixed
            detail = f"known bug: {case['known_bug']}: {detail}"
            if status == "fail":
                status = "xfail"
            elif status == "pass":
                detail = "known_bug is fixed, remove the field: " + detail
        counts[status] += 1
        print(f"{status.upper():4} {case['name']}: {detail}", flush=True)
    print(f"corpus: {counts['pass']} passed, {counts['fail']} failed, {counts['skip']} skipped, "
          f"{counts['xfail']} known bugs, of {len(cases)} cases")
    return 1 if counts["fail"] else 0


if __name__ == "__main__":
    sys.exit(main())
