#!/usr/bin/env bash
# The report page in headless Chromium: graphrun writes a report of the default graph (256x256 maps), the
# page is opened from file:// and checked (check_report_page.js), and the report's statistics of the raw
# histogram are compared with oiiotool's of the counts.exr the same run wrote.
# Usage: report_page_test.sh GRAPHRUN SCREENSHOT.png [SHARED_DIR]
# Exit 77 (skipped) only when Chromium, Node or playwright-core is not installed.
set -euo pipefail
G=$1 SHOT=$2 SHARED=${3:-}
command -v chromium >/dev/null || { echo "SKIP: chromium is not installed (tools/install-test-deps.sh)"; exit 77; }
command -v node >/dev/null || { echo "SKIP: node is not installed (tools/install-test-deps.sh)"; exit 77; }
export NODE_PATH=${NODE_PATH:-$(cd "$(dirname "$0")/../.." && pwd)/build/npm/node_modules}
node -e "require('playwright-core')" 2>/dev/null ||
  { echo "SKIP: playwright-core is not installed (tools/install-test-deps.sh)"; exit 77; }
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
run() { "$G" scratch_default.json --set 'resolution=[256,256]' --out "$T/out" --cache "$T/cache" -q --report; }
run
# The 3D view needs a .glb: the default graph's model.glb, or else a Khronos sample put where the report
# looks for one (the report says it was not written by the run).
expect=()
# The run's own model carries albedo.png: the toggle is also checked for orientation with it.
[ -f "$T/out/model.glb" ] && expect=(--same-texture "$T/out/albedo.png")
if [ ! -f "$T/out/model.glb" ] && [ -n "$SHARED" ] && [ -f "$SHARED/data/gltf/CesiumMan/CesiumMan.glb" ]; then
  cp "$SHARED/data/gltf/CesiumMan/CesiumMan.glb" "$T/out/model.glb"
  run
fi
if [ -f "$T/out/model.glb" ]; then expect+=(--expect-model); else echo "note: no model.glb: the 3D view is not checked"; fi
node "$(dirname "$0")/check_report_page.js" "$T/out/report/index.html" "$SHOT" "${expect[@]}"

# The report's numbers against an independent reader of the file written from the same value.
python3 - "$T/out/report/data.js" "$T/out/counts.exr" "$T/out/density.exr" <<'PY'
import json, re, subprocess, sys
text = open(sys.argv[1]).read()
data = json.loads(text[text.index("=") + 1:text.rindex(";")])
hist = next(n for n in data["nodes"] if n["id"] == "hist")
im = next(o["image"] for o in hist["outputs"] if o["name"] == "image")
out = subprocess.run(["oiiotool", "--stats", sys.argv[2]], capture_output=True, text=True, check=True).stdout
def row(name):
    return [float(v) for v in re.search("Stats " + name + r":\s*(.*)", out).group(1).split() if not v.startswith("(")]
ref = {"min": row("Min"), "max": row("Max"), "mean": row("Avg")}
ok = im["width"] == 256 and im["height"] == 256 and im["channels"] == 1
for k in ("min", "max", "mean"):
    mine = im["channel_stats"][0][k]
    good = abs(mine - ref[k][0]) <= 1e-5 * max(1.0, abs(ref[k][0]))
    print(("ok" if good else "FAIL") + f": hist {k} {mine:g} (oiiotool on counts.exr: {ref[k][0]:g})")
    ok &= good
print(("ok" if ok else "FAIL") + f": hist is {im['width']}x{im['height']}x{im['channels']}")
# The legend's top value: the heat node's percentile of the positive texels of the filtered histogram,
# recomputed here (nearest rank) from density.exr as oiiotool dumps it.
legend = data["heat_legend"]
dump = subprocess.run(["oiiotool", "--dumpdata", sys.argv[3]], capture_output=True, text=True, check=True).stdout
vals = sorted(v for v in (float(l.split(":")[1].split()[0]) for l in dump.splitlines() if l.strip().startswith("Pixel")) if v > 0)
import math
want = vals[max(1, math.ceil(legend["percentile"] / 100 * len(vals))) - 1]
good = legend["normalize"] == "percentile" and abs(legend["norm"] - want) <= 1e-3 * want
print(("ok" if good else "FAIL") + f": legend top value {legend['norm']:g} ({legend['percentile']:g}th percentile of {len(vals)} texels of density.exr: {want:g})")
ok &= good
sys.exit(0 if ok else 1)
PY
echo "report page checks passed"
