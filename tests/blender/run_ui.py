"""Runs ui_test.py in Blender with a window on a virtual X server (xvfb-run). Exit 77 (ctest: skipped)
when blender or xvfb-run is not installed."""
import os
import shutil
import subprocess
import sys
import tempfile

blender, xvfb = shutil.which("blender"), shutil.which("xvfb-run")
if not blender or not xvfb:
    print("SKIPPED: needs blender and xvfb-run (tools/install-test-deps.sh installs both)")
    sys.exit(77)
here = os.path.dirname(os.path.abspath(__file__))
out = os.environ.get("TEXGRAPH_TEST_OUT") or tempfile.mkdtemp(prefix="texgraph-blender-ui-")
os.makedirs(out, exist_ok=True)
with tempfile.TemporaryDirectory(prefix="texgraph-blender-user-") as user:
    env = dict(os.environ, BLENDER_USER_CONFIG=os.path.join(user, "config"),
               BLENDER_USER_SCRIPTS=os.path.join(user, "scripts"), TEXGRAPH_TEST_OUT=out,
               TEXGRAPH_BLENDER_ZIP=os.path.abspath(os.environ["TEXGRAPH_BLENDER_ZIP"]))
    env.pop("PYTHONPATH", None)
    run = subprocess.run([xvfb, "-a", "-s", "-screen 0 1280x800x24", blender, "--factory-startup",
                          "--enable-event-simulate", "--python", os.path.join(here, "ui_test.py")],
                         env=env, capture_output=True, text=True, timeout=600)
print(run.stdout[-20000:])
print(run.stderr[-8000:], file=sys.stderr)
print("outputs in", out)
sys.exit(run.returncode)
