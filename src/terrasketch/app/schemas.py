"""The app's request and response models: what every endpoint takes and answers, so that
``/openapi.json`` documents the API from the code itself."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, Field

MAX_VARIANTS = 12
MAX_FRAMES = 60


# ---------------------------------------------------------------------------- requests

def _pixel_size():
    return Field(None, gt=0, le=1e5, allow_inf_nan=False,
                 description="ground metres per pixel (default: the model's); finer pixels get a smoother "
                             "terrain, smoothest at 100 m and finer")


def _pixel_size_b():
    return Field(None, gt=0, le=1e5, allow_inf_nan=False,
                 description="slot B's ground metres per pixel (default: pixel_size): a blend at g is made "
                             "for pixel_size^g * pixel_size_b^(1-g), so each endpoint is its slot's own terrain")


class Terrain(BaseModel):
    """What to generate: a map (z = mu, or a seeded sample), or a blend of two maps, at a
    ground pixel size."""

    map: str = Field(description="the topographic map, a PNG data URL")
    seed: int | None = Field(None, ge=0, lt=2**63, description="sample z = mu + T*sigma*eps from this seed; null: z = mu")
    temperature: float = Field(1.0, ge=0, le=4, allow_inf_nan=False, description="T, the spread of samples")
    map_b: str | None = Field(None, description="slot B's map: with g, interpolate z = g*mu_A + (1-g)*mu_B")
    g: float | None = Field(None, ge=0, le=1, allow_inf_nan=False, description="the interpolation weight of map (A)")
    pixel_size: float | None = _pixel_size()
    pixel_size_b: float | None = _pixel_size_b()


class GenerateRequest(Terrain):
    base: str | None = Field(None, pattern=r"^[0-9a-f]{1,64}$",
                             description="the token of a terrain the client holds (an earlier answer's): "
                                         "the answer may then carry only the box of heights that differ from it")
    map_box: list[int] | None = Field(None, min_length=4, max_length=4,
                                      description="[top, bottom, left, right): map holds only these rows and columns "
                                                  "(at least 8 of each), to paste into the map that made base's "
                                                  "terrain; an edit then sends what it changed only. 409 when the "
                                                  "server has forgotten that map: send the whole map")


class Units(BaseModel):
    min_elevation: float = Field(0.0, ge=-12000, le=9000, allow_inf_nan=False, description="metres at height 0")
    max_elevation: float | None = Field(None, ge=-12000, le=20000, allow_inf_nan=False,
                                        description="metres at height 1 (default: min + the model's typical relief)")
    pixel_size: float | None = _pixel_size()


class ExportRequest(Terrain, Units):
    format: Literal["geotiff", "png16", "r16", "glb", "obj", "stl"] = "geotiff"
    name: str = Field("terrain", pattern=r"^[A-Za-z0-9_.-]{1,64}$", description="download file stem")
    unity: bool = Field(False, description="png16/r16: resample to Unity's square 2^n+1 size")
    max_triangles: int | None = Field(None, ge=2, le=50_000_000, description="meshes: decimate to at most this many")
    georef: GeorefModel | None = Field(None, description="place the terrain here (a DEM upload's georef, "
                                       "for a map of that size); sets the pixel size")
    max_error: float | None = Field(None, gt=0, le=10_000, allow_inf_nan=False,
                                    description="meshes: fewest triangles within this many metres of the grid "
                                    "(instead of max_triangles)")


class VariantsRequest(BaseModel):
    map: str
    n: int = Field(6, ge=1, le=MAX_VARIANTS)
    seed: int = Field(0, ge=0, lt=2**63, description="variant k uses seed + k")
    temperature: float = Field(1.0, ge=0, le=4, allow_inf_nan=False)
    pixel_size: float | None = _pixel_size()


class AnimationRequest(Units):
    map: str = Field(description="slot A (g = 1)")
    map_b: str = Field(description="slot B (g = 0)")
    pixel_size_b: float | None = _pixel_size_b()
    frames: int = Field(24, ge=2, le=MAX_FRAMES)
    format: Literal["gif", "zip"] = "gif"
    duration_ms: int = Field(80, ge=10, le=2000, description="per frame (GIF)")
    spacing: Literal["even", "uniform"] = Field(
        "even", description="even: weights g at which the terrain changes by the same amount per frame; "
                            "uniform: g evenly spaced from 1 to 0")


# ---------------------------------------------------------------------------- answers

class Heights(BaseModel):
    width: int
    height: int
    data: str = Field(description="base64 of little-endian float32 heights 0..1, row by row from the top")


class GenerateAnswer(Heights):
    ms: float = Field(description="the model call's time on the server, ms")
    token: str = Field(description="names this terrain: send it as the next request's base")
    box: list[int] | None = Field(None, min_length=4, max_length=4,
                                  description="[top, bottom, left, right), set when the request's base is "
                                              "known: data holds only these rows and columns, and every other "
                                              "height is within 1e-6 of the base terrain's (keep the base's)")


class Variant(Heights):
    seed: int


class VariantsAnswer(BaseModel):
    variants: list[Variant]


class Info(BaseModel):
    version: str
    model: str
    kind: str
    size: int = Field(description="the model's patch size, px")
    bands: int
    band_levels: list[int] = Field(description="G values of the bands, lowest first")
    latent: bool = Field(description="variants and interpolation available")
    one_pass: bool = Field(description="maps larger than the patch are made in one pass of the model "
                                       "(fully convolutional), not from overlapping tiles")
    typical_relief_m: float
    typical_pixel_size_m: float
    formats: list[str]
    samples: int = Field(description="held-out real patches shipped")
    max_upload_bytes: int
    max_side: int
    max_variants: int
    max_canvas: int
    exaggeration_range: list[float] = Field(description="the vertical exaggeration's range; the automatic "
                                            "choice stays in it too")


class Stats(BaseModel):
    model_calls: int = Field(description="model calls since the server started")
    dropped: int = Field(description="requests dropped: their client left before their turn")
    cancelled: int = Field(description="animations stopped between frames: their client left")
    batched: int = Field(description="terrain requests answered from shared batches")


class MapAnswer(BaseModel):
    map: str = Field(description="the map as a PNG data URL")


class GeorefModel(BaseModel):
    """Where a map's grid lies: pass it back with an export and the GeoTIFF lands there."""
    crs: str = Field(max_length=20_000, description="WKT (or EPSG:n)")
    transform: list[float] = Field(min_length=6, max_length=6,
                                   description="a, b, c, d, e, f of the map grid's affine transform")


class DemMeta(BaseModel):
    source: str
    elevation_min_m: float
    elevation_max_m: float
    pixel_size_m: list[float] | None
    cropped: bool = Field(description="the DEM was not square: its centre square was used")
    size: int
    georef: GeorefModel | None = Field(None, description="the map grid's CRS and transform, when the DEM has them")


class DemMapAnswer(MapAnswer):
    meta: DemMeta


class SampleMeta(BaseModel):
    source: str
    window: list[int] = Field(description="row, col, height, width in the source raster")
    elevation_min_m: float
    elevation_max_m: float
    pixel_size_m: list[float] | None
    centre: list[float] | None = Field(None, description="lon, lat")
    place: str | None = Field(None, description="the nearest town of over 1000 people")
    size: int


class SampleAnswer(MapAnswer):
    index: int
    meta: SampleMeta


class SampleEntry(BaseModel):
    index: int
    place: str | None
    source: str
    elevation_min_m: float
    elevation_max_m: float


class SampleList(BaseModel):
    samples: list[SampleEntry]
