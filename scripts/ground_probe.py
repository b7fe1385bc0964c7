"""The ground between the strokes in the generator's guide (``ground_reach``, docs/results.md):
a model's terrain with the ground at several reaches, scored on a split's maps as they are and
as the hand-drawn protocol redraws them, paired against the first reach; and a picture of
drawings as a user makes them.

    python scripts/ground_probe.py [--model DIR] [--split val] [--reaches 0 80 160]
                                   [--cases test two_bands one_band] [--limit N]
                                   [--picture docs/img/ground.png]

Case ``test`` is the split's own maps; the others are cases of ``evaluate.handdrawn``. Rows:
mean RMSE 0..255 against the real DEM, sketch F1 and obedience (the protocol's rules), and
the paired differences to the first reach.
"""

from __future__ import annotations

import argparse
from dataclasses import replace
from pathlib import Path

import numpy as np
from _guides import shaded_under
from scipy import ndimage
from tqdm import tqdm

from terrasketch.arrays import minmax01
from terrasketch.data.store import DatasetStore
from terrasketch.evaluate.handdrawn import CASES, redraw, score_drawn
from terrasketch.pipeline import TerrainPipeline
from terrasketch.render import grid, save_png
from terrasketch.sketch.encoding import encode_map
from terrasketch.train.loop import resolve_dataset

SIZE = 256


def _line(points, width: int = 3) -> np.ndarray:
    m = np.zeros((SIZE, SIZE), bool)
    for (y0, x0), (y1, x1) in zip(points[:-1], points[1:]):
        t = np.linspace(0, 1, 4 * SIZE)
        m[np.round(y0 + (y1 - y0) * t).astype(int), np.round(x0 + (x1 - x0) * t).astype(int)] = True
    return ndimage.binary_dilation(m, iterations=width // 2)


def drawings() -> dict[str, np.ndarray]:
    """Maps drawn the way people draw them: strokes on a plain field, two bands, a canyon."""
    yy, xx = np.mgrid[:SIZE, :SIZE]
    none = np.zeros((SIZE, SIZE), bool)
    plain = np.full((SIZE, SIZE), 1, np.int8)
    hill = np.where(np.hypot(yy - 128, xx - 100) < 70, 2, 1).astype(np.int8)
    return {
        "single ridge": encode_map(plain, _line([(60, 40), (120, 128), (200, 210)]), none),
        "ridge + valley": encode_map(plain, _line([(40, 60), (140, 100), (220, 90)]),
                                     _line([(30, 170), (128, 180), (250, 200)])),
        "two bands + valley": encode_map(hill, _line([(128, 60), (100, 100)]),
                                         _line([(128, 100), (170, 200), (250, 250)])),
        "canyon": encode_map(np.full((SIZE, SIZE), 2, np.int8),
                             _line([(20, 90), (128, 110), (240, 100)]) | _line([(20, 150), (128, 170), (240, 160)]),
                             _line([(0, 120), (128, 140), (255, 130)])),
    }


def score(pipe: TerrainPipeline, store: DatasetStore, split: str, cases: list[str], reaches: list[float],
          limit: int | None) -> None:
    recs = store.records(split)[:limit] if limit else store.records(split)
    own = pipe.runtime.guide
    rows: dict[tuple[float, str], list[dict]] = {}
    with tqdm(total=len(recs) * len(cases) * len(reaches), desc="ground probe", unit="map") as bar:
        for i, rec in enumerate(recs):
            topo, elev = store.pair(rec)
            dem01 = minmax01(elev)
            for case in cases:
                drawn = topo if case == "test" else redraw(topo, dem01, case,
                                                           np.random.default_rng([0, i, CASES.index(case)]), pipe.bands)
                for reach in reaches:
                    pipe.runtime.guide = replace(own, ground_reach=reach)
                    rows.setdefault((reach, case), []).append(score_drawn(pipe.generate(drawn).height, drawn, dem01))
                    bar.update(1)
    pipe.runtime.guide = own
    print(f"{split}, {len(recs)} maps; paired differences against ground_reach {reaches[0]:g}")
    print("| case | ground_reach | RMSE 0..255 | paired | sketch F1 | paired | obedience |")
    print("|---|---|---|---|---|---|---|")
    for case in cases:
        first = rows[(reaches[0], case)]
        for reach in reaches:
            r = rows[(reach, case)]
            rm, f1 = (np.array([x[k] for x in r]) for k in ("rmse_255", "sketch_f1"))
            d_rm = rm - np.array([x["rmse_255"] for x in first])
            d_f1 = f1 - np.array([x["sketch_f1"] for x in first])
            ob = np.nanmean([x["obedience"] for x in r])
            print(f"| {case} | {reach:g} | {rm.mean():.2f} | {d_rm.mean():+.3f} | {f1.mean():.3f} | "
                  f"{d_f1.mean():+.3f} | {ob:.3f} |")


def picture(pipe: TerrainPipeline, reaches: list[float], path: Path) -> None:
    own = pipe.runtime.guide
    rules = {f"ground_reach {reach:g}": replace(own, ground_reach=reach) for reach in reaches}
    cells, labels = [], []
    for name, m in drawings().items():
        shaded, under = shaded_under(pipe, m, rules)
        cells += [m, *shaded]
        labels += [name, *under]
    save_png(path, grid(cells, 1 + len(reaches), labels))
    print(f"wrote {path}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", type=Path, help="model folder (default: the shipped model)")
    ap.add_argument("--split", default="val", choices=("train", "val", "test"))
    ap.add_argument("--reaches", type=float, nargs="+", default=[0.0, 80.0, 160.0])
    ap.add_argument("--cases", nargs="+", default=["test", "two_bands", "one_band"],
                    choices=["test", *CASES])
    ap.add_argument("--limit", type=int, help="only the first N maps of the split")
    ap.add_argument("--picture", type=Path, help="also write the drawings' terrains here")
    a = ap.parse_args()
    pipe = TerrainPipeline.from_pretrained(a.model)
    store = DatasetStore(resolve_dataset("default", pipe.size))
    score(pipe, store, a.split, a.cases, a.reaches, a.limit)
    if a.picture:
        picture(pipe, a.reaches, a.picture)


if __name__ == "__main__":
    main()
