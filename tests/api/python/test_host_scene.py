"""texgraph.Scene: a scene built from arrays (what a host such as Blender supplies) read by graphs as
host:NAME. Run by ctest (api_python_host_scene) with /usr/bin/python3.

Expected coverage comes from a brute-force distance in numpy, and the same meshes written as an OBJ
sequence and run through graphrun (a different reader and process) must give the same counts.
"""
import json
import os
import pathlib
import subprocess
import tempfile
import unittest

import numpy as np

import texgraph

GRAPHRUN = os.environ.get("TEXGRAPH_GRAPHRUN", "")

PLATE = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], np.float32)
PLATE_TRIS = np.array([[0, 1, 2], [0, 2, 3]], np.uint32)
PLATE_UV = (PLATE[:, :2] + 1) / 2  # u = (x + 1) / 2, v = (y + 1) / 2, V up

BOX_LO, BOX_HI = np.array([-0.1, -0.15, 0.05]), np.array([0.1, 0.15, 0.3])
BOX = np.array([[x, y, z] for x in (BOX_LO[0], BOX_HI[0]) for y in (BOX_LO[1], BOX_HI[1])
                for z in (BOX_LO[2], BOX_HI[2])], np.float32)
BOX_TRIS = np.array([[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
                     [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]], np.uint32)
OFFSETS = [(-0.5, 0.2), (0.0, 0.0), (0.4, -0.3)]  # the box's (x, y) at frames 1, 2, 3
RES = 64
THRESHOLD = 0.1


def make_scene():
    s = texgraph.Scene(fps=24, frames=[1, 2, 3])
    s.add_object("plate", positions=PLATE, triangles=PLATE_TRIS, uvs={"UVMap": PLATE_UV})
    s.add_object("arm", positions=np.stack([BOX + [dx, dy, 0] for dx, dy in OFFSETS]), triangles=BOX_TRIS)
    return s


def texel_graph(frames=(1, 3)):
    g = texgraph.Graph.load_file(texgraph.find_graph_file("scratch_texels.json"))
    g.set("scene", "host:test")
    g.set("frames", list(frames))
    g.set("threshold", THRESHOLD)
    g.set("resolution", [RES, RES])
    return g


def brute_force_counts():
    """Frames in which each texel centre lies within THRESHOLD of the (solid) box; row 0 at the top."""
    u = (np.arange(RES) + 0.5) / RES
    v = 1 - (np.arange(RES) + 0.5) / RES
    x = 2 * u[None, :] - 1
    y = 2 * v[:, None] - 1
    counts = np.zeros((RES, RES))
    margin = np.zeros((RES, RES)) + np.inf  # distance of each texel's decision from the threshold
    for dx, dy in OFFSETS:
        ex = np.maximum(np.maximum(BOX_LO[0] + dx - x, x - BOX_HI[0] - dx), 0)
        ey = np.maximum(np.maximum(BOX_LO[1] + dy - y, y - BOX_HI[1] - dy), 0)
        d = np.sqrt(ex ** 2 + ey ** 2 + BOX_LO[2] ** 2)
        counts += d <= THRESHOLD
        margin = np.minimum(margin, np.abs(d - THRESHOLD))
    return counts, margin


class HostScene(unittest.TestCase):
    def setUp(self):
        texgraph.register_scene("test", make_scene())

    def tearDown(self):
        texgraph.unregister_scene("test")

    def test_texel_counts_match_brute_force(self):
        counts = texgraph.Evaluator(use_disk=False).evaluate(texel_graph(), outputs=["hist"])["hist"].pixels[..., 0]
        expected, margin = brute_force_counts()
        self.assertGreater(expected.sum(), 300)
        decided = margin > 1e-4
        np.testing.assert_array_equal(counts[decided], expected[decided])

    def test_same_counts_as_the_same_meshes_as_an_obj_sequence_through_graphrun(self):
        if not GRAPHRUN:
            self.skipTest("TEXGRAPH_GRAPHRUN is not set")
        ours = texgraph.Evaluator(use_disk=False).evaluate(texel_graph(), outputs=["hist"])["hist"].pixels[..., 0]
        with tempfile.TemporaryDirectory() as tmp:
            tmp = pathlib.Path(tmp)
            for f, (dx, dy) in enumerate(OFFSETS, start=1):
                lines = ["o plate"] + [f"v {p[0]} {p[1]} {p[2]}" for p in PLATE]
                lines += [f"vt {t[0]} {t[1]}" for t in PLATE_UV]
                lines += [f"f {a+1}/{a+1} {b+1}/{b+1} {c+1}/{c+1}" for a, b, c in PLATE_TRIS]
                lines += ["o arm"] + [f"v {p[0] + dx} {p[1] + dy} {p[2]}" for p in BOX.astype(np.float64)]
                lines += [f"f {a+5} {b+5} {c+5}" for a, b, c in BOX_TRIS]
                (tmp / f"scene.{f:04d}.obj").write_text("\n".join(lines) + "\n")
            graph = texgraph.find_graph_file("scratch_texels.json")
            run = subprocess.run([GRAPHRUN, graph, "--no-cache", "--out", str(tmp / "out"),
                                  "--set", f"scene={tmp / 'scene.####.obj'}", "--set", "frames=[1,3]",
                                  "--set", f"threshold={THRESHOLD}", "--set", f"resolution=[{RES},{RES}]"],
                                 capture_output=True, text=True)
            self.assertEqual(run.returncode, 0, run.stderr)
            import OpenImageIO as oiio  # Debian's python3-openimageio, an independent EXR reader
            theirs = oiio.ImageBuf(str(tmp / "out" / "counts.exr")).get_pixels(oiio.FLOAT)[..., 0]
        np.testing.assert_array_equal(ours, theirs)

    def test_same_content_again_is_a_cache_hit_and_a_change_is_not(self):
        ev = texgraph.Evaluator(use_disk=False)
        g = texel_graph()
        first = ev.evaluate(g, outputs=["hist"])
        self.assertIn("scene", first.computed)
        texgraph.register_scene("test", make_scene())  # rebuilt from the same arrays
        self.assertEqual(ev.evaluate(g, outputs=["hist"]).computed, [])
        moved = texgraph.Scene(fps=24, frames=[1, 2, 3])
        moved.add_object("plate", positions=PLATE, triangles=PLATE_TRIS, uvs={"UVMap": PLATE_UV})
        moved.add_object("arm", positions=np.stack([BOX + [dx, dy, 0.5] for dx, dy in OFFSETS]),
                         triangles=BOX_TRIS)
        texgraph.register_scene("test", moved)
        r = ev.evaluate(g, outputs=["hist"])
        self.assertIn("scene", r.computed)
        self.assertEqual(float(r["hist"].pixels.sum()), 0.0, "lifted 0.5 above the plate: nothing within 0.1")

    def test_corners_split_at_seams_share_points(self):
        # The box with every face its own corners (24, as a UV-mapped box arrives): vertex sampling
        # still takes its 8 points, as in the OBJ test above where corners are welded by 'v' index.
        s = texgraph.Scene(fps=24, frames=[1, 2, 3])
        s.add_object("plate", positions=PLATE, triangles=PLATE_TRIS, uvs={"UVMap": PLATE_UV})
        corners = BOX_TRIS.reshape(-1)
        s.add_object("arm", positions=np.stack([BOX + [dx, dy, 0] for dx, dy in OFFSETS]), corners=corners,
                     triangles=np.arange(len(corners), dtype=np.uint32).reshape(-1, 3))
        texgraph.register_scene("test", s)
        g = texel_graph()
        g.set("sample.sampling", "vertices")
        r = texgraph.Evaluator(use_disk=False).evaluate(g, outputs=["sample"])
        summary = next(n["summary"] for n in r.nodes if n["id"] == "sample")
        self.assertRegex(summary, r"\b8 points\b")

    def test_inconsistent_arrays_are_value_errors_naming_the_object(self):
        bad = texgraph.Scene(fps=24, frames=[1, 2])
        bad.add_object("arm", positions=np.zeros((3, 8, 3)), triangles=BOX_TRIS)
        with self.assertRaisesRegex(ValueError, "object 'arm' has positions for 3 frames; the scene has 2"):
            texgraph.register_scene("bad", bad)
        bad = texgraph.Scene(fps=24, frames=[1])
        bad.add_object("arm", positions=BOX, triangles=[[0, 1, 9]])
        with self.assertRaisesRegex(ValueError, "object 'arm': a triangle refers to a corner past 8"):
            texgraph.register_scene("bad", bad)
        with self.assertRaisesRegex(ValueError, "positions must have shape"):
            texgraph.Scene(fps=24, frames=[1]).add_object("arm", positions=np.zeros((8, 2)), triangles=BOX_TRIS)
        with self.assertRaisesRegex(ValueError, "ascending"):
            s = texgraph.Scene(fps=24, frames=[2, 1])
            texgraph.register_scene("bad", s)
        self.assertNotIn("bad", texgraph.registered_scenes())

    def test_an_unregistered_name_is_a_compute_error_on_the_source(self):
        g = texel_graph()
        g.set("scene", "host:nobody")
        with self.assertRaises(texgraph.ComputeError) as e:
            texgraph.Evaluator(use_disk=False).evaluate(g, outputs=["hist"])
        self.assertEqual((e.exception.node, e.exception.param), ("scene", "source"))
        self.assertIn("no host scene 'host:nobody' is registered (registered: host:test)", str(e.exception))


if __name__ == "__main__":
    unittest.main()
