"""The README's pictures, from the shipped models (nothing hand-edited).

    python scripts/make_figures.py [--out docs/img]

* ``generated.png``: held-out test maps, their real terrain, and the terrain of the default
  model, of contour interpolation and of the paper's model (``weights/cpu-128``);
* ``drawn.png``: maps drawn the way a person would (a single ridge on a blank canvas, a
  single valley, two bands, a canyon through a plateau, a volcano), with the default model's
  terrain of each, hillshaded.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
from scipy import ndimage

from terrasketch import TerrainPipeline
from terrasketch.data.store import DatasetStore
from terrasketch.evaluate.handdrawn import random_curve
from terrasketch.pipeline import shipped_model_dir
from terrasketch.render import grid, hillshade, save_png
from terrasketch.sketch.encoding import encode_map
from terrasketch.train.loop import resolve_dataset

SIZE = 256


def _disc_mask(size, cy, cx, r):
    yy, xx = np.mgrid[:size, :size]
    return (yy - cy) ** 2 + (xx - cx) ** 2 <= r * r


def drawn_maps(size: int = SIZE) -> list[tuple[str, np.ndarray]]:
    """Maps as a user draws them in the app: few bands, a few strokes, pen width 2 px."""
    rng = np.random.default_rng(3)
    none = np.zeros((size, size), bool)
    blank = np.zeros((size, size), np.int8)
    out = [("a ridge on a blank canvas", encode_map(blank, random_curve(size, rng), none)),
           ("a valley on a blank canvas", encode_map(blank, none, random_curve(size, rng)))]
    yy, xx = np.mgrid[:size, :size]
    wobble = 12 * np.sin(yy / 23.0)
    two = np.where(xx + wobble > size * 0.55, 1, 0).astype(np.int8)
    out.append(("two bands", encode_map(two, none, none)))
    plateau = np.full((size, size), 2, np.int8)
    canyon = np.zeros((size, size), bool)
    path = (size / 2 + 30 * np.sin(np.linspace(0, 3, size))).astype(int)
    canyon[np.arange(size), path] = True
    canyon = ndimage.binary_dilation(canyon, iterations=1)
    floor = ndimage.distance_transform_edt(~canyon) < 14
    plateau[floor] = 1
    rims = ndimage.binary_dilation(floor, iterations=8) & ~ndimage.binary_dilation(floor, iterations=6)
    out.append(("a canyon through a plateau", encode_map(plateau, rims, canyon)))
    cone = np.zeros((size, size), np.int8)
    for k, r in enumerate((0.42, 0.3, 0.18)):
        cone[_disc_mask(size, size / 2, size / 2, r * size)] = k + 1
    valleys = none.copy()
    for a in np.linspace(0, 2 * np.pi, 6, endpoint=False):
        t = np.linspace(0.08, 0.45, 200) * size
        valleys[(size / 2 + t * np.sin(a)).astype(int), (size / 2 + t * np.cos(a)).astype(int)] = True
    out.append(("a volcano", encode_map(cone, none, ndimage.binary_dilation(valleys))))
    return out


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", type=Path, default=Path(__file__).resolve().parents[1] / "docs" / "img")
    a = ap.parse_args()
    pipe = TerrainPipeline.from_pretrained()
    contour = TerrainPipeline.from_pretrained("contour")
    paper = TerrainPipeline.from_pretrained(shipped_model_dir("cpu-128"))

    store = DatasetStore(resolve_dataset("default", pipe.size))
    recs = store.records("test")
    pick = np.random.default_rng(0).choice(len(recs), size=4, replace=False)
    cells, labels = [], []
    for i in sorted(pick):
        topo, true_m = store.pair(recs[i])
        cells += [topo, hillshade(true_m)] + [hillshade(p.generate(topo).height) for p in (pipe, contour, paper)]
        labels += ["test map", "real terrain", "default model", "contour interpolation", "paper's model"]
    save_png(a.out / "generated.png", grid(cells, 5, labels))

    cells, labels = [], []
    for name, m in drawn_maps():
        h = pipe.generate(m).height
        cells += [m, hillshade(h)]
        labels += [name, "its terrain"]
    save_png(a.out / "drawn.png", grid(cells, 2, labels))
    print(f"wrote {a.out / 'generated.png'} and {a.out / 'drawn.png'}")


if __name__ == "__main__":
    main()
