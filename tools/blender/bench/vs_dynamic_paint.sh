#!/usr/bin/env bash
# The add-on's bake beside Dynamic Paint's on the same scene and resolution: medians of 3 runs each,
# alternating, one Blender process per run (vs_dynamic_paint.py). Not a test: a table to read.
# Usage: tools/blender/bench/vs_dynamic_paint.sh [build dir, default build/release]
set -euo pipefail
cd "$(dirname "$0")/../../.."
B=$(realpath "${1:-build/release}")
U=$(mktemp -d)
trap 'rm -rf "$U"' EXIT
export TEXGRAPH_BLENDER_ZIP="$B/blender/texgraph_blender.zip" BLENDER_USER_SCRIPTS="$U/scripts" BLENDER_USER_CONFIG="$U/config"
unset PYTHONPATH
for res in 256 512 1024; do
  for run in 1 2 3; do
    blender -b --factory-startup --python-exit-code 1 --python tools/blender/bench/vs_dynamic_paint.py -- "$res" \
      >"$U/log" 2>&1 && grep '^ROW' "$U/log" || { echo "run failed: $res" >&2; tail -15 "$U/log" >&2; }
  done
done | /usr/bin/python3 -c '
import statistics, sys
rows = {}
for line in sys.stdin:
    _, res, ours, dp, stages = line.split()
    rows.setdefault(int(res), []).append((float(ours), float(dp), stages))
print("%10s  %15s  %15s  %13s  %s" % ("resolution", "texgraph bake s", "Dynamic Paint s", "DP / texgraph", "texgraph stages (last run)"))
for res, r in sorted(rows.items()):
    a, b = statistics.median(x[0] for x in r), statistics.median(x[1] for x in r)
    print(f"{res:>10}  {a:>15.3f}  {b:>15.3f}  {b / a:>13.2f}  {r[-1][2]}")
'
