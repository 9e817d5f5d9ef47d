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
"$G" scratch_default.json --dot > "$T/default.dot"
dot -Tpng -Gdpi=72 "$T/default.dot" -o "$D/scratch_default_graph.png"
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
