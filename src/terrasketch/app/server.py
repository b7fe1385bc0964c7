"""The authoring app's HTTP layer: thin FastAPI endpoints over :class:`TerrainPipeline`.

``create_app(pipeline)`` returns the app; ``terrasketch serve`` runs it with uvicorn.
Model calls run one at a time, off the event loop (:class:`ModelGate`): a request whose
client has gone by its turn (the page aborts a terrain request a newer stroke supersedes)
is dropped without touching the model, so stale work never queues behind the latest.
Requests carry maps as PNG data URLs and get heights back as base64 float32 (0..1, row
major, little-endian), so the page can shade and mesh them itself.  Uploads are checked in
memory (:mod:`terrasketch.app.uploads`); nothing a request sends is written to disk, and
files leave only as explicit downloads.  ``docs/api.md`` documents every endpoint.
"""

from __future__ import annotations

import asyncio
import base64
import io
import json
import threading
import time
import zipfile
from importlib import resources
from pathlib import Path
from typing import Literal

import numpy as np
from fastapi import FastAPI, Query, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import FileResponse, JSONResponse, Response
from fastapi.staticfiles import StaticFiles
from starlette.concurrency import run_in_threadpool
from PIL import Image
from pydantic import BaseModel, Field

from terrasketch import __version__
from terrasketch.app.uploads import (MAX_BYTES, MAX_SIDE, UploadError, check_size, data_url_bytes,
                                     map_array, open_png)
from terrasketch.errors import TerrasketchError
from terrasketch.pipeline import TerrainPipeline, TerrainResult
from terrasketch.sketch.drawing import resize_map
from terrasketch.sketch.encoding import band_levels

STATIC = Path(str(resources.files("terrasketch.app").joinpath("static")))
SAMPLES = Path(str(resources.files("terrasketch.app").joinpath("samples.npz")))
#: Export formats offered for download, with their file suffix and media type.
DOWNLOADS = {"geotiff": (".tif", "image/tiff"), "png16": (".png", "image/png"),
             "r16": (".r16", "application/octet-stream"), "glb": (".glb", "model/gltf-binary"),
             "obj": (".obj", "model/obj"), "stl": (".stl", "model/stl")}
MAX_VARIANTS = 12
MAX_FRAMES = 60
#: Largest canvas the page offers (terrain from overlapping model tiles past the model's size).
MAX_CANVAS = 2048


# ---------------------------------------------------------------------------- requests

class Terrain(BaseModel):
    """What to generate: a map (z = mu, or a seeded sample), or a blend of two maps."""

    map: str = Field(description="the topographic map, a PNG data URL")
    seed: int | None = Field(None, ge=0, lt=2**63, description="sample z = mu + T*sigma*eps from this seed; null: z = mu")
    temperature: float = Field(1.0, ge=0, le=4, allow_inf_nan=False, description="T, the spread of samples")
    map_b: str | None = Field(None, description="slot B's map: with g, interpolate z = g*mu_A + (1-g)*mu_B")
    g: float | None = Field(None, ge=0, le=1, allow_inf_nan=False, description="the interpolation weight of map (A)")


class Units(BaseModel):
    min_elevation: float = Field(0.0, ge=-12000, le=9000, allow_inf_nan=False, description="metres at height 0")
    max_elevation: float | None = Field(None, ge=-12000, le=20000, allow_inf_nan=False, description="metres at height 1 (default: min + the model's typical relief)")
    pixel_size: float | None = Field(None, gt=0, le=1e5, allow_inf_nan=False, description="ground metres per pixel (default: the model's)")


class ExportRequest(Terrain, Units):
    format: Literal["geotiff", "png16", "r16", "glb", "obj", "stl"] = "geotiff"
    name: str = Field("terrain", pattern=r"^[A-Za-z0-9_.-]{1,64}$", description="download file stem")
    unity: bool = Field(False, description="png16/r16: resample to Unity's square 2^n+1 size")
    max_triangles: int | None = Field(None, ge=2, le=50_000_000, description="meshes: decimate to at most this many")


class VariantsRequest(BaseModel):
    map: str
    n: int = Field(6, ge=1, le=MAX_VARIANTS)
    seed: int = Field(0, ge=0, lt=2**63, description="variant k uses seed + k")
    temperature: float = Field(1.0, ge=0, le=4, allow_inf_nan=False)


class AnimationRequest(Units):
    map: str = Field(description="slot A (g = 1)")
    map_b: str = Field(description="slot B (g = 0)")
    frames: int = Field(24, ge=2, le=MAX_FRAMES)
    format: Literal["gif", "zip"] = "gif"
    duration_ms: int = Field(80, ge=10, le=2000, description="per frame (GIF)")


# ---------------------------------------------------------------------------- the app

class BodyLimit:
    """Refuses POSTs without a Content-Length or over the upload limit before reading them.
    Plain ASGI (not Starlette's BaseHTTPMiddleware, whose wrapped ``receive`` hides a client's
    disconnect from the endpoint, which :class:`ModelGate` relies on)."""

    def __init__(self, app):
        self.app = app

    async def __call__(self, scope, receive, send):
        if scope["type"] == "http" and scope["method"] == "POST":
            length = dict(scope["headers"]).get(b"content-length")
            problem = None
            if length is None:
                problem = ("send a Content-Length header", 411)
            elif not length.isdigit() or int(length) > MAX_BYTES * 4 // 3 + 65536:
                problem = (f"the request is over {MAX_BYTES // 2**20} MB; the limit is "
                           f"{MAX_BYTES // 2**20} MB", 413)
            if problem:
                await JSONResponse({"detail": problem[0]}, status_code=problem[1])(scope, receive, send)
                return
        await self.app(scope, receive, send)


class ClientGone(Exception):
    """The client closed its request before the model got to it."""


class ModelGate:
    """One model call at a time, in a worker thread, in arrival order. When a request's
    turn comes and its client has disconnected, the call is skipped (``dropped``): a page
    that aborted a superseded request leaves no stale work on the server.

    Terrain requests (``run_batched``) wait together: when the model frees up, every waiting
    one of the first one's map shape goes in one batch (``batch_fn``, at most
    ``max_batch``), so concurrent clients share model calls instead of queueing one by one.
    """

    def __init__(self, batch_fn=None, max_batch: int = 16):
        self.lock = asyncio.Lock()
        self.batch_fn = batch_fn
        self.max_batch = max_batch
        self.waiting: list[tuple[Request, tuple, object, asyncio.Future]] = []
        self.calls = 0
        self.dropped = 0
        self.cancelled = 0   # calls stopped part-way because their client left
        self.batched = 0     # terrain requests answered from batches of two or more

    async def run(self, request: Request, fn, *args, cancellable: bool = False):
        """``fn(*args)`` in a worker thread when the request's turn comes. ``cancellable``:
        ``fn`` also gets ``stop``, a :class:`threading.Event` set if the client disconnects
        while it runs; ``fn`` checks it between steps and raises :class:`ClientGone`."""
        # asked once on arrival too: besides catching a client already gone, it lets the
        # server read the connection again (it stops reading after a large body), so a
        # disconnect while waiting is seen by the time the request's turn comes
        if await request.is_disconnected():
            self.dropped += 1
            raise ClientGone
        async with self.lock:
            if await request.is_disconnected():
                self.dropped += 1
                raise ClientGone
            self.calls += 1
            if not cancellable:
                return await run_in_threadpool(fn, *args)
            stop = threading.Event()
            watcher = asyncio.create_task(_watch(request, stop))
            try:
                return await run_in_threadpool(fn, *args, stop)
            finally:
                watcher.cancel()

    async def run_batched(self, request: Request, item, key) -> object:
        """``(batch_fn([item, ...])[i], ms)`` for this request's ``item``, batched with the
        waiting items of the same ``key`` (the map's shape); ``ms``: the model call's time."""
        if await request.is_disconnected():
            self.dropped += 1
            raise ClientGone
        fut = asyncio.get_running_loop().create_future()
        self.waiting.append((request, item, key, fut))
        async with self.lock:
            if not fut.done():           # not answered by an earlier batch: this one leads
                await self._run_batch(key)
        return await fut

    async def _run_batch(self, key) -> None:
        mine = [w for w in self.waiting if w[2] == key][:self.max_batch]
        self.waiting = [w for w in self.waiting if not any(w is m for m in mine)]
        live = []
        for w in mine:
            if await w[0].is_disconnected():
                self.dropped += 1
                w[3].set_exception(ClientGone())
            else:
                live.append(w)
        if not live:
            return
        self.calls += 1
        try:
            results = await self._timed([w[1] for w in live])
        except Exception as e:           # noqa: BLE001 - handed to the requests
            if len(live) == 1:
                live[0][3].set_exception(e)
                return
            for w in live:               # one request's problem stays its own: one by one
                try:
                    w[3].set_result((await self._timed([w[1]]))[0])
                except Exception as e1:  # noqa: BLE001
                    w[3].set_exception(e1)
            return
        if len(live) > 1:
            self.batched += len(live)
        for w, r in zip(live, results):
            w[3].set_result(r)

    async def _timed(self, items) -> list[tuple[object, float]]:
        """``batch_fn(items)`` in a worker thread, each result with the call's time in ms."""
        t0 = time.perf_counter()
        results = await run_in_threadpool(self.batch_fn, items)
        ms = (time.perf_counter() - t0) * 1e3
        return [(r, ms) for r in results]


async def _watch(request: Request, stop: threading.Event, every_s: float = 0.1) -> None:
    while not stop.is_set():
        if await request.is_disconnected():
            stop.set()
            return
        await asyncio.sleep(every_s)


class Samples:
    """Held-out real test patches shipped with the package (``scripts/make_samples.py``)."""

    def __init__(self, path: Path = SAMPLES):
        with np.load(path, allow_pickle=False) as f:
            self.maps = f["maps"]
            self.meta = json.loads(str(f["meta"]))

    def __len__(self) -> int:
        return len(self.maps)


def _png_data_url(arr: np.ndarray) -> str:
    buf = io.BytesIO()
    Image.fromarray(arr).save(buf, format="PNG")
    return "data:image/png;base64," + base64.b64encode(buf.getvalue()).decode()


def _heights(result: TerrainResult) -> dict:
    h = np.ascontiguousarray(result.height, dtype="<f4")
    return {"width": int(h.shape[1]), "height": int(h.shape[0]),
            "data": base64.b64encode(h.tobytes()).decode()}


def _one_line(e: RequestValidationError) -> str:
    parts = []
    for err in e.errors():
        where = ".".join(str(p) for p in err.get("loc", ()) if p not in ("body", "query"))
        parts.append(f"{where}: {err.get('msg', 'invalid')}" if where else err.get("msg", "invalid"))
    return "; ".join(parts) or "invalid request"


def create_app(pipeline: TerrainPipeline | None = None, samples: Samples | None = None) -> FastAPI:
    pipe = pipeline or TerrainPipeline.from_pretrained()
    real = samples or Samples()
    app = FastAPI(title="terrasketch", version=__version__,
                  description="Sketch-to-terrain authoring: topographic maps in, DEMs out. "
                              "Request and response formats: docs/api.md.")
    model_name = pipe.folder.name if pipe.folder else "model"
    def _batch(items):
        return pipe.generate_batch([m for m, _, _ in items], [s for _, s, _ in items], [t for _, _, t in items])

    gate = ModelGate(_batch)
    app.state.gate = gate

    @app.exception_handler(ClientGone)
    async def _gone(request: Request, e: ClientGone):
        return Response(status_code=499)   # nobody is listening; the status is for logs

    @app.exception_handler(TerrasketchError)
    async def _user_error(request: Request, e: TerrasketchError):
        return JSONResponse({"detail": str(e)}, status_code=getattr(e, "status", 400))

    @app.exception_handler(RequestValidationError)
    async def _bad_request(request: Request, e: RequestValidationError):
        return JSONResponse({"detail": _one_line(e)}, status_code=422)

    app.add_middleware(BodyLimit)

    def the_map(text: str, what: str = "map") -> np.ndarray:
        return map_array(open_png(data_url_bytes(text, what), what), what)

    def terrain(t: Terrain) -> TerrainResult:
        a = the_map(t.map)
        if t.map_b is not None or t.g is not None:
            if t.map_b is None or t.g is None:
                raise UploadError("interpolation needs both map_b and g", 422)
            b = the_map(t.map_b, "map_b")
            return pipe.interpolate(a, b, [t.g])[0]
        return pipe.generate(a, seed=t.seed, temperature=t.temperature)

    @app.get("/", include_in_schema=False)
    def index():
        return FileResponse(STATIC / "index.html", headers={"Cache-Control": "no-cache"})

    app.mount("/static", StaticFiles(directory=STATIC), name="static")

    @app.get("/api/info")
    def info():
        """The model and the limits the page works with."""
        return {"version": __version__, "model": model_name, "kind": pipe.kind, "size": pipe.size,
                "bands": pipe.bands, "band_levels": [int(v) for v in band_levels(pipe.bands)],
                "latent": pipe.latent, "typical_relief_m": pipe.default_relief,
                "typical_pixel_size_m": pipe.default_pixel_size, "formats": list(DOWNLOADS),
                "samples": len(real), "max_upload_bytes": MAX_BYTES, "max_side": MAX_SIDE,
                "max_variants": MAX_VARIANTS, "max_canvas": MAX_CANVAS}

    @app.get("/api/stats")
    def stats():
        """Model calls made, requests dropped because their client left before their turn, and
        calls stopped part-way (animations) because it left while they ran."""
        return {"model_calls": gate.calls, "dropped": gate.dropped, "cancelled": gate.cancelled,
                "batched": gate.batched}

    @app.post("/api/generate")
    async def generate(t: Terrain, request: Request):
        """Heights (0..1) of a map, a seeded sample of it, or an A/B blend. Concurrent
        requests for maps of one size share a model call."""
        if t.map_b is None and t.g is None:
            a = await run_in_threadpool(the_map, t.map)
            result, ms = await gate.run_batched(request, (a, t.seed, t.temperature), a.shape)
            return dict(_heights(result), ms=round(ms, 2))

        def work():
            t0 = time.perf_counter()
            out = _heights(terrain(t))
            out["ms"] = round((time.perf_counter() - t0) * 1e3, 2)
            return out
        return await gate.run(request, work)

    @app.post("/api/variants")
    async def variants(v: VariantsRequest, request: Request):
        """``n`` samples; variant k is exactly /api/generate with seed + k."""
        seeds = [v.seed + k for k in range(v.n)]
        results = await gate.run(request, lambda: pipe.samples(the_map(v.map), seeds, v.temperature))
        return {"variants": [dict(_heights(r), seed=s) for r, s in zip(results, seeds)]}

    @app.post("/api/export")
    async def export(x: ExportRequest, request: Request):
        """The terrain as a file in metres: GeoTIFF, 16-bit PNG, RAW 16-bit, .glb, OBJ or STL."""
        return await gate.run(request, export_file, x)

    def export_file(x: ExportRequest) -> Response:
        from terrasketch.export import encode
        dem = terrain(x).to_dem(x.min_elevation, x.max_elevation, x.pixel_size, name=x.name)
        suffix, media = DOWNLOADS[x.format]
        options = {}
        if x.unity:
            if x.format not in ("png16", "r16"):
                raise UploadError("unity sizes apply to png16 and r16 only", 422)
            options["unity"] = True
        if x.max_triangles is not None and x.format in ("glb", "obj", "stl"):
            options["max_triangles"] = x.max_triangles
        files = encode(dem, x.format, **options)
        body = files[suffix]
        headers = {"Content-Disposition": f'attachment; filename="{x.name}{suffix}"'}
        if ".json" in files:  # the metre range of quantised formats travels in a header too
            headers["X-Terrasketch-Sidecar"] = base64.b64encode(files[".json"]).decode()
        return Response(body, media_type=media, headers=headers)

    @app.post("/api/animation")
    async def animation(x: AnimationRequest, request: Request):
        """Hillshaded frames from A (g = 1) to B (g = 0): an animated GIF or a ZIP of PNGs."""
        return await gate.run(request, animation_file, x, cancellable=True)

    def animation_file(x: AnimationRequest, stop: threading.Event) -> Response:
        from terrasketch.render import hillshade
        a, b = the_map(x.map), the_map(x.map_b, "map_b")
        gammas = np.linspace(1.0, 0.0, x.frames)

        def check(done, total):   # the client cancelled: stop between frames
            if stop.is_set():
                gate.cancelled += 1
                raise ClientGone
        results = pipe.interpolate(a, b, gammas, progress=check)
        dems = [r.to_dem(x.min_elevation, x.max_elevation, x.pixel_size) for r in results]
        lo = min(float(np.nanmin(d.elevation)) for d in dems)
        hi = max(float(np.nanmax(d.elevation)) for d in dems)
        # one colour scale and one exaggeration for all frames, so heights compare across them
        frames = [Image.fromarray(hillshade(d.elevation, d.valid, d.pixel_size, vert_exag=2.0,
                                            limits=(lo, hi))) for d in dems]
        if frames[0].width < 256:   # small maps: upscaled to be seen; large ones: at most 512 px
            k = 256 // frames[0].width
            frames = [f.resize((f.width * k, f.height * k), Image.Resampling.NEAREST) for f in frames]
        elif max(frames[0].size) > 512:
            k = 512 / max(frames[0].size)
            size = (round(frames[0].width * k), round(frames[0].height * k))
            frames = [f.resize(size, Image.Resampling.BOX) for f in frames]
        buf = io.BytesIO()
        if x.format == "gif":
            frames[0].save(buf, format="GIF", save_all=True, append_images=frames[1:],
                           duration=x.duration_ms, loop=0)
            return Response(buf.getvalue(), media_type="image/gif",
                            headers={"Content-Disposition": 'attachment; filename="interpolation.gif"'})
        with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as z:
            for i, (f, g) in enumerate(zip(frames, gammas)):
                png = io.BytesIO()
                f.save(png, format="PNG")
                z.writestr(f"frame-{i:03d}-g{g:.3f}.png", png.getvalue())
        return Response(buf.getvalue(), media_type="application/zip",
                        headers={"Content-Disposition": 'attachment; filename="interpolation-frames.zip"'})

    async def body(request: Request, what: str) -> bytes:
        """The raw request body, read in memory and cut off past the limit."""
        chunks, n = [], 0
        async for chunk in request.stream():
            n += len(chunk)
            if n > MAX_BYTES:
                raise UploadError(f"the {what} is over {MAX_BYTES // 2**20} MB; the limit is "
                                  f"{MAX_BYTES // 2**20} MB", 413)
            chunks.append(chunk)
        return b"".join(chunks)

    raw_body = {"requestBody": {"required": True, "content": {"application/octet-stream": {
        "schema": {"type": "string", "format": "binary"}}}}}

    def canvas_size(size: int | None) -> int:
        if size is None:
            return pipe.size
        if not pipe.size <= size <= MAX_CANVAS:
            raise UploadError(f"size must be {pipe.size}..{MAX_CANVAS} px, not {size}", 422)
        return size

    @app.post("/api/map", openapi_extra=raw_body)
    async def load_map(request: Request, size: int | None = Query(None, description="canvas size (default: the model's)")):
        """An uploaded map (the PNG file as the body; a 2:1 aligned pair gives its sketch
        half), at ``size`` px with bands snapped and strokes thin and unbroken."""
        n = canvas_size(size)
        data = await body(request, "uploaded map")
        arr = map_array(open_png(data, "uploaded map"), "uploaded map", canvas=True)
        return {"map": _png_data_url(resize_map(arr, n, pipe.bands))}

    @app.post("/api/map/from-dem", openapi_extra=raw_body)
    async def map_from_dem(request: Request,
                           filename: str = Query("upload.tif", max_length=255,
                                                 description="the file's name; its suffix picks the reader"),
                           size: int | None = Query(None, description="map size (default: the model's)")):
        """The topographic map of an uploaded DEM file (the body): GeoTIFF or another GDAL
        raster, .npz, 16-bit PNG.  Its centre square is resampled to ``size`` px."""
        n = canvas_size(size)
        from terrasketch.geo import read_dem_bytes
        from terrasketch.geo.tiling import centre_square, resize_dem
        from terrasketch.sketch import extract_map
        data = await body(request, "DEM file")
        check_size(data, "DEM file")
        dem = read_dem_bytes(data, filename, max_side=MAX_SIDE)
        square = centre_square(dem)
        patch = resize_dem(square, n, n)
        topo = extract_map(patch, pipe.bands)
        e = patch.elevation[patch.valid]
        px = patch.pixel_size
        return {"map": _png_data_url(topo), "meta": {
            "source": Path(filename).name, "elevation_min_m": float(e.min()),
            "elevation_max_m": float(e.max()),
            "pixel_size_m": None if px is None else [float(px[0]), float(px[1])],
            "cropped": list(square.shape) != list(dem.shape), "size": n}}

    @app.get("/api/samples")
    def list_samples():
        """The shipped held-out real test patches, for the page's gallery: per patch its
        index, place (nearest town), source and elevation range."""
        return {"samples": [{"index": i, "place": m.get("place"), "source": m["source"],
                             "elevation_min_m": m["elevation_min_m"], "elevation_max_m": m["elevation_max_m"]}
                            for i, m in enumerate(real.meta)]}

    @app.get("/api/samples/random")
    def random_sample(seed: int | None = Query(None, ge=0, lt=2**63)):
        """A random held-out real test patch's map (``seed`` picks it reproducibly)."""
        rng = np.random.default_rng(seed)
        i = int(rng.integers(len(real)))
        return {"index": i, "map": _png_data_url(pipe.prepare(real.maps[i])),
                "meta": dict(real.meta[i], size=pipe.size)}

    @app.get("/api/samples/{index}")
    def one_sample(index: int):
        """One held-out real test patch's map, by its gallery index."""
        if not 0 <= index < len(real):
            raise UploadError(f"there are {len(real)} sample patches (0..{len(real) - 1}), not {index}", 404)
        return {"index": index, "map": _png_data_url(pipe.prepare(real.maps[index])),
                "meta": dict(real.meta[index], size=pipe.size)}

    return app
