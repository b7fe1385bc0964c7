"""Map -> DEM latency at batch 1 (the interactive path), median of repeated runs.

    python bench/latency.py [--repeats 50]

Rows: the shipped model (``TerrainPipeline.generate`` on a real map from the test fixture:
map resizing, VAE encode + decode, U-Net, resize back), its network part alone, and the
paper-256 architecture (full width, 256 px; untrained weights, same compute) for comparison.
Run on an otherwise idle machine: the figure is only as quiet as the machine.
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

import torch

from terrasketch import TerrainPipeline
from terrasketch.geo import read_dem
from terrasketch.geo.tiling import centre_square, resize_dem
from terrasketch.models import TopoVAE, UNetConfig, UNetGenerator, VAEConfig
from terrasketch.sketch import extract_map

FIXTURE = Path(__file__).resolve().parents[1] / "tests" / "fixtures" / "srtm_tamalpais.tif"


def median_ms(fn, repeats: int) -> float:
    for _ in range(3):
        fn()
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        times.append((time.perf_counter() - t) * 1000)
    return statistics.median(times)


def networks(vae, g, size: int):
    x = torch.rand(1, 3, size, size)

    @torch.inference_mode()
    def fn():
        return g(vae.decode(vae.encode(x)[0]))
    return fn


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=50)
    a = ap.parse_args()
    print(f"torch {torch.__version__}, {torch.get_num_threads()} threads")
    pipe = TerrainPipeline.from_pretrained()
    dem = resize_dem(centre_square(read_dem(FIXTURE)), pipe.size, pipe.size)
    topo = extract_map(dem)
    print(f"shipped model, {pipe.size} px, generate(map): {median_ms(lambda: pipe.generate(topo), a.repeats):.1f} ms")
    print(f"shipped model, {pipe.size} px, networks only: "
          f"{median_ms(networks(pipe.vae, pipe.generator, pipe.size), a.repeats):.1f} ms")
    vae = TopoVAE(VAEConfig(image_size=256)).eval()
    g = UNetGenerator(UNetConfig(image_size=256)).eval()
    print(f"paper-256 architecture (width 1.0), networks only: "
          f"{median_ms(networks(vae, g, 256), max(5, a.repeats // 5)):.1f} ms")


if __name__ == "__main__":
    main()
