"""Building a dataset: real DEMs -> patches -> topographic maps -> shards + manifest.

Steps (``terrasketch data build``):

1. Sources: catalogue names or the user's files/folders, read as :class:`~terrasketch.geo.Dem`.
2. Candidate windows inside spatial blocks (:func:`terrasketch.geo.windows.block_windows`).
3. Rejected: any invalid pixel (nodata, sea), relief under ``min_relief`` metres (by default
   the catalogue's value per packaged source, since the right threshold depends on how much
   ground a patch spans: 500 m for GLOBE's ~120 km patches, 150 m for SRTM's ~4 km ones;
   ``DEFAULT_MIN_RELIEF`` for the user's files), or more than
   ``max_flat_fraction`` of the pixels at the patch minimum (lakes, reservoirs, sea-level flats).
4. Split by whole blocks, per source, so train / val / test are disjoint in space: blocks are
   shuffled with the seed and each goes to the split furthest below its target share of patches.
5. Maps extracted in a process pool (both cores), shard by shard: ``{split}-{k}.dem.npy``
   (float32 metres), ``{split}-{k}.map.npy`` (uint8 RGB) and ``{split}-{k}.json`` (the patch
   records), each written atomically, the JSON last; a rerun skips shards already written.
6. ``manifest.json``: parameters, sources (with checksums), and every patch's source, checksum,
   window, CRS, pixel size, elevation range and split; then ``contact_sheet.png``.

Augmentation is not stored: :class:`terrasketch.data.dataset.PairDataset` applies it at load
time to training data only.
"""

from __future__ import annotations

import hashlib
import json
import multiprocessing as mp
import os
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path

import numpy as np
from tqdm import tqdm

from terrasketch.atomic import sha256_file, write_json, write_npy
from terrasketch.data.catalog import expand_specs, fetch, get_source, is_packaged, resolve_dem
from terrasketch.errors import TerrasketchError
from terrasketch.geo import Dem
from terrasketch.geo.windows import PatchWindow, block_windows
from terrasketch.sketch import DEFAULT_BANDS, LineParams, extract_map

SPLITS = ("train", "val", "test")
FORMAT_VERSION = 1
DEFAULT_SOURCES = ("globe", "srtm-sf")
DEFAULT_MIN_RELIEF = 150.0


@dataclass(frozen=True)
class BuildParams:
    """How a dataset is built: patch size and stride, bands, filters, split blocks and shares,
    seed, shard size, line extraction."""
    size: int = 128
    stride: int = 64
    bands: int = DEFAULT_BANDS
    min_relief: float | None = None
    max_flat_fraction: float = 0.05
    block_patches: int = 6
    buffer: int | None = None
    val_fraction: float = 0.1
    test_fraction: float = 0.1
    seed: int = 0
    shard_size: int = 1024
    lines: LineParams = field(default_factory=LineParams)

    @property
    def block(self) -> int:
        """The side of a split block, in pixels."""
        return self.block_patches * self.size

    @property
    def buffer_px(self) -> int:
        """Pixels dropped around each block, so no held-out patch touches a training one (default:
        a quarter patch)."""
        return self.size // 4 if self.buffer is None else self.buffer

    def problems(self) -> list[str]:
        """Everything wrong with these parameters, as the CLI's options name them (empty when
        usable)."""
        out = []
        if self.size not in (64, 128, 256, 512):
            out.append(f"--size must be 64, 128, 256 or 512 (got {self.size})")
        if self.stride <= 0:
            out.append(f"--stride must be positive (got {self.stride})")
        if not 2 <= self.bands <= 16:
            out.append(f"--bands must be 2..16 (got {self.bands})")
        if self.min_relief is not None and self.min_relief < 0:
            out.append(f"--min-relief must be >= 0 metres (got {self.min_relief})")
        if not (0 <= self.val_fraction < 1 and 0 <= self.test_fraction < 1
                and self.val_fraction + self.test_fraction < 1):
            out.append("--val and --test must be fractions with val + test < 1")
        if self.block_patches < 1:
            out.append("--block must be at least 1 patch")
        if self.buffer_px < 0:
            out.append("--buffer must be >= 0")
        elif self.block - 2 * (self.buffer_px // 2) < self.size:
            out.append(f"a block of {self.block} px minus the {self.buffer_px} px buffer cannot hold a patch")
        return out

    def to_dict(self) -> dict:
        """The parameters as JSON-ready values, the buffer resolved (for the manifest)."""
        d = asdict(self)
        d["buffer"] = self.buffer_px
        return d


def split_blocks(block_counts: dict[tuple[int, int], int], val: float, test: float,
                 seed: int, every_split: bool = False) -> dict[tuple[int, int], str]:
    """Assign whole blocks to splits so that patch counts approach the target shares.
    ``every_split``: first give each held-out split with a share one of the smallest blocks
    (a few blocks in all would otherwise all go to training)."""
    targets = {"train": 1 - val - test, "val": val, "test": test}
    blocks = sorted(b for b, n in block_counts.items() if n > 0)
    order = list(np.random.default_rng(seed).permutation(len(blocks)))
    counts = {s: 0 for s in SPLITS}
    out = {}
    if every_split:
        for split in ("test", "val"):
            if targets[split] > 0 and len(order) > 1:
                i = min(order, key=lambda j: block_counts[blocks[j]])
                order.remove(i)
                out[blocks[i]] = split
                counts[split] += block_counts[blocks[i]]
    for i in order:
        b = blocks[i]
        total = sum(counts.values()) + block_counts[b]
        # the split with the largest shortfall against its target once this block is placed
        split = max((s for s in SPLITS if targets[s] > 0),
                    key=lambda s: (targets[s] * total - counts[s], -SPLITS.index(s)))
        out[b] = split
        counts[split] += block_counts[b]
    return out


def source_min_relief(spec: str, params: BuildParams) -> float:
    """The relief (m) a patch of ``spec`` needs: the option, else the packaged source's own, else
    the default."""
    if params.min_relief is not None:
        return params.min_relief
    if is_packaged(spec):
        return get_source(spec).min_relief or DEFAULT_MIN_RELIEF
    return DEFAULT_MIN_RELIEF


def accept(patch: Dem, min_relief: float, params: BuildParams) -> bool:
    """Whether a candidate patch is kept: no invalid cells, at least ``min_relief`` metres of
    relief, at most ``max_flat_fraction`` of its pixels at its minimum (flat sea or lakes)."""
    if not patch.valid.all():
        return False
    e = patch.elevation
    lo, hi = float(e.min()), float(e.max())
    if hi - lo < min_relief or hi <= lo:
        return False
    return float((e <= lo).mean()) <= params.max_flat_fraction


# Sources are handed to the pool's forked workers through this module global, so that
# patches are not pickled (each worker reads its windows straight from the inherited array).
_WORKER_SOURCES: list[Dem] = []


def _extract(task: tuple[int, int, int, int, int, LineParams]) -> np.ndarray:
    src, row, col, size, bands, lines = task
    return extract_map(_WORKER_SOURCES[src].window(row, col, size, size), bands, lines)


@dataclass
class _Planned:
    source: int
    window: PatchWindow
    split: str


def _source_record(spec: str, dem: Dem) -> dict:
    if is_packaged(spec):
        s = get_source(spec)
        rec = dict(name=spec, package=s.requirement, path_in_package=s.path, sha256=s.sha256,
                   licence=s.licence, resolution=s.resolution, region=s.region)
    else:
        p = Path(spec)
        rec = dict(name=dem.name, file=str(p.resolve()), sha256=sha256_file(p))
    rec.update(shape=list(dem.shape), crs=dem.crs.to_string() if dem.crs else None,
               transform=list(dem.transform)[:6] if dem.transform else None)
    return rec


def build_dataset(out: str | os.PathLike, sources: list[str] | None = None,
                  params: BuildParams = BuildParams(), workers: int | None = None,
                  overwrite: bool = False, progress: bool = True) -> dict:
    """Build (or finish building) a dataset in ``out``; returns the manifest."""
    problems = params.problems()
    if problems:
        raise TerrasketchError("; ".join(problems))
    out = Path(out)
    specs = expand_specs(list(sources or DEFAULT_SOURCES))
    for spec in specs:
        if is_packaged(spec):
            fetch(spec)
    dems = [resolve_dem(s, quiet=True) for s in specs]
    for spec, dem in zip(specs, dems):
        if min(dem.shape) < params.size:
            raise TerrasketchError(f"{spec} is {dem.shape[1]}x{dem.shape[0]} px, smaller than the "
                                   f"{params.size} px patch size; use --size {min(dem.shape) // 64 * 64 or 64} or a larger DEM")
    source_records = [_source_record(s, d) for s, d in zip(specs, dems)]
    for spec, rec in zip(specs, source_records):
        rec["min_relief"] = source_min_relief(spec, params)
    build_key = dict(format=FORMAT_VERSION, params=params.to_dict(),
                     sources=[[r["sha256"], r["min_relief"]] for r in source_records])
    _check_existing(out, build_key, overwrite)
    # planned before anything is written: a refused split leaves no folder behind
    planned, params = _plan_every_split(dems, [r["min_relief"] for r in source_records], params, progress)
    out.mkdir(parents=True, exist_ok=True)
    write_json(out / "build.json", build_key)
    shards = _shards(planned, params.shard_size)
    pending = [(name, items) for name, items in shards.items() if not (out / f"{name}.json").exists()]
    todo = sum(len(items) for _, items in pending)
    global _WORKER_SOURCES
    _WORKER_SOURCES = dems
    n_workers = max(1, workers or os.cpu_count() or 1)
    bar = tqdm(total=todo, unit="patch", desc="extracting maps", disable=not progress or todo == 0)
    ctx = mp.get_context("fork")
    pool = ctx.Pool(n_workers) if n_workers > 1 and todo > 0 else None
    try:
        for name, items in pending:
            tasks = [(p.source, p.window.row, p.window.col, params.size, params.bands, params.lines)
                     for p in items]
            it = pool.imap(_extract, tasks, chunksize=8) if pool else map(_extract, tasks)
            maps = []
            for m in it:
                maps.append(m)
                bar.update(1)
            _write_shard(out, name, items, np.stack(maps), dems, source_records)
    finally:
        bar.close()
        if pool:
            pool.close()
            pool.join()
        _WORKER_SOURCES = []

    records = []
    for name in shards:
        records.extend(json.loads((out / f"{name}.json").read_text())["patches"])
    counts = {s: sum(1 for r in records if r["split"] == s) for s in SPLITS}
    manifest = dict(format=FORMAT_VERSION, params=params.to_dict(), sources=source_records,
                    counts=counts, shards=list(shards), patches=records)
    write_json(out / "manifest.json", manifest)
    from terrasketch.data.sheet import contact_sheet
    contact_sheet(out, out / "contact_sheet.png")
    return manifest


def _check_existing(out: Path, build_key: dict, overwrite: bool) -> None:
    state = out / "build.json"
    if not state.exists():
        if out.exists() and any(out.iterdir()) and not overwrite:
            raise TerrasketchError(f"{out} exists and is not a terrasketch dataset; choose another -o")
        return
    if json.loads(state.read_text()) == build_key:
        return
    if not overwrite:
        raise TerrasketchError(f"{out} holds a dataset built with other parameters or sources; "
                               "use another -o or --overwrite")
    for f in out.iterdir():
        if f.suffix in (".npy", ".json", ".png") and f.is_file():
            f.unlink()


def _plan_every_split(dems: list[Dem], min_reliefs: list[float], params: BuildParams,
                      progress: bool = False) -> tuple[list[_Planned], BuildParams]:
    """The patches and their splits, every split that should have patches having some: when
    the asked block size leaves one empty (a small folder of DEMs: a few blocks, all drawn
    for training), smaller blocks are tried, down to the smallest that still fits the buffer,
    and the parameters used are returned (the manifest records them). If even those leave a
    split empty, the build is refused with what to do."""
    sizes = [b for b in range(params.block_patches, 0, -1)
             if b == params.block_patches or not replace(params, block_patches=b).problems()]
    wanted = [s for s, share in zip(SPLITS, (1 - params.val_fraction - params.test_fraction,
                                             params.val_fraction, params.test_fraction)) if share > 0]
    # as asked; smaller blocks; all DEMs' blocks together; one block set aside for each held-out split
    attempts = ([(False, False, b) for b in sizes] + [(True, False, b) for b in sizes if len(dems) > 1]
                + [(len(dems) > 1, True, b) for b in sizes])
    for joint, every, b in attempts:
        tried = replace(params, block_patches=b)
        planned = _plan(dems, min_reliefs, tried, joint, every)
        if not planned:
            raise TerrasketchError("no patch passed the filters (nodata, sea, too little relief); "
                                   "lower --min-relief or add sources")
        counts = {s: sum(1 for p in planned if p.split == s) for s in SPLITS}
        if all(counts[s] for s in wanted):
            if (b != params.block_patches or joint or every) and progress:
                how = (" over all DEMs together" if joint else "") + (", one set aside per held-out split" if every else "")
                print(f"split blocks of {params.block_patches} patches per DEM left a split empty; used blocks "
                      f"of {b}{how} "
                      f"({counts['train']} train, "
                      f"{counts['val']} val, {counts['test']} test)")
            return planned, tried
    found = ", ".join(f"{counts[s]} {s}" for s in SPLITS)
    raise TerrasketchError(
        f"{len(planned)} usable patches ({found}, with blocks as small as {sizes[-1]} patches) cannot be split "
        "into train, val and test by place; add DEMs or larger ones, lower --stride or --min-relief, "
        "or build without held-out splits (--val 0 --test 0)")


def _plan(dems: list[Dem], min_reliefs: list[float], params: BuildParams,
          joint: bool = False, every_split: bool = False) -> list[_Planned]:
    """Accepted windows and their splits: blocks split per source (each source in every split),
    or with ``joint`` over all sources' blocks together (for a few small DEMs), ``every_split``
    as for :func:`split_blocks`."""
    kept = []
    for si, (dem, min_relief) in enumerate(zip(dems, min_reliefs)):
        windows = block_windows(dem.shape, params.size, params.stride, params.block, params.buffer_px)
        kept.extend((si, w) for w in windows
                    if accept(dem.window(w.row, w.col, w.size, w.size), min_relief, params))
    groups = [kept] if joint else [[k for k in kept if k[0] == si] for si in range(len(dems))]
    planned = []
    for gi, group in enumerate(groups):
        per_block: dict[tuple, int] = {}
        for si, w in group:
            per_block[(si, *w.block)] = per_block.get((si, *w.block), 0) + 1
        assignment = split_blocks(per_block, params.val_fraction, params.test_fraction, params.seed + gi,
                                  every_split)
        planned.extend(_Planned(si, w, assignment[(si, *w.block)]) for si, w in group)
    planned.sort(key=lambda p: p.source)
    return planned


def _shards(planned: list[_Planned], shard_size: int) -> dict[str, list[_Planned]]:
    shards = {}
    for split in SPLITS:
        items = [p for p in planned if p.split == split]
        for k in range(0, len(items), shard_size):
            shards[f"{split}-{k // shard_size:05d}"] = items[k:k + shard_size]
    return shards


def _write_shard(out: Path, name: str, items: list[_Planned], maps: np.ndarray,
                 dems: list[Dem], source_records: list[dict]) -> None:
    patches = []
    elev = np.empty(maps.shape[:3], np.float32)
    for i, p in enumerate(items):
        w = p.window
        patch = dems[p.source].window(w.row, w.col, w.size, w.size)
        elev[i] = patch.elevation
        lo, hi = patch.elevation_range()
        centre = None
        if patch.transform is not None:
            cx, cy = patch.transform @ (w.size / 2, w.size / 2)
            centre = [round(cx, 6), round(cy, 6)]
        patches.append(dict(
            source=source_records[p.source]["name"], split=p.split, shard=name, index=i,
            window=[w.row, w.col, w.size, w.size], block=list(w.block),
            crs=source_records[p.source]["crs"], centre=centre,
            pixel_size_m=[round(v, 3) for v in patch.pixel_size] if patch.pixel_size else None,
            elevation_min=lo, elevation_max=hi,
            sha256=hashlib.sha256(patch.elevation.tobytes()).hexdigest()))
    write_npy(out / f"{name}.dem.npy", elev)
    write_npy(out / f"{name}.map.npy", maps)
    write_json(out / f"{name}.json", dict(shard=name, patches=patches))
