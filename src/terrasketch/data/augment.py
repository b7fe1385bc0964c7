"""Training pairs that look hand-drawn: real maps rebanded, blobbed and thinned out
(``AugmentParams``, ``SketchDataset``).

Every training map in a built dataset has all four bands and every stroke the extractor
found; people draw one or two bands, blobby edges and a few strokes. ``SketchDataset``
serves the real pairs with, on training data, these changes drawn per sample (see
:mod:`terrasketch.sketch.handdrawn` for each):

* with ``p_reband``: the DEM's bands recut into 1, 2 or 3 adjacent bands at a random offset;
* with ``p_single``: a plain field (one band) and a single stroke;
* with ``p_blob``: band edges smoothed (sigma ``blob_sigma`` px);
* with ``p_drop``: strokes dropped, each with probability ``drop_rate``;
* always on training data: one of the 8 flips/rotations, the same for map and DEM.

Items are ``(map, target, weight)``: the map ``3 x S x S`` in 0..1 (the usual encoding),
the DEM in *band space* (where the map's bands put it: the 0..1 DEM for a four-band map)
``1 x S x S``, and the weight ``bands / count`` that turns band-space errors back into
errors of the 0..1 DEM.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
from torch.utils.data import Dataset

from terrasketch.data.dataset import dihedral, normalise
from terrasketch.data.store import DatasetStore
from terrasketch.sketch import handdrawn as hd
from terrasketch.sketch.encoding import BAND, RIDGE, VALLEY, decode_bands, encode_map


@dataclass(frozen=True)
class AugmentParams:
    p_reband: float = 0.3
    p_single: float = 0.08
    p_blob: float = 0.2
    blob_sigma: tuple[float, float] = (1.0, 3.0)
    p_drop: float = 0.3
    drop_rate: float = 0.35


def augment_pair(topo: np.ndarray, dem01: np.ndarray, bands: int, params: AugmentParams,
                 rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray, float]:
    """One hand-drawn-looking (map, band-space DEM, weight) from a real pair."""
    b = decode_bands(topo[..., BAND], bands)
    ridges, valleys = topo[..., RIDGE] > 0, topo[..., VALLEY] > 0
    count, offset = bands, 0
    u = rng.random()
    if u < params.p_single:
        count, offset = 1, int(rng.integers(bands))
        ridges, valleys = hd.keep_one_stroke(ridges, valleys, rng)
    elif u < params.p_single + params.p_reband:
        count = int(rng.integers(1, bands))
        offset = int(rng.integers(bands - count + 1))
    if count != bands:
        b = hd.reband(dem01, bands, count, offset)
    if count > 1 and rng.random() < params.p_blob:
        b = hd.blob_bands(b, bands, float(rng.uniform(*params.blob_sigma)))
    if rng.random() < params.p_drop:
        ridges = hd.drop_strokes(ridges, params.drop_rate, rng)
        valleys = hd.drop_strokes(valleys, params.drop_rate, rng)
    return encode_map(b, ridges, valleys, bands), hd.band_space(dem01, bands, count, offset), bands / count


class SketchDataset(Dataset):
    """(map, band-space DEM, weight) tensors; hand-drawn augmentation on training data."""

    def __init__(self, root: str | Path, split: str = "train", params: AugmentParams | None = AugmentParams(),
                 bands: int | None = None, seed: int = 0):
        self.store = DatasetStore(root)
        self.split = split
        self.records = self.store.records(split)
        self.bands = int(bands or self.store.manifest["params"].get("bands", 4))
        self.augment = split == "train"
        self.params = params
        self.reseed(seed)

    def reseed(self, seed: int) -> None:
        """Draw augmentations from generators seeded with ``seed`` (every epoch is reseeded,
        so a resumed run repeats the same maps). Each item gets its own stream, so the
        result does not depend on the order items are read in."""
        self._seed = int(seed)

    def __len__(self) -> int:
        return len(self.records)

    def __getitem__(self, i: int):
        topo, elev = self.store.pair(self.records[i])
        dem01 = normalise(elev)
        target, weight = dem01, 1.0
        if self.augment:
            rng = np.random.default_rng([self._seed, i])
            if self.params is not None:
                topo, target, weight = augment_pair(topo, dem01, self.bands, self.params, rng)
            k = int(rng.integers(8))
        m = torch.from_numpy(topo.astype(np.float32) / 255.0).permute(2, 0, 1)
        d = torch.from_numpy(np.ascontiguousarray(target, np.float32))[None]
        if self.augment:
            m, d = dihedral(m, k).contiguous(), dihedral(d, k).contiguous()
        return m, d, torch.tensor(weight, dtype=torch.float32)
