"""The thesis' method on a scene Blender made stays exact: with sampling=vertices, min_speed=0,
side=both and hist.splat=nearest, the default graph's counts.exr on the glTF Blender exports equals a
histogram of the contacts Blender's own evaluation gives by brute force (fidelity_scene.py), texel for
texel. A contact within 1e-4 of the threshold or within 1e-3 texel of a texel edge could go either way in
float (the keyed box's corners at frame 1 sit on texel edges); such a contact may land in any texel
next to its own or be left out, and the test says how many there were. Exit 77 (ctest: skipped) without blender."""
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np
import OpenImageIO as oiio

blender = shutil.which("blender")
if not blender:
    print("SKIPPED: blender is not installed (tools/install-test-deps.sh installs Debian's blender)")
    sys.exit(77)
graphrun = os.environ["TEXGRAPH_GRAPHRUN"]
here = os.path.dirname(os.path.abspath(__file__))
work = tempfile.mkdtemp(prefix="texgraph-fidelity-")
RES = 97  # odd: no corner of the scene lands on a texel edge
failures = []


def check(ok, what):
    print(("ok: " if ok else "FAIL: ") + what)
    if not ok:
        failures.append(what)


subprocess.run([blender, "-b", "--factory-startup", "--python-exit-code", "1", "--python",
                os.path.join(here, "fidelity_scene.py"), "--", work], check=True, capture_output=True,
               timeout=300)
with open(os.path.join(work, "reference.json")) as f:
    ref = json.load(f)

# Texel (column, row from the top) of a Blender UV (V up): glTF's V runs down the image.
expected = np.zeros((RES, RES), np.int64)
doubtful = np.zeros((RES, RES), np.int64)  # contacts that may land here or stay out
sure = 0
for c in ref["contacts"]:
    x, y = c["u"] * RES, (1 - c["v"]) * RES
    col, row = min(int(math.floor(x)), RES - 1), min(int(math.floor(y)), RES - 1)
    near_edge = min(x - math.floor(x), math.ceil(x) - x, y - math.floor(y), math.ceil(y) - y) < 1e-3
    if near_edge or abs(c["distance"] - ref["threshold"]) < 1e-4:
        doubtful[max(row - 1, 0):row + 2, max(col - 1, 0):col + 2] += 1
        print(f"within the float margin: frame {c['frame']} {c['part']} texel coordinates ({x:.5f}, {y:.5f}), "
              f"distance {c['distance']:.6f}")
    else:
        expected[row, col] += 1
        sure += 1
parts = sorted({c["part"] for c in ref["contacts"]})
print(f"brute force: {len(ref['contacts'])} contacts ({sure} clear of texel edges and the threshold) from "
      f"{', '.join(parts)} over frames {ref['frames']}")
check(parts == ["arm", "follower", "swing"], "every box reaches the plate")

out = os.path.join(work, "out")
r = subprocess.run([graphrun, "scratch_default.json", "--no-cache", "--out", out, "--only", "write_counts",
                    "--set", "scene=" + os.path.join(work, "scene.glb"),
                    "--set", 'scratcher=["arm","swing","follower"]', "--set", "scratchee=plate",
                    "--set", f"threshold={ref['threshold']}", "--set", f"frames={json.dumps(ref['frames'])}",
                    "--set", f"resolution=[{RES},{RES}]", "--set", "sampling=vertices",
                    "--set", "contacts.min_speed=0", "--set", "contacts.side=both", "--set", "hist.splat=nearest"],
                   capture_output=True, text=True)
check(r.returncode == 0, "graphrun: " + r.stderr)
if r.returncode == 0:
    img = oiio.ImageBuf(os.path.join(out, "counts.exr"))
    check(not img.has_error, "counts.exr reads: " + img.geterror())
    ours = img.get_pixels(oiio.FLOAT)[..., 0]
    check(ours.shape == (RES, RES), f"counts.exr is {RES}x{RES}")
    check(bool((ours == np.round(ours)).all()), "every count is a whole number")
    diff = ours.astype(np.int64) - expected
    check(bool(((diff >= 0) & (diff <= doubtful)).all()),
          f"counts.exr equals the brute-force histogram texel for texel (texels differing: "
          f"{int((diff != 0).sum())}, of them outside the float margin: "
          f"{int(((diff < 0) | (diff > doubtful)).sum())})")
    check(int(ours.sum()) >= sure and int(ours.sum()) <= len(ref["contacts"]),
          f"total {int(ours.sum())} contacts, brute force {len(ref['contacts'])}")
if failures:
    print("work folder kept: " + work)
    sys.exit(1)
shutil.rmtree(work)
