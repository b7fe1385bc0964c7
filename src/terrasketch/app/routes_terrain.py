"""Endpoints that run the model: terrain, variants, exports, interpolation animations."""

from __future__ import annotations

import base64
import threading
import time

import numpy as np
from fastapi import APIRouter, Depends, Request
from fastapi.responses import Response
from starlette.concurrency import run_in_threadpool

from terrasketch.app.context import BINARY, BINARY_HEADER, AppContext, context, is_blend, variants_answer, wants_binary
from terrasketch.app.gate import ClientGone
from terrasketch.app.schemas import (
    AnimationRequest,
    ExportRequest,
    GenerateAnswer,
    GenerateRequest,
    VariantsAnswer,
    VariantsRequest,
)
from terrasketch.app.uploads import UploadError

router = APIRouter()

#: Export formats offered for download, with their file suffix and media type.
DOWNLOADS = {"geotiff": (".tif", "image/tiff"), "png16": (".png", "image/png"),
             "r16": (".r16", "application/octet-stream"), "glb": (".glb", "model/gltf-binary"),
             "obj": (".obj", "model/obj"), "stl": (".stl", "model/stl")}
FILES = {"content": {m: {} for _, m in DOWNLOADS.values()}, "description": "the file"}


@router.post("/api/generate", response_model=GenerateAnswer,
             responses={200: {"content": {BINARY: {}}, "description": (
                 f"JSON; or, asked with `Accept: {BINARY}`, the heights as raw little-endian float32 "
                 f"and every other field as JSON in the `{BINARY_HEADER}` header")}})
async def generate(t: GenerateRequest, request: Request, ctx: AppContext = Depends(context)):
    """Heights (0..1) of a map, a seeded sample of it, or an A/B blend. Concurrent requests
    for maps of one size share a model call. With ``base``, the answer may carry only the
    box that differs from that terrain."""
    binary = wants_binary(request)
    if not is_blend(t):
        pixels, a = await run_in_threadpool(ctx.request_map, t)
        result, ms = await ctx.gate.run_batched(request, (a, t.seed, t.temperature, t.pixel_size), a.shape)
        return await run_in_threadpool(ctx.shown.answer, result, t.base, binary, pixels, ms=round(ms, 2))

    def work():
        t0 = time.perf_counter()
        result = ctx.terrain(t)
        return ctx.shown.answer(result, t.base, binary, ms=round((time.perf_counter() - t0) * 1e3, 2))
    return await ctx.gate.run(request, work)


@router.post("/api/variants", response_model=VariantsAnswer)
async def variants(v: VariantsRequest, request: Request, ctx: AppContext = Depends(context)):
    """``n`` samples; variant k is exactly /api/generate with seed + k."""
    seeds = [v.seed + k for k in range(v.n)]
    results = await ctx.gate.run(request, lambda: ctx.pipe.samples(ctx.the_map(v.map), seeds, v.temperature,
                                                                   pixel_size=v.pixel_size))
    return await run_in_threadpool(variants_answer, results, seeds)


@router.post("/api/export", response_class=Response, responses={200: FILES})
async def export(x: ExportRequest, request: Request, ctx: AppContext = Depends(context)):
    """The terrain as a file in metres: GeoTIFF, 16-bit PNG, RAW 16-bit, .glb, OBJ or STL.
    Quantised formats carry their metre range in the ``X-Terrasketch-Sidecar`` header too."""
    return await ctx.gate.run(request, export_file, ctx, x)


def export_file(ctx: AppContext, x: ExportRequest) -> Response:
    """The file of an export request: the terrain in metres, placed by its georef if it has one, in
    the asked format; a heightmap's sidecar rides in a header."""
    from terrasketch.export import encode
    georef = None
    if x.georef is not None:
        from terrasketch.geo import Georef
        georef = Georef.from_json(x.georef.model_dump())
    result = ctx.terrain(x, georef)   # made for the georef's ground pixels when it has one
    # on the grid of the pixel size the terrain was made for (a blend's lies between its slots')
    dem = result.to_dem(x.min_elevation, x.max_elevation, name=x.name, georef=georef)
    suffix, media = DOWNLOADS[x.format]
    options = {}
    if x.unity:
        if x.format not in ("png16", "r16"):
            raise UploadError("unity sizes apply to png16 and r16 only", 422)
        options["unity"] = True
    if x.format in ("glb", "obj", "stl"):
        if x.max_error is not None:
            options["max_error"] = x.max_error
        elif x.max_triangles is not None:
            options["max_triangles"] = x.max_triangles
    files = encode(dem, x.format, **options)
    headers = {"Content-Disposition": f'attachment; filename="{x.name}{suffix}"'}
    if ".json" in files:  # the metre range of quantised formats travels in a header too
        headers["X-Terrasketch-Sidecar"] = base64.b64encode(files[".json"]).decode()
    return Response(files[suffix], media_type=media, headers=headers)


@router.post("/api/animation", response_class=Response,
             responses={200: {"content": {"image/gif": {}, "application/zip": {}}, "description": "the file"}})
async def animation(x: AnimationRequest, request: Request, ctx: AppContext = Depends(context)):
    """Hillshaded frames from A (g = 1) to B (g = 0): an animated GIF or a ZIP of PNGs.
    Stops between frames if the client leaves (the page's Cancel)."""
    return await ctx.gate.run(request, animation_file, ctx, x, cancellable=True)


def animation_file(ctx: AppContext, x: AnimationRequest, stop: threading.Event) -> Response:
    """An interpolation animation (GIF, or a ZIP of PNG frames), stopped between frames when
    ``stop`` is set (the client left)."""
    from terrasketch.render import animation_bytes, animation_frames
    a, b = ctx.the_map(x.map), ctx.the_map(x.map_b, "map_b")
    gammas = (ctx.pipe.even_gammas(a, b, x.frames, pixel_size=x.pixel_size, pixel_size_b=x.pixel_size_b)
              if x.spacing == "even" else np.linspace(1.0, 0.0, x.frames))

    def check(done, total):   # the client cancelled: stop between frames
        if stop.is_set():
            ctx.gate.cancelled += 1
            raise ClientGone
    results = ctx.pipe.interpolate(a, b, gammas, progress=check, pixel_size=x.pixel_size,
                                   pixel_size_b=x.pixel_size_b)
    # each frame at the pixel size it was made for (A's to B's)
    frames = animation_frames([r.to_dem(x.min_elevation, x.max_elevation) for r in results])
    name, media = (("interpolation.gif", "image/gif") if x.format == "gif"
                   else ("interpolation-frames.zip", "application/zip"))
    return Response(animation_bytes(frames, x.format, gammas, x.duration_ms), media_type=media,
                    headers={"Content-Disposition": f'attachment; filename="{name}"'})
