"""Contact sheet of random pairs of a dataset: map | hillshaded DEM, labelled by source."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from terrasketch.data.store import DatasetStore
from terrasketch.errors import TerrasketchError
from terrasketch.render import grid, hillshade, save_png, side_by_side


def contact_sheet(dataset: str | Path, out: str | Path, split: str = "train", n: int = 16,
                  seed: int = 0, columns: int = 4) -> Path:
    """A PNG of ``n`` random (map, hillshade) pairs of a dataset's split, ``columns`` pairs a row."""
    store = DatasetStore(dataset)
    records = store.records(split)
    if not records:
        raise TerrasketchError(f"{dataset} has no {split} patches")
    rng = np.random.default_rng(seed)
    pick = rng.choice(len(records), size=min(n, len(records)), replace=False)
    cells, labels = [], []
    for i in sorted(pick):
        rec = records[i]
        mp, elev = store.pair(rec)
        px = tuple(rec["pixel_size_m"]) if rec.get("pixel_size_m") else None
        cells.append(side_by_side([mp, hillshade(elev, np.isfinite(elev), px)], gap=2))
        lo, hi = rec.get("elevation_min"), rec.get("elevation_max")
        rng_txt = f" {lo:.0f}-{hi:.0f} m" if lo is not None and rec.get("units", "m") == "m" else ""
        labels.append(f"{rec['source']}{rng_txt}")
    return save_png(out, grid(cells, columns, labels))
