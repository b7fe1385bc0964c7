"""Where a map skips a band between neighbouring pixels (a drawn cliff): the default model's
terrain with the walls spread over the pixels either side (``kinds.spatial.soften_walls``) at several sigmas,
scored on the validation split against every pixel held in its band, and pictured on drawn
cliffs (docs/results.md, twenty-seventh session).

    python scripts/walls_probe.py [--model FOLDER] [--sigmas 0 0.5 0.7 1.0] [--picture PNG]

Every validation patch is made for its own pixel size by ``terrasketch evaluate``'s own
``evaluate_model``; sigma 0 is every pixel kept in its band (the model before the walls).
The table gives each metric's mean and the paired RMSE difference against sigma 0 with a
95 % bootstrap interval. The test split is not read: the sigma is chosen here.
``--picture``: two drawn maps with a skipped band (a mesa of band 4 on a band-2 plain, a
band-1 canyon cut into a band-3 plateau), hillshaded at the typical pixel size and at 30 m,
with sigma 0 and each other sigma, enlarged around the cliff.
"""

from __future__ import annotations

import argparse

import numpy as np

from terrasketch.evaluate.run import evaluate_model
from terrasketch.pipeline import TerrainPipeline
from terrasketch.render import grid, hillshade, save_png
from terrasketch.sketch.encoding import encode_map
from terrasketch.train.loop import resolve_dataset

METRICS = ("rmse_255", "band_agreement", "sketch_f1", "slope_err_deg", "roughness",
           "ridge_share_one_band", "valley_share_one_band")


def drawn_cliffs(size: int = 192) -> list[tuple[str, np.ndarray, tuple[slice, slice]]]:
    """Two drawings with a skipped band, and the window of each to enlarge."""
    yy, xx = np.mgrid[:size, :size]
    none = np.zeros((size, size), bool)
    mesa = np.ones((size, size), np.int8)
    mesa[np.hypot(yy - 96, xx - 90) < 50 + 8 * np.sin(3 * np.arctan2(yy - 96, xx - 90))] = 3
    plateau = np.full((size, size), 2, np.int8)
    path = size / 2 + 25 * np.sin(yy / 30.0)
    plateau[np.abs(xx - path) < 12] = 0
    return [("mesa: band 4 on band 2", encode_map(mesa, none, none), (slice(56, 136), slice(20, 100))),
            ("canyon: band 1 in band 3", encode_map(plateau, none, none), (slice(56, 136), slice(56, 136)))]


def _enlarged(h: np.ndarray, window, k: int = 3) -> np.ndarray:
    img = np.asarray(hillshade(h))[window]
    return np.kron(img, np.ones((k, k, 1) if img.ndim == 3 else (k, k), np.uint8))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--model", default=None, help="model folder (default: the shipped model)")
    ap.add_argument("--sigmas", type=float, nargs="+", default=[0.0, 0.5, 0.7, 1.0])
    ap.add_argument("--picture", default=None, metavar="PNG")
    a = ap.parse_args()
    pipe = TerrainPipeline.from_pretrained(a.model)
    if not hasattr(pipe.runtime, "wall_sigma"):
        raise SystemExit(f"this model ({pipe.kind}) places no heights in bands: it has no walls to soften")
    sigmas = sorted(set(a.sigmas) | {0.0})
    dataset = resolve_dataset("default", pipe.size)
    rows = {}
    for s in sigmas:
        pipe.runtime.wall_sigma = s
        rows[s] = evaluate_model(pipe, dataset, split="val", progress=False)
    base = np.array([r["rmse_255"] for r in rows[0.0]])
    print(f"| sigma (px) | {' | '.join(METRICS)} | RMSE against sigma 0, paired (95 % CI) |")
    print("|---" * (len(METRICS) + 2) + "|")
    rng = np.random.default_rng(0)
    for s in sigmas:
        means = [np.nanmean([r[m] for r in rows[s]]) for m in METRICS]
        d = np.array([r["rmse_255"] for r in rows[s]]) - base
        boot = [d[rng.integers(0, d.size, d.size)].mean() for _ in range(2000)]
        paired = "" if s == 0 else f"{d.mean():+.4f} [{np.percentile(boot, 2.5):+.4f}, {np.percentile(boot, 97.5):+.4f}]"
        print(f"| {s:g} | " + " | ".join(f"{v:.4f}" for v in means) + f" | {paired} |")
    if len(sigmas) > 1:
        changed = np.array([r["rmse_255"] for r in rows[sigmas[1]]]) != base
        print(f"\n{len(base)} validation patches; {changed.mean():.0%} of them have a wall (their terrain "
              f"changes at sigma {sigmas[1]:g})")
    if a.picture:
        cells, labels = [], []
        for name, m, window in drawn_cliffs():
            for px in (None, 30.0):
                cells.append(np.kron(m[window], np.ones((3, 3, 1), np.uint8)))
                labels.append(f"{name}, {'typical' if px is None else f'{px:g} m'} pixels")
                for s in sigmas:
                    pipe.runtime.wall_sigma = s
                    cells.append(_enlarged(pipe.generate(m, pixel_size=px).height, window))
                    labels.append("every pixel in its band" if s == 0 else f"walls, sigma {s:g} px")
        save_png(a.picture, grid(cells, len(sigmas) + 1, labels))
        print(f"wrote {a.picture}")


if __name__ == "__main__":
    main()
