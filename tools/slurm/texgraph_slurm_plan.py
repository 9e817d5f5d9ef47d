"""The pure half of texgraph-slurm: batch manifests, the task plan and the summary.

A plan is a list of tasks (one graphrun process each; a Slurm array index each) and of merges (one
graphrun --merge-shards each, after the tasks they need). Nothing here talks to Slurm or runs a process,
so it is tested directly.
"""

import csv
import json
import os
import re

NAME_RE = re.compile(r"^[A-Za-z0-9_][A-Za-z0-9_.-]*$")
ROW_KEYS = {"name", "graph", "scene", "scratcher", "scratchee", "shards", "overrides"}


class ManifestError(Exception):
    """A manifest that cannot be run; the message names the file and the row."""


def parse_set_value(text):
    """A cell or JSON value as graphrun --set takes it after '=' (JSON, or else a bare string)."""
    if isinstance(text, str):
        return text
    return json.dumps(text, separators=(",", ":"))


def _row_from_mapping(raw, where, base_dir):
    if not isinstance(raw, dict):
        raise ManifestError(f"{where}: a row is an object of name, scene, scratcher, scratchee, overrides, shards")
    row = {"name": None, "graph": None, "shards": 1, "sets": []}
    for key in ("scene", "scratcher", "scratchee"):
        value = raw.get(key)
        if value in (None, ""):
            continue
        if key == "scene" and isinstance(value, str) and not value.startswith("builtin:"):
            value = os.path.normpath(os.path.join(base_dir, value))
        row["sets"].append(f"{key}={parse_set_value(value)}")
    overrides = raw.get("overrides", {})
    if isinstance(overrides, str):  # CSV: "threshold=2mm;frames=[1,64]"
        pairs = [p.strip() for p in overrides.split(";") if p.strip()]
        for p in pairs:
            if "=" not in p:
                raise ManifestError(f"{where}: override '{p}' is not NAME=VALUE")
        row["sets"] += pairs
    elif isinstance(overrides, dict):
        row["sets"] += [f"{k}={parse_set_value(v)}" for k, v in overrides.items()]
    else:
        raise ManifestError(f"{where}: 'overrides' is an object (JSON) or NAME=VALUE;... (CSV)")
    for key, value in raw.items():  # any other CSV column is an override of that name
        if key in ROW_KEYS or value in (None, ""):
            continue
        if key.startswith("_"):
            continue
        row["sets"].append(f"{key}={parse_set_value(value)}")
    shards = raw.get("shards", 1)
    try:
        shards = int(shards) if shards not in (None, "") else 1
    except (TypeError, ValueError):
        raise ManifestError(f"{where}: 'shards' is a whole number, got {shards!r}") from None
    if shards < 1 or shards > 100000:
        raise ManifestError(f"{where}: 'shards' must be between 1 and 100000, got {shards}")
    row["shards"] = shards
    if raw.get("graph") not in (None, ""):
        g = raw["graph"]
        row["graph"] = g if os.sep not in g else os.path.normpath(os.path.join(base_dir, g))
    name = raw.get("name")
    if name in (None, ""):
        scene = raw.get("scene") or "row"
        name = re.sub(r"[^A-Za-z0-9_.-]", "_", os.path.splitext(os.path.basename(str(scene)))[0])
    if not NAME_RE.match(str(name)):
        raise ManifestError(f"{where}: name '{name}' must be letters, digits, '_', '.', '-' (it names a folder)")
    row["name"] = str(name)
    return row


def parse_manifest(path):
    """Rows of a batch manifest: .csv (a header row; columns name, graph, scene, scratcher, scratchee,
    shards, overrides and any parameter name) or .json (a list of rows, or {"graph", "shards", "overrides",
    "rows": [...]} whose top-level values are the rows' defaults). Relative scene and graph paths resolve
    against the manifest's folder. Raises ManifestError."""
    base_dir = os.path.dirname(os.path.abspath(path))
    try:
        with open(path, newline="", encoding="utf-8") as f:
            text = f.read()
    except OSError as e:
        raise ManifestError(f"{path}: cannot read the manifest ({e.strerror})") from None
    defaults = {}
    if path.lower().endswith(".csv"):
        reader = csv.DictReader(text.splitlines())
        if not reader.fieldnames:
            raise ManifestError(f"{path}: a CSV manifest starts with a header row (name,scene,scratcher,...)")
        raws = []
        for i, r in enumerate(reader):
            if None in r:
                raise ManifestError(f"{path}: row {i + 1}: more cells than the header has columns")
            raws.append({k.strip(): (v.strip() if isinstance(v, str) else v) for k, v in r.items()})
    else:
        try:
            doc = json.loads(text)
        except json.JSONDecodeError as e:
            raise ManifestError(f"{path}: not JSON (line {e.lineno}, column {e.colno}: {e.msg})") from None
        if isinstance(doc, dict):
            unknown = set(doc) - {"graph", "shards", "overrides", "rows"}
            unknown = {k for k in unknown if not k.startswith("_")}
            if unknown:
                raise ManifestError(f"{path}: unknown key(s) {', '.join(sorted(unknown))} (graph, shards, overrides, rows)")
            defaults = {k: v for k, v in doc.items() if k != "rows"}
            raws = doc.get("rows")
        else:
            raws = doc
        if not isinstance(raws, list):
            raise ManifestError(f"{path}: expected a list of rows (or an object with 'rows')")
    if not raws:
        raise ManifestError(f"{path}: no rows")
    rows, names = [], set()
    for i, raw in enumerate(raws):
        where = f"{path}: row {i + 1}"
        if isinstance(raw, dict) and not path.lower().endswith(".csv"):
            unknown = {k for k in raw if k not in ROW_KEYS and not k.startswith("_")}
            if unknown:
                raise ManifestError(f"{where}: unknown key(s) {', '.join(sorted(unknown))} "
                                    "(name, graph, scene, scratcher, scratchee, overrides, shards)")
            merged = dict(defaults)
            merged["overrides"] = {**(defaults.get("overrides") or {}), **(raw.get("overrides") or {})}
            merged.update({k: v for k, v in raw.items() if k != "overrides"})
            raw = merged
        row = _row_from_mapping(raw, where, base_dir)
        if row["name"] in names:
            raise ManifestError(f"{where}: name '{row['name']}' is used twice (each row writes its own folder)")
        names.add(row["name"])
        rows.append(row)
    return rows


def build_plan(rows, graph, out_dir, job_dir, common_args):
    """Tasks and merges for `rows`: a row of one shard is one task writing out_dir/NAME; a row of N shards is
    N tasks writing job_dir/shards/NAME and a merge writing out_dir/NAME. Task argv lists lack the graphrun
    executable (the task runner puts it first)."""
    tasks, merges = [], []
    for row in rows:
        g = row["graph"] or graph
        sets = [a for s in row["sets"] for a in ("--set", s)]
        out = os.path.join(out_dir, row["name"])
        n = row["shards"]
        if n == 1:
            tasks.append({"row": row["name"], "shard": None, "argv": [g, *sets, *common_args, "--out", out]})
            continue
        shard_dir = os.path.join(job_dir, "shards", row["name"])
        first = len(tasks)
        for k in range(n):
            tasks.append({"row": row["name"], "shard": [k, n],
                          "argv": [g, *sets, *common_args, "--shard", f"{k}/{n}", "--out", shard_dir]})
        merges.append({"row": row["name"], "tasks": list(range(first, first + n)),
                       "argv": [g, *sets, *common_args, "--merge-shards", shard_dir, "--out", out]})
    return {"format": 1, "rows": [r["name"] for r in rows], "tasks": tasks, "merges": merges,
            "out": out_dir}


def array_spec(indices):
    """sbatch --array ranges for sorted indices: [0,1,2,5,7,8] -> '0-2,5,7-8'."""
    parts, run = [], []
    for i in sorted(set(indices)):
        if run and i == run[-1] + 1:
            run.append(i)
            continue
        if run:
            parts.append(f"{run[0]}-{run[-1]}" if len(run) > 1 else str(run[0]))
        run = [i]
    if run:
        parts.append(f"{run[0]}-{run[-1]}" if len(run) > 1 else str(run[0]))
    return ",".join(parts)


def merges_to_submit(plan, indices, merge_status):
    """The merges a submission of the task `indices` needs, each with the tasks of this submission it waits
    for: every sharded row not merged yet (merge_status {row: {"rc": ...}}), after its own tasks only, so a
    row whose task fails holds back no other row's merge. [(merge, [task index, ...]), ...]."""
    wanted = set(indices)
    out = []
    for m in plan["merges"]:
        if (merge_status.get(m["row"]) or {}).get("rc") == 0:
            continue
        out.append((m, [i for i in m["tasks"] if i in wanted]))
    return out


def afterok(array_id, tasks, indices):
    """sbatch --dependency for a job after `tasks` of array job `array_id` (submitted with `indices`): the
    whole array when they are all of it, else each array task (JOBID_TASKID); None when there are none."""
    if not tasks:
        return None
    if set(tasks) == set(indices):
        return f"afterok:{array_id}"
    return "afterok:" + ":".join(f"{array_id}_{i}" for i in sorted(set(tasks)))


def summarize(plan, task_status, merge_status):
    """What succeeded: per row 'ok', 'failed' (a task or the merge exited non-zero) or 'incomplete' (a task or
    the merge has not reported an exit code: queued, running, or killed on the way). task_status:
    {index: {"rc": int or None, ...}}; merge_status: {row: {"rc": int, ...}}."""
    rows = []
    for name in plan["rows"]:
        idx = [i for i, t in enumerate(plan["tasks"]) if t["row"] == name]
        merge = next((m for m in plan["merges"] if m["row"] == name), None)
        failed = [i for i in idx if task_status.get(i, {}).get("rc") not in (0, None)]
        # No record, or one without an exit code: not run yet, running, or killed on the way.
        missing = [i for i in idx if task_status.get(i, {}).get("rc") is None]
        state = "ok"
        if failed:
            state = "failed"
        elif missing:
            state = "incomplete"
        elif merge is not None:
            ms = merge_status.get(name)
            state = "incomplete" if ms is None else ("ok" if ms.get("rc") == 0 else "failed")
        seconds = [task_status[i]["seconds"] for i in idx if i in task_status and "seconds" in task_status[i]]
        rows.append({"name": name, "status": state, "out": os.path.join(plan["out"], name), "tasks": idx,
                     "failed_tasks": failed, "missing_tasks": missing,
                     "task_seconds": seconds,
                     "merge_seconds": (merge_status.get(name) or {}).get("seconds") if merge else None})
    return {"rows": rows, "ok": sum(r["status"] == "ok" for r in rows),
            "failed": sum(r["status"] == "failed" for r in rows),
            "incomplete": sum(r["status"] == "incomplete" for r in rows)}
