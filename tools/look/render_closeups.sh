#!/bin/bash
# Cycles close-ups of the default graph's model.glb made by two graphrun builds (before | after) on the
# pendulum, the built-in robot and the Khronos BoxAnimated sample (a multi-part asset without UVs, so a
# generated layout of many small islands), composed as docs/images/look_closeups.png.
#
#   tools/look/render_closeups.sh GRAPHRUN_BEFORE GRAPHRUN_AFTER OUT.png
#
# Needs Blender (Cycles, headless), Debian's python3 with Pillow, and ../shared/data/gltf/BoxAnimated.
set -euo pipefail
before=$(realpath "$1")
after=$(realpath "$2")
out=$3
root=$(cd "$(dirname "$0")/../.." && pwd)
box=$(realpath "$root/../shared/data/gltf/BoxAnimated/BoxAnimated.gltf")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# name | frame | scratchee object (substring) | zoom, "alone" to hide the other parts | --set ...
scenes=(
  "pendulum|200|plate|2.5|"
  "robot|1|body|1.0|--set scene=builtin:robot --set scratchee=body --set threshold=0.4"
  "box|0|nodes[3]|0.8 alone|--set scene=$box --set scratcher=mesh:inner_box --set scratchee=mesh:outer_box --set threshold=0.05 --set scratch_length=0.12 --set scratch_width=0.0032 --set scratch_density=7500"
)
for s in "${scenes[@]}"; do
  IFS='|' read -r name frame part zoom sets <<<"$s"
  for side in before after; do
    g=$before
    [ "$side" = after ] && g=$after
    # shellcheck disable=SC2086  # sets is a list of flags
    "$g" "$root/graphs/scratch_default.json" --no-cache --quiet --out "$tmp/$name-$side" $sets 2>/dev/null
    # shellcheck disable=SC2086  # zoom may carry "alone"
    blender -b --factory-startup --python-exit-code 1 -P "$root/tools/look/render_closeup.py" -- \
      "$tmp/$name-$side/model.glb" "$tmp/$name-$side.png" "$frame" "$part" $zoom >/dev/null
  done
done
/usr/bin/python3 - "$tmp" "$out" <<'PY'
import sys
from PIL import Image, ImageDraw
tmp, out = sys.argv[1], sys.argv[2]
names = ["pendulum", "robot", "box"]
w, h = Image.open(f"{tmp}/pendulum-before.png").size
sheet = Image.new("RGB", (2 * w, len(names) * h), (60, 62, 66))
for row, name in enumerate(names):
    for col, side in enumerate(["before", "after"]):
        sheet.paste(Image.open(f"{tmp}/{name}-{side}.png").convert("RGB"), (col * w, row * h))
d = ImageDraw.Draw(sheet)
for row, name in enumerate(names):
    for col, side in enumerate(["before", "after"]):
        d.rectangle((col * w, row * h, col * w + 150, row * h + 20), fill=(60, 62, 66))
        d.text((col * w + 6, row * h + 5), f"{name}: {side}", fill=(255, 255, 255))
sheet.save(out)
PY
echo "wrote $out"
