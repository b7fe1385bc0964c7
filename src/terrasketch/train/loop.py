"""Training: the generic loop over a kind's stages (``run``), checkpoints, logs, exports.

The kind (:mod:`terrasketch.kinds`) says what each stage trains and how; this module runs
its epochs: reseeding every epoch from ``(seed, stage, epoch)`` (so a resumed run is
bit-identical to an uninterrupted one), checkpointing, logging and exporting.

A run folder holds ``config.json``, ``checkpoint.pt`` (every epoch, atomic),
``vae_log.csv`` / ``gan_log.csv`` (every loss, every epoch), ``val/*.png`` grids
(map | reconstruction | generated | truth, hillshaded) and ``model/``, the self-describing
model folder, updated every epoch so a usable model is always there. A stage the kind
selects by a validation metric (``Kind.selection``) updates it only on a new best epoch:
the folder holds the best epoch's networks, and ``pipeline.json`` says which epoch
(``selected``); the checkpoint always holds the last, to resume from.

``seed_first_stage`` starts a run at the end of a first stage trained elsewhere (another
run's checkpoint, or a model folder's part), so stage 2 can be retrained on its own.

``device`` moves the networks and every batch (``cpu``, ``cuda``, ``auto``); bf16 autocast
follows it. Multi-process training uses PyTorch's DDP when started by ``torchrun`` (gloo on
CPU, NCCL on GPUs): each process sees ``batch_size / world_size`` samples of a
DistributedSampler; rank 0 writes files.
"""

from __future__ import annotations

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
from terrasketch.data.store import DatasetStore
from terrasketch.errors import TerrasketchError
from terrasketch.kinds import get_kind
from terrasketch.kinds.base import Kind, TrainConfig
from terrasketch.models import save_model
from terrasketch.models.io import unwrap, write_pipeline_info
from terrasketch.render import grid, hillshade, save_png
from terrasketch.train.checkpoint import load_state, save_state

STAGES = ("vae", "gan")


def epoch_seed(seed: int, stage: str, epoch: int) -> int:
    """The seed of one stage's epoch: distinct per (seed, stage, epoch), so a resumed run draws
    what an uninterrupted one would."""
    return seed * 1_000_003 + STAGES.index(stage) * 10_007 + epoch


# --------------------------------------------------------------------------- setup

def _world() -> tuple[int, int]:
    if dist.is_available() and dist.is_initialized():
        return dist.get_rank(), dist.get_world_size()
    return 0, 1


def _loader(ds, batch: int, seed: int, shuffle: bool) -> DataLoader:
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


def resolve_device(spec: str | None) -> torch.device:
    """``cpu``, ``cuda`` (or ``cuda:N``), or ``auto`` (CUDA when available); under torchrun
    each process takes the GPU of its local rank."""
    spec = spec or "cpu"
    if spec == "auto":
        spec = "cuda" if torch.cuda.is_available() else "cpu"
    if spec.startswith("cuda"):
        if not torch.cuda.is_available():
            raise TerrasketchError(f"--device {spec}: this machine has no CUDA GPU (use cpu or auto)")
        if spec == "cuda" and "LOCAL_RANK" in os.environ:
            spec = f"cuda:{int(os.environ['LOCAL_RANK'])}"
    elif spec != "cpu":
        raise TerrasketchError(f"--device must be cpu, cuda or auto, not {spec!r}")
    return torch.device(spec)


def val_picture(batch, n: int = 4) -> np.ndarray:
    """A grid of validation rows: map, decoded map, generated and real hillshade."""
    maps, recon, gen, dems = batch
    cells, labels = [], []
    def to_img(t):
        return (t.permute(1, 2, 0).clamp(0, 1).numpy() * 255).astype(np.uint8)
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
    """A dataset folder from a config's name or path, building the default dataset first when it is
    missing."""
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


def pipeline_extra(cfg: TrainConfig, store: DatasetStore) -> dict:
    """What a model folder records about its map format, its heights and its training data."""
    from terrasketch.sketch.encoding import CHANNELS, band_levels
    recs = store.records("train")
    ranges = [r["elevation_max"] - r["elevation_min"] for r in recs if r.get("units", "m") == "m"]
    px = [r["pixel_size_m"][1] for r in recs if r.get("pixel_size_m")]
    bands = int(store.manifest["params"].get("bands", 4))
    return {
        "sketch": {"channels": list(CHANNELS), "bands": bands,
                   "band_levels": band_levels(bands).tolist(), "stroke_values": [0, 255],
                   "image_size": cfg.image_size},
        "dem": {"normalisation": "heights 0..1 are min-max normalised per map; "
                                 "metres = min + h * (max - min)",
                "typical_relief_m": float(np.median(ranges)) if ranges else None,
                "typical_pixel_size_m": float(np.median(px)) if px else None},
        "training": {"config": cfg.name, "dataset": cfg.dataset, "train_patches": len(recs),
                     "dataset_counts": store.manifest.get("counts")},
    }


def selected_epoch(kind: Kind, stage: str, rows: list[dict]) -> int:
    """The epoch (1-based) a stage exports: its best by ``kind.selection`` (the first of
    equals), or its last."""
    metric = kind.selection.get(stage)
    values = [r.get(metric) for r in rows] if metric else []
    if not values or any(v is None for v in values):
        return len(rows)
    return int(np.argmin(values)) + 1


def export_model(run_dir: Path, kind: Kind, nets: dict, extra: dict, history: dict) -> Path:
    """The self-describing model folder: the parts trained so far, and ``pipeline.json``."""
    folder = run_dir / "model"
    trained = [s for s in kind.stages if history.get(s)]
    parts = kind.export_parts(nets, trained)
    for part, module in parts.items():
        save_model(unwrap(module), folder / part, extra=extra)
    done = [p for p in kind.parts if p in parts]
    selected = {s: selected_epoch(kind, s, history[s]) for s in trained if s in kind.selection}
    write_pipeline_info(folder, kind.name, done, complete=done == list(kind.parts),
                        epochs={k: len(v) for k, v in history.items()},
                        **({"selected": {s: {"epoch": e, "by": kind.selection[s]} for s, e in selected.items()}}
                           if selected else {}), **extra)
    return folder


def seed_first_stage(run_dir: Path, cfg: TrainConfig, state: dict, history: list[dict],
                     optimiser: dict | None = None, scheduler: dict | None = None) -> None:
    """Write ``run_dir``'s checkpoint as if its first stage had just finished with the
    first stage network's ``state`` (and ``history``, its log rows): every other network
    and optimiser is freshly initialised from the config's seed, exactly as ``run`` builds
    them, so resuming trains the later stages as an uninterrupted run would. ``optimiser``
    and ``scheduler``: the first stage's own states, when known (stage 2 does not use them)."""
    if (run_dir / "checkpoint.pt").exists():
        raise TerrasketchError(f"{run_dir} already holds a run; choose another --out")
    kind = get_kind(cfg.kind)(cfg)
    first = kind.stages[0]
    if len(history) != cfg.section(first).epochs:
        raise TerrasketchError(f"the first stage was trained {len(history)} epochs, the config "
                               f"says {cfg.section(first).epochs}")
    torch.manual_seed(cfg.seed)
    nets = kind.build()
    opts, scheds = kind.optimisers(nets)
    try:
        nets[first].load_state_dict(state, strict=True)
    except RuntimeError as e:
        raise TerrasketchError(f"the given {first} does not match the config's: "
                               f"{str(e).strip().splitlines()[-1].strip()}") from None
    optimisers = {k: o.state_dict() for k, o in opts.items()}
    schedulers = {k: s.state_dict() for k, s in scheds.items()}
    if optimiser is not None:
        optimisers[first] = optimiser
    if scheduler is not None:
        schedulers[first] = scheduler
    run_dir.mkdir(parents=True, exist_ok=True)
    save_state(run_dir, {"config": cfg.to_dict(),
                         "history": {s: list(history) if s == first else [] for s in kind.stages},
                         "models": {k: m.state_dict() for k, m in nets.items()},
                         "optimisers": optimisers, "schedulers": schedulers})
    _write_csv(run_dir / f"{first}_log.csv", list(history))


def seed_from_model(run_dir: Path, cfg: TrainConfig, model_folder: Path, label: str | None = None) -> None:
    """``seed_first_stage`` from a model folder's first part (e.g. a shipped model's VAE)
    and its ``<stage>_log.csv`` when the folder has one. The log rows record ``label``
    (default: the folder's name) as where stage 1 came from."""
    from terrasketch.models import load_model
    kind = get_kind(cfg.kind)(cfg)
    first, part = kind.stages[0], kind.parts[0]
    if not (model_folder / part).is_dir():
        raise TerrasketchError(f"{model_folder} has no {part}/ to start stage 2 from")
    state = load_model(model_folder / part).state_dict()
    log = model_folder / f"{first}_log.csv"
    if log.exists():
        with open(log, newline="") as f:
            history = [{k: _number(v) for k, v in r.items()} for r in csv.DictReader(f)]
    else:
        history = [{"epoch": e + 1} for e in range(cfg.section(first).epochs)]
    for r in history:
        r["seeded_from"] = label or model_folder.name
    seed_first_stage(run_dir, cfg, state, history)


def _number(text: str):
    try:
        return int(text)
    except ValueError:
        try:
            return float(text)
        except ValueError:
            return text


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


def _init_distributed(device) -> bool:
    """Join the torchrun process group: NCCL when training on CUDA, gloo on the CPU."""
    if int(os.environ.get("WORLD_SIZE", "1")) > 1 and not dist.is_initialized():
        on_gpu = str(device).startswith("cuda") or (device == "auto" and torch.cuda.is_available())
        dist.init_process_group("nccl" if on_gpu else "gloo")
        return True
    return False


def run(cfg: TrainConfig, run_dir: str | Path, resume: bool = False, progress: bool = True,
        stop_after: tuple[str, int] | None = None, device: str | torch.device = "cpu") -> dict:
    """Train (or resume) every stage of the config's kind; returns the loss history.

    ``stop_after=(stage, epoch)`` ends the run once that epoch's checkpoint is written
    (used to test resuming). ``device`` is ``cpu``, ``cuda`` or ``auto``.
    """
    started_dist = _init_distributed(device)
    rank, world = _world()
    run_dir = Path(run_dir)
    dev = device if isinstance(device, torch.device) else resolve_device(device)
    try:
        kind = get_kind(cfg.kind)(cfg, dev)
        torch.manual_seed(cfg.seed)
        nets = kind.build()
        opts, scheds = kind.optimisers(nets)
        history = {s: [] for s in kind.stages}
        if resume:
            state = load_state(run_dir)
            _check_resumable(state, cfg, kind.stages, run_dir)
            for name, mod in nets.items():
                mod.load_state_dict(state["models"][name])
            for name in opts:
                opts[name].load_state_dict(state["optimisers"][name])
                scheds[name].load_state_dict(state["schedulers"][name])
            history = state["history"]
        elif (run_dir / "checkpoint.pt").exists():
            raise TerrasketchError(f"{run_dir} already holds a run; add --resume to go on, or "
                                   "choose another --out")
        for m in nets.values():
            m.to(dev)
        for o in opts.values():   # optimiser state follows its parameters' device
            for st in o.state.values():
                for k, v in st.items():
                    if torch.is_tensor(v) and k != "step":
                        st[k] = v.to(dev)
        if rank == 0:
            run_dir.mkdir(parents=True, exist_ok=True)
            write_json(run_dir / "config.json", cfg.to_dict())

        data_root = resolve_dataset(cfg.dataset, cfg.image_size)
        store = DatasetStore(data_root)
        if store.size != cfg.image_size:
            raise TerrasketchError(f"{data_root} holds {store.size} px patches, the config "
                                   f"wants {cfg.image_size}")
        n_train, n_val = len(store.records("train")), len(store.records("val"))
        biggest = max(cfg.section(s).batch_size for s in kind.stages)
        if n_train < biggest or n_val == 0:
            raise TerrasketchError(f"{data_root} has too few patches ({n_train} train, "
                                   f"{n_val} val) for this config")
        extra = {**pipeline_extra(cfg, store), **kind.folder_extra()}
        ids = [] if dev.type == "cpu" else [dev.index if dev.index is not None else 0]
        wrapped = {k: DDP(m, device_ids=ids or None) if world > 1 and any(p.requires_grad for p in m.parameters())
                   else m for k, m in nets.items()}

        for stage in kind.stages:
            s_cfg = cfg.section(stage)
            train_ds = kind.dataset(data_root, "train", stage)
            val_loader = DataLoader(kind.dataset(data_root, "val", stage), batch_size=16, shuffle=False)
            for epoch in range(len(history[stage]), s_cfg.epochs):
                seed = epoch_seed(cfg.seed, stage, epoch)
                torch.manual_seed(seed + 7919 * rank)
                train_ds.reseed(seed + 7919 * rank)
                loader = _loader(train_ds, s_cfg.batch_size, seed, shuffle=True)
                steps = len(loader) if s_cfg.max_steps_per_epoch is None else min(len(loader), s_cfg.max_steps_per_epoch)
                t0 = time.perf_counter()
                with tqdm(total=steps, desc=f"{stage} {epoch + 1}/{s_cfg.epochs}", unit="batch",
                          disable=not progress or rank != 0, leave=False) as bar:
                    row = kind.train_epoch(stage, wrapped, loader, opts, bar)
                    kind.step_schedulers(stage, scheds)
                val, pics = kind.validate(stage, nets, val_loader)
                row = {"epoch": epoch + 1, **row, **val, "lr": kind.lr(stage, opts),
                       "seconds": round(time.perf_counter() - t0, 2)}
                history[stage].append(row)
                if rank == 0:
                    save_state(run_dir, {
                        "config": cfg.to_dict(), "history": history,
                        "models": {k: {n: t.cpu() for n, t in unwrap(m).state_dict().items()}
                                   for k, m in nets.items()},
                        "optimisers": {k: _cpu(o.state_dict()) for k, o in opts.items()},
                        "schedulers": {k: sc.state_dict() for k, sc in scheds.items()}})
                    _write_csv(run_dir / f"{stage}_log.csv", history[stage])
                    save_png(run_dir / "val" / f"{stage}-epoch-{epoch + 1:03d}.png", val_picture(pics))
                    if selected_epoch(kind, stage, history[stage]) == epoch + 1:
                        export_model(run_dir, kind, nets, extra, history)
                    if progress:
                        shown = ", ".join(f"{k} {v:.4g}" for k, v in row.items()
                                          if k in ("total", "kl", "val_total", "g_l1", "g_adv",
                                                   "d_loss", "dd_bce", "val_l1", "val_band_accuracy",
                                                   "seconds"))
                        print(f"{stage} epoch {epoch + 1}/{s_cfg.epochs}: {shown}", flush=True)
                if stop_after == (stage, epoch + 1):
                    return history
        return history
    finally:
        if started_dist:
            dist.destroy_process_group()


def _check_resumable(state: dict, cfg: TrainConfig, stages, run_dir: Path) -> None:
    """A run resumes with the config it was started with; only the sections of stages that
    have not started yet may differ (so stage 2 can still be tuned while stage 1 trains)."""
    old, new = dict(state["config"]), cfg.to_dict()
    for s in stages:
        if not state["history"].get(s):
            old.pop(s, None)
            new.pop(s, None)
    if old != new:
        keys = sorted(k for k in set(old) | set(new) if old.get(k) != new.get(k))
        raise TerrasketchError(f"{run_dir} was started with another config ({', '.join(keys)} differ); "
                               "resume with the same config or use another --out")


def _cpu(obj):
    """A state dict (nested) with every tensor on the CPU, so checkpoints load anywhere."""
    if torch.is_tensor(obj):
        return obj.cpu()
    if isinstance(obj, dict):
        return {k: _cpu(v) for k, v in obj.items()}
    if isinstance(obj, list):
        return [_cpu(v) for v in obj]
    return obj
