"""Map extraction speed and stroke coverage on real GLOBE patches.

    python bench/extract_speed.py [--patches 60] [--repeats 5]

Prints, for 128 and 256 px patches of the packaged GLOBE tile (fetched on first use):
median patches per second of one process (over ``--repeats`` runs of ``--patches`` patches;
``data build`` runs one such process per core), and the median / 10th / 90th percentile of
the ridge (R) and valley (B) coverage on mountainous patches (relief >= 1500 m).
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

from terrasketch.data.catalog import load_source
from terrasketch.sketch import BAND, RIDGE, VALLEY, extract_map


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--patches", type=int, default=60)
    ap.add_argument("--repeats", type=int, default=5)
    a = ap.parse_args()
    dem = load_source("globe")
    rng = np.random.default_rng(0)
    for size in (128, 256):
        patches = []
        while len(patches) < a.patches:
            r, c = rng.integers(0, dem.shape[0] - size), rng.integers(0, dem.shape[1] - size)
            p = dem.window(int(r), int(c), size, size)
            if p.valid.all():
                lo, hi = p.elevation_range()
                if hi - lo >= 1500:
                    patches.append(p)
        extract_map(patches[0])  # warm-up (numba cache load)
        rates, cover = [], []
        for _ in range(a.repeats):
            t = time.perf_counter()
            maps = [extract_map(p) for p in patches]
            rates.append(len(patches) / (time.perf_counter() - t))
        for m in maps:
            cover.append(((m[..., RIDGE] > 0).mean() * 100, (m[..., VALLEY] > 0).mean() * 100))
        cov = np.array(cover)
        print(f"{size} px: {statistics.median(rates):6.1f} patches/s per process "
              f"(median of {a.repeats} x {len(patches)}); "
              f"R cover {np.median(cov[:, 0]):.1f} % (p10 {np.percentile(cov[:, 0], 10):.1f}, "
              f"p90 {np.percentile(cov[:, 0], 90):.1f}), "
              f"B cover {np.median(cov[:, 1]):.1f} % (p10 {np.percentile(cov[:, 1], 10):.1f}, "
              f"p90 {np.percentile(cov[:, 1], 90):.1f})")
        assert maps[0][..., BAND].min() > 0


if __name__ == "__main__":
    main()
