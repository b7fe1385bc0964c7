"""Where the default model's texture goes: EMA blends and the texture noise (docs/results.md).

    python scripts/texture_probe.py RUN -o out/texture [--shares 0.5 0.8] [--plains shipped "blend 0"]

From a finished run of the default kind (its last checkpoint), writes one model folder per
share ``a`` whose generator is ``(1 - a) * EMA + a * last step`` (BatchNorm statistics: the
last step's, which the EMA copies anyway), and ``texture.png``: zoomed hillshades of two
held-out test maps (the truth, the shipped model, each blend) and of single valleys on plain
fields with the texture noise as trained and switched off (for the shipped model, or for each
model named by ``--plains``), with the mean |second difference| of each plain field printed.
Score a folder with
``terrasketch evaluate --model out/texture/blend-0.5 --split val``.
"""

from __future__ import annotations

import argparse
import copy
import json
import shutil
from pathlib import Path

import numpy as np
import torch
from PIL import Image

import terrasketch.models.band_generator as band_generator
from terrasketch.data.store import DatasetStore
from terrasketch.evaluate.handdrawn import single_stroke_map
from terrasketch.evaluate.metrics import minmax01
from terrasketch.kinds import get_kind
from terrasketch.models.io import save_model
from terrasketch.pipeline import TerrainPipeline, shipped_model_dir
from terrasketch.render import grid, hillshade, save_png
from terrasketch.train.checkpoint import load_state
from terrasketch.train.config import config_from_dict
from terrasketch.train.loop import resolve_dataset


@torch.no_grad()
def blend(ema: torch.nn.Module, last: torch.nn.Module, share: float) -> torch.nn.Module:
    out = copy.deepcopy(ema)
    for po, pe, pl in zip(out.parameters(), ema.parameters(), last.parameters()):
        po.copy_(pe.lerp(pl, share))
    for bo, bl in zip(out.buffers(), last.buffers()):
        bo.copy_(bl)
    return out


def zoom(h: np.ndarray, relief: float, box=slice(None)) -> np.ndarray:
    return np.asarray(Image.fromarray(hillshade(h[box] * relief)).resize((256, 256), Image.NEAREST))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("run", type=Path)
    ap.add_argument("-o", "--out", type=Path, required=True)
    ap.add_argument("--shares", type=float, nargs="+", default=[0.5, 0.8])
    ap.add_argument("--plains", nargs="+", default=["shipped"],
                    help='the models whose single valleys are shown: "shipped" or "blend A"')
    a = ap.parse_args()
    state = load_state(a.run)
    cfg = config_from_dict(state["config"], str(a.run))
    nets = get_kind(cfg.kind)(cfg).build()
    for name in ("g", "g_ema"):
        nets[name].load_state_dict(state["models"][name])
    shipped = shipped_model_dir()
    extra = json.loads((shipped / "generator" / "config.json").read_text())["extra"]
    pipes = {"shipped": TerrainPipeline.from_pretrained(shipped)}
    for share in a.shares:
        folder = a.out / f"blend-{share:g}"
        if folder.exists():
            shutil.rmtree(folder)
        shutil.copytree(shipped, folder, ignore=shutil.ignore_patterns("generator", "*.md", "*.csv"))
        save_model(blend(nets["g_ema"], nets["g"], share), folder / "generator", extra=extra)
        pipes[f"blend {share:g}"] = TerrainPipeline.from_pretrained(folder)
        print(f"wrote {folder}")

    store = DatasetStore(resolve_dataset(cfg.dataset, cfg.image_size))
    recs = store.records("test")
    cells, labels = [], []
    corner = (slice(0, 64), slice(64, 128))
    for i in (5, 150):
        topo, elev = store.pair(recs[i])
        cells.append(zoom(minmax01(elev), 2000, corner))
        labels.append(f"test map {i}: real")
        for name, p in pipes.items():
            cells.append(zoom(p.generate(topo).height, 2000, corner))
            labels.append(name)
    rng = np.random.default_rng(3)
    plains = [single_stroke_map(128, "valley", rng, band=b) for b in (0, 1)]
    fixed = band_generator._fixed_field
    unknown = [n for n in a.plains if n not in pipes]
    if unknown:
        raise SystemExit(f"--plains: no model {unknown[0]!r}; choose from {', '.join(pipes)}")
    for name in a.plains:
        for scale, label in ((1.0, "noise as trained"), (0.0, "noise off")):
            band_generator._fixed_field = lambda c, h, w, seed, s=scale: fixed(c, h, w, seed) * s
            for k, m in enumerate(plains):
                h = pipes[name].generate(m).height
                d2 = float(np.abs(np.diff(h, 2, axis=0)).mean())
                print(f"{name}, valley, band {k + 1}, {label}: mean |second difference| down the rows {d2:.3f}")
                cells.append(zoom(h, 300))
                labels.append(f"{'' if name == 'shipped' else name + ', '}valley, band {k + 1}, {label}")
        band_generator._fixed_field = fixed
    path = save_png(a.out / "texture.png", grid(cells, len(pipes) + 1, labels))
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
