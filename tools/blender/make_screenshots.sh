#!/usr/bin/env bash
# Regenerates the README's Blender pictures: the add-on's panel in the 3D View sidebar after a bake
# (Material Preview) and a Cycles render of the test scene, from Blender under Xvfb
# (tests/blender/ui_test.py; needs tools/install-test-deps.sh). Usage: tools/blender/make_screenshots.sh
# [build dir, default build/release].
set -euo pipefail
cd "$(dirname "$0")/../.."
B=${1:-build/release}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
cmake --build "$B" --target texgraph_blender_zip >/dev/null
TEXGRAPH_BLENDER_ZIP="$B/blender/texgraph_blender.zip" TEXGRAPH_TEST_OUT="$T" /usr/bin/python3 tests/blender/run_ui.py >"$T/log" || { tail -30 "$T/log"; exit 1; }
mkdir -p docs/images
oiiotool "$T/blender_view.png" --ch R,G,B -o docs/images/blender_panel.png
oiiotool "$T/blender_render.png" --ch R,G,B -o docs/images/blender_render.png
echo "docs/images/blender_panel.png docs/images/blender_render.png"
