"""Aligned-pair collections <-> datasets (``data import-pairs`` / ``data export-pairs``).

Imported pairs carry no georeferencing, so they cannot be split by space.  They are split by
*group*: the file name with augmentation suffixes removed (``_rot90``, ``_flip``, ``_fliplr``,
``_r2``...), so that flips and rotations of one source patch never land in different splits
(the authors' own split mixed them).  ``group_regex`` replaces the rule: its first group is
the key.
"""

from __future__ import annotations

import hashlib
import re
from pathlib import Path

import numpy as np
from tqdm import tqdm

from terrasketch.atomic import write_json, write_npy
from terrasketch.data.build import FORMAT_VERSION, SPLITS, split_blocks
from terrasketch.data.store import DatasetStore
from terrasketch.errors import TerrasketchError
from terrasketch.sketch.pairs import read_pair, write_pair

DEFAULT_GROUP_REGEX = r"^(.*?)(?:[_-](?:rot\d*|r\d|flip\w*|[hv]flip|mirror\w*|aug\d*))*$"


def group_key(stem: str, regex: str = DEFAULT_GROUP_REGEX) -> str:
    """The group of a pair file's stem (augmented copies of one terrain share it): ``regex``'s
    first group, else the stem."""
    m = re.match(regex, stem)
    return m.group(1) if m and m.group(1) else stem


def import_pairs(src: str | Path, out: str | Path, val: float = 0.1, test: float = 0.1,
                 seed: int = 0, group_regex: str = DEFAULT_GROUP_REGEX,
                 progress: bool = True) -> dict:
    """A folder of aligned-pair PNGs (map left, DEM right) as a dataset in ``out``, split by group;
    returns the manifest."""
    src, out = Path(src), Path(out)
    if not src.is_dir():
        raise TerrasketchError(f"{src} is not a folder of aligned-pair PNGs")
    files = sorted(f for f in src.rglob("*") if f.suffix.lower() in (".png", ".jpg", ".jpeg"))
    if not files:
        raise TerrasketchError(f"{src} holds no PNG or JPEG images")
    if (out / "manifest.json").exists():
        raise TerrasketchError(f"{out} already holds a dataset; choose another -o")
    maps, dems, size = [], [], None
    for f in tqdm(files, desc="reading pairs", unit="pair", disable=not progress):
        m, d = read_pair(f)
        if size is None:
            size = m.shape[0]
        elif m.shape[0] != size:
            raise TerrasketchError(f"{f} is {2 * m.shape[0]}x{m.shape[0]}, but the first pair was "
                                   f"{2 * size}x{size}; pairs must share one size")
        maps.append(m)
        dems.append(d)
    keys = [group_key(f.stem, group_regex) for f in files]
    groups = sorted(set(keys))
    gid = {g: (i, 0) for i, g in enumerate(groups)}
    counts = {gid[g]: keys.count(g) for g in groups}
    assignment = split_blocks(counts, val, test, seed)
    records = []
    out.mkdir(parents=True, exist_ok=True)
    shards = []
    for split in SPLITS:
        idx = [i for i, k in enumerate(keys) if assignment[gid[k]] == split]
        if not idx:
            continue
        name = f"{split}-00000"
        shards.append(name)
        elev = np.stack([dems[i] for i in idx])
        write_npy(out / f"{name}.dem.npy", elev)
        write_npy(out / f"{name}.map.npy", np.stack([maps[i] for i in idx]))
        shard_recs = []
        for j, i in enumerate(idx):
            shard_recs.append(dict(
                source=files[i].name, group=keys[i], split=split, shard=name, index=j,
                window=[0, 0, size, size], block=list(gid[keys[i]]), crs=None, centre=None,
                pixel_size_m=None, units="relative", elevation_min=float(dems[i].min()),
                elevation_max=float(dems[i].max()),
                sha256=hashlib.sha256(elev[j].tobytes()).hexdigest()))
        write_json(out / f"{name}.json", dict(shard=name, patches=shard_recs))
        records.extend(shard_recs)
    manifest = dict(format=FORMAT_VERSION,
                    params=dict(size=size, imported_from=str(src.resolve()), val_fraction=val,
                                test_fraction=test, seed=seed, group_regex=group_regex),
                    sources=[dict(name=str(src.resolve()), kind="aligned pairs", files=len(files))],
                    counts={s: sum(r["split"] == s for r in records) for s in SPLITS},
                    shards=shards, patches=records)
    write_json(out / "manifest.json", manifest)
    return manifest


def _split_counts(store: DatasetStore) -> str:
    return ", ".join(f"{len(store.records(s))} {s}" for s in SPLITS)


def export_pairs(dataset: str | Path, out: str | Path, split: str | None = None,
                 progress: bool = True) -> int:
    """A dataset's patches (one split, or all) as aligned-pair PNGs in ``out``; returns how many
    were written."""
    store = DatasetStore(dataset)
    out = Path(out)
    splits = [split] if split else list(SPLITS)
    if not any(store.records(s) for s in splits):
        raise TerrasketchError(f"{dataset} has no {split + ' ' if split else ''}patches to export"
                               + (f" (its splits: {_split_counts(store)})" if split else ""))
    n = 0
    for s in splits:
        recs = store.records(s)
        for k, rec in enumerate(tqdm(recs, desc=f"writing {s} pairs", unit="pair", disable=not progress)):
            m, e = store.pair(rec)
            write_pair(out / f"{s}-{k:05d}.png", m, e)
            n += 1
    return n
