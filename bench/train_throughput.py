"""Training throughput per stage, samples per second, for a config (default spatial-128).

    python bench/train_throughput.py [--config spatial-128] [--steps 10] [--bf16] [--device cpu]

Runs the kind's real training step (:meth:`terrasketch.kinds.base.Kind.train_epoch`) on
``--steps`` batches of the config's dataset at its batch size, augmentation included, after
one warm-up batch, and reports the median of three such runs per stage.
"""

from __future__ import annotations

import argparse
import statistics
import time

import torch

from terrasketch.kinds import get_kind
from terrasketch.train.config import load_config
from terrasketch.train.loop import _loader, resolve_dataset, resolve_device


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--config", default="spatial-128")
    ap.add_argument("--steps", type=int, default=10)
    ap.add_argument("--bf16", action="store_true")
    ap.add_argument("--device", default="cpu")
    a = ap.parse_args()
    cfg = load_config(a.config)
    cfg.bf16 = a.bf16 or cfg.bf16
    dev = resolve_device(a.device)
    kind = get_kind(cfg.kind)(cfg, dev)
    torch.manual_seed(0)
    nets = {k: m.to(dev) for k, m in kind.build().items()}
    opts, _ = kind.optimisers(nets)
    root = resolve_dataset(cfg.dataset, cfg.image_size)
    print(f"{cfg.name} ({cfg.kind}) on {dev}, torch {torch.__version__}, {torch.get_num_threads()} threads")
    for stage in kind.stages:
        s = cfg.section(stage)
        ds = kind.dataset(root, "train", stage)
        times = []
        for rep in range(3):
            s.max_steps_per_epoch = 1
            kind.train_epoch(stage, nets, _loader(ds, s.batch_size, rep, True), opts)   # warm-up
            s.max_steps_per_epoch = a.steps
            t = time.perf_counter()
            kind.train_epoch(stage, nets, _loader(ds, s.batch_size, rep, True), opts)
            times.append(time.perf_counter() - t)
        med = statistics.median(times)
        print(f"{stage}: {a.steps * s.batch_size / med:.1f} samples/s (batch {s.batch_size}, {a.steps} steps, "
              f"median of 3{', bf16' if cfg.bf16 else ''}); an epoch of {len(ds)} patches: "
              f"{len(ds) / (a.steps * s.batch_size / med) / 60:.1f} min")


if __name__ == "__main__":
    main()
