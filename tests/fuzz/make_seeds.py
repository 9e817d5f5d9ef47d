#!/usr/bin/env python3
"""Seed corpora for the fuzz targets: make_seeds.py OUT_DIR -> OUT_DIR/{graph,set_value,scene}/.

graph:     the shipped graphs and every graph of the bad-input corpus (and its generated graphs).
set_value: every --set of the corpus, one per file, plus a few multi-line ones.
scene:     the first byte picks the extension (0 .glb, 1 .gltf, 2 .obj, 3 .dae, 4 .fbx): the corpus'
           generated glb files, small OBJ and Collada texts, and the Khronos glTF assets if present.
"""
import json
import shutil
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent
sys.path.insert(0, str(ROOT / "tests" / "reliability"))
import gen_inputs  # noqa: E402

OBJ = b"""o plate
v -1 0 -1
v 1 0 -1
v 1 0 1
v -1 0 1
vt 0 0
vt 1 0
vt 1 1
vt 0 1
f 1/1 2/2 3/3
f 1/1 3/3 4/4
o arm
v 0 0.1 0
v 0.2 0.1 0
v 0 0.1 0.2
f 5 6 7
"""

DAE = b"""<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><up_axis>Y_UP</up_axis></asset>
  <library_geometries><geometry id="plate" name="plate"><mesh>
    <source id="p"><float_array id="pa" count="9">0 0 0 1 0 0 0 0 1</float_array>
      <technique_common><accessor source="#pa" count="3" stride="3">
        <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
      </accessor></technique_common></source>
    <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
    <triangles count="1"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s"><node name="plate">
    <instance_geometry url="#plate"/></node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
"""


def main():
    out = Path(sys.argv[1])
    shutil.rmtree(out, ignore_errors=True)
    for t in ("graph", "set_value", "scene"):
        (out / t).mkdir(parents=True)

    n = 0
    for src in sorted((ROOT / "graphs").glob("*.json")) + sorted((ROOT / "tests/reliability/corpus").glob("*.json")):
        shutil.copyfile(src, out / "graph" / f"{n:03d}-{src.name}")
        n += 1
    for kind in ("invalid_utf8_json", "binary_json"):
        (out / "graph" / f"gen-{kind}").write_bytes(gen_inputs.GENERATORS[kind]())
    (out / "graph" / "gen-deep").write_bytes(gen_inputs.deep_json(300))
    (out / "graph" / "gen-wide").write_bytes(gen_inputs.wide_json(50))

    cases = json.loads((ROOT / "tests/reliability/corpus/cases.json").read_text(encoding="utf-8"))["cases"]
    sets = [a[i + 1] for a in (c.get("args", []) for c in cases) for i in range(len(a) - 1) if a[i] == "--set"]
    sets += ["value=2\ndelay=5\nmode=color", "size=[4,4]\nfile=sub/x.txt", "k.value=[1,{\"a\":null}]",
             "delay=1e308", "file=../../x", "grad.resolution=[65536,65536]"]
    for i, s in enumerate(sets):
        (out / "set_value" / f"{i:03d}").write_text(s, encoding="utf-8")

    scenes = [(0, gen_inputs.glb()), (0, gen_inputs.glb(with_uvs=False)), (0, gen_inputs.glb(degenerate=True)),
              (0, gen_inputs.truncated(gen_inputs.glb())), (2, OBJ), (3, DAE)]
    shared = ROOT.parent / "shared" / "data" / "gltf"
    for f in sorted(shared.glob("*/*.gl*")) if shared.is_dir() else []:
        if f.suffix in (".glb", ".gltf") and f.stat().st_size < 300_000:
            scenes.append((0 if f.suffix == ".glb" else 1, f.read_bytes()))
    for i, (ext, data) in enumerate(scenes):
        (out / "scene" / f"{i:03d}").write_bytes(bytes([ext]) + data)
    print(f"seeds: {n + 4} graph, {len(sets)} set_value, {len(scenes)} scene in {out}")


if __name__ == "__main__":
    main()
