"""texgraph-slurm's pure half: manifests (CSV and JSON), the task plan, --array ranges and the summary."""

import json
import os
import sys
import tempfile
import unittest

sys.path.insert(0, sys.argv.pop(1) if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "..",
                                                                           "tools", "slurm"))
import texgraph_slurm_plan as plan  # noqa: E402


class Manifests(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp()

    def write(self, name, text):
        path = os.path.join(self.dir, name)
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
        return path

    def test_csv_rows_columns_and_overrides(self):
        path = self.write("rows.csv", 'name,scene,scratcher,scratchee,shards,threshold,overrides\n'
                                      'crate,crate.glb,lid,box,4,2mm,"frames=[1,64];padding=0.3"\n'
                                      ',builtin:robot,arm,body,,,\n')
        rows = plan.parse_manifest(path)
        self.assertEqual([r["name"] for r in rows], ["crate", "builtin_robot"])
        self.assertEqual(rows[0]["shards"], 4)
        self.assertEqual(rows[1]["shards"], 1)
        self.assertEqual(rows[0]["sets"], [f"scene={os.path.join(self.dir, 'crate.glb')}", "scratcher=lid",
                                           "scratchee=box", "frames=[1,64]", "padding=0.3", "threshold=2mm"])
        self.assertEqual(rows[1]["sets"], ["scene=builtin:robot", "scratcher=arm", "scratchee=body"])

    def test_json_defaults_and_rows(self):
        path = self.write("rows.json", json.dumps({
            "shards": 2, "overrides": {"resolution": [64, 64]},
            "rows": [{"name": "a", "scene": "sub/a.fbx", "overrides": {"threshold": 0.5}},
                     {"name": "b", "scene": "builtin:pendulum", "shards": 1, "graph": "scratch_texels.json"}]}))
        a, b = plan.parse_manifest(path)
        self.assertEqual(a["shards"], 2)
        self.assertEqual(a["sets"], [f"scene={os.path.join(self.dir, 'sub', 'a.fbx')}", "resolution=[64,64]",
                                     "threshold=0.5"])
        self.assertEqual(b["shards"], 1)
        self.assertEqual(b["graph"], "scratch_texels.json")
        self.assertEqual(b["sets"], ["scene=builtin:pendulum", "resolution=[64,64]"])

    def test_refusals_name_the_file_and_row(self):
        cases = {
            "dup.csv": ("name,scene\nx,a.glb\nx,b.glb\n", "row 2: name 'x' is used twice"),
            "shards.csv": ("name,shards\nx,many\n", "row 1: 'shards' is a whole number"),
            "zero.csv": ("name,shards\nx,0\n", "row 1: 'shards' must be between 1"),
            "name.csv": ("name\n../up\n", "row 1: name '../up'"),
            "cells.csv": ("name\nx,y\n", "row 1: more cells"),
            "bad.json": ("[{\"name\": \"x\",}]", "not JSON (line 1"),
            "key.json": ("[{\"nme\": \"x\"}]", "row 1: unknown key(s) nme"),
            "empty.json": ("[]", "no rows"),
            "override.csv": ("name,overrides\nx,threshold\n", "override 'threshold' is not NAME=VALUE"),
        }
        for name, (text, message) in cases.items():
            path = self.write(name, text)
            with self.assertRaises(plan.ManifestError, msg=name) as e:
                plan.parse_manifest(path)
            self.assertIn(path, str(e.exception))
            self.assertIn(message, str(e.exception))
        with self.assertRaises(plan.ManifestError) as e:
            plan.parse_manifest(os.path.join(self.dir, "absent.csv"))
        self.assertIn("cannot read", str(e.exception))


class Plans(unittest.TestCase):
    def test_one_task_per_row_and_per_shard_and_a_merge_per_sharded_row(self):
        rows = [{"name": "a", "graph": None, "shards": 1, "sets": ["threshold=2"]},
                {"name": "b", "graph": "g.json", "shards": 3, "sets": []}]
        p = plan.build_plan(rows, "scratch_default.json", "/out", "/job", ["--cache", "/c"])
        self.assertEqual(len(p["tasks"]), 4)
        self.assertEqual(p["tasks"][0]["argv"],
                         ["scratch_default.json", "--set", "threshold=2", "--cache", "/c", "--out", "/out/a"])
        self.assertEqual([t["argv"][t["argv"].index("--shard") + 1] for t in p["tasks"][1:]], ["0/3", "1/3", "2/3"])
        self.assertTrue(all(t["argv"][-1] == "/job/shards/b" for t in p["tasks"][1:]))
        self.assertEqual(len(p["merges"]), 1)
        self.assertEqual(p["merges"][0]["tasks"], [1, 2, 3])
        self.assertEqual(p["merges"][0]["argv"], ["g.json", "--cache", "/c", "--merge-shards", "/job/shards/b",
                                                  "--out", "/out/b"])

    def test_each_merge_waits_for_its_own_rows_tasks(self):
        rows = [{"name": "a", "graph": None, "shards": 1, "sets": []},
                {"name": "b", "graph": None, "shards": 2, "sets": []},
                {"name": "c", "graph": None, "shards": 3, "sets": []}]
        p = plan.build_plan(rows, "g.json", "/out", "/job", [])
        everything = list(range(6))
        got = [(m["row"], t) for m, t in plan.merges_to_submit(p, everything, {})]
        self.assertEqual(got, [("b", [1, 2]), ("c", [3, 4, 5])])
        self.assertEqual(plan.afterok("7", [1, 2], everything), "afterok:7_1:7_2")
        # A retry of task 4 alone: b is merged already, c waits for task 4 only, which is the whole array.
        got = [(m["row"], t) for m, t in plan.merges_to_submit(p, [4], {"b": {"rc": 0}})]
        self.assertEqual(got, [("c", [4])])
        self.assertEqual(plan.afterok("9", [4], [4]), "afterok:9")
        # Every task succeeded but c's merge failed: it goes in again, after nothing.
        got = [(m["row"], t) for m, t in plan.merges_to_submit(p, [], {"b": {"rc": 0}, "c": {"rc": 1}})]
        self.assertEqual(got, [("c", [])])
        self.assertIsNone(plan.afterok(None, [], []))

    def test_array_spec(self):
        self.assertEqual(plan.array_spec([0, 1, 2, 5, 7, 8]), "0-2,5,7-8")
        self.assertEqual(plan.array_spec([3]), "3")
        self.assertEqual(plan.array_spec([4, 2, 3, 3]), "2-4")
        self.assertEqual(plan.array_spec([]), "")

    def test_summary(self):
        rows = [{"name": "a", "graph": None, "shards": 1, "sets": []},
                {"name": "b", "graph": None, "shards": 2, "sets": []},
                {"name": "c", "graph": None, "shards": 2, "sets": []}]
        p = plan.build_plan(rows, "g.json", "/out", "/job", [])
        tasks = {0: {"rc": 0, "seconds": 1.0}, 1: {"rc": 0, "seconds": 2.0}, 2: {"rc": 0, "seconds": 3.0},
                 3: {"rc": 3}, 4: {"rc": None}}
        s = plan.summarize(p, tasks, {"b": {"rc": 0, "seconds": 0.5}})
        self.assertEqual([r["status"] for r in s["rows"]], ["ok", "ok", "failed"])
        self.assertEqual(s["rows"][2]["failed_tasks"], [3])
        self.assertEqual(s["rows"][2]["missing_tasks"], [4])
        self.assertEqual((s["ok"], s["failed"], s["incomplete"]), (2, 1, 0))
        s = plan.summarize(p, {0: {"rc": 0}, 1: {"rc": 0}, 2: {"rc": 0}}, {})
        self.assertEqual([r["status"] for r in s["rows"]], ["ok", "incomplete", "incomplete"])


if __name__ == "__main__":
    unittest.main()
