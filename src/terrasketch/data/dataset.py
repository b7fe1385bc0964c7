"""The torch ``Dataset`` over a built dataset: (map, DEM) tensor pairs.

* map: float32 ``3 x S x S`` in 0..1, channels R, G, B = ridges, bands, valleys;
* DEM: float32 ``1 x S x S``, the patch min-max normalised to 0..1 (the per-patch range in
  metres is in the record, ``elevation_min`` / ``elevation_max``).

Training data gets one of the 8 flips/rotations (the dihedral group), the same for map and
DEM; validation and test data never do.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch
from torch.utils.data import Dataset

from terrasketch.arrays import minmax01
from terrasketch.data.build import SPLITS
from terrasketch.data.store import DatasetStore
from terrasketch.errors import TerrasketchError


def dihedral(x: torch.Tensor, k: int) -> torch.Tensor:
    """The k-th (0..7) of the 8 rotations/flips of a ``... x H x W`` tensor; k=0 is identity."""
    if k >= 4:
        x = torch.flip(x, dims=(-1,))
    return torch.rot90(x, k % 4, dims=(-2, -1))


def normalise(elevation: np.ndarray) -> np.ndarray:
    """A patch's heights to 0..1, float32 (the DEM side of a training pair)."""
    return minmax01(elevation, np.float32)


class PairDataset(Dataset):
    def __init__(self, root: str | Path, split: str = "train", augment: bool | None = None,
                 seed: int | None = None):
        if split not in SPLITS:
            raise TerrasketchError(f"split must be one of {', '.join(SPLITS)}, not {split!r}")
        self.store = DatasetStore(root)
        self.split = split
        self.records = self.store.records(split)
        self.augment = (split == "train") if augment is None else augment
        self._gen = torch.Generator().manual_seed(seed) if seed is not None else None

    def reseed(self, seed: int) -> None:
        """Draw augmentations from a generator seeded with ``seed`` (training reseeds it
        every epoch, so a resumed run repeats the same flips and rotations)."""
        self._gen = torch.Generator().manual_seed(seed)

    def __len__(self) -> int:
        return len(self.records)

    def __getitem__(self, i: int) -> tuple[torch.Tensor, torch.Tensor]:
        mp, elev = self.store.pair(self.records[i])
        m = torch.from_numpy(mp.astype(np.float32) / 255.0).permute(2, 0, 1)
        d = torch.from_numpy(normalise(elev))[None]
        if self.augment:
            k = int(torch.randint(8, (1,), generator=self._gen))
            m, d = dihedral(m, k).contiguous(), dihedral(d, k).contiguous()
        return m, d
