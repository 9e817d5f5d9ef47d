#!/bin/bash
# Cycles renders of the default graph's model.glb on the pendulum (frame 200) and the built-in robot,
# composed next to an earlier composite's "after" column as before | after (docs/images/look_renders.png).
#
#   tools/look/render_looks.sh GRAPHRUN OUT.png [BEFORE.png]
#
# BEFORE.png: a composite of this layout whose right column is the look before (default: OUT.png as it is).
# Needs Blender (Cycles, headless) and Debian's python3 with Pillow.
set -euo pipefail
graphrun=$(realpath "$1")
out=$2
before=${3:-$2}
root=$(cd "$(dirname "$0")/../.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$graphrun" "$root/graphs/scratch_default.json" --no-cache --quiet --out "$tmp/pendulum"
"$graphrun" "$root/graphs/scratch_default.json" --no-cache --quiet --out "$tmp/robot" \
  --set scene=builtin:robot --set scratchee=body --set threshold=0.4
render() { blender -b --factory-startup --python-exit-code 1 -P "$root/tests/export/blender_check_glb.py" -- "$@" >/dev/null; }
render "$tmp/pendulum/model.glb" --render "$tmp/pendulum.png" --frame 200
render "$tmp/robot/model.glb" --render "$tmp/robot.png" --frame 1
cp "$before" "$tmp/before.png"
/usr/bin/python3 - "$tmp" "$out" <<'PY'
import sys
from PIL import Image, ImageDraw
tmp, out = sys.argv[1], sys.argv[2]
old = Image.open(f"{tmp}/before.png").convert("RGB")
w, h = old.size[0] // 2, old.size[1] // 2
sheet = Image.new("RGB", (2 * w, 2 * h), (60, 62, 66))
sheet.paste(old.crop((w, 0, 2 * w, 2 * h)), (0, 0))
for row, name in enumerate(["pendulum", "robot"]):
    sheet.paste(Image.open(f"{tmp}/{name}.png").convert("RGB").resize((w, h), Image.LANCZOS), (w, row * h))
d = ImageDraw.Draw(sheet)
d.rectangle((0, 0, 2 * w, 22), fill=(60, 62, 66))
d.text((8, 6), "before", fill=(255, 255, 255))
d.text((w + 8, 6), "after", fill=(255, 255, 255))
sheet.save(out)
PY
echo "wrote $out"
