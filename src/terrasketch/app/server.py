"""The authoring app's HTTP layer: thin FastAPI endpoints over :class:`TerrainPipeline`,
assembled here from routers (``routes_terrain``: the model; ``routes_maps``: maps, DEM
uploads, real patches) with typed request/answer models (``schemas``), so ``/openapi.json``
documents the API.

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

from importlib import resources
from pathlib import Path

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.openapi.docs import get_swagger_ui_html
from fastapi.responses import FileResponse, JSONResponse, Response
from fastapi.staticfiles import StaticFiles

from terrasketch import __version__
from terrasketch.app import routes_maps, routes_terrain
from terrasketch.app.context import MAX_CANVAS, AppContext, Samples, context
from terrasketch.app.gate import BodyLimit, ClientGone, ModelGate
from terrasketch.app.routes_terrain import DOWNLOADS
from terrasketch.app.schemas import MAX_VARIANTS, Info, Stats
from terrasketch.app.uploads import MAX_BYTES, MAX_SIDE
from terrasketch.errors import TerrasketchError
from terrasketch.limits import MAX_EXAGGERATION, MIN_EXAGGERATION
from terrasketch.pipeline import TerrainPipeline
from terrasketch.sketch.encoding import band_levels

__all__ = ["create_app", "Samples"]

STATIC = Path(str(resources.files("terrasketch.app").joinpath("static")))


def _one_line(e: RequestValidationError) -> str:
    parts = []
    for err in e.errors():
        where = ".".join(str(p) for p in err.get("loc", ()) if p not in ("body", "query"))
        parts.append(f"{where}: {err.get('msg', 'invalid')}" if where else err.get("msg", "invalid"))
    return "; ".join(parts) or "invalid request"


def create_app(pipeline: TerrainPipeline | None = None, samples: Samples | None = None) -> FastAPI:
    """The FastAPI app over a pipeline (default: the shipped model) and the real patches it offers:
    the page, ``/docs``, and the routers of ``routes_terrain`` and ``routes_maps``."""
    pipe = pipeline or TerrainPipeline.from_pretrained()
    app = FastAPI(title="terrasketch", version=__version__, docs_url=None, redoc_url=None,
                  description="Sketch-to-terrain authoring: topographic maps in, DEMs out. "
                              "Conventions (map encoding, heights, units, errors): docs/api.md.")

    edits = pipe.edit_cache(8)   # a stroke regenerates what it reaches, not the whole map

    def batch(items):
        if len(items) == 1:
            m, s, t, px = items[0]
            return [pipe.generate(m, s, t, edits=edits, pixel_size=px)]
        return pipe.generate_batch(*(list(col) for col in zip(*items)))

    app.state.ctx = AppContext(pipe, samples or Samples(), ModelGate(batch),
                               pipe.folder.name if pipe.folder else "model", edits)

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

    @app.get("/", include_in_schema=False)
    def index():
        return FileResponse(STATIC / "index.html", headers={"Cache-Control": "no-cache"})

    app.mount("/static", StaticFiles(directory=STATIC), name="static")

    @app.get("/docs", include_in_schema=False)
    def docs():
        """Swagger UI from the vendored files (web/build.sh), not a CDN: it works offline."""
        ui = "/static/vendor/swagger-ui"
        return get_swagger_ui_html(openapi_url=app.openapi_url, title="terrasketch API",
                                   swagger_js_url=f"{ui}/swagger-ui-bundle.js", swagger_css_url=f"{ui}/swagger-ui.css",
                                   swagger_favicon_url=f"{ui}/favicon-32x32.png")

    @app.get("/api/info", response_model=Info)
    def info(request: Request):
        """The model and the limits the page works with."""
        ctx = context(request)
        p = ctx.pipe
        return {"version": __version__, "model": ctx.model_name, "kind": p.kind, "size": p.size,
                "bands": p.bands, "band_levels": [int(v) for v in band_levels(p.bands)],
                "latent": p.latent, "one_pass": p.runtime.fully_convolutional, "typical_relief_m": p.default_relief,
                "typical_pixel_size_m": p.default_pixel_size, "formats": list(DOWNLOADS),
                "samples": len(ctx.real), "max_upload_bytes": MAX_BYTES, "max_side": MAX_SIDE,
                "max_variants": MAX_VARIANTS, "max_canvas": MAX_CANVAS,
                "exaggeration_range": [MIN_EXAGGERATION, MAX_EXAGGERATION]}

    @app.get("/api/stats", response_model=Stats)
    def stats(request: Request):
        """Model calls made, requests dropped because their client left before their turn,
        animations stopped part-way because it left while they ran, batched requests."""
        g = context(request).gate
        return {"model_calls": g.calls, "dropped": g.dropped, "cancelled": g.cancelled, "batched": g.batched}

    app.include_router(routes_terrain.router)
    app.include_router(routes_maps.router)
    return app
