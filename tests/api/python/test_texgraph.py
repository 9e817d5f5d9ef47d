"""The Python module's behaviour, run by ctest (api_python) with /usr/bin/python3.

PYTHONPATH holds the built module; TEXGRAPH_GRAPHRUN and TEXGRAPH_DUMP_IMAGE name graphrun and the
C++ tool that prints an evaluated image, so pixels and messages are compared with the C++ side.
"""
import gc
import json
import os
import pathlib
import signal
import subprocess
import sys
import tempfile
import threading
import time
import unittest

import numpy as np

import texgraph

HERE = pathlib.Path(__file__).resolve().parent
GRADIENT = HERE / "gradient.json"
GRAPHRUN = os.environ.get("TEXGRAPH_GRAPHRUN", "")
DUMP_IMAGE = os.environ.get("TEXGRAPH_DUMP_IMAGE", "")


def expected_gradient(width, height, channels):
    """util.gradient's documented content, computed independently in float64 then rounded to float32."""
    x = np.arange(width, dtype=np.float64)[None, :]
    y = np.arange(height, dtype=np.float64)[:, None]
    planes = [
        np.broadcast_to((x + 0.5) / width, (height, width)),
        np.broadcast_to(1.0 - (y + 0.5) / height, (height, width)),
        (y * width + x) / (width * height),
        np.ones((height, width)),
    ]
    return np.stack(planes[:channels], axis=-1).astype(np.float32)


def memory_evaluator():
    return texgraph.Evaluator(use_disk=False)


def graph(nodes, **extra):
    return texgraph.Graph.load_string(json.dumps({"texgraph": 1, "nodes": nodes, **extra}))


class Images(unittest.TestCase):
    def test_pixels_match_the_formula_and_the_cpp_api(self):
        result = memory_evaluator().evaluate(texgraph.Graph.load_file(GRADIENT))
        image = result["grad"]
        self.assertIsInstance(image, texgraph.Image)
        self.assertEqual((image.width, image.height, image.channels, image.role), (7, 5, 4, "data"))
        self.assertEqual(image.udims, [1001])
        pixels = image.pixels
        self.assertEqual(pixels.dtype, np.float32)
        self.assertEqual(pixels.shape, (5, 7, 4))
        np.testing.assert_array_equal(pixels, expected_gradient(7, 5, 4))

        dump = json.loads(subprocess.run([DUMP_IMAGE, str(GRADIENT), "grad"], check=True, capture_output=True,
                                         text=True).stdout)
        from_cpp = np.array(dump["pixels"], dtype=np.float32).reshape(dump["height"], dump["width"],
                                                                         dump["channels"])
        np.testing.assert_array_equal(pixels, from_cpp)

    def test_arrays_are_read_only_views_that_outlive_the_result(self):
        evaluator = memory_evaluator()
        pixels = evaluator.evaluate(texgraph.Graph.load_file(GRADIENT))["grad"].pixels
        with self.assertRaises(ValueError):
            pixels[0, 0, 0] = 5.0  # the cache shares these pixels
        del evaluator
        gc.collect()
        np.testing.assert_array_equal(pixels, expected_gradient(7, 5, 4))
        image = memory_evaluator().evaluate(texgraph.Graph.load_file(GRADIENT))["grad"]
        np.testing.assert_array_equal(np.asarray(image), image.tile(1001))

    def test_numbers_are_floats(self):
        r = memory_evaluator().evaluate(graph({"n": {"type": "const.number", "params": {"value": 2.5}}}))
        self.assertEqual(r["n"], 2.5)
        self.assertEqual(r.value("n", "value"), 2.5)
        with self.assertRaises(KeyError):
            r["missing"]


class ScenePipeline(unittest.TestCase):
    """Contacts come out as numpy arrays and JSON reports as dicts; checked against each other."""

    def test_contacts_arrays_agree_with_the_histogram(self):
        threshold = 1.5
        g = graph({
            "scene": {"type": "scene.load", "params": {"source": "builtin:pendulum"}},
            "sample": {"type": "animation.sample", "inputs": {"scene": "scene"}, "params": {"frames": [1, 48]}},
            "contacts": {"type": "proximity.filter", "inputs": {"samples": "sample"},
                         "params": {"threshold": threshold}},
            "hist": {"type": "histogram", "inputs": {"contacts": "contacts.contacts"},
                     "params": {"resolution": [32, 32]}},
            "report": {"type": "report.hotspots", "inputs": {"image": "hist.image", "contacts": "contacts.contacts"},
                       "params": {"count": 3}},
        }, outputs=["contacts", "hist", "report"])
        r = memory_evaluator().evaluate(g)
        c = r.value("contacts", "contacts")
        n = len(c["distance"])
        self.assertGreater(n, 0, "the pendulum made no contacts")
        self.assertEqual(c["uv"].shape, (n, 2))
        self.assertEqual(c["position"].shape, (n, 3))
        for key in ("triangle", "time", "point_id", "pair", "depth", "wear", "previous"):
            self.assertEqual(c[key].shape, (n,), key)
        self.assertEqual(c["threshold"], threshold)
        self.assertTrue(np.all(c["distance"] <= threshold))
        np.testing.assert_allclose(c["depth"], threshold - c["distance"], atol=1e-5)
        # Every contact in UDIM 1001 adds 1 to one texel (count weight, nearest splat).
        uv = c["uv"]
        in_tile = np.sum((uv[:, 0] >= 0) & (uv[:, 0] < 1) & (uv[:, 1] >= 0) & (uv[:, 1] < 1))
        self.assertEqual(float(np.sum(r["hist"].tile(1001), dtype=np.float64)), float(in_tile))
        layout = r.value("contacts", "layout")
        self.assertEqual(layout["triangles"].shape[1], 3)
        report = r["report"]
        self.assertIsInstance(report, dict)
        self.assertLessEqual(len(report["hotspots"]), 3)


class Parameters(unittest.TestCase):
    def test_listed_and_set(self):
        g = texgraph.Graph.load_file(GRADIENT)
        self.assertEqual(list(g.parameters), ["size"])
        size = g.parameters["size"]
        self.assertEqual((size["default"], size["bind"], size["doc"]), ([7, 5], ["grad.resolution"], "[width, height]"))
        self.assertEqual(g.nodes["grad"]["type"], "util.gradient")
        g.set("size", (3, 2))
        g.set("grad.channels", 2)  # any node param
        pixels = memory_evaluator().evaluate(g)["grad"].pixels
        np.testing.assert_array_equal(pixels, expected_gradient(3, 2, 2))

    def test_unknown_name_is_a_graph_error_with_a_suggestion(self):
        g = texgraph.Graph.load_file(GRADIENT)
        with self.assertRaises(texgraph.GraphError) as cm:
            g.set("sise", [2, 2])
        self.assertIn("size", str(cm.exception))
        self.assertTrue(cm.exception.diagnostics)

    def test_validate_computes_nothing(self):
        g = texgraph.Graph.load_file(GRADIENT)
        g.validate()
        g.set("grad.role", "colour")
        with self.assertRaises(texgraph.GraphError) as cm:
            g.validate()
        self.assertIn("param 'role'", str(cm.exception))

    def test_out_of_range_value_names_node_and_param(self):
        g = texgraph.Graph.load_file(GRADIENT)
        g.set("grad.channels", 9)
        with self.assertRaises(texgraph.GraphError) as cm:
            memory_evaluator().evaluate(g)
        (d,) = cm.exception.diagnostics
        self.assertEqual((d["node"], d["param"]), ("grad", "channels"))
        self.assertIn("node 'grad'", str(cm.exception))


CHAIN = {
    "a": {"type": "const.number", "params": {"value": 1}},
    "b": {"type": "const.number"},
    "sum": {"type": "math.add", "inputs": {"values": ["a", "b"]}},
    "total": {"type": "math.add", "inputs": {"values": ["sum"]}, "params": {"offset": 10}},
    "other": {"type": "const.number", "params": {"value": 7}},
}


class Incremental(unittest.TestCase):
    def test_only_what_a_change_reaches_is_recomputed(self):
        g = graph(CHAIN, parameters={"gain": {"default": 2, "bind": ["b.value"]}}, outputs=["total", "other"])
        ev = memory_evaluator()
        first = ev.evaluate(g)
        self.assertEqual(sorted(first.computed), ["a", "b", "other", "sum", "total"])
        self.assertEqual(first["total"], 13)
        self.assertEqual(ev.evaluate(g).computed_count, 0)
        g.set("gain", 5)
        changed = ev.evaluate(g)
        self.assertEqual(sorted(changed.computed), ["b", "sum", "total"])
        self.assertEqual((changed["total"], changed["other"]), (16, 7))
        stats = {n["id"]: n for n in changed.nodes}
        self.assertEqual(stats["a"]["computed"], False)
        self.assertEqual(stats["total"]["type"], "math.add")

    def test_outputs_argument_leaves_the_graph_unchanged(self):
        g = graph(CHAIN, outputs=["total", "other"])
        r = memory_evaluator().evaluate(g, outputs=["sum"])
        self.assertEqual(list(r.values), ["sum"])
        self.assertEqual(g.outputs, ["total", "other"])


class InMemory(unittest.TestCase):
    def test_non_writing_outputs_write_nothing(self):
        if "util.write_number" not in texgraph.node_types():
            self.skipTest("util.write_number is not built")
        nodes = {"n": {"type": "const.number", "params": {"value": 4}},
                 "write": {"type": "util.write_number", "inputs": {"in": "n"}, "params": {"path": "n.txt"}}}
        with tempfile.TemporaryDirectory() as tmp:
            out = pathlib.Path(tmp) / "out"
            r = memory_evaluator().evaluate(graph(nodes), outputs=["n"], out_dir=out)
            self.assertEqual(r["n"], 4)
            self.assertFalse(out.exists())
            r = memory_evaluator().evaluate(graph(nodes), out_dir=out)  # the control: it does write
            self.assertEqual((out / "n.txt").read_text(), "4\n")
            self.assertEqual(r["write"], [str(out / "n.txt")])


class PythonNodes(unittest.TestCase):
    calls = 0

    @classmethod
    def setUpClass(cls):
        def invert(ctx):
            PythonNodes.calls += 1
            if ctx.param("gain") > 100:
                raise texgraph.NodeError("too bright", param="gain")
            if ctx.param("gain") < 0:
                raise ValueError("negative gain")
            ctx.set_output("image", ctx.param("gain") * (1.0 - ctx.input("image").pixels))

        texgraph.register_node_type(
            "pytest.invert", invert, inputs=[("image", "image")], outputs=[("image", "image", "1 - image, scaled")],
            params=[{"name": "gain", "type": "float", "default": 1.0, "doc": "multiplier"}], doc="1 - x, times gain")

        def mean(ctx):
            ctx.set_output("mean", float(np.mean(ctx.input("image").pixels)))

        texgraph.register_node_type("pytest.mean", mean, inputs=[("image", "image")], outputs=[("mean", "number")])

        def spin(ctx):
            while True:
                ctx.check_cancelled()
                time.sleep(0.001)

        texgraph.register_node_type("pytest.spin", spin, outputs=[("out", "number")], cache="none")

    NODES = {
        "grad": {"type": "util.gradient", "params": {"resolution": [6, 4], "channels": 3}},
        "inv": {"type": "pytest.invert", "inputs": {"image": "grad"}},
        "avg": {"type": "pytest.mean", "inputs": {"image": "inv"}},
        "plus": {"type": "math.add", "inputs": {"values": ["avg"]}, "params": {"offset": 1}},
    }

    def test_used_from_json_with_cpp_nodes_on_both_sides(self):
        self.assertIn("pytest.invert", texgraph.node_types())
        self.assertIn("gain", texgraph.describe_node_type("pytest.invert"))
        ev = memory_evaluator()
        g = graph(self.NODES, outputs=["inv", "plus"])
        r = ev.evaluate(g)
        expected = 1.0 - expected_gradient(6, 4, 3)
        np.testing.assert_allclose(r["inv"].pixels, expected, rtol=0, atol=1e-7)
        self.assertAlmostEqual(r["plus"], 1.0 + float(np.mean(expected)), places=6)

        before = PythonNodes.calls
        g.set("inv.gain", 2.0)
        again = ev.evaluate(g)
        self.assertEqual(sorted(again.computed), ["avg", "inv", "plus"])  # grad is a cache hit
        self.assertEqual(PythonNodes.calls - before, 1)
        np.testing.assert_allclose(again["inv"].pixels, 2.0 * expected, rtol=0, atol=1e-6)

    def test_node_error_names_node_and_param(self):
        g = graph(self.NODES, outputs=["inv"])
        g.set("inv.gain", 500)
        with self.assertRaises(texgraph.ComputeError) as cm:
            memory_evaluator().evaluate(g)
        self.assertEqual((cm.exception.node, cm.exception.param), ("inv", "gain"))
        self.assertEqual(str(cm.exception), "<string>: node 'inv' param 'gain': too bright")

    def test_other_exceptions_become_compute_errors(self):
        g = graph(self.NODES, outputs=["inv"])
        g.set("inv.gain", -1)
        with self.assertRaises(texgraph.ComputeError) as cm:
            memory_evaluator().evaluate(g)
        self.assertEqual(cm.exception.node, "inv")
        self.assertIn("ValueError: negative gain", str(cm.exception))

    def test_python_node_is_cancelled(self):
        token = texgraph.CancelToken()
        threading.Timer(0.2, token.cancel).start()
        t = time.monotonic()
        with self.assertRaises(texgraph.Cancelled):
            memory_evaluator().evaluate(graph({"s": {"type": "pytest.spin"}}), cancel=token)
        self.assertLess(time.monotonic() - t, 1.2)


class Cancellation(unittest.TestCase):
    def test_cancel_from_another_thread_stops_within_a_second(self):
        token = texgraph.CancelToken()
        cancelled_at = []

        def cancel():
            cancelled_at.append(time.monotonic())
            token.cancel()

        threading.Timer(0.2, cancel).start()
        g = graph({"wait": {"type": "util.sleep", "params": {"ms": 60000}}})
        with self.assertRaises(texgraph.Cancelled):
            memory_evaluator().evaluate(g, cancel=token)
        self.assertLess(time.monotonic() - cancelled_at[0], 1.0)
        self.assertTrue(token.cancelled)

    def test_the_gil_is_released_while_evaluating(self):
        ticks = [0]
        done = threading.Event()

        def count():
            while not done.is_set():
                ticks[0] += 1

        counter = threading.Thread(target=count)
        counter.start()
        try:
            before = ticks[0]
            memory_evaluator().evaluate(graph({"wait": {"type": "util.sleep", "params": {"ms": 300}}}))
            during = ticks[0] - before
        finally:
            done.set()
            counter.join()
        self.assertGreater(during, 1000, "another Python thread could not run while evaluating")

    def test_ctrl_c_cancels_and_raises_keyboard_interrupt(self):
        script = ("import json, sys, texgraph\n"
                  "g = texgraph.Graph.load_string(json.dumps({'texgraph': 1, 'nodes': {'wait': "
                  "{'type': 'util.sleep', 'params': {'ms': 60000}}}}))\n"
                  "print('evaluating', flush=True)\n"
                  "try:\n"
                  "    texgraph.Evaluator(use_disk=False).evaluate(g)\n"
                  "except KeyboardInterrupt:\n"
                  "    print('interrupted', flush=True)\n")
        proc = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True)
        self.assertEqual(proc.stdout.readline().strip(), "evaluating")
        time.sleep(0.3)
        t = time.monotonic()
        proc.send_signal(signal.SIGINT)
        out, _ = proc.communicate(timeout=10)
        self.assertLess(time.monotonic() - t, 1.0)
        self.assertEqual(out.strip(), "interrupted")
        self.assertEqual(proc.returncode, 0)


class Progress(unittest.TestCase):
    def test_reported_on_the_calling_thread(self):
        calls = []
        g = graph({"wait": {"type": "util.sleep", "params": {"ms": 150}}})
        memory_evaluator().evaluate(g, progress=lambda node, f: calls.append((node, f, threading.get_ident())))
        self.assertGreaterEqual(len(calls), 2)
        self.assertEqual({c[0] for c in calls}, {"wait"})
        self.assertEqual({c[2] for c in calls}, {threading.get_ident()})
        fractions = [c[1] for c in calls]
        self.assertEqual(fractions, sorted(fractions))
        self.assertGreater(fractions[-1], 0.5)

    def test_an_exception_in_the_callback_stops_the_evaluation(self):
        def fail(node, f):
            raise RuntimeError("stop here")

        t = time.monotonic()
        with self.assertRaisesRegex(RuntimeError, "stop here"):
            memory_evaluator().evaluate(graph({"wait": {"type": "util.sleep", "params": {"ms": 60000}}}),
                                        progress=fail)
        self.assertLess(time.monotonic() - t, 1.5)


class NodeEvents(unittest.TestCase):
    def test_started_and_finished_on_the_calling_thread_in_order(self):
        events = []
        g = graph({"first": {"type": "util.sleep", "params": {"ms": 20}},
                   "second": {"type": "util.sleep", "inputs": {"in": "first"}, "params": {"ms": 20}}})
        ev = memory_evaluator()
        ev.evaluate(g, on_node=lambda e: events.append((e, threading.get_ident())))
        self.assertEqual({t for _, t in events}, {threading.get_ident()})
        self.assertEqual([(e["kind"], e["node"]) for e, _ in events],
                         [("started", "first"), ("finished", "first"), ("started", "second"),
                          ("finished", "second")])
        finished = [e for e, _ in events if e["kind"] == "finished"]
        self.assertEqual([(e["type"], e["computed"], e["source"]) for e in finished],
                         [("util.sleep", True, "computed")] * 2)
        self.assertGreater(finished[0]["seconds"], 0)

        # The same graph again: the output is a cache hit (one Finished event, no Started), and "first" is
        # not needed at all.
        events.clear()
        ev.evaluate(g, on_node=lambda e: events.append((e, threading.get_ident())))
        self.assertEqual([(e["kind"], e["node"], e["computed"], e["source"]) for e, _ in events],
                         [("finished", "second", False, "memory")])

    def test_progress_and_events_together_and_a_failing_callback(self):
        seen = []
        g = graph({"wait": {"type": "util.sleep", "params": {"ms": 150}}})
        memory_evaluator().evaluate(g, progress=lambda node, f: seen.append("progress"),
                                    on_node=lambda e: seen.append(e["kind"]))
        self.assertEqual(seen[0], "started")
        self.assertEqual(seen[-1], "finished")
        self.assertIn("progress", seen[1:-1])

        def fail(e):
            raise RuntimeError("stop at " + e["node"])

        t = time.monotonic()
        with self.assertRaisesRegex(RuntimeError, "stop at wait"):
            memory_evaluator().evaluate(graph({"wait": {"type": "util.sleep", "params": {"ms": 60000}}}),
                                        on_node=fail)
        self.assertLess(time.monotonic() - t, 1.5)
        with self.assertRaises(TypeError):
            memory_evaluator().evaluate(g, on_node=42)


class Logging(unittest.TestCase):
    def test_framework_warnings_reach_the_callback(self):
        with tempfile.TemporaryDirectory() as tmp:
            g = graph({"wait": {"type": "util.sleep", "params": {"ms": 0}}})
            texgraph.Evaluator(cache_dir=tmp).evaluate(g)
            entries = [p for p in pathlib.Path(tmp).rglob("*") if p.is_file()]
            self.assertTrue(entries, "nothing was cached on disk")
            for p in entries:
                p.write_bytes(b"not a cache entry at all")
            messages = []
            texgraph.set_log_callback(lambda level, message: messages.append((level, message)))
            try:
                r = texgraph.Evaluator(cache_dir=tmp).evaluate(g)
            finally:
                texgraph.set_log_callback(None)
        self.assertEqual(r.computed, ["wait"])
        self.assertEqual(len(messages), 1, messages)
        self.assertEqual(messages[0][0], "warning")
        self.assertIn("node 'wait'", messages[0][1])


class Errors(unittest.TestCase):
    def graphrun(self, path, tmp):
        return subprocess.run([GRAPHRUN, "-q", "--no-cache", "--out", str(pathlib.Path(tmp) / "out"), str(path)],
                              capture_output=True, text=True)

    def test_graph_error_has_graphruns_messages(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = pathlib.Path(tmp) / "bad.json"
            path.write_text(json.dumps({"texgraph": 1, "nodes": {
                "nap": {"type": "util.sleep", "params": {"ms": -5}}, "blur": {"type": "filter.bxo"}}}))
            with self.assertRaises(texgraph.GraphError) as cm:
                memory_evaluator().evaluate(texgraph.Graph.load_file(path))
            self.assertIn("node 'blur'", str(cm.exception))
            run = self.graphrun(path, tmp)
        self.assertEqual(run.returncode, 2)
        self.assertEqual(run.stderr.splitlines(), ["graphrun: error: " + l for l in str(cm.exception).splitlines()])
        self.assertEqual(len(cm.exception.diagnostics), 2)

    def test_compute_error_has_graphruns_message(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = pathlib.Path(tmp) / "fails.json"
            path.write_text(json.dumps({"texgraph": 1, "nodes": {
                "oops": {"type": "util.fail", "params": {"message": "no luck today"}}}}))
            with self.assertRaises(texgraph.ComputeError) as cm:
                memory_evaluator().evaluate(texgraph.Graph.load_file(path))
            run = self.graphrun(path, tmp)
        self.assertEqual(cm.exception.node, "oops")
        self.assertEqual(run.returncode, 3)
        self.assertEqual(run.stderr.splitlines(), ["graphrun: error: " + str(cm.exception)])

    def test_interpreter_exits_cleanly_with_python_objects_held_by_texgraph(self):
        # The registry and the logger outlive the interpreter; they must not touch Python objects then.
        script = ("import json, texgraph\n"
                  "texgraph.set_log_callback(lambda level, message: None)\n"
                  "texgraph.register_node_type('py.three', lambda ctx: ctx.set_output('out', 3.0), "
                  "outputs=[('out', 'number')])\n"
                  "g = texgraph.Graph.load_string(json.dumps({'texgraph': 1, 'nodes': {'t': {'type': 'py.three'}, "
                  "'g': {'type': 'util.gradient'}}}))\n"
                  "r = texgraph.Evaluator(use_disk=False).evaluate(g)\n"
                  "pixels = r['g'].pixels\n"
                  "print(r['t'])\n")
        run = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=30)
        self.assertEqual((run.returncode, run.stdout.strip(), run.stderr), (0, "3.0", ""))

    def test_classes(self):
        for cls in (texgraph.GraphError, texgraph.ComputeError, texgraph.Cancelled, texgraph.NodeError):
            self.assertTrue(issubclass(cls, texgraph.Error))
        self.assertEqual(texgraph.GraphError.__module__, "texgraph")
        with self.assertRaises(texgraph.GraphError):
            texgraph.Graph.load_string('{"texgraph": 1, "nodes": {')
        with self.assertRaises(TypeError):
            graph(CHAIN).set("a.value", object())


class Registration(unittest.TestCase):
    def test_an_existing_name_needs_replace(self):
        box = texgraph.node_types()
        self.assertIn("filter.box", box)
        with self.assertRaises(ValueError) as cm:
            texgraph.register_node_type("filter.box", lambda ctx: None, inputs=[("image", "image")],
                                        outputs=[("image", "image")])
        self.assertIn("filter.box is already registered (a built-in)", str(cm.exception))
        texgraph.register_node_type("pyreg.twice", lambda ctx: ctx.set_output("out", 1.0), outputs=[("out", "number")])
        with self.assertRaises(ValueError):
            texgraph.register_node_type("pyreg.twice", lambda ctx: ctx.set_output("out", 2.0),
                                        outputs=[("out", "number")])
        texgraph.register_node_type("pyreg.twice", lambda ctx: ctx.set_output("out", 2.0),
                                    outputs=[("out", "number")], replace=True)
        result = memory_evaluator().evaluate(graph({"t": {"type": "pyreg.twice"}}))
        self.assertEqual(result["t"], 2.0)

    def test_a_port_type_typo_is_refused_at_registration(self):
        with self.assertRaises(ValueError) as cm:
            texgraph.register_node_type("pyreg.typo", lambda ctx: None, inputs=[("image", "imagee")],
                                        outputs=[("out", "number")])
        self.assertIn("port 'image': unknown port type 'imagee' (did you mean 'image'?)", str(cm.exception))

    def test_the_code_is_the_salt_of_a_persisted_type(self):
        """Same name and version, other code: never the other's value from the disk cache."""
        nodes = {"t": {"type": "pyreg.persisted"}}
        with tempfile.TemporaryDirectory() as cache:
            def run():
                result = texgraph.Evaluator(cache_dir=cache).evaluate(graph(nodes))
                return result["t"], result.computed

            def one(ctx):
                ctx.set_output("out", 1.0)

            def two(ctx):
                ctx.set_output("out", 2.0)

            for compute, expected in ((one, (1.0, ["t"])), (two, (2.0, ["t"])), (one, (1.0, []))):
                texgraph.register_node_type("pyreg.persisted", compute, outputs=[("out", "number")],
                                            cache="disk", persist=True, replace=True)
                self.assertEqual(run(), expected, compute.__name__)

    def test_host_types_stay_off_the_disk_unless_persisted(self):
        texgraph.register_node_type("pyreg.memory", lambda ctx: ctx.set_output("out", 4.0),
                                    outputs=[("out", "number")], cache="disk")
        with tempfile.TemporaryDirectory() as cache:
            for _ in range(2):  # a fresh evaluator each time: nothing in memory
                result = texgraph.Evaluator(cache_dir=cache).evaluate(graph({"t": {"type": "pyreg.memory"}}))
                self.assertEqual(result.computed, ["t"])

    def test_an_unknown_input_port_is_an_error_naming_node_and_port(self):
        texgraph.register_node_type("pyreg.typo_input", lambda ctx: ctx.set_output("out", ctx.input("valeu")),
                                    inputs=[("value", "number")], outputs=[("out", "number")])
        g = graph({"c": {"type": "const.number", "params": {"value": 1}},
                   "t": {"type": "pyreg.typo_input", "inputs": {"value": "c"}}})
        with self.assertRaises(texgraph.ComputeError) as cm:
            memory_evaluator().evaluate(g)
        self.assertEqual(str(cm.exception), "<string>: node 't': pyreg.typo_input has no input port 'valeu' "
                                            "(did you mean 'value'?); inputs: value")

    def test_a_value_of_the_wrong_type_is_an_error_at_set_output(self):
        texgraph.register_node_type("pyreg.wrong", lambda ctx: ctx.set_output("image", 3.0),
                                    outputs=[("image", "image")])
        with self.assertRaises(texgraph.ComputeError) as cm:
            memory_evaluator().evaluate(graph({"t": {"type": "pyreg.wrong"}}))
        self.assertIn("node 't': pyreg.wrong set output port 'image' (type image) to a value of type number",
                      str(cm.exception))


class Builder(unittest.TestCase):
    def test_builds_the_twin_of_a_shipped_graph(self):
        twin = json.loads((HERE.parents[2] / "graphs" / "wear_mesh.json").read_text())
        b = texgraph.GraphBuilder()
        b.describe(twin["description"])
        for name, p in twin["parameters"].items():
            extra = {k: v for k, v in p.items() if k not in ("default", "bind", "doc")}
            b.parameter(name, p["default"], p["bind"], p["doc"], extra)
        scene = b.add("scene.load", {"source": "builtin:pendulum"}, id="scene")
        sample = b.add("animation.sample", id="sample")
        b.document(sample, "as in scratch_default.json")
        b.connect(scene, sample)
        contacts = b.add("proximity.filter", id="contacts")
        b.connect(sample, contacts)
        write = b.add("wear.write_glb", {"path": "wear_mesh.glb"}, id="write_wear")
        b.connect(sample, write, "samples")
        b.connect(contacts.out("contacts"), write, "contacts")
        b.output(write)
        self.assertEqual(b.to_json(), twin)
        self.assertEqual(b.build().outputs, ["write_wear"])

    def test_evaluates_and_validates_like_json(self):
        b = texgraph.GraphBuilder()
        a = b.add("const.number", {"value": 40})
        s = b.add("math.add", {"offset": 2})
        b.connect(a, s)
        b.connect("number", s)  # "node" or "node.port" strings work too
        self.assertEqual(memory_evaluator().evaluate(b.build())["add"], 82.0)
        b.add("filter.box", {"radius": "big"})
        with self.assertRaises(texgraph.GraphError) as cm:
            memory_evaluator().evaluate(b.build())
        self.assertIn("node 'box' param 'radius'", str(cm.exception))


if __name__ == "__main__":
    unittest.main()
