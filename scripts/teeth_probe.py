"""The teeth along a slanted stroke: how much the terrain wiggles beside a straight ridge or
valley drawn at an angle (docs/results.md).

    python scripts/teeth_probe.py [--model DIR ...] [--smooth S ...] [--lock-smooth S ...]
                                  [--picture out/teeth.png] [--drawings out/drawings.png]

A straight 2 px ridge or valley, 90 px long, is drawn through the middle of a plain band-1
field (128 px) at 10, 20, 30 and 45 degrees, and each model makes its terrain
(``TerrainPipeline.generate``, heights 0..1). The wiggle is the standard deviation of the
height along lines 3, 4 and 5 px to either side of the stroke (sampled every 0.25 px,
bilinear), after taking out its running mean over 9 px, averaged over the six lines: a
stroke drawn at a slant is a pixel staircase, and teeth along its flanks show up here at the
staircase's period (1 / tan(angle) px). At 45 degrees, where the staircase is finest, the
shipped model reads 0.013-0.018: the texture noise's grain is in every figure. ``--smooth``:
also each model with its guide's stroke distances smoothed by that sigma (the generator's
``carve_smooth``; the lock weight made of them, not held) at inference only;
``--lock-smooth``: the distances its lock weight is made of (``lock_smooth``) smoothed
instead, the carving's and the folder's ``lock_hold`` left as they are.
``--picture``: zoomed hillshades of the 10 and 30 degree valleys of each row; ``--drawings``:
the terrains of drawings as a user makes them (``scripts/ground_probe.py``) under each row.
"""

from __future__ import annotations

import argparse
import math
from dataclasses import replace
from pathlib import Path

import numpy as np
from _guides import shaded_under
from ground_probe import drawings
from PIL import Image, ImageDraw
from scipy import ndimage

from terrasketch.pipeline import TerrainPipeline
from terrasketch.render import grid, hillshade, save_png
from terrasketch.sketch.encoding import BAND, RIDGE, VALLEY, band_levels

SIZE = 128
ANGLES = (10, 20, 30, 45)
OFFSETS = (-5, -4, -3, 3, 4, 5)


def straight_stroke(angle: float, kind: str, size: int = SIZE, length: float = 90) -> np.ndarray:
    """A plain band-1 map with one straight 2 px ridge (``"r"``) or valley (``"v"``)."""
    m = np.zeros((size, size, 3), np.uint8)
    m[..., BAND] = band_levels(4)[0]
    c, a = size / 2, math.radians(angle)
    dx, dy = math.cos(a) * length / 2, math.sin(a) * length / 2
    ch = RIDGE if kind == "r" else VALLEY
    layer = Image.fromarray(m[..., ch].copy())
    ImageDraw.Draw(layer).line([(c - dx, c - dy), (c + dx, c + dy)], fill=255, width=2)
    m[..., ch] = np.asarray(layer)
    return m


def wiggle(h: np.ndarray, angle: float, size: int = SIZE) -> float:
    """Mean over ``OFFSETS`` of the detrended height's standard deviation beside the stroke."""
    a = math.radians(angle)
    t = np.arange(-35, 35.001, 0.25)
    c = size / 2
    out = []
    for off in OFFSETS:
        xs = c + t * math.cos(a) - off * math.sin(a)
        ys = c + t * math.sin(a) + off * math.cos(a)
        v = ndimage.map_coordinates(h.astype(np.float64), [ys - 0.5, xs - 0.5], order=1)
        d = v - ndimage.uniform_filter1d(v, 37, mode="nearest")      # 37 samples: 9 px
        out.append(d[20:-20].std())
    return float(np.mean(out))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--model", type=Path, nargs="+", default=[None],
                    help="model folders (default: the shipped model)")
    ap.add_argument("--smooth", type=float, nargs="*", default=[], help="carve_smooth values to try at inference")
    ap.add_argument("--lock-smooth", type=float, nargs="*", default=[],
                    help="lock_smooth values to try at inference (the carving's distances as the folder has them)")
    ap.add_argument("--picture", type=Path, help="write zoomed hillshades of the 10 and 30 degree valleys here")
    ap.add_argument("--drawings", type=Path,
                    help="write the terrains of drawings as a user makes them (scripts/ground_probe.py's) under each row here")
    a = ap.parse_args()
    rows, tiles, labels = [], [], []
    columns = []   # (pipeline, {row label: rule}) for --drawings
    for folder in a.model:
        pipe = TerrainPipeline.from_pretrained(folder)
        name = "shipped" if folder is None else (folder.parent.name if folder.name == "model" else folder.name)
        own_rule = pipe.runtime.guide
        tried = [own_rule]
        for rule in ([replace(own_rule, smooth=v, lock_smooth=0.0, lock_hold=0.0) for v in a.smooth]
                     + [replace(own_rule, lock_smooth=v) for v in a.lock_smooth]):
            if rule not in tried:
                tried.append(rule)
        for rule in tried:
            pipe.runtime.guide = rule
            setting = (f"carve_smooth {rule.smooth:g}" + (f", lock_smooth {rule.lock_smooth:g}" if rule.lock_smooth else "")
                       + (f", lock_hold {rule.lock_hold:g}" if rule.lock_hold else ""))
            columns.append((pipe, {f"{name}, {setting}": rule}))
            row = [f"{name}, {setting}" + (" (its folder's)" if rule == own_rule else "")]
            for kind in "rv":
                for angle in ANGLES:
                    h = pipe.generate(straight_stroke(angle, kind)).height
                    row.append(f"{wiggle(h, angle):.4f}")
                    if kind == "v" and angle in (10, 30):
                        box = slice(SIZE // 2 - 24, SIZE // 2 + 24)
                        shade = hillshade(h[box, box] * 200.0)
                        tiles.append(np.asarray(Image.fromarray(shade).resize((192, 192), Image.NEAREST)))
                        labels.append(f"{name}, {setting}, valley {angle} deg")
            rows.append(row)
        pipe.runtime.guide = own_rule
    head = ["model"] + [f"{k} {g}°" for k in ("ridge", "valley") for g in ANGLES]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for row in rows:
        print("| " + " | ".join(row) + " |")
    if a.picture:
        save_png(a.picture, grid(tiles, 2, labels))
        print(f"wrote {a.picture}")
    if a.drawings:
        cells, names = [], []
        for name, m in drawings().items():
            cells.append(m)
            names.append(name)
            for pipe, rules in columns:
                shaded, under = shaded_under(pipe, m, rules)
                cells += shaded
                names += under
        save_png(a.drawings, grid(cells, 1 + len(columns), names))
        print(f"wrote {a.drawings}")


if __name__ == "__main__":
    main()
