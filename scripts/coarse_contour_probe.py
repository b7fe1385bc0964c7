"""What making the guide's contour interpolation on every other pixel (maps over
``contour.COARSE_SIDE`` px, ``contour.ContourBase``) changes in the terrain of large maps.

    python scripts/coarse_contour_probe.py [--sizes 1024 2048] [--model DIR]

Each map is generated whole twice: as shipped (the contour from every other pixel) and with the
contour made pixel for pixel (the threshold out of reach). The maps: three of the app's real
held-out patches enlarged to the size as the page enlarges them (nearest), and three GLOBE
crops of that size extracted at their own resolution (1 km cells: the map ``terrasketch extract
globe --crop ROW,COL,SIZE`` writes). Prints, heights 0..255, the RMSE between the two terrains,
their mean, 99th-percentile and largest difference, the time of each pass, and for the GLOBE
crops each terrain's RMSE against the crop's own heights (min-max normalised over its valid
pixels).
"""

from __future__ import annotations

import argparse
import dataclasses
import time

import numpy as np
from PIL import Image

from terrasketch.app.context import SAMPLES
from terrasketch.data.catalog import load_source
from terrasketch.pipeline import TerrainPipeline
from terrasketch.sketch import extract_map

#: app patches enlarged, and GLOBE crops (row, column of the top-left corner): mountains, all land
PATCHES = (0, 3, 7)
CROPS = ((1300, 8700), (600, 7000), (2000, 3500))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[1024, 2048])
    ap.add_argument("--model", default=None, help="model folder (default: the shipped model)")
    a = ap.parse_args()
    pipe = TerrainPipeline.from_pretrained(a.model)
    rt = pipe.runtime
    rules = {"exact": dataclasses.replace(rt.guide, coarse_side=10 ** 9), "coarse": rt.guide}
    patches = np.load(SAMPLES)["maps"]
    globe = load_source("globe", quiet=True)
    for size in a.sizes:
        cases = [(f"app patch {i}, enlarged", np.asarray(Image.fromarray(patches[i]).resize((size, size), Image.NEAREST)),
                  None) for i in PATCHES]
        for r, c in CROPS:
            crop = globe.window(r, c, size, size)
            truth = np.where(crop.valid, crop.elevation, np.nan).astype(np.float64)
            truth = (truth - np.nanmin(truth)) / (np.nanmax(truth) - np.nanmin(truth))
            cases.append((f"GLOBE crop at {r}, {c}", extract_map(crop), truth))
        print(f"{size} px: RMSE between the two / mean / p99 / largest difference (0..255); pass: exact, coarse")
        for name, m, truth in cases:
            h, ms = {}, {}
            for key, rule in rules.items():
                rt.guide = rule
                t0 = time.perf_counter()
                h[key] = pipe.generate(m).height
                ms[key] = (time.perf_counter() - t0) * 1e3
            rt.guide = rules["coarse"]
            d = np.abs(h["coarse"] - h["exact"]) * 255
            line = (f"  {name:26s} {np.sqrt((d ** 2).mean()):5.2f} / {d.mean():4.2f} / {np.percentile(d, 99):5.2f} / "
                    f"{d.max():5.1f}   pass {ms['exact']:6.0f} / {ms['coarse']:6.0f} ms")
            if truth is not None:
                err = {k: float(np.sqrt(np.nanmean((v - truth) ** 2)) * 255) for k, v in h.items()}
                line += f"   against its heights: exact {err['exact']:.2f}, coarse {err['coarse']:.2f}"
            print(line)


if __name__ == "__main__":
    main()
