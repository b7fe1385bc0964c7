"""Reading elevation files into :class:`Dem`, and writing GeoTIFFs.

Supported inputs:

* anything GDAL reads, through rasterio: GeoTIFF, SRTM ``.hgt``, netCDF, ASCII grids...
  (nodata and internal masks become the validity mask);
* ``.npz`` arrays: the ``key`` given, else the only 2-D array in the file;
* 16-bit grayscale PNG heightmaps (the game-engine convention): heights are relative,
  ``value / 65535 * height_scale`` metres (``height_scale`` defaults to 1).
"""

from __future__ import annotations

import os
import warnings
import zipfile
from pathlib import Path
from typing import Iterable

import numpy as np
import rasterio
from affine import Affine
from PIL import Image
from rasterio.crs import CRS
from rasterio.errors import RasterioIOError

from terrasketch.atomic import atomic_path
from terrasketch.errors import TerrasketchError
from terrasketch.geo.dem import Dem

#: File suffixes treated as elevation rasters when a folder is given.
RASTER_SUFFIXES = (".tif", ".tiff", ".hgt", ".nc", ".asc", ".img", ".dem", ".bil", ".vrt",
                   ".npz", ".png")

#: Largest raster side accepted by the image readers (guards against decompression bombs).
MAX_SIDE = 65536


def read_dem(path: str | os.PathLike, *, key: str | None = None, band: int = 1,
             height_scale: float | None = None, transform: Affine | None = None,
             crs: CRS | str | None = None, invalid_values: Iterable[float] = (),
             pixel_size: float | tuple[float, float] | None = None) -> Dem:
    """Read one elevation file.

    ``transform``/``crs`` georeference formats that carry none (npz, PNG).
    ``invalid_values`` are source conventions turned into the mask (GLOBE's sea is 0).
    ``pixel_size`` overrides the ground pixel size in metres.
    """
    path = Path(path)
    if not path.exists():
        raise TerrasketchError(f"{path}: no such file")
    if path.is_dir():
        raise TerrasketchError(f"{path} is a folder; give an elevation file")
    if crs is not None and not isinstance(crs, CRS):
        crs = CRS.from_user_input(crs)
    suffix = path.suffix.lower()
    if suffix == ".npz":
        elev, valid = _read_npz(path, key)
    elif suffix == ".png":
        elev, valid = _read_png_heightmap(path, height_scale)
    else:
        elev, valid, file_tr, file_crs = _read_gdal(path, band)
        transform = transform or file_tr
        crs = crs or file_crs
    for v in invalid_values:
        valid &= elev != np.float32(v)
    dem = Dem.from_array(elev, valid, transform, crs, pixel_size, name=path.name)
    if not dem.has_data:
        raise TerrasketchError(f"{path} holds no valid elevations (all nodata or NaN)")
    return dem


def _read_gdal(path: Path, band: int):
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", rasterio.errors.NotGeoreferencedWarning)
            with rasterio.open(path) as src:
                if src.width > MAX_SIDE or src.height > MAX_SIDE:
                    raise TerrasketchError(
                        f"{path} is {src.width}x{src.height}; rasters over {MAX_SIDE} px a side "
                        "are not supported, crop it first (gdal_translate -srcwin)")
                if not 1 <= band <= src.count:
                    raise TerrasketchError(f"{path} has {src.count} band(s); band {band} does not exist")
                arr = src.read(band, masked=True)
                tr = src.transform if not src.transform.is_identity else None
                crs = src.crs
    except RasterioIOError as e:
        raise TerrasketchError(f"{path} is not a raster GDAL can read ({_first_line(e)})") from None
    except rasterio.errors.RasterioError as e:
        raise TerrasketchError(f"{path} could not be read as a raster ({_first_line(e)})") from None
    if arr.dtype.kind not in "iuf":
        raise TerrasketchError(f"{path} band {band} is {arr.dtype}, not numeric elevations")
    elev = np.asarray(arr.data, dtype=np.float32)
    valid = ~np.ma.getmaskarray(arr) & np.isfinite(elev)
    return elev, valid, tr, crs


def _read_npz(path: Path, key: str | None):
    try:
        with np.load(path, allow_pickle=False) as f:
            keys = list(f.files)
            if key is None:
                grids = [k for k in keys if f[k].ndim == 2]
                if len(grids) != 1:
                    raise TerrasketchError(
                        f"{path} holds {len(grids)} 2-D arrays ({', '.join(grids) or 'none'}); "
                        "name the elevation array with --key")
                key = grids[0]
            if key not in keys:
                raise TerrasketchError(f"{path} has no array {key!r} (it has: {', '.join(keys)})")
            arr = f[key]
    except (zipfile.BadZipFile, ValueError, OSError, EOFError) as e:
        raise TerrasketchError(f"{path} is not a readable .npz file ({_first_line(e)})") from None
    if arr.ndim != 2 or arr.dtype.kind not in "iuf":
        raise TerrasketchError(f"{path}: array {key!r} is {arr.dtype} {arr.shape}, not a 2-D elevation grid")
    elev = arr.astype(np.float32)
    return elev, np.isfinite(elev)


def _read_png_heightmap(path: Path, height_scale: float | None):
    try:
        with Image.open(path) as im:
            if im.format != "PNG":
                raise TerrasketchError(f"{path} is not a PNG file")
            if max(im.size) > MAX_SIDE:
                raise TerrasketchError(f"{path} is {im.size[0]}x{im.size[1]}; over {MAX_SIDE} px a side")
            mode = im.mode
            if mode not in ("I;16", "I;16B", "I;16L", "I"):
                raise TerrasketchError(
                    f"{path} is a {mode} PNG, not a 16-bit grayscale heightmap; "
                    "save heightmaps as 16-bit grayscale PNG")
            arr = np.array(im)
    except Image.DecompressionBombError:
        raise TerrasketchError(f"{path} claims too many pixels to be a heightmap") from None
    except (OSError, SyntaxError) as e:
        raise TerrasketchError(f"{path} is not a readable PNG ({_first_line(e)})") from None
    if mode == "I" and (arr.min() < 0 or arr.max() > 65535):
        raise TerrasketchError(f"{path} holds values outside 0..65535; not a 16-bit heightmap")
    scale = 1.0 if height_scale is None else float(height_scale)
    elev = (arr.astype(np.float64) / 65535.0 * scale).astype(np.float32)
    return elev, np.ones(elev.shape, bool)


def write_geotiff(path: str | os.PathLike, dem: Dem) -> Path:
    """Write float32 metres with an internal validity mask (no magic nodata value)."""
    path = Path(path)
    profile = dict(driver="GTiff", width=dem.shape[1], height=dem.shape[0], count=1,
                   dtype="float32", compress="deflate", predictor=3,
                   transform=dem.transform or Affine.identity(), crs=dem.crs)
    with atomic_path(path) as tmp:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", rasterio.errors.NotGeoreferencedWarning)
            with rasterio.Env(GDAL_TIFF_INTERNAL_MASK=True):
                with rasterio.open(tmp, "w", **profile) as dst:
                    dst.write(dem.elevation, 1)
                    if not dem.valid.all():
                        dst.write_mask(dem.valid.astype(np.uint8) * 255)
    return path


def _first_line(e: BaseException) -> str:
    return (str(e).strip().splitlines() or [type(e).__name__])[0]
