"""Where the top and bottom bands of the guide end (``far_end``, docs/results.md): the two rules
of ``contour.contour_fraction`` scored as contour interpolation, and a model's terrain under
each.

    python scripts/far_end_probe.py [--model DIR] [--splits train val test] [--picture docs/img/far_end.png [--zoom]]

* For each split of the default dataset: the RMSE (0..255, mean over patches, each surface
  min-max normalised as the evaluation does) of contour interpolation with each pixel's
  top or bottom band reaching its edge at its own region's far end (``"region"``) or at the
  band's farthest pixel in the whole map (``"map"``).
* ``--picture``: validation maps, their real terrain and the model's terrain with its
  guide built by each rule at inference, and by ``"region"`` with small regions reaching
  part-way (``far_reach``; the model's own rule is marked), and a drawn peak with small
  islands of every band, hillshaded; ``--zoom``: the top-left quarter of each, 4x.
"""

from __future__ import annotations

import argparse
from dataclasses import replace
from pathlib import Path

import numpy as np
from _guides import shaded_under

from terrasketch.arrays import minmax01
from terrasketch.data.store import DatasetStore
from terrasketch.pipeline import TerrainPipeline
from terrasketch.render import grid, hillshade, save_png
from terrasketch.sketch.contour import FAR_ENDS, contour_surface
from terrasketch.sketch.encoding import BAND, decode_bands, encode_map
from terrasketch.train.loop import resolve_dataset

#: validation patches shown in the picture
SHOWN = (3, 50, 120, 200)
#: the ``far_reach`` the picture shows beside the two rules (docs/results.md, twenty-third session)
FAR_REACH = 2.0


def contour_rmse(store: DatasetStore, split: str, far_end: str) -> float:
    errors = []
    for rec in store.records(split):
        topo, elev = store.pair(rec)
        h = minmax01(contour_surface(decode_bands(topo[..., BAND]), 4, far_end))
        errors.append(float(np.sqrt(np.mean((h - minmax01(elev)) ** 2))) * 255)
    return float(np.mean(errors))


def drawn_peak(n: int = 128) -> np.ndarray:
    """Rings of the four bands, with small islands of the upper three beside them."""
    yy, xx = np.mgrid[:n, :n]
    r = np.hypot(xx - n / 2, yy - n / 2)
    b = np.zeros((n, n), np.int8)
    for k, radius in ((1, 56), (2, 36), (3, 15)):
        b[r < radius] = k
    for k, (x, y, radius) in ((1, (14, 14, 4)), (2, (100, 30, 5)), (3, (80, 72, 2.5)), (3, (48, 84, 1.2))):
        b[np.hypot(xx - x, yy - y) < radius] = k
    none = np.zeros((n, n), bool)
    return encode_map(b, none, none)


def picture(pipe: TerrainPipeline, store: DatasetStore, path: Path, zoom: bool = False) -> None:
    own_rule = pipe.runtime.guide
    cells, labels = [], []
    maps = [store.pair(store.records("val")[i]) for i in SHOWN] + [(drawn_peak(), None)]
    names = [f"val {i}" for i in SHOWN] + ["drawn peak"]
    rules = {f'"{rule}"': replace(own_rule, far_end=rule, far_reach=0.0) for rule in FAR_ENDS}
    rules[f'"region", far_reach {FAR_REACH:g}'] = replace(own_rule, far_end="region", far_reach=FAR_REACH)
    for (topo, elev), name in zip(maps, names):
        shaded, under = shaded_under(pipe, topo, rules)
        cells += [topo, hillshade(minmax01(elev)) if elev is not None else np.zeros_like(topo), *shaded]
        labels += [name, "real" if elev is not None else "", *under]
    if zoom:    # the top-left quarter of each, 4x: the islands' spikes and pits
        q = cells[0].shape[0] // 2
        cells = [np.kron(c[:q, :q], np.ones((4, 4) + (1,) * (c.ndim - 2), c.dtype)) for c in cells]
    save_png(path, grid(cells, 2 + len(rules), labels))
    print(f"wrote {path}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", default=None, help="model folder (default: the shipped model)")
    ap.add_argument("--splits", nargs="*", default=["train", "val", "test"])
    ap.add_argument("--picture", type=Path, default=None)
    ap.add_argument("--zoom", action="store_true", help="the picture shows each map's top-left quarter, 4x")
    a = ap.parse_args()
    pipe = TerrainPipeline.from_pretrained(a.model)
    store = DatasetStore(resolve_dataset("default", pipe.size))
    for split in a.splits:
        scores = "   ".join(f'"{rule}" {contour_rmse(store, split, rule):.2f}' for rule in FAR_ENDS)
        print(f"contour interpolation, {split} ({len(store.records(split))} patches): RMSE {scores}")
    if a.picture is not None:
        picture(pipe, store, a.picture, a.zoom)


if __name__ == "__main__":
    main()
