"""Terrains larger than the model's patch: time, seams and memory of large-map generation.

    python bench/tiled.py [--sizes 1024x1024 2048x2048 1024x2048] [--repeats 3] [--figure PNG]
                          [--model DIR] [--system-malloc]

The shipped model takes a large map in one pass (fully convolutional); a patch model
(``--model`` the paper's ``src/terrasketch/weights/cpu-128``) tiles it.
Maps are the topographic maps of real GLOBE terrain (Himalaya, 900 m pixels), extracted at
each size. For each: the median time of ``TerrainPipeline.generate``, the
peak of array memory during one more (untimed) run, traced by ``tracemalloc`` (numpy
reports its buffers there; torch's per-batch activations are not included), and the
**seam ratio** (mean gradient on tile
borders over the mean gradient elsewhere: 1.0 = borders look like any other pixel). The
baseline is naive tiling (tiles side by side, no overlap or alignment, each tile's own
0..1 heights), which shows what a seam scores. ``--figure`` saves, for the first size, the
map beside the hillshades of the tiled terrain and of the naive tiling.
Runs with malloc set as the `terrasketch` command sets it (`terrasketch.heap`); `--system-malloc`
leaves it as a plain Python process has it.
"""

from __future__ import annotations

import sys

from terrasketch.heap import keep_freed_memory

if "--system-malloc" not in sys.argv:   # as the `terrasketch` command (and so the app) runs, set before
    keep_freed_memory()                # numpy and torch start threads (terrasketch/heap.py)

import argparse
import time
import tracemalloc

import numpy as np

from terrasketch.data.catalog import resolve_dem
from terrasketch.geo import Dem
from terrasketch.mosaic import TileParams, seam_ratio
from terrasketch.pipeline import TerrainPipeline
from terrasketch.render import hillshade, save_png, side_by_side
from terrasketch.sketch import extract_map


def naive(pipe: TerrainPipeline, topo: np.ndarray) -> np.ndarray:
    S = pipe.size
    H, W = topo.shape[:2]
    out = np.zeros((H // S * S, W // S * S), np.float32)
    for y in range(0, out.shape[0], S):
        row = [pipe.prepare(topo[y:y + S, x:x + S]) for x in range(0, out.shape[1], S)]
        hs = pipe.heights(row)
        for i, h in enumerate(hs):
            out[y:y + S, i * S:(i + 1) * S] = h
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", nargs="+", default=["1024x1024", "2048x2048", "1024x2048"])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--figure", metavar="PNG", help="save map | tiled | naive for the first size")
    ap.add_argument("--model", help="model folder (default: the shipped model)")
    ap.add_argument("--system-malloc", action="store_true",
                    help="leave malloc as it is (the figures of a plain Python process, not the app's)")
    a = ap.parse_args()
    globe = resolve_dem("globe")
    pipe = TerrainPipeline.from_pretrained(a.model)
    warm = np.zeros((256, 256, 3), np.uint8)
    warm[..., 1] = 63                  # a plain field of band 1
    pipe.generate(warm)   # warm-up
    S = pipe.size
    ov = int(round(TileParams().overlap_fraction * S))
    one_pass = pipe.runtime.fully_convolutional
    print(f"model {pipe.folder.name} ({pipe.kind}), " + ("one pass at any size" if one_pass else
          f"{S} px tiles, overlap {ov} px") + "; seam ratio (on the patch grid) 1.0 = no visible borders")
    print(f"{'map (HxW)':>11} {'tiles':>6} {'time median':>12} {'px/s':>10} {'seam ratio':>11} "
          f"{'naive tiling':>13} {'array peak':>11} {'output':>8}")
    for spec in a.sizes:
        h, w = (int(v) for v in spec.split("x"))
        y0, x0 = 1100, 8600   # Himalaya / Karakoram in the GLOBE tile
        e, v = globe.elevation[y0:y0 + h, x0:x0 + w], globe.valid[y0:y0 + h, x0:x0 + w]
        topo = extract_map(Dem.from_array(e, v, pixel_size=900.0))
        times = []
        for _ in range(a.repeats):
            t0 = time.perf_counter()
            result = pipe.generate(topo)
            times.append(time.perf_counter() - t0)
        n_tiles = (1, 1) if one_pass else (len(range(0, h - S, S - ov)) + 1, len(range(0, w - S, S - ov)) + 1)
        tracemalloc.start()
        pipe.generate(topo)
        peak = tracemalloc.get_traced_memory()[1] / 2**20
        tracemalloc.stop()
        seam = seam_ratio(result.height, S, ov)
        flat = naive(pipe, topo)
        base = seam_ratio(flat, S, 0)
        t = float(np.median(times))
        print(f"{spec:>11} {n_tiles[0] * n_tiles[1]:>6} {t:>10.2f} s {h * w / t:>10.0f} {seam:>11.3f} "
              f"{base:>13.3f} {peak:>8.0f} MB {h * w * 4 / 2**20:>5.0f} MB")
        if a.figure and spec == a.sizes[0]:
            k = max(1, max(h, w) // 512)
            cells = [topo[::k, ::k], hillshade(result.height[::k, ::k] * 6000, None, (900.0 * k,) * 2),
                     hillshade(flat[::k, ::k] * 6000, None, (900.0 * k,) * 2)]
            save_png(a.figure, side_by_side(cells))
            print(f"wrote {a.figure} (every {k}th pixel)")


if __name__ == "__main__":
    main()
