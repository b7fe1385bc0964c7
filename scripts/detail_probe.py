"""The roughness the default model's network leaves out, by local slope, and the inference
texture that puts it back (``BandGeneratorConfig.detail``; docs/results.md).

    python scripts/detail_probe.py -o out/detail [--model FOLDER] [--split train] [--every 9]
                                   [--limit 380] [--details 0.1 0.2] [--picture-split val]

Part 1, on every ``--every``-th patch of ``--split`` (the training split by default: what the
texture's rule was read from), with the model's texture switched off: each 8 x 8 cell's
roughness (mean |Laplacian|, ``local_roughness``) of the real terrain and of the model's, by
tenths of the model's local slope, and what is missing, ``sqrt(real^2 - model^2)`` (the grain
that, added independently, would make up the difference).

Part 2: writes one model folder per ``--details`` value (the model with that amplitude) and
``detail.png``: zoomed hillshades of four ``--picture-split`` maps (the truth, the model with
the texture off, each amplitude) and of a single ridge and a single valley on plain fields.
Score a folder with ``terrasketch evaluate --model out/detail/detail-0.1 --split val``.
"""

from __future__ import annotations

import argparse
import json
import shutil
from pathlib import Path

import numpy as np
import torch
import torch.nn.functional as F
from PIL import Image

from terrasketch.data.store import DatasetStore
from terrasketch.evaluate.handdrawn import single_stroke_map
from terrasketch.evaluate.metrics import minmax01
from terrasketch.models.band_generator import local_roughness, local_slope
from terrasketch.pipeline import TerrainPipeline, shipped_model_dir
from terrasketch.render import grid, hillshade, save_png
from terrasketch.train.loop import resolve_dataset


def with_detail(folder: Path, out: Path, detail: float) -> Path:
    """A copy of ``folder`` whose generator adds the texture at amplitude ``detail``."""
    if out.exists():
        shutil.rmtree(out)
    shutil.copytree(folder, out)
    meta_path = out / "generator" / "config.json"
    meta = json.loads(meta_path.read_text())
    meta["config"]["detail"] = detail
    meta_path.write_text(json.dumps(meta, indent=1) + "\n")
    return out


def cell_slope(h: torch.Tensor, cell: int = 8) -> torch.Tensor:
    """Mean slope (the texture's ``local_slope``) over the cells of ``local_roughness``
    (interior pixels)."""
    return F.avg_pool2d(local_slope(h)[..., 1:-1, 1:-1], cell, cell, ceil_mode=True)


def zoom(h: np.ndarray, relief: float = 1400.0) -> np.ndarray:
    return np.asarray(Image.fromarray(hillshade(h * relief)).resize((256, 256), Image.NEAREST))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("-o", "--out", type=Path, required=True)
    ap.add_argument("--model", type=Path, default=None, help="model folder (default: the shipped model)")
    ap.add_argument("--split", default="train")
    ap.add_argument("--every", type=int, default=9)
    ap.add_argument("--limit", type=int, default=380)
    ap.add_argument("--details", type=float, nargs="+", default=[0.1, 0.2])
    ap.add_argument("--picture-split", default="val")
    a = ap.parse_args()
    a.out.mkdir(parents=True, exist_ok=True)
    folder = a.model or shipped_model_dir()
    off = TerrainPipeline.from_pretrained(with_detail(folder, a.out / "detail-0", 0.0))
    store = DatasetStore(resolve_dataset("default", off.size))

    recs = store.records(a.split)[::a.every][:a.limit]
    pairs = [store.pair(r) for r in recs]
    pred = torch.from_numpy(np.stack(off.heights([m for m, _ in pairs]))).float()[:, None]
    true = torch.from_numpy(np.stack([minmax01(t) for _, t in pairs])).float()[:, None]
    rt, rp, s = (x.flatten().numpy() for x in (local_roughness(true), local_roughness(pred), cell_slope(pred)))
    print(f"{len(recs)} {a.split} patches, texture off: roughness real {rt.mean():.4f}, model {rp.mean():.4f}")
    print("| model's slope | real roughness | model's | ratio | missing |\n|---|---|---|---|---|")
    edges = np.quantile(s, np.linspace(0, 1, 11))
    for lo, hi in zip(edges[:-1], edges[1:]):
        sel = (s >= lo) & (s <= hi)
        t, p = rt[sel].mean(), rp[sel].mean()
        print(f"| {lo:.4f}-{hi:.4f} | {t:.4f} | {p:.4f} | {p / t:.2f} | {np.sqrt(max(t * t - p * p, 0)):.4f} |")

    pipes = [("off", off)] + [(f"detail {d:g}", TerrainPipeline.from_pretrained(
        with_detail(folder, a.out / f"detail-{d:g}", d))) for d in a.details]
    pics = [store.pair(r) for r in store.records(a.picture_split)[5::30][:4]]
    plains = [single_stroke_map(off.size, kind, np.random.default_rng(i)) for i, kind in enumerate(("ridge", "valley"))]
    cells, labels = [], []
    for m, t in pics:
        cells.append(zoom(minmax01(t)))
        labels.append("real")
        for name, pipe in pipes:
            cells.append(zoom(pipe.heights([m])[0]))
            labels.append(name)
    for m in plains:
        cells.append(np.full_like(cells[0], 255))
        labels.append("")
        for name, pipe in pipes:
            cells.append(zoom(pipe.heights([m])[0], 400.0))
            labels.append(name)
    save_png(a.out / "detail.png", grid(cells, len(pipes) + 1, labels))
    print(f"wrote {a.out / 'detail.png'} and the model folders in {a.out}")


if __name__ == "__main__":
    main()
