#!/usr/bin/env bash
# Regenerates the README's pictures from the project itself: the default graph's outputs, the thesis'
# threshold x frames contact sheet, and a drawing of the default graph (graphrun --dot, rendered by Graphviz).
# Usage: tools/make_readme_images.sh [path/to/graphrun]   (default build/release/bin/graphrun)
set -euo pipefail
cd "$(dirname "$0")/.."
G=${1:-build/release/bin/graphrun}
command -v dot >/dev/null || { echo "needs Graphviz: apt-get install graphviz" >&2; exit 1; }
D=docs/images
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
mkdir -p "$D"
"$G" scratch_default.json --out "$T/default" --cache "$T/cache" -q
for f in heatmap overlay albedo height normal; do
  oiiotool "$T/default/$f.png" --resize 256x256 -o "$D/$f.png"
done
# The raw and filtered histograms are float EXR: show them through the same log-free normalisation as
# the heat map would (divide by the maximum).
# The EXRs carry a reproducible DateTime (the epoch): erased, or it becomes a PNG tIME pngcheck rejects.
for f in counts density; do
  oiiotool "$T/default/$f.exr" --eraseattrib DateTime --ch 0,0,0 --rangecompress --resize 256x256 \
    --colorconvert linear sRGB -o "$D/$f.png" 2>/dev/null ||
    oiiotool "$T/default/$f.exr" --eraseattrib DateTime --ch 0,0,0 --resize 256x256 -o "$D/$f.png"
done
"$G" threshold_sweep.json --out "$T/sweep" --cache "$T/cache" -q
oiiotool "$T/sweep/contact_sheet.png" --resize 768x0 -o "$D/contact_sheet.png"
# The textured model.glb and the per-vertex wear_mesh.glb as Blender's importer and Cycles see them.
if command -v blender >/dev/null; then
  "$G" wear_mesh.json --out "$T/wear" --cache "$T/cache" -q
  render() { blender -b --factory-startup --python-exit-code 1 -P tests/export/blender_check_glb.py -- "$@" >/dev/null; }
  render "$T/default/model.glb" --render "$D/model_render.png" --frame 200
  render "$T/wear/wear_mesh.glb" --render "$D/wear_mesh_render.png"
else
  echo "Blender is absent: docs/images/model_render.png and wear_mesh_render.png kept as they are" >&2
fi
"$G" scratch_default.json --dot > "$T/default.dot"
dot -Tpng -Gdpi=72 "$T/default.dot" -o "$D/scratch_default_graph.png"
# The report page of the default graph, as headless Chromium shows it (needs tools/install-test-deps.sh).
export NODE_PATH=$PWD/build/npm/node_modules
if command -v chromium >/dev/null && node -e "require('playwright-core')" 2>/dev/null; then
  "$G" scratch_default.json --out "$T/default" --cache "$T/cache" -q --report
  expect=()
  [ -f "$T/default/model.glb" ] && expect=(--expect-model)
  node tests/report/check_report_page.js "$T/default/report/index.html" "$T/report.png" "${expect[@]}" >/dev/null
  oiiotool "$T/report.png" --resize 1024x0 -o "$D/report_page.png"
else
  echo "no Chromium or playwright-core (tools/install-test-deps.sh): $D/report_page.png left as it is" >&2
fi
# The README's node table, spliced between its markers.
"$G" --node-table > "$T/node_table.md"
python3 - "$T/node_table.md" <<'PY'
import re, sys
table = open(sys.argv[1]).read()
readme = open("README.md").read()
readme = re.sub(r"(<!-- node-table:begin -->\n).*?(<!-- node-table:end -->)", lambda m: m.group(1) + table + m.group(2),
                readme, flags=re.S)
open("README.md", "w").write(readme)
PY
echo "wrote $(ls "$D" | wc -l) files in $D"
