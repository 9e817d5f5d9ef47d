"""A cm FBX and an m glTF of the same motion, both written by Blender, give the same counts and density
maps with threshold "2cm" on the FBX and 0.02 on the glTF ("2cm" read as metres would be 0.02 cm there and
find nothing); "0.5cm", less than the 0.73 cm gap, finds nothing and says so.

Not byte-identical: the FBX's coordinates are the glTF's times 100 in float, so the segment splat's split
of a stroke between texels differs in the last bits (about 1e-4 of a count of 3). The texels with contacts
are the same, the totals agree to 1e-5 and each texel to 1e-3. Exit 77 (ctest: skipped) without blender."""
import os
import shutil
import subprocess
import sys
import tempfile

import OpenImageIO as oiio

blender = shutil.which("blender")
if not blender:
    print("SKIPPED: blender is not installed (tools/install-test-deps.sh installs Debian's blender)")
    sys.exit(77)
graphrun = os.environ["TEXGRAPH_GRAPHRUN"]
here = os.path.dirname(os.path.abspath(__file__))
work = tempfile.mkdtemp(prefix="texgraph-units-")
failures = []


def check(ok, what):
    print(("ok: " if ok else "FAIL: ") + what)
    if not ok:
        failures.append(what)


subprocess.run([blender, "-b", "--factory-startup", "--python-exit-code", "1", "--python",
                os.path.join(here, "units_scene.py"), "--", work], check=True, capture_output=True,
               timeout=120)

info = subprocess.run([graphrun, "--info", os.path.join(work, "scene_cm.fbx")], capture_output=True,
                      text=True, check=True).stdout
check("0.01 m per unit" in info, "the FBX is read as 1 cm per unit:\n" + info)
check("= 1 x 0.1073 x 1 m" in info, "the FBX's 1 m plate is 1 m wide:\n" + info)


def run(scene, threshold):
    out = os.path.join(work, scene + "-" + threshold)
    r = subprocess.run([graphrun, "scratch_default.json", "--no-cache", "--out", out, "--only", "write_counts",
                        "--only", "write_density", "--set", "scene=" + os.path.join(work, scene),
                        "--set", "scratcher=pin", "--set", "scratchee=plate", "--set",
                        "threshold=" + threshold], capture_output=True, text=True,
                       env=dict(os.environ, XDG_CACHE_HOME=os.path.join(work, "cache")))
    check(r.returncode == 0, f"graphrun on {scene} with threshold {threshold}: {r.stderr}")
    return out, r.stderr


def pixels(path):
    img = oiio.ImageBuf(path)
    check(not img.has_error, path + " reads: " + img.geterror())
    return img.get_pixels(oiio.FLOAT).reshape(-1)


m, _ = run("scene_m.glb", "0.02")
cm, _ = run("scene_cm.fbx", "2cm")
for name in ("counts.exr", "density.exr"):
    a, b = pixels(os.path.join(m, name)), pixels(os.path.join(cm, name))
    check(a.shape == b.shape, f"{name}: same size")
    if a.shape != b.shape:
        continue
    check(float(a.sum()) > 100, f"{name}: the box leaves a track (total {float(a.sum()):.1f})")
    check(bool(((a > 0) == (b > 0)).all()), f"{name}: the same texels have contacts")
    total = abs(float(a.sum()) - float(b.sum())) / float(a.sum())
    check(total < 1e-5, f"{name}: totals agree ({total:.2e} relative)")
    worst = float(abs(a - b).max())
    check(worst < 1e-3, f"{name}: every texel agrees within 1e-3 (worst {worst:.2e})")

short, said = run("scene_cm.fbx", "0.5cm")  # the box's bottom is 0.73 cm above the plate
check(float(pixels(os.path.join(short, "counts.exr")).sum()) == 0, "threshold 0.5cm on the cm FBX: no contacts")
check("no contacts" in said, "and a warning says so: " + said)
if failures:
    sys.exit(1)
shutil.rmtree(work)
