"""Reading a built dataset folder: its manifest and memory-mapped shards (no torch needed)."""

from __future__ import annotations

import json
from functools import cached_property
from pathlib import Path

import numpy as np

from terrasketch.errors import TerrasketchError


class DatasetStore:
    """A dataset folder written by ``data build`` or ``data import-pairs``."""

    def __init__(self, root: str | Path):
        self.root = Path(root)
        path = self.root / "manifest.json"
        if not path.exists():
            raise TerrasketchError(f"{self.root} is not a terrasketch dataset (no manifest.json); "
                                   "build one with 'terrasketch data build'")
        self.manifest = json.loads(path.read_text())

    @property
    def size(self) -> int:
        """The dataset's patch size in pixels."""
        return int(self.manifest["params"]["size"])

    def records(self, split: str) -> list[dict]:
        """The manifest records of one split's patches, in order."""
        return [r for r in self.manifest["patches"] if r["split"] == split]

    @cached_property
    def _arrays(self) -> dict[str, tuple[np.ndarray, np.ndarray]]:
        out = {}
        for name in self.manifest["shards"]:
            dem = np.load(self.root / f"{name}.dem.npy", mmap_mode="r")
            mp = np.load(self.root / f"{name}.map.npy", mmap_mode="r")
            out[name] = (mp, dem)
        return out

    def pair(self, record: dict) -> tuple[np.ndarray, np.ndarray]:
        """(map HxWx3 uint8, elevation HxW float32) of one patch record."""
        mp, dem = self._arrays[record["shard"]]
        i = record["index"]
        return np.asarray(mp[i]), np.asarray(dem[i])
