"""The one elevation value type used everywhere downstream of file reading.

A :class:`Dem` is float32 elevations in metres (NaN where invalid), an explicit boolean
validity mask, the affine transform and CRS when known, and the ground pixel size in
metres.  For geographic CRSs the pixel size is computed at the raster's centre latitude,
so GLOBE's non-square pixels (~926 m N-S, 926*cos(lat) m E-W) are stated explicitly as
``(x, y)`` rather than assumed square.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from affine import Affine
from rasterio.crs import CRS
from rasterio.windows import Window
from rasterio.windows import transform as window_transform

from terrasketch.errors import TerrasketchError


def metres_per_degree(lat_deg: float) -> tuple[float, float]:
    """(east-west, north-south) metres per degree on the WGS84 ellipsoid at a latitude."""
    p = math.radians(lat_deg)
    m_lat = 111132.92 - 559.82 * math.cos(2 * p) + 1.175 * math.cos(4 * p) - 0.0023 * math.cos(6 * p)
    m_lon = 111412.84 * math.cos(p) - 93.5 * math.cos(3 * p) + 0.118 * math.cos(5 * p)
    return m_lon, m_lat


def ground_pixel_size(transform: Affine | None, crs: CRS | None,
                      shape: tuple[int, int]) -> tuple[float, float] | None:
    """Ground size (x, y) of one pixel in metres, at the centre of a raster of ``shape``.

    Geographic CRSs: degrees times the metres per degree at the centre's latitude. Projected
    CRSs: the centre pixel's sides measured on the ground (their ends taken to longitude and
    latitude), so a projection that distorts scale (Web Mercator: 1/cos(lat), 1.24x at 36 N)
    gives the true size, not the projected one. Returns None when the raster carries no
    georeferencing (no CRS).
    """
    if transform is None or crs is None:
        return None
    sx = math.hypot(transform.a, transform.d)
    sy = math.hypot(transform.b, transform.e)
    if crs.is_geographic:
        _, lat = transform @ (shape[1] / 2, shape[0] / 2)
        m_lon, m_lat = metres_per_degree(lat)
        return sx * m_lon, sy * m_lat
    measured = _measured_on_ground(transform, crs, shape)
    if measured is not None:
        return measured
    factor = crs.linear_units_factor[1] if crs.linear_units_factor else 1.0
    return sx * factor, sy * factor


def _measured_on_ground(transform: Affine, crs: CRS, shape: tuple[int, int]) -> tuple[float, float] | None:
    """(x, y) metres of the centre pixel's sides of a projected raster, or None where the CRS
    cannot be taken to longitude/latitude (a local engineering CRS)."""
    from rasterio.warp import transform as reproject_points
    r, c = shape[0] / 2, shape[1] / 2
    cols, rows = [c - 0.5, c + 0.5, c, c], [r, r, r - 0.5, r + 0.5]
    xs, ys = zip(*(transform * (ci, ri) for ci, ri in zip(cols, rows)))
    try:
        lon, lat = reproject_points(crs, CRS.from_epsg(4326), list(xs), list(ys))
    except Exception:   # GDAL raises its own error types for CRSs without a geodetic datum
        return None
    if not all(map(math.isfinite, [*lon, *lat])):
        return None
    m_lon, m_lat = metres_per_degree(sum(lat) / 4)

    def side(i: int, j: int) -> float:
        return math.hypot((lon[j] - lon[i]) * m_lon, (lat[j] - lat[i]) * m_lat)
    return side(0, 1), side(2, 3)


@dataclass(frozen=True)
class Georef:
    """Where a grid lies on the Earth: a CRS and the affine transform of its pixels. Maps
    made from a real DEM carry one, so the terrain made from them lands where the DEM was."""

    crs: CRS
    transform: Affine

    def to_json(self) -> dict:
        """The georeference as JSON values: the CRS as WKT and the transform's six numbers."""
        return {"crs": self.crs.to_wkt(), "transform": [float(v) for v in tuple(self.transform)[:6]]}

    @classmethod
    def from_json(cls, data) -> "Georef":
        """From :meth:`to_json`'s form (``crs``: WKT, PROJ or "EPSG:n"; ``transform``: six
        numbers)."""
        try:
            crs = CRS.from_user_input(data["crs"])
            t = [float(v) for v in data["transform"]]
            if len(t) != 6 or not all(map(math.isfinite, t)):
                raise ValueError
            transform = Affine(*t)
            if transform.is_degenerate:
                raise ValueError
        except Exception:   # rasterio's CRSError and the shape problems alike
            raise TerrasketchError("not a georeference: it needs a CRS (WKT or EPSG:n) and a transform "
                                   "of six numbers") from None
        return cls(crs, transform)

    def pixel_metres(self, shape: tuple[int, int]) -> float | None:
        """The ground size of a pixel of a grid of ``shape`` placed here, as one number: the
        mean of its two sides at the grid's centre (:func:`ground_pixel_size`), as the app
        shows a DEM's pixel size; None where the CRS gives no ground size."""
        sides = ground_pixel_size(self.transform, self.crs, shape)
        return None if sides is None else (sides[0] + sides[1]) / 2


@dataclass(frozen=True, eq=False)
class Dem:
    """Float32 elevations in metres with a validity mask and georeferencing."""

    elevation: np.ndarray
    valid: np.ndarray
    transform: Affine | None = None
    crs: CRS | None = None
    pixel_size: tuple[float, float] | None = None
    name: str = ""

    def __post_init__(self):
        if self.elevation.ndim != 2 or self.elevation.dtype != np.float32:
            raise ValueError("Dem.elevation must be a 2-D float32 array")
        if self.valid.shape != self.elevation.shape or self.valid.dtype != bool:
            raise ValueError("Dem.valid must be a bool array of the elevation's shape")

    @classmethod
    def from_array(cls, elevation, valid=None, transform: Affine | None = None,
                   crs: CRS | None = None, pixel_size=None, name: str = "") -> "Dem":
        """Build a Dem, deriving the mask from non-finite values and the pixel size
        from the georeferencing when not given."""
        elev = np.array(elevation, dtype=np.float32, copy=True)
        mask = np.isfinite(elev)
        if valid is not None:
            mask &= np.asarray(valid, dtype=bool)
        elev[~mask] = np.nan
        if pixel_size is None:
            pixel_size = ground_pixel_size(transform, crs, elev.shape)
        elif np.isscalar(pixel_size):
            pixel_size = (float(pixel_size), float(pixel_size))
        else:
            pixel_size = (float(pixel_size[0]), float(pixel_size[1]))
        return cls(elev, mask, transform, crs, pixel_size, name)

    @property
    def shape(self) -> tuple[int, int]:
        """(rows, columns)."""
        return self.elevation.shape

    @property
    def has_data(self) -> bool:
        """Whether any cell is valid."""
        return bool(self.valid.any())

    def elevation_range(self) -> tuple[float, float]:
        """(min, max) of the valid elevations in metres."""
        if not self.has_data:
            raise TerrasketchError(f"{self.name or 'DEM'} holds no valid elevations")
        vals = self.elevation[self.valid]
        return float(vals.min()), float(vals.max())

    @property
    def georef(self) -> Georef | None:
        """Its CRS and transform, when it has both."""
        return Georef(self.crs, self.transform) if self.crs is not None and self.transform is not None else None

    def window(self, row: int, col: int, height: int, width: int) -> "Dem":
        """A sub-raster; its transform and (at its own latitude) pixel size follow."""
        if row < 0 or col < 0 or row + height > self.shape[0] or col + width > self.shape[1]:
            raise ValueError(f"window {row},{col},{height},{width} outside raster {self.shape}")
        sl = np.s_[row:row + height, col:col + width]
        tr = None
        if self.transform is not None:
            tr = window_transform(Window(col, row, width, height), self.transform)
        px = ground_pixel_size(tr, self.crs, (height, width)) or self.pixel_size
        return Dem(self.elevation[sl].copy(), self.valid[sl].copy(), tr, self.crs, px, self.name)

    def save(self, path, fmt: str | None = None, **options) -> list:
        """Write this DEM in any export format, chosen by ``path``'s suffix (``.tif``, ``.png``,
        ``.r16``/``.raw``, ``.obj``, ``.glb``, ``.stl``) or ``fmt``; ``options`` as for
        :func:`terrasketch.export.export_dem` (``unity=True``, ``size=``, ``mesh_step=``...).
        Atomic; returns the paths written (a heightmap's sidecar too)."""
        from terrasketch.export import export_dem  # export builds on Dem, so not at the top
        return export_dem(self, path, fmt, **options)

    def with_name(self, name: str) -> "Dem":
        """The same DEM under another name."""
        return replace(self, name=name)
