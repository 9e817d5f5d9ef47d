#!/bin/bash
# Runs the default graph on a scene at 1024 and 4096 and measures its look with measure_maps.py and
# stroke_angles.py (the numbers in docs/look.md).
#
#   tools/look/measure_look.sh GRAPHRUN OUT_DIR NAME [--set ...]
#
# Writes OUT_DIR/NAME-1024 and OUT_DIR/NAME-4096 (the default graph's files plus base.png and
# direction.exr, the histogram's direction map, which stroke_angles.py reads) and prints the measurements.
set -euo pipefail
graphrun=$(realpath "$1")
out=$2
name=$3
shift 3
root=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$out"
graph="$out/$name-graph.json"
# The default graph with two more files written: the base texture and the direction map.
/usr/bin/python3 - "$root/graphs/scratch_default.json" "$graph" <<'PY'
import json, sys
g = json.load(open(sys.argv[1]))
g["nodes"]["write_base"] = {"type": "image.write", "inputs": {"image": "base"}, "params": {"path": "base.png"}}
g["nodes"]["write_direction"] = {"type": "image.write", "inputs": {"image": "hist.direction"},
                                 "params": {"path": "direction.exr"}}
g["outputs"] += ["write_base", "write_direction"]
json.dump(g, open(sys.argv[2], "w"), indent=1)
PY
for n in 1024 4096; do
  "$graphrun" "$graph" --no-cache --quiet --out "$out/$name-$n" --set "resolution=[$n,$n]" "$@"
done
/usr/bin/python3 "$root/tools/look/stroke_angles.py" "$out/$name-1024"
/usr/bin/python3 "$root/tools/look/measure_maps.py" slope "$out/$name-1024"
/usr/bin/python3 "$root/tools/look/measure_maps.py" slope "$out/$name-4096"
/usr/bin/python3 "$root/tools/look/measure_maps.py" rms "$out/$name-1024" "$out/$name-4096"
