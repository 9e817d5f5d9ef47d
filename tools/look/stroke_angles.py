#!/usr/bin/python3
"""Median angle between the scratches in an albedo and the local sliding direction, measured from images.

  stroke_angles.py OUT_DIR     (needs OUT_DIR/albedo.png, base.png, heatmap.png and direction.exr, the
                                histogram's direction map: channels sum w cos 2t, sum w sin 2t)

The strokes are where the albedo is brighter than the base texture; their orientation at each such texel is
the structure tensor's (gradients of that difference, averaged over 5x5 texels): the stroke runs across the
dominant gradient. The sliding direction is the direction map averaged over the same window as the pattern
follows (1% of the size). oiiotool reads the EXR; Pillow and NumPy do the rest.
"""
import subprocess
import sys

import numpy as np
from PIL import Image


def box(a, r):
    """Mean over a (2r+1)^2 window, wrapping (as the pattern's direction smoothing)."""
    out = np.zeros_like(a)
    for dy in range(-r, r + 1):
        for dx in range(-r, r + 1):
            out += np.roll(np.roll(a, dy, axis=0), dx, axis=1)
    return out / (2 * r + 1) ** 2


def luminance(path):
    a = np.asarray(Image.open(path).convert("RGB")).astype(np.float64) / 255
    return a @ np.array([0.2126, 0.7152, 0.0722])


def exr(path, w, h):
    dump = subprocess.run(["oiiotool", "--dumpdata", path], capture_output=True, text=True, check=True).stdout
    rows = [l.split(":")[1].split() for l in dump.splitlines() if l.strip().startswith("Pixel")]
    return np.array(rows, dtype=np.float64).reshape(h, w, -1)


def main(out):
    s = luminance(f"{out}/albedo.png") - luminance(f"{out}/base.png")
    contact = np.asarray(Image.open(f"{out}/heatmap.png"))[..., 3] > 0
    h, w = s.shape
    d = exr(f"{out}/direction.exr", w, h)
    r = max(1, round(0.01 * max(w, h)))
    c2, s2 = box(d[..., 0], r), box(d[..., 1], r)
    motion = -0.5 * np.arctan2(s2, c2)  # UV angle (V up) -> image angle (rows down)
    gy, gx = np.gradient(s)
    jxx, jyy, jxy = box(gx * gx, 2), box(gy * gy, 2), box(gx * gy, 2)
    stroke = 0.5 * np.arctan2(2 * jxy, jxx - jyy) + np.pi / 2  # across the dominant gradient
    coherent = np.sqrt((jxx - jyy) ** 2 + 4 * jxy**2) > 0.5 * (jxx + jyy)  # a line, not a corner or noise
    m = contact & (s > 0.03) & coherent & (c2 * c2 + s2 * s2 > 1e-12)
    diff = np.abs((stroke - motion + np.pi / 2) % np.pi - np.pi / 2) * 180 / np.pi
    print(f"{out}: {int(m.sum())} stroke texels: median angle to the sliding direction "
          f"{np.median(diff[m]):.1f} deg, 90th percentile {np.percentile(diff[m], 90):.1f} deg")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
