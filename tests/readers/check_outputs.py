#!/usr/bin/env python3
"""Every file texgraph writes must be valid for readers that share no code with it.

Runs every shipped graph (graphs/*.json, at a small resolution and frame range so the whole set takes
seconds) and a graph that writes every format and sample depth image.write supports (PNG 8/16 bits with
1 to 4 channels, JPEG, TIFF 8/16, EXR half/float, UDIM tiles), then puts each written file, and each
picture under docs/images/, through independent readers:

  PNG   pngcheck (every chunk and CRC), libpng to png_read_end (CRC errors fatal), ImageMagick (full
        decode), Pillow (verify: every chunk's CRC to IEND, then a full load)
  JPEG  djpeg (libjpeg-turbo), ImageMagick, Pillow
  TIFF  tiffinfo -D (libtiff reads every strip), ImageMagick, Pillow where it supports the layout
  EXR   exrinfo -v and exrheader (OpenEXR's own tools), exrmaketiled (a full decode through the OpenEXR
        library), ImageMagick (its OpenEXR codec)

and checks that the size (and channel count where the reader reports it) is what texgraph meant to
write. Prints one line per file and reader, then a summary; exits 1 if any reader rejected any file.

Usage: check_outputs.py --graphrun BIN --png-reader BIN --source-dir DIR --work-dir DIR
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

# Small enough to take seconds per graph; every output file is still produced. Set only where a graph
# exposes the parameter.
OPTIONAL_SETS = {"resolution": "[96,96]", "frames": "[1,24]"}


class Verdicts:
    def __init__(self):
        self.rows = []  # (file, reader, ok, detail)

    def add(self, path, reader, ok, detail=""):
        self.rows.append((str(path), reader, ok, detail))
        print(f"{'ok' if ok else 'FAILED'}: {reader}: {path}{': ' + detail if detail else ''}", flush=True)

    def failures(self):
        return [r for r in self.rows if not r[2]]


def run(cmd, **kw):
    return subprocess.run(cmd, capture_output=True, text=True, **kw)


def require_tools():
    tools = ["pngcheck", "identify", "convert", "djpeg", "tiffinfo", "exrinfo", "exrheader", "exrmaketiled"]
    missing = [t for t in tools if shutil.which(t) is None]
    try:
        import PIL  # noqa: F401
    except ImportError:
        missing.append("python3-pil")
    if missing:
        sys.exit("missing independent readers: " + ", ".join(missing) + " (run tools/install-test-deps.sh)")


def magick_check(v, path, expect):
    """ImageMagick decodes every pixel (convert to the null format) and reports size and depth."""
    r = run(["convert", "-regard-warnings", str(path), "-format", "%w %h %z\n", "-write", "info:-", "null:"])
    ok = r.returncode == 0 and not r.stderr.strip()
    detail = (r.stdout.strip().splitlines() or [""])[0]
    if ok and expect:
        w, h = detail.split()[:2]
        if (int(w), int(h)) != expect["size"]:
            ok, detail = False, f"size {w}x{h}, expected {expect['size'][0]}x{expect['size'][1]}"
    v.add(path, "ImageMagick", ok, detail if ok else (r.stderr.strip() or detail))


def pillow_check(v, path, expect, verify=True):
    from PIL import Image

    try:
        if verify:
            with Image.open(path) as im:
                im.verify()  # PNG: reads every chunk to IEND and checks its CRC
        with Image.open(path) as im:
            im.load()
            size, mode = im.size, im.mode
    except Exception as e:  # Pillow raises many types for a bad file
        v.add(path, "Pillow", False, f"{type(e).__name__}: {e}")
        return
    ok = not expect or size == expect["size"]
    v.add(path, "Pillow", ok, f"{size[0]}x{size[1]} {mode}")


def check_png(v, path, png_reader, expect):
    r = run(["pngcheck", "-q", str(path)])
    v.add(path, "pngcheck", r.returncode == 0, r.stdout.strip())
    r = run([png_reader, str(path)])
    ok = r.returncode == 0
    detail = r.stdout.strip()
    if ok and expect:
        m = re.search(r" (\d+)x(\d+), (\d+)-bit, (\d+) channels$", detail)  # "ok: FILE WxH, B-bit, C channels"
        got = (int(m[1]), int(m[2])) if m else None
        if got != tuple(expect["size"]):
            ok, detail = False, f"{detail} (expected {expect['size'][0]}x{expect['size'][1]})"
        elif "channels" in expect and int(m[4]) != expect["channels"]:
            ok, detail = False, f"{detail} (expected {expect['channels']} channels)"
        elif "bits" in expect and int(m[3]) != expect["bits"]:
            ok, detail = False, f"{detail} (expected {expect['bits']}-bit)"
    v.add(path, "libpng to png_read_end", ok, detail)
    magick_check(v, path, expect)
    pillow_check(v, path, expect)


def check_jpeg(v, path, expect):
    r = run(["djpeg", "-outfile", os.devnull, str(path)])
    v.add(path, "djpeg", r.returncode == 0 and not r.stderr.strip(), r.stderr.strip())
    magick_check(v, path, expect)
    pillow_check(v, path, expect, verify=False)


def check_tiff(v, path, expect):
    r = run(["tiffinfo", "-D", str(path)])
    ok = r.returncode == 0 and "Error" not in r.stderr
    v.add(path, "tiffinfo -D", ok, r.stderr.strip())
    magick_check(v, path, expect)
    # Pillow has no mode for 16-bit samples with 2 to 4 channels; it reads 8-bit TIFF and 16-bit gray.
    if expect is None or expect.get("bits", 8) == 8 or expect.get("channels") == 1:
        pillow_check(v, path, expect, verify=False)


def check_exr(v, path, work, expect):
    r = run(["exrinfo", "-v", str(path)])
    ok = r.returncode == 0
    detail = r.stderr.strip()
    if ok and expect:
        # "dataWindow: box2i [ 0, 0 - 60 36 ] 61 x 37" and "channels: chlist 3 channels"
        window = re.search(r"dataWindow: box2i \[[^]]*\] (\d+) x (\d+)", r.stdout)
        chans = re.search(r"channels: chlist (\d+) channels", r.stdout)
        got = (int(window[1]), int(window[2])) if window else None
        if got != tuple(expect["size"]):
            ok, detail = False, f"dataWindow {got}, expected {tuple(expect['size'])}"
        elif "channels" in expect and (not chans or int(chans[1]) != expect["channels"]):
            ok, detail = False, f"{chans[1] if chans else '?'} channels, expected {expect['channels']}"
    v.add(path, "exrinfo -v", ok, detail)
    r = run(["exrheader", str(path)])
    v.add(path, "exrheader", r.returncode == 0, r.stderr.strip())
    tiled = work / "exrmaketiled.exr"
    r = run(["exrmaketiled", str(path), str(tiled)])
    v.add(path, "exrmaketiled (full decode)", r.returncode == 0 and tiled.exists(), r.stderr.strip())
    tiled.unlink(missing_ok=True)
    magick_check(v, path, expect)


def check_file(v, path, png_reader, work, expect=None):
    ext = path.suffix.lower()
    if ext == ".png":
        check_png(v, path, png_reader, expect)
    elif ext in (".jpg", ".jpeg"):
        check_jpeg(v, path, expect)
    elif ext in (".tif", ".tiff"):
        check_tiff(v, path, expect)
    elif ext == ".exr":
        check_exr(v, path, work, expect)
    else:
        return False
    return True


def format_matrix_graph(tiles_pattern):
    """A graph that writes every format, sample depth and channel count image.write supports."""
    nodes, outputs, expects = {}, [], {}
    W, H = 61, 37  # odd sizes: row padding and band edges are exercised
    for c in (1, 2, 3, 4):
        nodes[f"g{c}"] = {"type": "util.gradient",
                          "params": {"resolution": [W, H], "channels": c, "role": "color" if c >= 3 else "data"}}
    writes = []
    for c in (1, 2, 3, 4):
        for bits in ("8", "16"):
            writes.append((c, f"png{bits}_c{c}.png", bits, int(bits)))
    for c in (1, 3):
        writes.append((c, f"jpeg_c{c}.jpg", "auto", 8))
    for c in (1, 3, 4):
        for bits in ("8", "16"):
            writes.append((c, f"tiff{bits}_c{c}.tif", bits, int(bits)))
        for bits in ("half", "float"):
            writes.append((c, f"exr_{bits}_c{c}.exr", bits, None))
    for i, (c, name, bits, nbits) in enumerate(writes):
        node = f"w{i}"
        nodes[node] = {"type": "image.write", "inputs": {"image": f"g{c}"}, "params": {"path": name, "bits": bits}}
        outputs.append(node)
        e = {"size": (W, H), "channels": c}
        if nbits:
            e["bits"] = nbits
        expects[name] = e
    # UDIM: two tiles read through a <UDIM> pattern, written back as PNG, EXR and TIFF tiles.
    nodes["tiles"] = {"type": "image.read", "params": {"path": tiles_pattern}}
    for ext in ("png", "exr", "tif"):
        node = f"udim_{ext}"
        nodes[node] = {"type": "image.write", "inputs": {"image": "tiles"}, "params": {"path": f"udim/tile.<UDIM>.{ext}"}}
        outputs.append(node)
        for udim in (1001, 1002):
            expects[f"udim/tile.{udim}.{ext}"] = {"size": (16, 8)}
    return {"texgraph": 1, "description": "every format image.write supports", "nodes": nodes,
            "outputs": outputs}, expects


def graph_parameters(path):
    with open(path) as f:
        return set(json.load(f).get("parameters", {}))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--graphrun", required=True)
    ap.add_argument("--png-reader", required=True)
    ap.add_argument("--source-dir", required=True, type=Path)
    ap.add_argument("--work-dir", required=True, type=Path)
    ap.add_argument("--only-docs", action="store_true", help="check docs/images only")
    a = ap.parse_args()
    require_tools()
    work = a.work_dir
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    env = dict(os.environ, XDG_CACHE_HOME=str(work / "xdg"))
    v = Verdicts()
    checked = 0

    if not a.only_docs:
        # Tiles made by ImageMagick, not by texgraph, so the UDIM path reads files an outside tool wrote.
        tiles = work / "tiles"
        tiles.mkdir()
        for udim, colour in ((1001, "#c04020"), (1002, "#2040c0")):
            r = run(["convert", "-size", "16x8", f"xc:{colour}", f"PNG24:{tiles / f'in.{udim}.png'}"])
            if r.returncode != 0:
                sys.exit("ImageMagick could not write the UDIM input tiles: " + r.stderr)
        graph, expects = format_matrix_graph(str(tiles / "in.<UDIM>.png"))
        gpath = work / "every_format.json"
        gpath.write_text(json.dumps(graph, indent=1))
        runs = [("every_format", gpath, [], expects)]
        for g in sorted((a.source_dir / "graphs").glob("*.json")):
            params = graph_parameters(g)
            sets = []
            for k, val in OPTIONAL_SETS.items():
                if k in params:
                    sets += ["--set", f"{k}={val}"]
            runs.append((g.stem, g, sets, {}))
        for name, gpath, sets, expects in runs:
            out = work / "out" / name
            r = run([a.graphrun, str(gpath), "--out", str(out), "-q", *sets], env=env)
            if r.returncode != 0:
                v.add(gpath, "graphrun", False, f"exit {r.returncode}: {r.stderr.strip()}")
                continue
            files = sorted(p for p in out.rglob("*") if p.is_file())
            if not files:
                v.add(gpath, "graphrun", False, "wrote no files")
            for f in files:
                rel = str(f.relative_to(out))
                if check_file(v, f, a.png_reader, work, expects.get(rel)):
                    checked += 1
            missing = [k for k in expects if not (out / k).exists()]
            if missing:
                v.add(gpath, "graphrun", False, "did not write " + ", ".join(missing))

    for f in sorted((a.source_dir / "docs" / "images").glob("*")):
        if check_file(v, f, a.png_reader, work):
            checked += 1

    failed = v.failures()
    files_failed = len({r[0] for r in failed})
    print(f"\n{checked} files, {len(v.rows)} reader verdicts: {len(v.rows) - len(failed)} accepted, "
          f"{len(failed)} rejected ({files_failed} files)")
    for path, reader, _, detail in failed:
        print(f"  rejected by {reader}: {path}: {detail}")
    sys.exit(1 if failed or checked == 0 else 0)


if __name__ == "__main__":
    main()
