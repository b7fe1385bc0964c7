"""Maps as people draw them, made from real maps: the perturbations shared by training
augmentation (:mod:`terrasketch.data.augment`) and the hand-drawn evaluation protocol
(:mod:`terrasketch.evaluate.handdrawn`).

Each function takes and returns plain arrays (band indices ``int8``, strokes ``bool``) and
draws its randomness from a ``numpy.random.Generator``:

* :func:`reband`: the DEM's bands recut into fewer, adjacent bands (``count`` bands from
  ``offset``): a person who draws two greens means "low" and "high", and a map of band
  ``k`` only is a plain field. Because a map's bands are relative (band k is [k/K, (k+1)/K]
  of the terrain's range), ``count`` adjacent bands describe the DEM exactly as the full
  set does, so the true DEM stays a valid target (:func:`band_space`).
* :func:`blob_bands`: band edges smoothed into blobs (a Gaussian on the one-hot bands).
* :func:`drop_strokes`: whole strokes (connected components) left out.
* :func:`keep_one_stroke`: a single ridge or valley kept, the rest dropped.
* :func:`thin`, :func:`thicken`, :func:`jitter`: pen width and an unsteady hand.
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage
from skimage.morphology import skeletonize

_EIGHT = np.ones((3, 3), bool)


def reband(dem01: np.ndarray, bands: int, count: int, offset: int) -> np.ndarray:
    """Band indices ``offset .. offset + count - 1``: the 0..1 DEM cut into ``count`` equal
    intervals, shifted to start at band ``offset`` of ``bands``."""
    if not (1 <= count <= bands and 0 <= offset <= bands - count):
        raise ValueError(f"count {count} and offset {offset} do not fit {bands} bands")
    idx = np.minimum((np.asarray(dem01, np.float64) * count).astype(np.int64), count - 1)
    return (offset + idx).astype(np.int8)


def band_space(dem01: np.ndarray, bands: int, count: int, offset: int) -> np.ndarray:
    """The 0..1 DEM where a map rebanded with (count, offset) places it: ``(offset + count *
    h) / bands``; its min-max normalisation is the DEM again."""
    return ((offset + count * np.asarray(dem01, np.float32)) / bands).astype(np.float32)


def blob_bands(band_idx: np.ndarray, bands: int, sigma: float) -> np.ndarray:
    """Band indices with their edges smoothed into blobs (Gaussian of the one-hot, argmax)."""
    b = np.asarray(band_idx)
    present = np.unique(b)
    if present.size < 2:
        return b.astype(np.int8)
    stack = np.stack([ndimage.gaussian_filter((b == k).astype(np.float32), sigma, mode="nearest")
                      for k in present])
    return present[stack.argmax(0)].astype(np.int8)


def components(mask: np.ndarray) -> tuple[np.ndarray, int]:
    """8-connected components of a mask: (labels, count), as ``scipy.ndimage.label``."""
    return ndimage.label(mask, structure=_EIGHT)


def drop_strokes(mask: np.ndarray, rate: float, rng: np.random.Generator) -> np.ndarray:
    """The strokes with each connected component dropped with probability ``rate``."""
    labels, n = components(mask)
    if n == 0:
        return mask.copy()
    keep = np.concatenate([[False], rng.random(n) >= rate])
    return keep[labels]


def keep_one_stroke(ridges: np.ndarray, valleys: np.ndarray,
                    rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """One randomly chosen stroke (a connected component of either kind); the rest empty."""
    lr, nr = components(ridges)
    lv, nv = components(valleys)
    empty = np.zeros_like(ridges, bool)
    if nr + nv == 0:
        return empty, empty.copy()
    pick = int(rng.integers(nr + nv))
    if pick < nr:
        return lr == pick + 1, empty
    return empty, lv == pick - nr + 1


def thin(mask: np.ndarray) -> np.ndarray:
    """One-pixel centrelines."""
    return skeletonize(mask) if mask.any() else mask.copy()


def thicken(mask: np.ndarray, width: int) -> np.ndarray:
    """Centrelines redrawn ``width`` pixels wide (a disc pen)."""
    from terrasketch.sketch.lines import _disc
    return ndimage.binary_dilation(thin(mask), _disc(width)) if mask.any() else mask.copy()


def jitter(mask: np.ndarray, amplitude: float, rng: np.random.Generator,
           scale: float = 16.0) -> np.ndarray:
    """Strokes displaced by a smooth random field: up to about ``amplitude`` px, varying
    over ``scale`` px (an unsteady hand, not noise on every pixel)."""
    if not mask.any():
        return mask.copy()
    h, w = mask.shape
    field = []
    for _ in range(2):
        f = ndimage.gaussian_filter(rng.standard_normal((h, w)), scale, mode="wrap")
        f *= amplitude / max(float(np.abs(f).max()), 1e-9)
        field.append(f)
    yy, xx = np.mgrid[:h, :w].astype(np.float64)
    moved = ndimage.map_coordinates(mask.astype(np.float32), [yy + field[0], xx + field[1]],
                                    order=0, mode="nearest")
    return moved > 0.5
