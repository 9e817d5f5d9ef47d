"""Runs addon_test.py in Debian's Blender, headless, with a throw-away user folder (so installing the
add-on touches nothing of the user's). Exit 77 (ctest: skipped) when blender is not installed."""
import os
import shutil
import subprocess
import sys
import tempfile

blender = shutil.which("blender")
if not blender:
    print("SKIPPED: blender is not installed (tools/install-test-deps.sh installs Debian's blender)")
    sys.exit(77)
here = os.path.dirname(os.path.abspath(__file__))
out = os.environ.get("TEXGRAPH_TEST_OUT") or tempfile.mkdtemp(prefix="texgraph-blender-")
with tempfile.TemporaryDirectory(prefix="texgraph-blender-user-") as user:
    env = dict(os.environ, BLENDER_USER_CONFIG=os.path.join(user, "config"),
               BLENDER_USER_SCRIPTS=os.path.join(user, "scripts"), TEXGRAPH_TEST_OUT=out,
               TEXGRAPH_BLENDER_ZIP=os.path.abspath(os.environ["TEXGRAPH_BLENDER_ZIP"]))
    env.pop("PYTHONPATH", None)  # the add-on must find the module by itself
    run = subprocess.run([blender, "-b", "--factory-startup", "--python-exit-code", "1", "--python",
                          os.path.join(here, sys.argv[1] if len(sys.argv) > 1 else "addon_test.py")],
                         env=env, capture_output=True, text=True, timeout=600)
print(run.stdout[-20000:])
print(run.stderr[-8000:], file=sys.stderr)
print("outputs in", out)
sys.exit(run.returncode)
