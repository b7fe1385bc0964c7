"""Checking what the browser sends before any of it is decoded: size, type, pixel count.

Everything here works on bytes in memory: nothing from a request is written to disk.
"""

from __future__ import annotations

import base64
import binascii
import io
import warnings

import numpy as np
from PIL import Image

from terrasketch.errors import TerrasketchError
from terrasketch.limits import MAX_MAP_SIDE as MAX_SIDE
from terrasketch.sketch.drawing import checked_map, load_map, map_pixels

#: Largest upload accepted, bytes.
MAX_BYTES = 10 * 1024 * 1024

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


class UploadError(TerrasketchError):
    """A rejected upload; ``status`` is the HTTP status to answer with."""

    def __init__(self, message: str, status: int = 400):
        super().__init__(message)
        self.status = status


def check_size(data: bytes, what: str) -> None:
    """Refuse an empty upload (400) or one over :data:`MAX_BYTES` (413)."""
    if len(data) == 0:
        raise UploadError(f"the {what} is empty", 400)
    if len(data) > MAX_BYTES:
        raise UploadError(f"the {what} is {len(data) / 2**20:.1f} MB; the limit is "
                          f"{MAX_BYTES // 2**20} MB", 413)


def data_url_bytes(text: str, what: str = "map") -> bytes:
    """The bytes of a ``data:image/png;base64,...`` URL (or of bare base64)."""
    if not isinstance(text, str) or not text:
        raise UploadError(f"the {what} is missing", 422)
    if text.startswith("data:"):
        head, _, text = text.partition(",")
        if not head.endswith(";base64"):
            raise UploadError(f"the {what} must be a base64 data URL", 422)
    if len(text) > MAX_BYTES * 4 // 3 + 4:
        raise UploadError(f"the {what} is over {MAX_BYTES // 2**20} MB; the limit is "
                          f"{MAX_BYTES // 2**20} MB", 413)
    try:
        data = base64.b64decode(text, validate=True)
    except (binascii.Error, ValueError):
        raise UploadError(f"the {what} is not valid base64", 422) from None
    check_size(data, what)
    return data


def open_png(data: bytes, what: str = "map") -> Image.Image:
    """A PNG image from bytes, checked for type and size before its pixels are decoded."""
    check_size(data, what)
    if not data.startswith(PNG_MAGIC):
        raise UploadError(f"the {what} is not a PNG image; save it as PNG", 415)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error", Image.DecompressionBombWarning)
            im = Image.open(io.BytesIO(data), formats=["PNG"])
            w, h = im.size
            if w > MAX_SIDE or h > MAX_SIDE:
                raise UploadError(f"the {what} is {w}x{h} px; the limit is {MAX_SIDE} px a side", 413)
            if w < 8 or h < 8:
                raise UploadError(f"the {what} is {w}x{h} px; at least 8x8 is needed", 422)
            im.load()
    except (Image.DecompressionBombError, Image.DecompressionBombWarning):
        raise UploadError(f"the {what} claims more pixels than allowed (the limit is {MAX_SIDE} px a side)",
                          413) from None
    except (OSError, SyntaxError, ValueError) as e:
        raise UploadError(f"the {what} is not a readable PNG ({str(e).splitlines()[0] if str(e) else type(e).__name__})",
                          422) from None
    return im


def _as_upload_error(fn, arg, what: str):
    """``fn(arg)``, its user errors as a 422 naming the upload ``what``."""
    try:
        return fn(arg)
    except TerrasketchError as e:
        raise UploadError(str(e).replace("the map ", f"the {what} ", 1), 422) from None


def map_array(im: Image.Image, what: str = "map", canvas: bool = False) -> np.ndarray:
    """An uploaded map image as HxWx3 uint8, of any shape.  For the canvas (``canvas``),
    it must be square, or an aligned pair (sketch left, DEM right, twice as wide as high),
    which gives its left half."""
    w, h = im.size
    if canvas and w == 2 * h:
        im = im.crop((0, 0, h, h))   # the sketch half: the DEM half is no map, and is not checked as one
    elif canvas and w != h:
        raise UploadError(f"the {what} is {w}x{h} px; a map is square, or a pair twice as wide as high", 422)
    return _as_upload_error(load_map, im, what)


def map_and_pixels(im: Image.Image, what: str = "map") -> tuple[np.ndarray, np.ndarray]:
    """(the pixels, the map) of an uploaded map image: :func:`map_array`, with the pixels it
    was read from (what a later upload of a box of them is pasted into)."""
    pixels = _as_upload_error(map_pixels, im, what)
    return pixels, _as_upload_error(checked_map, pixels, what)


def patched_map(base: np.ndarray, im: Image.Image, box, what: str = "map") -> tuple[np.ndarray, np.ndarray]:
    """(the pixels, the map) of ``base`` (a map's pixels, :func:`map_pixels`) with the image
    ``im`` pasted at ``box`` (top, bottom, left, right; ends exclusive), checked as a whole map
    is: what the map the client holds is after an edit inside the box."""
    t, b, left, right = (int(v) for v in box)
    h, w = base.shape[:2]
    if not (0 <= t < b <= h and 0 <= left < right <= w):
        raise UploadError(f"the {what}_box {list(box)} is not inside the {w}x{h} map it patches", 422)
    if im.size != (right - left, b - t):
        raise UploadError(f"the {what} is {im.size[0]}x{im.size[1]} px; its box {list(box)} is "
                          f"{right - left}x{b - t}", 422)
    pixels = base.copy()
    pixels[t:b, left:right] = _as_upload_error(map_pixels, im, what)
    return pixels, _as_upload_error(checked_map, pixels, what)
