"""Training both stages: plain functions per epoch, and ``run`` tying them together.

Stage 1 trains the VAE on the maps (BCE(G) + alpha*(BCE(R)+BCE(B)) + gamma*KL, Adam,
exponential LR decay per epoch).  Stage 2 trains pix2pix on the **frozen** VAE's
``decode(mu)`` of each map, with :func:`terrasketch.models.gan_step` (adversarial + L1).

A run folder holds ``config.json``, ``checkpoint.pt`` (every epoch, atomic),
``vae_log.csv`` / ``gan_log.csv`` (every loss, every epoch), ``val/*.png`` grids
(map | VAE reconstruction | generated | truth, hillshaded) and ``model/``, the current
self-describing pipeline folder (updated every epoch, so the newest model is always usable).

Multi-process training uses PyTorch's DDP when started by ``torchrun`` (gloo on CPU, NCCL on
GPUs): each process sees ``batch_size / world_size`` samples of a DistributedSampler; rank 0
writes files.
"""

from __future__ import annotations

import contextlib
import csv
import io
import os
import time
from pathlib import Path

import numpy as np
import torch
import torch.distributed as dist
from torch.nn.parallel import DistributedDataParallel as DDP
from torch.utils.data import DataLoader, RandomSampler
from torch.utils.data.distributed import DistributedSampler
from tqdm import tqdm

from terrasketch.atomic import write_bytes, write_json
from terrasketch.data.dataset import PairDataset
from terrasketch.errors import TerrasketchError
from terrasketch.models import (PatchConfig, PatchDiscriminator, TopoVAE, UNetConfig,
                                UNetGenerator, VAEConfig, dem_to_signed, gan_step, save_model,
                                signed_to_dem, vae_dem_loss, vae_loss)
from terrasketch.models.io import unwrap
from terrasketch.render import grid, hillshade, save_png
from terrasketch.train.checkpoint import load_state, save_state
from terrasketch.train.config import TrainConfig

STAGES = ("vae", "gan")


def epoch_seed(seed: int, stage: str, epoch: int) -> int:
    return seed * 1_000_003 + STAGES.index(stage) * 10_007 + epoch


# --------------------------------------------------------------------------- setup

def build_models(cfg: TrainConfig) -> dict:
    """The networks a config trains: ``vae``, ``g``, ``d`` always (in this order, so the
    random initialisation is the same for every variant), ``dd`` (the second, DEM-emitting
    VAE) for the two-VAEs ablation."""
    vae_cfg = VAEConfig(image_size=cfg.image_size, width=cfg.vae.width, latent_dim=cfg.vae.latent_dim,
                        out_channels=1 if cfg.vae.target == "dem" else 3)
    nets = {"vae": TopoVAE(vae_cfg),
            "g": UNetGenerator(UNetConfig(image_size=cfg.image_size, width=cfg.gan.width)),
            "d": PatchDiscriminator(PatchConfig(image_size=cfg.image_size, width=cfg.gan.d_width))}
    if cfg.gan.kind == "dem_decoder":
        nets["dd"] = TopoVAE(VAEConfig(image_size=cfg.image_size, width=cfg.vae.width,
                                       latent_dim=cfg.vae.latent_dim, out_channels=1))
    return nets


def decoder_parameters(vae: TopoVAE) -> list:
    return [*vae.from_latent.parameters(), *vae.decoder.parameters(), *vae.head.parameters()]


def build_optimisers(cfg: TrainConfig, nets: dict):
    betas = (cfg.gan.beta1, cfg.gan.beta2)
    g_params = list(nets["g"].parameters())
    if cfg.gan.train_decoder:
        g_params += decoder_parameters(nets["vae"])
    opts = {"vae": torch.optim.Adam(nets["vae"].parameters(), lr=cfg.vae.lr),
            "g": torch.optim.Adam(g_params, lr=cfg.gan.lr, betas=betas),
            "d": torch.optim.Adam(nets["d"].parameters(), lr=cfg.gan.lr, betas=betas)}
    if "dd" in nets:
        opts["dd"] = torch.optim.Adam(decoder_parameters(nets["dd"]), lr=cfg.vae.lr)
    decay = {"vae": cfg.vae.lr_decay, "dd": cfg.vae.lr_decay}
    scheds = {k: torch.optim.lr_scheduler.ExponentialLR(o, decay.get(k, cfg.gan.lr_decay))
              for k, o in opts.items()}
    return opts, scheds


def _world() -> tuple[int, int]:
    if dist.is_available() and dist.is_initialized():
        return dist.get_rank(), dist.get_world_size()
    return 0, 1


def _loader(ds: PairDataset, batch: int, seed: int, shuffle: bool) -> DataLoader:
    rank, world = _world()
    per_rank = max(2, batch // world)
    if world > 1:
        sampler = DistributedSampler(ds, num_replicas=world, rank=rank, shuffle=shuffle, seed=seed,
                                     drop_last=True)
        sampler.set_epoch(0)
    elif shuffle:
        sampler = RandomSampler(ds, generator=torch.Generator().manual_seed(seed))
    else:
        sampler = None
    return DataLoader(ds, batch_size=per_rank, sampler=sampler, drop_last=shuffle, num_workers=0)


def _autocast(cfg: TrainConfig):
    return torch.autocast("cpu", dtype=torch.bfloat16) if cfg.bf16 else contextlib.nullcontext()


# --------------------------------------------------------------------------- epochs

def _mean(rows: list[dict]) -> dict:
    return {k: float(np.mean([r[k] for r in rows])) for k in rows[0]} if rows else {}


def _vae_losses(logits, maps, dems, mu, logvar, cfg: TrainConfig) -> dict:
    if cfg.vae.target == "dem":
        return vae_dem_loss(logits.float(), dems, mu.float(), logvar.float(), cfg.vae.gamma,
                            reduction="mean")
    return vae_loss(logits.float(), maps, mu.float(), logvar.float(), cfg.vae.alpha, cfg.vae.gamma,
                    reduction="mean")


def train_vae_epoch(vae, loader, opt, cfg: TrainConfig, bar=None) -> dict:
    vae.train()
    rows = []
    for step, (maps, dems) in enumerate(loader):
        if cfg.vae.max_steps_per_epoch is not None and step >= cfg.vae.max_steps_per_epoch:
            break
        with _autocast(cfg):
            logits, mu, logvar = vae(maps, return_logits=True)
        losses = _vae_losses(logits, maps, dems, mu, logvar, cfg)
        opt.zero_grad(set_to_none=True)
        losses["total"].backward()
        opt.step()
        rows.append({k: v.item() for k, v in losses.items()})
        if bar is not None:
            bar.update(1)
            bar.set_postfix(loss=f"{rows[-1]['total']:.4f}", kl=f"{rows[-1]['kl']:.4f}")
    return _mean(rows)


@torch.no_grad()
def vae_condition(vae, maps: torch.Tensor) -> torch.Tensor:
    """Stage 2's input: the frozen VAE's reconstruction decode(mu) of the maps."""
    mu, _ = unwrap(vae).encode(maps)
    return unwrap(vae).decode(mu)


def condition(vae, maps: torch.Tensor, cfg: TrainConfig) -> torch.Tensor:
    """What the generator sees: decode(mu) (frozen, or with the decoder trainable), or the map."""
    if cfg.gan.input == "map":
        return maps
    if cfg.gan.train_decoder:
        with torch.no_grad():
            mu, _ = unwrap(vae).encode(maps)
        return unwrap(vae).decode(mu)
    return vae_condition(vae, maps)


def train_gan_epoch(vae, g, d, loader, opt_g, opt_d, cfg: TrainConfig, bar=None) -> dict:
    vae.eval()
    g.train()
    d.train()
    rows = []
    for step, (maps, dems) in enumerate(loader):
        if cfg.gan.max_steps_per_epoch is not None and step >= cfg.gan.max_steps_per_epoch:
            break
        cond = condition(vae, maps, cfg)
        with _autocast(cfg):
            losses = gan_step(g, d, opt_g, opt_d, cond, dem_to_signed(dems),
                              l1_weight=cfg.gan.l1_weight, adv_weight=cfg.gan.adv_weight)
        rows.append(losses)
        if bar is not None:
            bar.update(1)
            bar.set_postfix(l1=f"{losses['g_l1']:.4f}", adv=f"{losses['g_adv']:.3f}",
                            d=f"{losses['d_loss']:.3f}")
    return _mean(rows)


def freeze_encoder(dd: TopoVAE, vae: TopoVAE) -> None:
    """The two-VAEs ablation: the second VAE borrows the stage-1 encoder, frozen."""
    for name in ("encoder", "to_mu", "to_logvar"):
        getattr(dd, name).load_state_dict(getattr(vae, name).state_dict())
        for p in getattr(dd, name).parameters():
            p.requires_grad_(False)


def train_dem_decoder_epoch(dd, loader, opt, cfg: TrainConfig, bar=None) -> dict:
    dd.train()
    for name in ("encoder", "to_mu", "to_logvar"):
        getattr(dd, name).eval()  # frozen: no BatchNorm statistics updates either
    rows = []
    for step, (maps, dems) in enumerate(loader):
        if cfg.gan.max_steps_per_epoch is not None and step >= cfg.gan.max_steps_per_epoch:
            break
        with _autocast(cfg):
            logits, mu, logvar = dd(maps, return_logits=True)
        losses = vae_dem_loss(logits.float(), dems, mu.float(), logvar.float(), cfg.vae.gamma,
                              reduction="mean")
        opt.zero_grad(set_to_none=True)
        losses["bce"].backward()  # the KL term is constant: the encoder is frozen
        opt.step()
        rows.append({"dd_" + k: v.item() for k, v in losses.items()})
        if bar is not None:
            bar.update(1)
            bar.set_postfix(bce=f"{rows[-1]['dd_bce']:.4f}")
    return _mean(rows)


@torch.no_grad()
def predict_heights(nets: dict, maps: torch.Tensor, cfg: TrainConfig) -> torch.Tensor:
    """DEMs in 0..1 (``B x 1 x S x S``) from maps, by the config's variant (z = mu)."""
    vae = unwrap(nets["vae"])
    kind = cfg.kind
    if kind == "tsynthnet":
        return signed_to_dem(unwrap(nets["g"])(maps)).clamp(0, 1)
    mu, _ = vae.encode(maps)
    if kind == "only_vae":
        return vae.decode(mu)
    if kind == "two_vaes":
        return unwrap(nets["dd"]).decode(mu)
    return signed_to_dem(unwrap(nets["g"])(vae.decode(mu))).clamp(0, 1)


@torch.no_grad()
def validate(nets: dict, loader, cfg: TrainConfig, with_dem: bool) -> tuple[dict, tuple | None]:
    """Validation losses (z = mu, no sampling; networks in eval mode) and one batch of
    pictures (maps, reconstructions, generated DEMs, true DEMs)."""
    for m in nets.values():
        m.eval()
    vae = unwrap(nets["vae"])
    rows, first = [], None
    for i, (maps, dems) in enumerate(loader):
        if i >= cfg.val_batches:
            break
        losses, recon = {}, None
        if cfg.kind != "tsynthnet":
            mu, logvar = vae.encode(maps)
            logits = vae.decode_logits(mu)
            losses = {f"val_{k}": float(v) for k, v in
                      _vae_losses(logits, maps, dems, mu, logvar, cfg).items()}
            recon = torch.sigmoid(logits) if cfg.vae.target == "map" else None
        gen = None
        if with_dem:
            gen = predict_heights(nets, maps, cfg)
            err = gen - dems
            losses["val_l1"] = float(err.abs().mean())
            losses["val_rmse"] = float(err.pow(2).mean().sqrt())
        rows.append(losses)
        if first is None:
            first = (maps, recon, gen, dems)
    return _mean(rows), first


def val_picture(batch, n: int = 4) -> np.ndarray:
    maps, recon, gen, dems = batch
    cells, labels = [], []
    to_img = lambda t: (t.permute(1, 2, 0).clamp(0, 1).numpy() * 255).astype(np.uint8)
    for i in range(min(n, maps.shape[0])):
        row = [to_img(maps[i]), to_img(recon[i]) if recon is not None else np.zeros_like(to_img(maps[i]))]
        row.append(hillshade(gen[i, 0].numpy()) if gen is not None else np.zeros_like(row[0]))
        row.append(hillshade(dems[i, 0].numpy()))
        cells.extend(row)
        labels.extend(["map", "VAE recon" if recon is not None else "(no map recon)",
                       "generated" if gen is not None else "(stage 2)", "truth"])
    return grid(cells, 4, labels)


# --------------------------------------------------------------------------- run

def resolve_dataset(spec: str, image_size: int) -> Path:
    from terrasketch.data.catalog import cache_dir
    if spec in ("default", "default-256"):
        path = cache_dir() / "datasets" / spec
        if not (path / "manifest.json").exists():
            from terrasketch.data.build import BuildParams, build_dataset
            size = 256 if spec == "default-256" else 128
            print(f"building the default dataset ({size} px) in {path} first", flush=True)
            build_dataset(path, None, BuildParams(size=size, stride=size // 2),
                          progress=_world()[0] == 0)
        return path
    return Path(spec)


def pipeline_extra(cfg: TrainConfig, ds: PairDataset) -> dict:
    from terrasketch.sketch.encoding import CHANNELS, band_levels
    recs = ds.records
    ranges = [r["elevation_max"] - r["elevation_min"] for r in recs if r.get("units", "m") == "m"]
    px = [r["pixel_size_m"][1] for r in recs if r.get("pixel_size_m")]
    bands = int(ds.store.manifest["params"].get("bands", 4))
    return {
        "sketch": {"channels": list(CHANNELS), "bands": bands,
                   "band_levels": band_levels(bands).tolist(), "stroke_values": [0, 255],
                   "image_size": cfg.image_size},
        "dem": {"normalisation": "per-patch min-max to 0..1; generator output y in -1..1 "
                                 "maps to (y + 1) / 2; metres = min + h * (max - min)",
                "typical_relief_m": float(np.median(ranges)) if ranges else None,
                "typical_pixel_size_m": float(np.median(px)) if px else None},
        "training": {"config": cfg.name, "dataset": cfg.dataset, "train_patches": len(recs),
                     "dataset_counts": ds.store.manifest.get("counts")},
    }


def export_model(run_dir: Path, nets: dict, cfg: TrainConfig, extra: dict, history: dict) -> Path:
    """The self-describing model folder: the parts trained so far, and ``pipeline.json``."""
    folder = run_dir / "model"
    names = {"vae": "vae", "generator": "g", "dem_decoder": "dd"}
    done = [p for p in cfg.parts
            if (p == "vae" and history["vae"]) or (p != "vae" and history["gan"])]
    for part in done:
        save_model(unwrap(nets[names[part]]), folder / part, extra=extra)
    write_json(folder / "pipeline.json", {"format": 1, "class": "TerrainPipeline", "kind": cfg.kind,
                                          "stages": done, "complete": done == cfg.parts,
                                          **extra, "epochs": {k: len(v) for k, v in history.items()}})
    return folder


def _write_csv(path: Path, rows: list[dict]) -> None:
    if not rows:
        return
    keys = list(rows[0])
    for r in rows:
        keys += [k for k in r if k not in keys]
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=keys)
    w.writeheader()
    w.writerows(rows)
    write_bytes(path, buf.getvalue().encode())


def _init_distributed() -> bool:
    if int(os.environ.get("WORLD_SIZE", "1")) > 1 and not dist.is_initialized():
        dist.init_process_group("nccl" if torch.cuda.is_available() else "gloo")
        return True
    return False


def run(cfg: TrainConfig, run_dir: str | Path, resume: bool = False, progress: bool = True,
        stop_after: tuple[str, int] | None = None) -> dict:
    """Train (or resume) both stages; returns the loss history.

    ``stop_after=(stage, epoch)`` ends the run once that epoch's checkpoint is written
    (used to test resuming).
    """
    started_dist = _init_distributed()
    rank, world = _world()
    run_dir = Path(run_dir)
    try:
        torch.manual_seed(cfg.seed)
        nets = build_models(cfg)
        opts, scheds = build_optimisers(cfg, nets)
        history = {"vae": [], "gan": []}
        if resume:
            state = load_state(run_dir)
            if state["config"] != cfg.to_dict():
                raise TerrasketchError(f"{run_dir} was started with another config; resume with "
                                       "the same config or use another --out")
            for name, mod in nets.items():
                mod.load_state_dict(state["models"][name])
            for name in opts:
                opts[name].load_state_dict(state["optimisers"][name])
                scheds[name].load_state_dict(state["schedulers"][name])
            history = state["history"]
        elif (run_dir / "checkpoint.pt").exists():
            raise TerrasketchError(f"{run_dir} already holds a run; add --resume to go on, or "
                                   "choose another --out")
        if rank == 0:
            run_dir.mkdir(parents=True, exist_ok=True)
            write_json(run_dir / "config.json", cfg.to_dict())

        data_root = resolve_dataset(cfg.dataset, cfg.image_size)
        train_ds = PairDataset(data_root, "train")
        val_ds = PairDataset(data_root, "val")
        if train_ds.store.size != cfg.image_size:
            raise TerrasketchError(f"{data_root} holds {train_ds.store.size} px patches, the config "
                                   f"wants {cfg.image_size}")
        if len(train_ds) < max(cfg.vae.batch_size, cfg.gan.batch_size) or len(val_ds) == 0:
            raise TerrasketchError(f"{data_root} has too few patches ({len(train_ds)} train, "
                                   f"{len(val_ds)} val) for this config")
        extra = pipeline_extra(cfg, train_ds)
        val_loader = DataLoader(val_ds, batch_size=16, shuffle=False)
        vae = nets["vae"]
        wrapped = {k: DDP(m) if world > 1 else m for k, m in nets.items()}

        for stage, total in (("vae", cfg.vae.epochs), ("gan", cfg.gan.epochs)):
            s_cfg = cfg.vae if stage == "vae" else cfg.gan
            for epoch in range(len(history[stage]), total):
                seed = epoch_seed(cfg.seed, stage, epoch)
                torch.manual_seed(seed + 7919 * rank)
                train_ds.reseed(seed + 7919 * rank)
                loader = _loader(train_ds, s_cfg.batch_size, seed, shuffle=True)
                steps = len(loader) if s_cfg.max_steps_per_epoch is None else min(len(loader), s_cfg.max_steps_per_epoch)
                t0 = time.perf_counter()
                with tqdm(total=steps, desc=f"{stage} {epoch + 1}/{total}", unit="batch",
                          disable=not progress or rank != 0, leave=False) as bar:
                    if stage == "vae":
                        row = train_vae_epoch(wrapped["vae"], loader, opts["vae"], cfg, bar)
                        scheds["vae"].step()
                    elif cfg.gan.kind == "dem_decoder":
                        if epoch == 0:
                            freeze_encoder(nets["dd"], vae)
                        row = train_dem_decoder_epoch(wrapped["dd"], loader, opts["dd"], cfg, bar)
                        scheds["dd"].step()
                    else:
                        row = train_gan_epoch(vae, wrapped["g"], wrapped["d"], loader, opts["g"],
                                              opts["d"], cfg, bar)
                        scheds["g"].step()
                        scheds["d"].step()
                dem_ready = stage == "gan" or cfg.kind == "only_vae"
                val, pics = validate(nets, val_loader, cfg, with_dem=dem_ready)
                row = {"epoch": epoch + 1, **row, **val,
                       "lr": opts["vae" if stage == "vae" else ("dd" if "dd" in opts else "g")].param_groups[0]["lr"],
                       "seconds": round(time.perf_counter() - t0, 2)}
                history[stage].append(row)
                if rank == 0:
                    save_state(run_dir, {
                        "config": cfg.to_dict(), "history": history,
                        "models": {k: unwrap(m).state_dict() for k, m in nets.items()},
                        "optimisers": {k: o.state_dict() for k, o in opts.items()},
                        "schedulers": {k: s.state_dict() for k, s in scheds.items()}})
                    _write_csv(run_dir / f"{stage}_log.csv", history[stage])
                    save_png(run_dir / "val" / f"{stage}-epoch-{epoch + 1:03d}.png", val_picture(pics))
                    export_model(run_dir, nets, cfg, extra, history)
                    if progress:
                        shown = ", ".join(f"{k} {v:.4g}" for k, v in row.items()
                                          if k in ("total", "kl", "val_total", "g_l1", "g_adv",
                                                   "d_loss", "dd_bce", "val_l1", "seconds"))
                        print(f"{stage} epoch {epoch + 1}/{total}: {shown}", flush=True)
                if stop_after == (stage, epoch + 1):
                    return history
        return history
    finally:
        if started_dist:
            dist.destroy_process_group()
