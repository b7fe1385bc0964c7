"""The "aligned pair" image layout of pix2pix and the authors' released samples.

One 8-bit PNG of ``S x 2S`` pixels: the topographic map on the left, the DEM on the right as
gray levels (the patch min-max normalised to 0..255).  Heights are relative in this layout.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
from PIL import Image

from terrasketch.errors import TerrasketchError
from terrasketch.render import save_png
from terrasketch.sketch.drawing import bands_under_strokes


def read_pair(path: str | os.PathLike) -> tuple[np.ndarray, np.ndarray]:
    """(map HxWx3 uint8, DEM HxW float32 in 0..1) from an aligned-pair PNG; strokes painted
    over the bands get back the band beneath them, as in :func:`~terrasketch.sketch.drawing.load_map`."""
    path = Path(path)
    try:
        with Image.open(path) as im:
            im.load()
            if im.mode not in ("RGB", "RGBA", "L", "P"):
                raise TerrasketchError(f"{path} is a {im.mode} image; aligned pairs are 8-bit RGB")
            arr = np.asarray(im.convert("RGB"))
    except Image.DecompressionBombError:
        raise TerrasketchError(f"{path} claims too many pixels") from None
    except (OSError, SyntaxError) as e:
        raise TerrasketchError(f"{path} is not a readable image ({e})") from None
    h, w = arr.shape[:2]
    if w != 2 * h:
        raise TerrasketchError(f"{path} is {w}x{h}; an aligned pair is twice as wide as high "
                               "(sketch left, DEM right)")
    sketch, dem = bands_under_strokes(arr[:, :h].copy()), arr[:, h:]
    return sketch, (dem.astype(np.float32).mean(axis=-1) / 255.0).astype(np.float32)


def pair_image(sketch: np.ndarray, elevation: np.ndarray) -> np.ndarray:
    """The aligned pair of a map and its DEM: the map left, the DEM's min-max grey levels right."""
    e = np.asarray(elevation, dtype=np.float64)
    lo, hi = np.nanmin(e), np.nanmax(e)
    gray = np.round((e - lo) / (hi - lo if hi > lo else 1.0) * 255).astype(np.uint8)
    return np.concatenate([sketch, np.repeat(gray[..., None], 3, axis=-1)], axis=1)


def write_pair(path: str | os.PathLike, sketch: np.ndarray, elevation: np.ndarray) -> Path:
    """Write a map and its DEM as an aligned-pair PNG, atomically."""
    return save_png(path, pair_image(sketch, elevation))
