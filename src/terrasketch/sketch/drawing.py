"""Maps as people hand them in: loading (path, PIL image or array) and resizing to the model.

Resizing keeps the map's meaning rather than its pixels:

* bands: the G channel is resampled (area average when shrinking), then snapped back to the
  nearest painted level, so no in-between greens appear;
* strokes: any stroke pixel marks the output pixels it covers (lines never break), the result
  is thinned to one-pixel centrelines (scikit-image ``skeletonize``) and redrawn at the
  training data's width (``stroke_fraction`` of the size), so a thick pen stroke on a big
  canvas looks like the strokes the model learned.
"""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

import numpy as np
from PIL import Image
from scipy import ndimage
from skimage.morphology import skeletonize

from terrasketch.errors import TerrasketchError
from terrasketch.sketch.encoding import BAND, DEFAULT_BANDS, RIDGE, VALLEY, band_levels, decode_bands
from terrasketch.sketch.lines import LineParams, _disc

MAX_SIDE = 4096
#: PIL modes that can hold a map (palette images convert to RGB losslessly).
MAP_MODES = ("RGB", "RGBA", "P", "PA")


def _name(im: Image.Image) -> str:
    name = im.info.get("name")
    return f"{name} " if name else "the map "


#: the PNG text chunk where a map made from a real DEM keeps where it lies (Georef JSON)
GEOREF_CHUNK = "terrasketch:georef"


def georef_text(georef) -> dict[str, str]:
    """The PNG text chunks of a map's georeference (none without one)."""
    return {} if georef is None else {GEOREF_CHUNK: json.dumps(georef.to_json())}


def map_georef(path: str | os.PathLike):
    """The georeference a map PNG carries (``extract`` writes it), or None."""
    from terrasketch.geo import Georef
    try:
        with Image.open(path) as im:
            text = getattr(im, "text", {}) or {}
    except (OSError, SyntaxError):
        return None
    if GEOREF_CHUNK not in text:
        return None
    try:
        data = json.loads(text[GEOREF_CHUNK])
    except ValueError:
        raise TerrasketchError(f"{path}: its {GEOREF_CHUNK} text chunk is not JSON") from None
    return Georef.from_json(data)


def load_map(source) -> np.ndarray:
    """An HxWx3 uint8 map from a path, a PIL image or an array (HxWx3 or HxWx4 uint8)."""
    if isinstance(source, (str, os.PathLike)):
        path = Path(source)
        if not path.exists():
            raise TerrasketchError(f"{path}: no such file")
        try:
            with Image.open(path) as im:
                if max(im.size) > MAX_SIDE:
                    raise TerrasketchError(f"{path} is {im.size[0]}x{im.size[1]}; maps are limited "
                                           f"to {MAX_SIDE} px a side")
                im.load()
                source = im.copy()
                source.info["name"] = path.name
        except Image.DecompressionBombError:
            raise TerrasketchError(f"{path} claims too many pixels") from None
        except (OSError, SyntaxError) as e:
            raise TerrasketchError(f"{path} is not a readable image ({e})") from None
    if isinstance(source, Image.Image):
        if source.mode not in MAP_MODES:
            raise TerrasketchError(
                f"{_name(source)}has {len(source.getbands())} channel(s) (image mode {source.mode}); a "
                "topographic map is an RGB image (G: elevation bands, R: ridges, B: valleys)")
        source = np.asarray(source.convert("RGB"))
    arr = np.asarray(source)
    if arr.ndim != 3 or arr.shape[2] not in (3, 4) or arr.dtype != np.uint8:
        raise TerrasketchError(f"a map must be an HxWx3 uint8 RGB image, got {arr.dtype} {arr.shape}")
    if min(arr.shape[:2]) < 8 or max(arr.shape[:2]) > MAX_SIDE:
        raise TerrasketchError(f"a map must be 8..{MAX_SIDE} px a side, got {arr.shape[1]}x{arr.shape[0]}")
    return np.ascontiguousarray(arr[..., :3])


def _resize_float(a: np.ndarray, h: int, w: int) -> np.ndarray:
    shrinking = h <= a.shape[0] and w <= a.shape[1]
    method = Image.Resampling.BOX if shrinking else Image.Resampling.BILINEAR
    return np.asarray(Image.fromarray(a.astype(np.float32), mode="F").resize((w, h), method))


def resize_map(topo: np.ndarray, size: int | tuple[int, int], bands: int = DEFAULT_BANDS,
               params: LineParams = LineParams(), stroke_width: int | None = None) -> np.ndarray:
    """The map at ``size x size`` (or ``(rows, cols)``), bands snapped to their levels,
    strokes thin, unbroken and ``stroke_width`` px wide (default: the training data's width
    at that size, ``stroke_fraction`` of it)."""
    h, w = topo.shape[:2]
    oh, ow = (size, size) if isinstance(size, int) else size
    out = np.zeros((oh, ow, 3), np.uint8)
    g = topo[..., BAND] if (oh, ow) == (h, w) else np.clip(np.round(_resize_float(topo[..., BAND], oh, ow)), 0, 255)
    idx = decode_bands(g.astype(np.uint8), bands)
    levels = band_levels(bands)
    out[..., BAND] = np.where(idx >= 0, levels[np.maximum(idx, 0)], 0)
    width = stroke_width or max(1, round(params.stroke_fraction * math.sqrt(oh * ow)))
    for ch in (RIDGE, VALLEY):
        stroke = topo[..., ch] >= 128
        if not stroke.any():
            continue
        if (h, w) != (oh, ow):
            stroke = _resize_float(stroke, oh, ow) > 0.0
        centre = skeletonize(stroke)
        if width > 1:
            centre = ndimage.binary_dilation(centre, _disc(width))
        out[..., ch] = np.where(centre, 255, 0)
    return out


def stroke_width(patch: int, params: LineParams = LineParams()) -> int:
    """Pixels a stroke is wide in a training patch of ``patch`` px (2 at 128)."""
    return max(1, round(params.stroke_fraction * patch))


def canonical_map(topo: np.ndarray, patch: int, bands: int = DEFAULT_BANDS,
                  params: LineParams = LineParams()) -> np.ndarray:
    """The map at its own size and scale, as a model trained on ``patch`` px patches reads
    it: bands snapped, strokes redrawn at the width they have in a training patch."""
    return resize_map(topo, topo.shape[:2], bands, params, stroke_width=stroke_width(patch, params))
