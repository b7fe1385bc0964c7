"""Reading elevation files into :class:`Dem`, and writing GeoTIFFs.

Supported inputs:

* anything GDAL reads, through rasterio: GeoTIFF, SRTM ``.hgt``, netCDF, ASCII grids...
  (nodata and internal masks become the validity mask);
* ``.npz`` arrays: the ``key`` given, else the only 2-D array in the file;
* 16-bit grayscale PNG heightmaps (the game-engine convention): heights are relative,
  ``value / 65535 * height_scale`` metres (``height_scale`` defaults to 1), unless the
  PNG has an export sidecar ``<file name>.json`` (or ``terrasketch:`` text chunks, see
  :mod:`terrasketch.export`): then ``min + value / 65535 * (max - min)`` metres and its
  pixel size (an explicit ``height_scale`` still wins);
* raw 16-bit heightmaps ``.r16``/``.raw`` (unsigned, row-major, north row first): with
  the sidecar, its size, byte order and metres range; without one, the file must be a
  square of little-endian values (side inferred from the byte count), heights relative
  as for PNG (``value / 65535 * height_scale``).

GeoTIFFs keep the ground pixel size in the tags ``TERRASKETCH_PIXEL_SIZE_X/Y``; a file
without a CRS reads it back from them.
"""

from __future__ import annotations

import io
import json
import math
import os
import re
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
from rasterio.io import MemoryFile

from terrasketch.atomic import atomic_path
from terrasketch.errors import TerrasketchError
from terrasketch.geo.dem import Dem
from terrasketch.limits import MAX_RASTER_SIDE as MAX_SIDE

#: File suffixes treated as elevation rasters when a folder is given.
RASTER_SUFFIXES = (".tif", ".tiff", ".hgt", ".nc", ".asc", ".img", ".dem", ".bil", ".vrt",
                   ".npz", ".png", ".r16", ".raw")

#: Raw 16-bit heightmap suffixes (no header; a sidecar JSON gives size and range).
RAW_SUFFIXES = (".r16", ".raw")

#: GeoTIFF tags holding the ground pixel size (metres) of a raster without a CRS.
PIXEL_SIZE_TAGS = ("TERRASKETCH_PIXEL_SIZE_X", "TERRASKETCH_PIXEL_SIZE_Y")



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
    file_px = None
    if suffix == ".npz":
        elev, valid = _read_npz(path, key)
    elif suffix == ".png":
        elev, valid, file_px = _read_png_heightmap(path, height_scale)
    elif suffix in RAW_SUFFIXES:
        elev, valid, file_px = _read_raw_heightmap(path, height_scale)
    else:
        elev, valid, file_tr, file_crs, file_px = _read_gdal(path, band)
        transform = transform or file_tr
        crs = crs or file_crs
    for v in invalid_values:
        valid &= elev != np.float32(v)
    if pixel_size is None and crs is None:
        pixel_size = file_px
    return _checked(Dem.from_array(elev, valid, transform, crs, pixel_size, name=path.name), str(path))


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
                _refuse_pictures(path, src)
                arr = src.read(band, masked=True)
                tr = src.transform if not src.transform.is_identity else None
                crs = src.crs
                tags = src.tags()
    except RasterioIOError as e:
        raise TerrasketchError(f"{path} is not a raster GDAL can read ({_first_line(e)})") from None
    except rasterio.errors.RasterioError as e:
        raise TerrasketchError(f"{path} could not be read as a raster ({_first_line(e)})") from None
    if arr.dtype.kind not in "iuf":
        raise TerrasketchError(f"{path} band {band} is {arr.dtype}, not numeric elevations")
    elev = np.asarray(arr.data, dtype=np.float32)
    valid = ~np.ma.getmaskarray(arr) & np.isfinite(elev)
    try:
        px = tuple(float(tags[t]) for t in PIXEL_SIZE_TAGS)
    except (KeyError, ValueError):
        px = None
    if px is not None and not all(math.isfinite(v) and v > 0 for v in px):
        px = None
    return elev, valid, tr, crs, px


def _refuse_pictures(path: Path, src) -> None:
    """A photo or a colour picture is not elevation data, whatever GDAL makes of it: JPEGs
    (lossy, 8-bit) and 8-bit images with colour bands are refused."""
    from rasterio.enums import ColorInterp
    colour = {ColorInterp.red, ColorInterp.green, ColorInterp.blue, ColorInterp.palette}
    if src.driver == "JPEG" or (src.dtypes[0] == "uint8" and colour & set(src.colorinterp)):
        raise TerrasketchError(f"{path} is an 8-bit {'JPEG' if src.driver == 'JPEG' else 'colour'} image, "
                               "not elevation data: a DEM is one band of heights (GeoTIFF, .hgt, a "
                               "16-bit grayscale PNG...). To make terrain from a picture of a map, "
                               "load it as a map instead")


def _read_npz(path, key: str | None, label=None):
    """``path``: a file path or a binary file object; ``label`` names it in messages."""
    label = path if label is None else label
    try:
        with np.load(path, allow_pickle=False) as f:
            keys = list(f.files)
            if key is None:
                grids = [k for k in keys if f[k].ndim == 2]
                if len(grids) != 1:
                    raise TerrasketchError(
                        f"{label} holds {len(grids)} 2-D arrays ({', '.join(grids) or 'none'}); "
                        "name the elevation array with --key")
                key = grids[0]
            if key not in keys:
                raise TerrasketchError(f"{label} has no array {key!r} (it has: {', '.join(keys)})")
            arr = f[key]
    except (zipfile.BadZipFile, ValueError, OSError, EOFError) as e:
        raise TerrasketchError(f"{label} is not a readable .npz file ({_first_line(e)})") from None
    if arr.ndim != 2 or arr.dtype.kind not in "iuf":
        raise TerrasketchError(f"{label}: array {key!r} is {arr.dtype} {arr.shape}, not a 2-D elevation grid")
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
            text = dict(getattr(im, "text", {}) or {})
    except Image.DecompressionBombError:
        raise TerrasketchError(f"{path} claims too many pixels to be a heightmap") from None
    except (OSError, SyntaxError) as e:
        raise TerrasketchError(f"{path} is not a readable PNG ({_first_line(e)})") from None
    if mode == "I" and (arr.min() < 0 or arr.max() > 65535):
        raise TerrasketchError(f"{path} holds values outside 0..65535; not a 16-bit heightmap")
    meta = _heightmap_meta(path, text)
    if meta and (meta["height"], meta["width"]) != arr.shape:
        raise TerrasketchError(f"{meta['source']} describes a {meta['width']}x{meta['height']} "
                               f"heightmap but {path} is {arr.shape[1]}x{arr.shape[0]}")
    return _heights(arr, meta, height_scale), _valid(arr, meta), meta["px"] if meta else None


def _read_raw_heightmap(path: Path, height_scale: float | None):
    meta = _heightmap_meta(path)
    nbytes = path.stat().st_size
    if meta:
        h, w = meta["height"], meta["width"]
        if nbytes != 2 * h * w:
            raise TerrasketchError(f"{path} is {nbytes} bytes but {meta['source']} describes "
                                   f"{w}x{h} 16-bit values ({2 * h * w} bytes)")
        order = meta["byte_order"]
    else:
        side = math.isqrt(nbytes // 2)
        if nbytes % 2 or side * side * 2 != nbytes or side < 2:
            raise TerrasketchError(
                f"{path} is {nbytes} bytes, not a square of 16-bit values; a raw heightmap "
                f"needs its sidecar {sidecar_path(path).name} (width, height, range) "
                "or must be square")
        h = w = side
        order = "little"
    if max(h, w) > MAX_SIDE:
        raise TerrasketchError(f"{path} is {w}x{h}; over {MAX_SIDE} px a side")
    arr = np.fromfile(path, dtype="<u2" if order == "little" else ">u2").reshape(h, w)
    return _heights(arr, meta, height_scale), _valid(arr, meta), meta["px"] if meta else None


def sidecar_path(path: str | os.PathLike) -> Path:
    """Where a heightmap's range sidecar goes: ``<file name>.json`` (``h.r16.json``, ``h.png.json``),
    so two exports that share a stem cannot overwrite each other's."""
    path = Path(path)
    return path.with_name(path.name + ".json")


def _heightmap_meta(path: Path, text: dict | None = None) -> dict | None:
    """Range and size of an exported heightmap: its sidecar ``<file name>.json``, or an older
    export's ``<stem>.json`` when that is the sidecar of this format; else PNG
    ``terrasketch:`` text chunks; else None."""
    fmt = "png16" if path.suffix.lower() == ".png" else "r16"
    meta, source = None, str(sidecar_path(path))
    for side in (sidecar_path(path), path.with_suffix(".json")):
        if not side.is_file():
            continue
        try:
            found = json.loads(side.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            continue
        if isinstance(found, dict) and found.get("format") == fmt:
            meta, source = found, str(side)   # else some other JSON file of that name
            break
    if meta is None and text:
        prefix = "terrasketch:"
        try:
            meta = {k[len(prefix):]: json.loads(v) for k, v in text.items() if k.startswith(prefix)}
        except (TypeError, ValueError):
            raise TerrasketchError(f"{path}: unreadable terrasketch text chunks") from None
        meta, source = meta or None, f"{path}'s text chunks"
    if meta is None:
        return None
    try:
        lo, hi = float(meta["min_elevation_m"]), float(meta["max_elevation_m"])
        w, h = meta["width"], meta["height"]
        px = meta.get("pixel_size_m")
        px = None if px is None else (float(px[0]), float(px[1]))
        order = meta.get("byte_order", "little")
        nodata = meta.get("nodata_value")
        ok = (nodata in (None, 0) and isinstance(w, int) and isinstance(h, int) and w > 0 and h > 0
              and math.isfinite(lo) and math.isfinite(hi) and hi >= lo
              and order in ("little", "big")
              and (px is None or all(math.isfinite(v) and v > 0 for v in px)))
    except (KeyError, TypeError, ValueError, IndexError):
        ok = False
    if not ok:
        raise TerrasketchError(f"{source}: not a valid heightmap sidecar (needs integer width and "
                               "height, min_elevation_m <= max_elevation_m, optional pixel_size_m "
                               "[x, y] and byte_order little/big)")
    return {"width": w, "height": h, "lo": lo, "hi": hi, "px": px, "byte_order": order,
            "nodata": nodata, "source": source}


def _valid(arr: np.ndarray, meta: dict | None) -> np.ndarray:
    """The mask of an exported heightmap: cells at its sidecar's ``nodata_value`` are holes."""
    if meta is None or meta["nodata"] is None:
        return np.ones(arr.shape, bool)
    return arr != meta["nodata"]


def _heights(arr: np.ndarray, meta: dict | None, height_scale: float | None) -> np.ndarray:
    """16-bit values to metres: the sidecar's range, else relative (``height_scale``)."""
    if meta is not None and meta["nodata"] is not None:   # heights in 1..65535, 0 = hole
        q = (arr.astype(np.float64) - 1.0) / 65534.0
    else:
        q = arr.astype(np.float64) / 65535.0
    if meta is None or height_scale is not None:
        return (q * (1.0 if height_scale is None else float(height_scale))).astype(np.float32)
    return (meta["lo"] + q * (meta["hi"] - meta["lo"])).astype(np.float32)


def write_geotiff(path: str | os.PathLike, dem: Dem) -> Path:
    """Write float32 metres with an internal validity mask (no magic nodata value), and
    the ground pixel size as tags ``TERRASKETCH_PIXEL_SIZE_X/Y`` when known."""
    path = Path(path)
    with atomic_path(path) as tmp:
        _write_gtiff(dem, lambda **profile: rasterio.open(tmp, "w", **profile))
    return path


def geotiff_bytes(dem: Dem) -> bytes:
    """The GeoTIFF :func:`write_geotiff` writes, as bytes (built in memory, no file)."""
    with MemoryFile() as mem:
        _write_gtiff(dem, mem.open)
        return bytes(mem.getbuffer())


def _write_gtiff(dem: Dem, opener) -> None:
    profile = dict(driver="GTiff", width=dem.shape[1], height=dem.shape[0], count=1,
                   dtype="float32", compress="deflate", predictor=3,
                   transform=dem.transform or Affine.identity(), crs=dem.crs)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", rasterio.errors.NotGeoreferencedWarning)
        with rasterio.Env(GDAL_TIFF_INTERNAL_MASK=True):
            with opener(**profile) as dst:
                dst.write(dem.elevation, 1)
                if dem.pixel_size is not None:
                    dst.update_tags(**{t: repr(float(v)) for t, v in zip(PIXEL_SIZE_TAGS, dem.pixel_size)})
                if not dem.valid.all():
                    dst.write_mask(dem.valid.astype(np.uint8) * 255)


def read_dem_bytes(data: bytes, filename: str, *, band: int = 1, max_side: int = MAX_SIDE) -> Dem:
    """Read an elevation file held in memory (an upload), without writing it anywhere.

    ``filename``'s suffix picks the reader: ``.npz`` as in :func:`read_dem`; anything else
    goes to GDAL through an in-memory file (``/vsimem``), so a 16-bit PNG gives its raw
    0..65535 values.  Rasters over ``max_side`` pixels a side are refused before decoding.
    """
    name = Path(filename).name or "upload"
    if Path(name).suffix.lower() == ".npz":
        elev, valid = _read_npz(io.BytesIO(data), None, label=name)
        if max(elev.shape) > max_side:
            raise TerrasketchError(f"{name} is {elev.shape[1]}x{elev.shape[0]}; the limit is {max_side} px a side")
        return _checked(Dem.from_array(elev, valid, name=name), name)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", rasterio.errors.NotGeoreferencedWarning)
            with MemoryFile(data, filename=name) as mem:
                with mem.open() as src:
                    if src.width > max_side or src.height > max_side:
                        raise TerrasketchError(f"{name} is {src.width}x{src.height}; the limit is "
                                               f"{max_side} px a side")
                elev, valid, tr, crs, px = _read_gdal(Path(mem.name), band)
    except TerrasketchError as e:   # messages name the upload, not GDAL's in-memory path
        raise TerrasketchError(_VSIMEM.sub(name, str(e))) from None
    except rasterio.errors.RasterioError as e:
        raise TerrasketchError(f"{name} is not an elevation raster GDAL can read "
                               f"({_VSIMEM.sub(name, _first_line(e))})") from None
    return _checked(Dem.from_array(elev, valid, tr, crs, px, name=name), name)


_VSIMEM = re.compile(r"'?/vsimem/[^' ]*'?")


def _checked(dem: Dem, name: str) -> Dem:
    if not dem.has_data:
        raise TerrasketchError(f"{name} holds no valid elevations (all nodata or NaN)")
    return dem


def _first_line(e: BaseException) -> str:
    return (str(e).strip().splitlines() or [type(e).__name__])[0]
