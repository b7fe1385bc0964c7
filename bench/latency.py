"""Map -> DEM latency at batch 1 (the interactive path), median of repeated runs.

    python bench/latency.py [--repeats 50] [--system-malloc]

Rows: the shipped model (``TerrainPipeline.generate`` on a real map from the test fixture:
the map read as the model reads it, encode, decode, terrain, back to 0..1), where those
milliseconds go (the default kind's steps, each timed alone: the map prepared, stage 1's
encoder and decoder, the generator's guide, the generator, the result's normalisation; the
rest is the glue between them, and what a step timed alone keeps in cache), the same on a
1024 x 1024 map (one pass for the default model), and the paper-256 architecture
(full width, 256 px; untrained weights, same compute) for comparison.
Run on an otherwise idle machine: the figure is only as quiet as the machine.
Runs with malloc set as the `terrasketch` command sets it (`terrasketch.heap`); `--system-malloc`
leaves it as a plain Python process has it.
"""

from __future__ import annotations

import sys

from terrasketch.heap import keep_freed_memory

if "--system-malloc" not in sys.argv:   # as the `terrasketch` command (and so the app) runs, set before
    keep_freed_memory()                # numpy and torch start threads (terrasketch/heap.py)

import argparse
import statistics
import time
from pathlib import Path

import torch

from terrasketch import TerrainPipeline
from terrasketch.geo import read_dem
from terrasketch.geo.windows import centre_square, resize_dem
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


def steps(pipe, topo, repeats: int) -> dict[str, float]:
    """Median ms of each step of the default kind's ``generate`` at z = mu, each run alone on
    the inputs the step before made (``SpatialRuntime.decode``'s order)."""
    import torch.nn.functional as F

    from terrasketch.kinds.spatial import band_argmax, fractions, split_map
    rt = pipe.runtime
    x = rt._padded([rt.prepare(topo)])
    z = rt.encode([rt.prepare(topo)])[0]
    mu = z[:, :rt.map_channels]
    v = F.pixel_unshuffle(z[:, rt.map_channels:], rt.pack)
    with torch.inference_mode():
        soft = rt.vae.decode_map(mu)
        idx = band_argmax(soft, rt.bands)
        guide = fractions(soft, rt.bands, rt.guide, idx)
        band = idx[:, None].to(soft.dtype)
    h, recon = rt.decode(z)
    with torch.inference_mode():
        return {"map prepared": median_ms(lambda: rt._padded([rt.prepare(topo)]), repeats),
                "stage 1 encoder": median_ms(lambda: rt.vae.encode(rt.vae.features(*split_map(x, rt.bands))), repeats),
                "stage 1 decoder": median_ms(lambda: rt.vae.decode_map(mu), repeats),
                "guide": median_ms(lambda: fractions(soft, rt.bands, rt.guide, idx), repeats),
                "generator": median_ms(lambda: rt.generator(soft, guide, v, band), repeats),
                "normalised": median_ms(lambda: pipe._result(h[0], topo.shape[:2], recon[0]), repeats)}


def big_map(topo, n: int):
    """A real map tiled up to n x n (mirrored, so it stays continuous)."""
    import numpy as np
    reps = -(-n // topo.shape[0])
    row = np.concatenate([topo if i % 2 == 0 else topo[:, ::-1] for i in range(reps)], axis=1)
    full = np.concatenate([row if i % 2 == 0 else row[::-1] for i in range(reps)], axis=0)
    return np.ascontiguousarray(full[:n, :n])


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=50)
    ap.add_argument("--system-malloc", action="store_true",
                    help="leave malloc as it is (the figures of a plain Python process, not the app's)")
    a = ap.parse_args()
    print(f"torch {torch.__version__}, {torch.get_num_threads()} threads")
    pipe = TerrainPipeline.from_pretrained()
    dem = resize_dem(centre_square(read_dem(FIXTURE)), pipe.size, pipe.size)
    topo = extract_map(dem)
    total = median_ms(lambda: pipe.generate(topo), a.repeats)
    print(f"shipped model ({pipe.kind}), {pipe.size} px, generate(map): {total:.1f} ms")
    if pipe.kind == "spatial":
        parts = steps(pipe, topo, a.repeats)
        print("  of which: " + ", ".join(f"{k} {v:.1f}" for k, v in parts.items())
              + f"; the rest (glue, and what a step timed alone keeps in cache) {total - sum(parts.values()):.1f} ms")
    large = big_map(topo, 1024)
    print(f"shipped model, 1024 x 1024 map, generate(map): "
          f"{median_ms(lambda: pipe.generate(large), max(3, a.repeats // 10)):.0f} ms")
    vae = TopoVAE(VAEConfig(image_size=256)).eval()
    g = UNetGenerator(UNetConfig(image_size=256)).eval()
    print(f"paper-256 architecture (width 1.0), networks only: "
          f"{median_ms(networks(vae, g, 256), max(5, a.repeats // 5)):.1f} ms")


if __name__ == "__main__":
    main()
