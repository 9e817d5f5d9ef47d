#!/usr/bin/python3
"""Measures the look of a scratch run's maps, independently of texgraph (Pillow and NumPy read the PNGs).

  measure_maps.py slope OUT_DIR
      mean slope |(nx, ny)| / nz of normal.png over the texels with contacts (heatmap.png alpha > 0) and
      over the scratched texels (where height.png is below its most common value, the intact surface), and
      how many scratched texels lie outside the contacts, and how many farther than 0.002 UV from every
      contact (a stroke running on past the end of its track)
  measure_maps.py rms OUT_1024 OUT_4096 [FILE ...]
      RMS difference (0..255, over RGB(A)) between each FILE of OUT_1024 and the same FILE of OUT_4096 box-
      downsampled to 1024 (default: heatmap.png albedo.png normal.png height.png)
"""
import sys

import numpy as np
from PIL import Image


def load(path):
    """Pixels scaled to 0..255 whatever the bit depth."""
    a = np.asarray(Image.open(path))
    scale = 255.0 / 65535.0 if a.dtype == np.uint16 or a.max() > 255 else 1.0
    return a.astype(np.float64) * scale


def slope(out):
    n = load(f"{out}/normal.png")[..., :3] / 255.0 * 2 - 1
    contact = load(f"{out}/heatmap.png")[..., 3] > 0
    h = np.asarray(Image.open(f"{out}/height.png"))
    h = (h[..., 0] if h.ndim == 3 else h).astype(np.int64)
    intact = np.bincount(h.ravel()).argmax()
    scratched = h < intact
    s = np.hypot(n[..., 0], n[..., 1]) / np.maximum(n[..., 2], 1e-6)
    for name, m in (("contact", contact), ("scratched", scratched)):
        print(f"{out}: mean slope over {name} texels ({int(m.sum())}): {s[m].mean() if m.any() else 0:.4f}")
    outside = scratched & ~contact
    print(f"{out}: scratched texels outside every contact: {int(outside.sum())} of {int(scratched.sum())}")
    r = max(1, round(0.002 * max(contact.shape)))
    near = contact.copy()
    for axis in (0, 1):
        grown = near.copy()
        for k in range(1, r + 1):
            grown |= np.roll(near, k, axis=axis) | np.roll(near, -k, axis=axis)
        near = grown
    beyond = scratched & ~near
    print(f"{out}: scratched texels farther than {r} texels (0.002 UV) from every contact: "
          f"{int(beyond.sum())} of {int(scratched.sum())}")


def rms(a, b, files):
    for f in files or ["heatmap.png", "albedo.png", "normal.png", "height.png"]:
        small = load(f"{a}/{f}")
        big = load(f"{b}/{f}")
        k = big.shape[1] // small.shape[1]
        big = big.reshape(big.shape[0] // k, k, big.shape[1] // k, k, *big.shape[2:]).mean(axis=(1, 3))
        print(f"{f}: RMS {np.sqrt(((big - small) ** 2).mean()):.3f} of 255 ({a} vs {b} downsampled {k}x)")
        if small.ndim == 3 and small.shape[2] == 4:
            # Where both are opaque: the colours, without the footprint's edge (a texel with any contact is
            # opaque, so the finer map's edge texels average to partial alpha).
            m = (small[..., 3] > 0) & (big[..., 3] >= 254.5)
            rgb = np.sqrt(((big[m][:, :3] - small[m][:, :3]) ** 2).mean())
            print(f"{f}: RMS {rgb:.3f} of 255 over RGB where both are opaque ({int(m.sum())} texels)")


if __name__ == "__main__":
    if len(sys.argv) >= 3 and sys.argv[1] == "slope":
        slope(sys.argv[2])
    elif len(sys.argv) >= 4 and sys.argv[1] == "rms":
        rms(sys.argv[2], sys.argv[3], sys.argv[4:])
    else:
        sys.exit(__doc__)
