"""Maps as people hand them in: loading (path, PIL image or array) and resizing to the model.

Loading gives strokes painted *over* the bands (pure red or blue, green 0 beneath them, as
image editors and the paper's drawing tool paint) the band they were drawn on
(:func:`bands_under_strokes`); maps in the encoding keep the band's green under a stroke.

Resizing keeps the map's meaning rather than its pixels:

* bands: the G channel is resampled (area average when shrinking), then snapped back to the
  nearest painted level, so no in-between greens appear;
* strokes: any stroke pixel marks the output pixels it covers (lines never break), the result
  is thinned to one-pixel centrelines (scikit-image ``skeletonize``) and redrawn at the
  training data's width (``stroke_fraction`` of the size), so a thick pen stroke on a big
  canvas looks like the strokes the model learned.
"""

from __future__ import annotations

import functools
import hashlib
import json
import math
import os
import threading
from collections import OrderedDict
from pathlib import Path

import edt
import numpy as np
from PIL import Image
from scipy import ndimage
from skimage.morphology import skeletonize

from terrasketch.arrays import box_of, resize_cells
from terrasketch.errors import TerrasketchError
from terrasketch.limits import MAX_MAP_SIDE as MAX_SIDE
from terrasketch.sketch.encoding import BAND, DEFAULT_BANDS, RIDGE, VALLEY, band_levels, decode_bands
from terrasketch.sketch.lines import LineParams, _disc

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
    arr, name = _pixels(source)
    return checked_map(arr, name)


def map_pixels(source) -> np.ndarray:
    """The HxWx3 uint8 pixels of a map image (a path, a PIL image or an array), checked for
    mode and size only: what :func:`checked_map` then reads as a map (a region pasted into
    a map is checked with the map)."""
    return _pixels(source)[0]


def checked_map(arr: np.ndarray, name: str = "the map ") -> np.ndarray:
    """HxWx3 uint8 pixels (:func:`map_pixels`) as a map: refused when they look like no map (a
    photo), strokes painted over the bands given their band back."""
    _refuse_non_maps(arr, name)
    return bands_under_strokes(arr)


def _pixels(source) -> tuple[np.ndarray, str]:
    """(:func:`map_pixels` of ``source``, how messages name it)."""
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
    name = _name(source) if isinstance(source, Image.Image) else "the map "
    if isinstance(source, Image.Image):
        if source.mode not in MAP_MODES:
            raise TerrasketchError(
                f"{_name(source)}has {len(source.getbands())} channel(s) (image mode {source.mode}); a "
                "topographic map is an RGB image (G: elevation bands, R: ridges, B: valleys)")
        # RGB and RGBA are read as they are (the alpha is dropped below): a conversion is a copy
        source = np.asarray(source if source.mode in ("RGB", "RGBA") else source.convert("RGB"))
    arr = np.asarray(source)
    if arr.ndim != 3 or arr.shape[2] not in (3, 4) or arr.dtype != np.uint8:
        raise TerrasketchError(f"a map must be an HxWx3 uint8 RGB image, got {arr.dtype} {arr.shape}")
    if min(arr.shape[:2]) < 8 or max(arr.shape[:2]) > MAX_SIDE:
        raise TerrasketchError(f"a map must be 8..{MAX_SIDE} px a side, got {arr.shape[1]}x{arr.shape[0]}")
    return np.ascontiguousarray(arr[..., :3]), name


#: a stroke pixel this dark in green was painted over its band: pure red or blue, the way
#: image editors and the paper's own drawing tool paint (no band level is this dark: 16
#: bands start at 15; the map encoding keeps the band's green under a stroke)
PAINTED_GREEN = 7
#: in a map with painted strokes, a pixel whose red or blue is above this is touched by a
#: stroke (an antialiased edge at 6 % coverage still is), so its green is not its band's
TOUCHED = 16


def bands_under_strokes(arr: np.ndarray) -> np.ndarray:
    """A map whose strokes were painted over the bands (green 0 under them, as in pure red /
    blue paint, antialiased edges dimming the green) in the map encoding: every pixel a stroke
    touches takes the green of the nearest pixel no stroke touches, so a stroke keeps the
    band it was drawn on (one drawn on black stays on black). Maps in the encoding, whose
    strokes keep their band's green, come back as they are (the same array)."""
    g = arr[..., BAND]
    dark = g <= PAINTED_GREEN
    if not dark.any():
        return arr
    r, b = arr[..., RIDGE], arr[..., VALLEY]
    if not (dark & ((r >= 128) | (b >= 128))).any():
        return arr
    touched = (r > TOUCHED) | (b > TOUCHED)
    if touched.all():
        return arr
    _, (iy, ix) = ndimage.distance_transform_edt(touched, return_indices=True)
    out = arr.copy()
    out[..., BAND][touched] = g[iy[touched], ix[touched]]
    return out


#: a map's ridges (R) and valleys (B) cover a few per cent of it and rarely the same pixel
#: (held-out maps: at most 0.07 %, 0.2 % saved as JPEG at quality 15); in photos, most
#: bright pixels are bright in both
MAX_RED_AND_BLUE = 0.05
#: pixels whose ridge or valley channel is neither off nor on (a map's strokes are 0 or 255;
#: its bands may sit at any level, K being 2..16): none in a map, at most 15 % in JPEGs of
#: held-out maps at quality 15, 54 % in a photo
MAX_OFF_PALETTE = 0.35
#: per value 0..255: neither off nor on
_HALF_ON = (np.arange(256) > 48) & (np.arange(256) < 207)
#: pixels looked at (a strided sample of larger maps: shares to a fraction of a per cent)
_SAMPLE = 2 ** 18


def _refuse_non_maps(arr: np.ndarray, name: str) -> None:
    """A photo is not a topographic map: refuse what looks like none (a JPEG *of* a map passes)."""
    step = max(1, int(math.sqrt(arr.shape[0] * arr.shape[1] / _SAMPLE)))
    px = arr[::step, ::step]
    r, b = px[..., 0], px[..., 2]
    both = float(np.mean((r > 100) & (b > 100)))
    off = float(np.mean(_HALF_ON[r] | _HALF_ON[b]))
    if both > MAX_RED_AND_BLUE or off > MAX_OFF_PALETTE:
        white = float(np.mean((r > 200) & (px[..., 1] > 200) & (b > 200)))
        if white > MAX_RED_AND_BLUE:   # a drawing on a white canvas: say what to paint instead
            raise TerrasketchError(f"{name}does not look like a topographic map ({white:.0%} of its pixels are "
                                   "white): a map is elevation bands in green, ridges in red and valleys in "
                                   "blue on black; paint unpainted ground black (it is read as the lowest band)")
        why = (f"{both:.0%} of its pixels are both red and blue" if both > MAX_RED_AND_BLUE
               else f"{off:.0%} of its pixels are half red or half blue")
        raise TerrasketchError(f"{name}does not look like a topographic map ({why}; a photo?): a map is "
                               "elevation bands in green, ridges in red and valleys in blue on black")


def resize_map(topo: np.ndarray, size: int | tuple[int, int], bands: int = DEFAULT_BANDS,
               params: LineParams = LineParams(), stroke_width: int | None = None) -> np.ndarray:
    """The map at ``size x size`` (or ``(rows, cols)``), bands snapped to their levels,
    strokes thin, unbroken and ``stroke_width`` px wide (default: the training data's width
    at that size, ``stroke_fraction`` of it)."""
    h, w = topo.shape[:2]
    oh, ow = (size, size) if isinstance(size, int) else size
    out = np.zeros((oh, ow, 3), np.uint8)
    g = np.asarray(topo[..., BAND] if (oh, ow) == (h, w) else np.round(resize_cells(topo[..., BAND], oh, ow)))
    if g.dtype != np.uint8:   # out-of-range values belong to the nearest end (decode_bands)
        g = np.clip(g, 0, 255).astype(np.uint8)
    # np.take: half the time of indexing by the array; each channel made contiguous, then
    # written into the interleaved map (a ufunc writing there directly is 5x slower)
    out[..., BAND] = np.take(_snapped_levels(bands), g)
    width = stroke_width or max(1, round(params.stroke_fraction * math.sqrt(oh * ow)))
    for ch in (RIDGE, VALLEY):
        stroke = topo[..., ch] >= 128
        if not stroke.any():
            continue
        if (h, w) != (oh, ow):
            stroke = resize_cells(stroke, oh, ow) > 0.0
        out[..., ch] = np.multiply(_thin(stroke, width), np.uint8(255))
    return out


@functools.lru_cache(maxsize=None)
def _snapped_levels(bands: int) -> np.ndarray:
    """Each green value 0..255 snapped to its band's level (``decode_bands``; 0 where unset),
    as a table: one look-up per pixel."""
    idx = decode_bands(np.arange(256, dtype=np.uint8), bands)
    out = np.where(idx >= 0, band_levels(bands)[np.maximum(idx, 0)], 0).astype(np.uint8)
    out.flags.writeable = False
    return out


#: Stroke masks of at least this many pixels have their thinned form remembered (the last
#: THIN_KEEP of them): a live edit redraws one stroke kind, and thinning the other one again
#: is a quarter of a second at 2048 px. A mask that differs from a remembered one in a region
#: is thinned again around that region only (:func:`_rethin`).
THIN_REMEMBER_PIXELS = 512 * 512
THIN_KEEP = 4
#: Re-thin around a change only while the crop stays under this share of the map.
RETHIN_MAX_SHARE = 0.5
_thinned: OrderedDict = OrderedDict()   # key -> (mask, skeleton, thinned at width)
_thinned_lock = threading.Lock()


def _thin(stroke: np.ndarray, width: int) -> np.ndarray:
    """The stroke mask skeletonised, then ``width`` px wide (read-only)."""
    key = None
    if stroke.size >= THIN_REMEMBER_PIXELS:
        key = (stroke.shape, width, hashlib.blake2b(np.packbits(stroke).tobytes(), digest_size=16).digest())
        with _thinned_lock:
            if key in _thinned:
                _thinned.move_to_end(key)
                return _thinned[key][2]
            recent = [v for k, v in _thinned.items() if k[0] == stroke.shape and k[1] == width]
    made = None
    if key is not None and recent:
        made = _rethin(stroke, width, recent)
    if made is None:
        centre = skeletonize(stroke)
        made = centre, ndimage.binary_dilation(centre, _disc(width)) if width > 1 else centre.copy()
    centre, out = made
    out.flags.writeable = False
    if key is not None:
        mask = stroke.copy()
        mask.flags.writeable = centre.flags.writeable = False
        with _thinned_lock:
            _thinned[key] = (mask, centre, out)
            while len(_thinned) > THIN_KEEP:
                _thinned.popitem(last=False)
    return out


def _grown(box, m: int, shape) -> tuple[slice, slice]:
    r0, r1, c0, c1 = box
    return slice(max(0, r0 - m), min(shape[0], r1 + m)), slice(max(0, c0 - m), min(shape[1], c1 + m))


def _rethin(stroke: np.ndarray, width: int, recent: list) -> tuple[np.ndarray, np.ndarray] | None:
    """The skeleton of ``stroke`` and its ``width`` px form, from the remembered mask nearest
    to it (the smallest box of changed pixels), thinned again around the change only; None
    when the crop would cover more than RETHIN_MAX_SHARE of the map.

    Zhang-Suen thinning decides each pixel from its 3x3 neighbourhood, so a change reaches
    only as far as the thinning goes on, which is about a stroke's half-width: on random
    edits of strokes 2-32 px wide, at most 1.5x the largest depth (distance to the
    background) of the old or new mask around it. The crop reaches ``m`` = 2 x that depth + 4 px
    past the kept part, and the kept part ``m`` past the change: the kept pixels see neither
    the crop's cut edges nor the change's reach beyond them, and every pixel outside keeps
    its remembered value. The depth is taken over the whole crop, grown until it holds.
    Equal to thinning afresh on the tests' random edits (``test_rethinning_...``)."""
    best = None
    for mask, centre, out in recent:
        box = box_of(mask != stroke)
        if box is None:
            return centre, out
        area = (box[1] - box[0]) * (box[3] - box[2])
        if best is None or area < best[0]:
            best = area, box, mask, centre, out
    _, box, mask, centre, out = best
    shape, m = stroke.shape, 4
    for _ in range(6):
        cr, cc = _grown(box, 2 * m, shape)
        if (cr.stop - cr.start) * (cc.stop - cc.start) > RETHIN_MAX_SHARE * stroke.size:
            return None
        both = np.ascontiguousarray(mask[cr, cc] | stroke[cr, cc])
        depth = float(edt.edt(both, black_border=False).max()) if both.any() else 0.0
        need = 2 * math.ceil(depth) + 4
        if need <= m:
            break
        m = need
    else:
        return None
    kr, kc = _grown(box, m, shape)
    inner = (slice(kr.start - cr.start, kr.stop - cr.start), slice(kc.start - cc.start, kc.stop - cc.start))
    new_centre = centre.copy()
    new_centre[kr, kc] = skeletonize(stroke[cr, cc])[inner]
    if width <= 1:
        return new_centre, new_centre.copy()
    r = width   # the disc's reach, generously: the dilation is redone a disc around the kept part
    dr, dc = _grown((kr.start, kr.stop, kc.start, kc.stop), r, shape)
    sr, sc = _grown((dr.start, dr.stop, dc.start, dc.stop), r, shape)
    new_out = out.copy()
    part = ndimage.binary_dilation(new_centre[sr, sc], _disc(width))
    new_out[dr, dc] = part[dr.start - sr.start:dr.stop - sr.start, dc.start - sc.start:dc.stop - sc.start]
    return new_centre, new_out


def stroke_width(patch: int, params: LineParams = LineParams()) -> int:
    """Pixels a stroke is wide in a training patch of ``patch`` px (2 at 128)."""
    return max(1, round(params.stroke_fraction * patch))


def canonical_map(topo: np.ndarray, patch: int, bands: int = DEFAULT_BANDS,
                  params: LineParams = LineParams()) -> np.ndarray:
    """The map at its own size and scale, as a model trained on ``patch`` px patches reads
    it: bands snapped, strokes redrawn at the width they have in a training patch."""
    return resize_map(topo, topo.shape[:2], bands, params, stroke_width=stroke_width(patch, params))
