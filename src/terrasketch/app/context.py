"""What every endpoint shares (:class:`AppContext`: the pipeline, the shipped real patches,
the model gate) and the conversions between the API's formats and arrays."""

from __future__ import annotations

import base64
import io
import json
import secrets
import threading
from collections import OrderedDict
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path

import numpy as np
import pybase64
from fastapi import Request
from fastapi.responses import Response
from PIL import Image

from terrasketch.app.gate import ModelGate
from terrasketch.app.schemas import Terrain
from terrasketch.app.uploads import UploadError, data_url_bytes, map_and_pixels, map_array, open_png, patched_map
from terrasketch.arrays import box_of
from terrasketch.limits import MAX_CANVAS
from terrasketch.pipeline import TerrainPipeline, TerrainResult

SAMPLES = Path(str(resources.files("terrasketch.app").joinpath("samples.npz")))


class Samples:
    """Held-out real test patches shipped with the package (``scripts/make_samples.py``)."""

    def __init__(self, path: Path = SAMPLES):
        with np.load(path, allow_pickle=False) as f:
            self.maps = f["maps"]
            self.meta = json.loads(str(f["meta"]))

    def __len__(self) -> int:
        return len(self.maps)


@dataclass
class AppContext:
    pipe: TerrainPipeline
    real: Samples
    gate: ModelGate
    model_name: str
    #: the pipeline's edit cache (None for patch models): a stroke regenerates only what it reaches
    edits: object = None
    #: the terrains answered lately, so that the next answer to a client can be what changed
    shown: "Shown" = field(default_factory=lambda: Shown())

    def the_map(self, text: str, what: str = "map") -> np.ndarray:
        """A map sent as a PNG data URL, checked, as an array."""
        return map_array(open_png(data_url_bytes(text, what), what), what)

    def request_map(self, t: Terrain) -> tuple[np.ndarray, np.ndarray]:
        """(the pixels, the map) a terrain request's ``map`` names: the map sent, or with
        ``map_box`` that box pasted into the map of the terrain ``base`` names."""
        box = getattr(t, "map_box", None)
        im = open_png(data_url_bytes(t.map, "map"), "map")
        if box is None:
            return map_and_pixels(im)
        if t.base is None:
            raise UploadError("map_box needs base: the token of the terrain whose map the box patches", 422)
        base = self.shown.pixels(t.base)
        if base is None:
            raise UploadError("the map of the base terrain is forgotten (the server keeps its last few): "
                              "send the whole map", 409)
        return patched_map(base, im, box)

    def terrain(self, t: Terrain, georef=None) -> TerrainResult:
        """The terrain a specification names: a map (z = mu or a seeded sample), or a blend;
        made for the request's pixel size, or with ``georef`` (a ``Georef`` the terrain is
        placed by) for that place's own ground pixels, the mean of their sides (as the page
        shows a DEM upload's map)."""
        a = self.request_map(t)[1]
        px = t.pixel_size if georef is None else georef.pixel_metres(a.shape[:2])
        if is_blend(t):
            return self.pipe.interpolate(a, self.the_map(t.map_b, "map_b"), [t.g], pixel_size=px,
                                         pixel_size_b=t.pixel_size_b)[0]
        return self.pipe.generate(a, seed=t.seed, temperature=t.temperature, edits=self.edits, pixel_size=px)

    def canvas_size(self, size: int | None) -> int:
        """A canvas size asked for (None: the model's patch), checked against the app's range."""
        if size is None:
            return self.pipe.size
        if not self.pipe.size <= size <= MAX_CANVAS:
            raise UploadError(f"size must be {self.pipe.size}..{MAX_CANVAS} px, not {size}", 422)
        return size


def is_blend(t: Terrain) -> bool:
    """Whether a terrain request names a blend of two maps; a clear error for half of one."""
    if t.map_b is None and t.g is None:
        if t.pixel_size_b is not None:
            raise UploadError("pixel_size_b is slot B's pixel size: it goes with map_b and g (a blend)", 422)
        return False
    if t.map_b is None or t.g is None:
        raise UploadError("interpolation needs both map_b and g", 422)
    return True


def context(request: Request) -> AppContext:
    """The app's shared state (a FastAPI dependency)."""
    return request.app.state.ctx


def png_data_url(arr: np.ndarray) -> str:
    """An image array as a ``data:image/png;base64,...`` URL (how maps travel to the page)."""
    buf = io.BytesIO()
    Image.fromarray(arr).save(buf, format="PNG")
    return "data:image/png;base64," + base64.b64encode(buf.getvalue()).decode()


def heights_json(result: TerrainResult, **extra) -> bytes:
    """A terrain's 0..1 heights for the page as a JSON object (the API's ``Heights``, plus
    ``extra``): width, height and little-endian float32 rows in base64."""
    h = np.ascontiguousarray(result.height, dtype="<f4")
    return _heights_bytes(h, h.shape, **extra)


def _heights_bytes(rows: np.ndarray, shape, **extra) -> bytes:
    """``{"width", "height", **extra, "data"}`` of ``rows`` (the whole terrain of ``shape``, or
    the box ``extra`` names).

    Written by hand: the base64 text needs no escaping, and ``json.dumps`` scanning it took
    ~110 ms at 2048 px (22 MB); SIMD base64 (pybase64) takes 2.5 ms there, the standard
    library's ~40."""
    rows = np.ascontiguousarray(rows, dtype="<f4")
    head = json.dumps({"width": int(shape[1]), "height": int(shape[0]), **extra})
    data = pybase64.b64encode(memoryview(rows).cast("B")) if rows.size else b""
    return head[:-1].encode() + b', "data": "' + data + b'"}'


class Shown:
    """The terrains ``/api/generate`` answered lately, by token, as their clients hold them. A
    client names the one it holds as its next request's ``base``; when the new terrain
    differs from it by more than ``TOLERANCE`` only inside a box (a ridge or valley on a
    large canvas changes ~5-30 % of it), the answer carries that box alone, which is less to
    send, decode and draw. What the client then holds (the base outside the box, the new
    terrain inside) is what is kept under the new token, so a client's terrain is never more
    than ``TOLERANCE`` from the true one, however many edits follow. At most ``keep``
    terrains, and fewer when they would take over ``max_bytes``; an unknown or evicted base
    gets a whole answer. Each terrain keeps the pixels of the map it was made from, so that a
    client's next map can be the box it edited (``map_box``), pasted into them."""

    #: heights (0..1) closer than this to the base count as unchanged: an edit regenerates
    #: crops, whose kept pixels come back a float32 rounding (~1e-7) off in places, and the
    #: box of exact changes was up to twice the box of real ones
    TOLERANCE = 1e-6
    #: a box answer only while the box is at most this share of the terrain
    MAX_BOX_SHARE = 0.6

    def __init__(self, keep: int = 8, max_bytes: int = 128 * 2 ** 20):
        self.keep, self.max_bytes = keep, max_bytes
        self._made: OrderedDict[str, tuple[np.ndarray, np.ndarray | None]] = OrderedDict()   # heights, map pixels
        self._lock = threading.Lock()

    def pixels(self, token: str) -> np.ndarray | None:
        """The pixels of the map that made the terrain ``token`` names (None: forgotten, or
        not made from one map)."""
        with self._lock:
            made = self._made.get(token)
        return None if made is None else made[1]

    def answer(self, result: TerrainResult, base: str | None = None, binary: bool = False,
               pixels: np.ndarray | None = None, **extra) -> Response:
        """The API's ``GenerateAnswer`` of ``result``: a new token, and the box that differs
        from ``base`` when that is known and the box is small enough. ``binary``: as
        :func:`binary_heights` (the page's form), else JSON. ``pixels``: the map's
        (:meth:`AppContext.request_map`), kept with the terrain for a later ``map_box``."""
        h = np.ascontiguousarray(result.height, dtype="<f4")
        with self._lock:
            old = self._made.get(base) if base else None
            old = None if old is None else old[0]
        box, held = None, h
        if old is not None and old.shape == h.shape:
            box = box_of(np.abs(old - h) > self.TOLERANCE) or (0, 0, 0, 0)
            if (box[1] - box[0]) * (box[3] - box[2]) <= self.MAX_BOX_SHARE * h.size:
                held = old.copy()
                held[box[0]:box[1], box[2]:box[3]] = h[box[0]:box[1], box[2]:box[3]]
            else:
                box = None
        token = secrets.token_hex(8)
        with self._lock:
            self._made[token] = held, pixels
            while len(self._made) > self.keep or (len(self._made) > 1 and sum(
                    a.nbytes + (0 if p is None else p.nbytes) for a, p in self._made.values()) > self.max_bytes):
                self._made.popitem(last=False)
        rows = h if box is None else h[box[0]:box[1], box[2]:box[3]]
        extra = {**extra, "token": token, "box": None if box is None else list(box)}
        if binary:
            return binary_heights(rows, h.shape, **extra)
        return JSONBytes(_heights_bytes(rows, h.shape, **extra))


#: the media type of a binary heights answer, and the header that carries its other fields
BINARY = "application/octet-stream"
BINARY_HEADER = "X-Terrasketch-Heights"


def wants_binary(request: Request) -> bool:
    """Whether a request asks for heights as raw bytes (``Accept: application/octet-stream``)."""
    return BINARY in request.headers.get("accept", "")


def binary_heights(rows: np.ndarray, shape, **extra) -> Response:
    """A heights answer as raw bytes: the body is little-endian float32 ``rows`` (the whole
    terrain of ``shape``, or the box ``extra`` names), row by row from the top; the other
    fields (``width``, ``height``, ``extra``) are a JSON object in the ``X-Terrasketch-Heights``
    header. What the page asks for: no base64 to encode here, nor to parse and decode in the
    browser (a 1024 px terrain is 5.6 MB of JSON text)."""
    head = json.dumps({"width": int(shape[1]), "height": int(shape[0]), **extra})
    body = np.ascontiguousarray(rows, dtype="<f4").tobytes()
    return Response(body, media_type=BINARY, headers={BINARY_HEADER: head})


class JSONBytes(Response):
    """A JSON answer already serialised (:func:`heights_json`): FastAPI passes a Response
    through as it is, and the route's ``response_model`` still documents it."""

    media_type = "application/json"


def variants_answer(results, seeds) -> JSONBytes:
    """The API's ``VariantsAnswer``: ``{"variants": [heights_json(result, seed=seed), ...]}``."""
    return JSONBytes(b'{"variants": [' + b", ".join(heights_json(r, seed=s) for r, s in zip(results, seeds)) + b"]}")
