"""The topographic-map ("sketch") encoding shared by training data, the model and the app.

It follows the authors' released samples exactly:

* **G**: the patch's min-max normalised height cut into K equal bands, every pixel in one
  band, painted ``256*(k+1)//K - 1`` (63/127/191/255 for K=4; lowest band darkest);
* **R**: ridge lines, **B**: valley lines, binary 0/255 strokes a few pixels wide.

Invalid (nodata) pixels are black in all three channels.
"""

from __future__ import annotations

import functools

import numpy as np

from terrasketch.arrays import minmax01

#: Channel order of a topographic map, R, G, B.
CHANNELS = ("ridges", "bands", "valleys")
RIDGE, BAND, VALLEY = 0, 1, 2
DEFAULT_BANDS = 4


def band_levels(k: int = DEFAULT_BANDS) -> np.ndarray:
    """G values painted for bands 0..k-1 (uint8)."""
    if not 2 <= k <= 16:
        raise ValueError(f"the number of bands must be 2..16, not {k}")
    return np.array([256 * (i + 1) // k - 1 for i in range(k)], dtype=np.uint8)


def band_index(elevation: np.ndarray, valid: np.ndarray, k: int = DEFAULT_BANDS) -> np.ndarray:
    """Band 0..k-1 of each valid pixel (min-max normalised height in k equal intervals); -1
    elsewhere."""
    out = np.full(elevation.shape, -1, dtype=np.int8)
    if not valid.any():
        return out
    norm = minmax01(elevation[valid])
    out[valid] = np.minimum((norm * k).astype(np.int64), k - 1)
    return out


def encode_map(bands: np.ndarray, ridges: np.ndarray, valleys: np.ndarray,
               k: int = DEFAULT_BANDS) -> np.ndarray:
    """HxWx3 uint8 map from band indices (-1 = invalid) and boolean stroke masks."""
    levels = band_levels(k)
    valid = bands >= 0
    out = np.zeros(bands.shape + (3,), dtype=np.uint8)
    out[..., BAND][valid] = levels[bands[valid]]
    out[..., RIDGE] = np.where(ridges & valid, 255, 0)
    out[..., VALLEY] = np.where(valleys & valid, 255, 0)
    return out


def decode_bands(green: np.ndarray, k: int = DEFAULT_BANDS) -> np.ndarray:
    """Band index of each pixel from a (possibly hand-drawn, antialiased) G channel:
    the nearest painted level; pixels darker than half the first level are -1 (unset)."""
    green = np.asarray(green)
    if green.dtype != np.uint8:   # out-of-range values belong to the nearest end, as before
        green = np.clip(green, 0, 255).astype(np.uint8)
    return _band_lookup(k)[green]


@functools.lru_cache(maxsize=None)
def _band_lookup(k: int) -> np.ndarray:
    """``decode_bands`` of every green value 0..255, as a table (one look-up per pixel)."""
    levels = band_levels(k).astype(np.int16)
    g = np.arange(256, dtype=np.int16)
    idx = np.abs(g[:, None] - levels).argmin(axis=-1).astype(np.int8)
    idx[g < levels[0] // 2] = -1
    idx.flags.writeable = False
    return idx
