"""Endpoints that make maps: uploaded map PNGs, maps of uploaded DEM files, and the shipped
held-out real patches (random, by index, the gallery's list)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from fastapi import APIRouter, Depends, Query, Request

from terrasketch.app.context import AppContext, context, png_data_url
from terrasketch.app.schemas import DemMapAnswer, MapAnswer, SampleAnswer, SampleList
from terrasketch.app.uploads import MAX_BYTES, MAX_SIDE, UploadError, check_size, map_array, open_png
from terrasketch.sketch.drawing import resize_map

router = APIRouter()

RAW_BODY = {"requestBody": {"required": True, "content": {"application/octet-stream": {
    "schema": {"type": "string", "format": "binary"}}}}}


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


@router.post("/api/map", openapi_extra=RAW_BODY, response_model=MapAnswer)
async def load_map(request: Request, size: int | None = Query(None, description="canvas size (default: the model's)"),
                   ctx: AppContext = Depends(context)):
    """An uploaded map (the PNG file as the body; a 2:1 aligned pair gives its sketch half),
    at ``size`` px with bands snapped and strokes thin and unbroken."""
    n = ctx.canvas_size(size)
    data = await body(request, "uploaded map")
    arr = map_array(open_png(data, "uploaded map"), "uploaded map", canvas=True)
    return {"map": png_data_url(resize_map(arr, n, ctx.pipe.bands))}


@router.post("/api/map/from-dem", openapi_extra=RAW_BODY, response_model=DemMapAnswer)
async def map_from_dem(request: Request,
                       filename: str = Query("upload.tif", max_length=255,
                                             description="the file's name; its suffix picks the reader"),
                       size: int | None = Query(None, description="map size (default: the model's)"),
                       ctx: AppContext = Depends(context)):
    """The topographic map of an uploaded DEM file (the body): GeoTIFF or another GDAL
    raster, .npz, 16-bit PNG.  Its centre square is resampled to ``size`` px."""
    from terrasketch.geo import read_dem_bytes
    from terrasketch.geo.windows import centre_square, resize_dem
    from terrasketch.sketch import extract_map
    n = ctx.canvas_size(size)
    data = await body(request, "DEM file")
    check_size(data, "DEM file")
    dem = read_dem_bytes(data, filename, max_side=MAX_SIDE)
    square = centre_square(dem)
    patch = resize_dem(square, n, n)
    topo = extract_map(patch, ctx.pipe.bands)
    e = patch.elevation[patch.valid]
    px = patch.pixel_size
    return {"map": png_data_url(topo), "meta": {
        "source": Path(filename).name, "elevation_min_m": float(e.min()), "elevation_max_m": float(e.max()),
        "pixel_size_m": None if px is None else [float(px[0]), float(px[1])],
        "cropped": list(square.shape) != list(dem.shape), "size": n,
        "georef": None if patch.georef is None else patch.georef.to_json()}}


@router.get("/api/samples", response_model=SampleList)
def list_samples(ctx: AppContext = Depends(context)):
    """The shipped held-out real test patches, for the page's gallery: per patch its index,
    place (nearest town), source and elevation range."""
    return {"samples": [{"index": i, "place": m.get("place"), "source": m["source"],
                         "elevation_min_m": m["elevation_min_m"], "elevation_max_m": m["elevation_max_m"]}
                        for i, m in enumerate(ctx.real.meta)]}


def _sample(ctx: AppContext, i: int) -> dict:
    return {"index": i, "map": png_data_url(ctx.pipe.prepare(ctx.real.maps[i])),
            "meta": dict(ctx.real.meta[i], size=ctx.pipe.size)}


@router.get("/api/samples/random", response_model=SampleAnswer)
def random_sample(seed: int | None = Query(None, ge=0, lt=2**63), ctx: AppContext = Depends(context)):
    """A random held-out real test patch's map (``seed`` picks it reproducibly)."""
    return _sample(ctx, int(np.random.default_rng(seed).integers(len(ctx.real))))


@router.get("/api/samples/{index}", response_model=SampleAnswer)
def one_sample(index: int, ctx: AppContext = Depends(context)):
    """One held-out real test patch's map, by its gallery index."""
    if not 0 <= index < len(ctx.real):
        raise UploadError(f"there are {len(ctx.real)} sample patches (0..{len(ctx.real) - 1}), not {index}", 404)
    return _sample(ctx, index)
