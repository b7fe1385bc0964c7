"""Training throughput per stage, samples per second, for a config (default cpu-128).

    python bench/train_throughput.py [--config cpu-128] [--steps 10] [--bf16]

Times ``--steps`` optimisation steps of each stage at the config's batch size on random
inputs of the right shape (compute does not depend on the values), median step time.
"""

from __future__ import annotations

import argparse
import contextlib
import statistics
import time

import torch

from terrasketch.models import dem_to_signed, gan_step, vae_loss
from terrasketch.train.config import load_config
from terrasketch.train.loop import build_models, build_optimisers, vae_condition


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--config", default="cpu-128")
    ap.add_argument("--steps", type=int, default=10)
    ap.add_argument("--bf16", action="store_true")
    a = ap.parse_args()
    cfg = load_config(a.config)
    torch.manual_seed(0)
    nets = build_models(cfg)
    vae, g, d = nets["vae"], nets["g"], nets["d"]
    opts, _ = build_optimisers(cfg, nets)
    s = cfg.image_size
    ctx = (lambda: torch.autocast("cpu", dtype=torch.bfloat16)) if a.bf16 else contextlib.nullcontext

    def vae_step(bs):
        maps = (torch.rand(bs, 3, s, s) > 0.5).float()
        with ctx():
            logits, mu, logvar = vae(maps, return_logits=True)
        loss = vae_loss(logits.float(), maps, mu.float(), logvar.float(), reduction="mean")["total"]
        opts["vae"].zero_grad()
        loss.backward()
        opts["vae"].step()

    def gan(bs):
        maps = torch.rand(bs, 3, s, s)
        with ctx():
            gan_step(g, d, opts["g"], opts["d"], vae_condition(vae, maps), dem_to_signed(torch.rand(bs, 1, s, s)))

    for name, fn, bs in (("vae", vae_step, cfg.vae.batch_size), ("gan", gan, cfg.gan.batch_size)):
        vae.train() if name == "vae" else vae.eval()
        fn(bs)
        times = []
        for _ in range(a.steps):
            t = time.perf_counter()
            fn(bs)
            times.append(time.perf_counter() - t)
        med = statistics.median(times)
        print(f"{cfg.name} {name}: {bs / med:.1f} samples/s (batch {bs}, median of {a.steps} steps"
              f"{', bf16' if a.bf16 else ''})")


if __name__ == "__main__":
    main()
