"""Terrain exporters: a :class:`~terrasketch.geo.Dem` as GeoTIFF, 16-bit heightmaps or meshes.

:func:`encode` gives the file(s) as bytes keyed by suffix (what a web server sends);
:func:`export_dem` writes the same bytes atomically and returns the paths written.

Formats and their conventions:

``geotiff`` (.tif .tiff)
    float32 metres with an internal validity mask, CRS and transform when known, and the
    ground pixel size as the tags ``TERRASKETCH_PIXEL_SIZE_X/Y`` (so a terrain without a CRS
    keeps it when read back). Lossless.
``png16`` (.png)
    16-bit grayscale PNG, rows north first. Metres are quantised linearly, 0 -> the lowest
    valid elevation and 65535 -> the highest (a flat terrain is all 0); the error is at most
    half a step of (max - min) / 65535. A terrain with invalid cells keeps its mask: they
    are written as 0, the heights use 1..65535, and the sidecar says ``"nodata_value": 0``
    (readers of the sidecar turn it back into the mask). The range, size and pixel size
    go in a sidecar ``<file name>.json`` (``h.png.json``; older exports wrote ``h.json``,
    which is still read)::

        {"format", "width", "height", "min_elevation_m", "max_elevation_m",
         "pixel_size_m": [x, y] or null, "nodata_cells", ["nodata_value": 0]}

    and, as JSON values, in the PNG's text chunks ``terrasketch:<key>``.
``r16`` (.r16 .raw)
    The same quantisation as raw uint16, little-endian, row-major, north row first, no
    header; the sidecar adds ``"byte_order": "little"``. Unity's *Import Raw* (Depth Bit 16,
    Byte Order Windows) puts the file's first row at the terrain's z = 0 (south) edge, so
    tick *Flip Vertically* to keep north towards +z. Unity needs a square of side 2^n+1:
    use ``unity=True``.
``obj``, ``glb``, ``stl``
    Triangle meshes over the elevation grid, in metres (pixel size 1 when unknown). A vertex
    is x = column * pixel_x (east), height = elevation * vertical_scale (absolute metres),
    and row * pixel_y (south). OBJ (text: ``v`` to the millimetre, ``vt``, ``vn``, then
    ``f a/a/a b/b/b c/c/c`` with 1-based shared indices; numbers right-aligned in columns
    padded with spaces, which OBJ reads as separators) and glTF binary (GLB:
    POSITION, NORMAL, TEXCOORD_0, uint32 indices, one mesh and node) are Y up: (x, height,
    row * pixel_y). STL (binary, per-face normals) is Z up: (x, (rows - 1 - row) * pixel_y,
    height), north towards +y. Both frames are right-handed, so the terrain is not mirrored.
    A triangle exists only where its three corners are valid (nodata becomes a hole); every
    triangle winds counter-clockwise seen from above, so normals point up. Each grid quad
    is split along its north-east to south-west diagonal. UVs map the grid onto [0, 1]:
    glTF's v runs down from the north edge, OBJ's v runs up (its origin is bottom-left).

Options (:func:`encode` and :func:`export_dem`):

``size``
    ``N``, ``(height, width)`` or ``"HxW"``: resample (bilinear, corner to corner, so the
    outer pixel centres stay in place and the pixel size grows accordingly) before
    exporting; default keeps the input size. A cell is invalid if any input cell it
    interpolates from is.
``unity`` (png16, r16)
    Unity terrains are square heightmaps of side 2^n+1 with square ground cells. The DEM is
    first *cropped* to its centred window that is square on the ground (not padded: a
    Unity heightmap has no holes to pad with), then resampled to the size 2^n+1
    (33..4097) nearest that window's larger side (ties to the larger), bilinearly as for
    ``size``. The sidecar says what was kept (``"unity_crop"``: rows and columns of the
    input) and the terrain's size in metres (``"terrain_size_m"``: Unity's Width and
    Length).
``mesh_step`` (meshes)
    keep every k-th row and column, and always the last, so a mesh decimates regularly.
``max_triangles`` (meshes)
    use the smallest mesh step (at least ``mesh_step``) whose mesh has at most this many
    triangles (and at least one).
``max_error`` (meshes)
    metres: a mesh whose height is nowhere more than this from the grid's, with large
    triangles on plain ground and small ones where it is rough (:func:`tin_mesh`); instead
    of ``mesh_step`` / ``max_triangles``. DEMs with nodata are refused.
``vertical_scale`` (meshes)
    multiply heights (exaggeration); must be positive.
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import struct
from dataclasses import dataclass
from pathlib import Path
from typing import NamedTuple

import numpy as np
from affine import Affine

from terrasketch.arrays import resize_corners
from terrasketch.atomic import atomic_path
from terrasketch.errors import TerrasketchError
from terrasketch.geo.dem import Dem
from terrasketch.geo.io import geotiff_bytes, sidecar_path, write_geotiff
from terrasketch.limits import MAX_EXPORT_SIDE as MAX_SIZE

#: Format name -> file suffixes (the first is the default one, and the key :func:`encode` uses).
FORMATS: dict[str, tuple[str, ...]] = {
    "geotiff": (".tif", ".tiff"),
    "png16": (".png",),
    "r16": (".r16", ".raw"),
    "obj": (".obj",),
    "glb": (".glb",),
    "stl": (".stl",),
}
MESHES = ("obj", "glb", "stl")
HEIGHTMAPS = ("png16", "r16")
#: The square sizes Unity terrains accept: 2^n + 1.
UNITY_SIZES = tuple(2 ** n + 1 for n in range(5, 13))


def format_for(path: str | os.PathLike, fmt: str | None = None) -> str:
    """The format for an output path: its suffix decides, unless ``fmt`` is given."""
    suffix = Path(path).suffix.lower()
    by_suffix = {s: name for name, sfx in FORMATS.items() for s in sfx}
    if fmt is None:
        if suffix not in by_suffix:
            raise TerrasketchError(f"{path}: unknown export format {suffix or '(no suffix)'}; "
                                   f"choose one of {_CHOICES}")
        return by_suffix[suffix]
    name = _format_name(fmt)
    if suffix in by_suffix and by_suffix[suffix] != name:
        raise TerrasketchError(f"{path} ends in {suffix} ({by_suffix[suffix]}), "
                               f"not {name} ({' '.join(FORMATS[name])})")
    if suffix == ".json":
        raise TerrasketchError(f"{path}: .json is the sidecar's suffix; give the file another name")
    return name


_CHOICES = ", ".join(f"{n} ({' '.join(s)})" for n, s in FORMATS.items())


def _format_name(fmt: str) -> str:
    name = str(fmt).lower()
    if name not in FORMATS:
        raise TerrasketchError(f"unknown export format {fmt!r}; choose one of {_CHOICES}")
    return name


@dataclass(frozen=True)
class ExportOptions:
    """Validated export options (see the module docstring)."""

    unity: bool = False
    size: tuple[int, int] | None = None
    mesh_step: int = 1
    max_triangles: int | None = None
    max_error: float | None = None
    vertical_scale: float = 1.0


_APPLIES = {"unity": HEIGHTMAPS, "mesh_step": MESHES, "max_triangles": MESHES,
            "max_error": MESHES, "vertical_scale": MESHES}


def check_options(fmt: str | None, **options) -> ExportOptions:
    """Validate export options for a format (None: skip the checks of which options apply to
    which formats); every problem is reported in one error."""
    problems = []
    unknown = sorted(set(options) - set(ExportOptions.__dataclass_fields__))
    if unknown:
        problems.append(f"unknown export option(s) {', '.join(unknown)}; options: "
                        f"{', '.join(ExportOptions.__dataclass_fields__)}")
    default = ExportOptions()
    for key, formats in _APPLIES.items():
        if fmt is not None and fmt not in formats and options.get(key) not in (None, getattr(default, key)):
            problems.append(f"{key.replace('_', ' ')} applies to {', '.join(formats)} only, not {fmt}")
    size = options.get("size")
    if size is not None:
        try:
            size = _parse_size(size)
        except TerrasketchError as e:
            problems.append(str(e))
            size = None
    unity = bool(options.get("unity", False))
    if unity and size is not None:
        problems.append("give either unity or size, not both")
    step = options.get("mesh_step", 1)
    if not _is_int(step) or step < 1:
        problems.append(f"mesh step must be a whole number >= 1 (got {step!r})")
    max_tri = options.get("max_triangles")
    if max_tri is not None and (not _is_int(max_tri) or max_tri < 2):
        problems.append(f"max triangles must be a whole number >= 2 (got {max_tri!r})")
    max_err = options.get("max_error")
    if max_err is not None:
        try:
            max_err = float(max_err)
            err_ok = math.isfinite(max_err) and max_err > 0
        except (TypeError, ValueError):
            err_ok = False
        if not err_ok:
            problems.append(f"max error must be a positive number of metres (got {options.get('max_error')!r})")
        elif step != 1 or max_tri is not None:
            problems.append("give max error alone: it replaces mesh step and max triangles")
    vs = options.get("vertical_scale", 1.0)
    try:
        vs_ok = math.isfinite(float(vs)) and float(vs) > 0
    except (TypeError, ValueError):
        vs_ok = False
    if not vs_ok:
        problems.append(f"vertical scale must be a positive number (got {vs!r})")
    if problems:
        raise TerrasketchError("; ".join(problems))
    return ExportOptions(unity, size, int(step), None if max_tri is None else int(max_tri),
                         None if max_err is None else float(max_err), float(vs))


def encode(dem: Dem, fmt: str, **options) -> dict[str, bytes]:
    """The export of ``dem`` as bytes, keyed by suffix: the file under its format's first
    suffix (``.png``, ``.r16``...) and, for png16 and r16, the sidecar under ``.json``."""
    fmt = _format_name(fmt)
    opt = check_options(fmt, **options)
    dem, notes = _prepare(dem, opt)
    main = FORMATS[fmt][0]
    if fmt == "geotiff":
        return {main: geotiff_bytes(dem)}
    if fmt in HEIGHTMAPS:
        q, meta = _quantise(dem, fmt)
        meta.update(notes)
        if fmt == "png16":
            data = _png16(q, meta)
        else:
            data = q.astype("<u2").tobytes()
        return {main: data, ".json": (json.dumps(meta, indent=1) + "\n").encode()}
    if opt.max_error is not None:
        mesh = tin_mesh(dem, opt.max_error, opt.vertical_scale, vertex_attributes=fmt != "stl")
    else:
        mesh = _mesh(dem, _mesh_step(dem, opt), opt.vertical_scale, vertex_attributes=fmt != "stl")
    return {main: {"obj": _obj, "glb": _glb, "stl": _stl}[fmt](mesh, dem)}


def export_dem(dem: Dem, path: str | os.PathLike, fmt: str | None = None, **options) -> list[Path]:
    """Write ``dem`` to ``path`` (and its sidecar ``<file name>.json`` for png16/r16), each file
    atomically and renamed only once all are written. Returns the paths written."""
    path = Path(path)
    fmt = format_for(path, fmt)
    if fmt == "geotiff":  # written straight to the file, no bytes in between
        opt = check_options(fmt, **options)
        return [write_geotiff(path, _prepare(dem, opt)[0])]
    files = encode(dem, fmt, **options)
    targets = [(path if suffix != ".json" else sidecar_path(path), data)
               for suffix, data in files.items()]
    with contextlib.ExitStack() as stack:
        for target, data in targets:
            stack.enter_context(atomic_path(target)).write_bytes(data)
    return [t for t, _ in targets]


# -- resampling ---------------------------------------------------------------------------

def _is_int(v) -> bool:
    return isinstance(v, (int, np.integer)) and not isinstance(v, bool)


def _parse_size(size) -> tuple[int, int]:
    """``N``, ``(h, w)``, ``"N"`` or ``"HxW"`` -> (h, w)."""
    if isinstance(size, str):
        parts = size.lower().split("x")
        try:
            size = tuple(int(p) for p in parts)
        except ValueError:
            raise TerrasketchError(f"size {size!r}: expected N or HxW, e.g. 513 or 512x1024") from None
    if _is_int(size):
        size = (size, size)
    if not (isinstance(size, (tuple, list)) and len(size) in (1, 2) and all(_is_int(s) for s in size)):
        raise TerrasketchError(f"size {size!r}: expected N or (height, width)")
    h, w = (size[0], size[0]) if len(size) == 1 else size
    if not (2 <= h <= MAX_SIZE and 2 <= w <= MAX_SIZE):
        raise TerrasketchError(f"size {h}x{w}: each side must be 2..{MAX_SIZE}")
    return int(h), int(w)


def unity_size(shape: tuple[int, int]) -> int:
    """The Unity heightmap size 2^n+1 (33..4097) nearest the larger side (ties: the larger)."""
    side = max(shape)
    return min(UNITY_SIZES, key=lambda s: (abs(s - side), -s))


def _prepare(dem: Dem, opt: ExportOptions) -> tuple[Dem, dict]:
    """The DEM as the options want it, and what the sidecar should say about that."""
    if not dem.has_data:
        raise TerrasketchError(f"{dem.name or 'the DEM'} holds no valid elevations; nothing to export")
    if opt.unity:
        return unity_square(dem)
    if opt.size is not None:
        return resample(dem, *opt.size), {}
    return dem, {}


def unity_square(dem: Dem) -> tuple[Dem, dict]:
    """``dem`` as a Unity heightmap: its centred window that is square on the ground (its
    ground cells stay square, whatever the raster's shape or pixel shape), resampled to
    :func:`unity_size`; and the sidecar's note of the crop and the terrain's size."""
    h, w = dem.shape
    px, py = dem.pixel_size or (1.0, 1.0)
    side = min((w - 1) * px, (h - 1) * py)
    cols = min(w, max(2, round(side / px) + 1))
    rows = min(h, max(2, round(side / py) + 1))
    r0, c0 = (h - rows) // 2, (w - cols) // 2
    square = dem if (rows, cols) == (h, w) else dem.window(r0, c0, rows, cols)
    n = unity_size(square.shape)
    out = resample(square, n, n)
    notes = {"unity_crop": {"rows": [r0, r0 + rows], "cols": [c0, c0 + cols], "of": [h, w]}}
    if out.pixel_size is not None:
        notes["terrain_size_m"] = [round((n - 1) * out.pixel_size[0], 3), round((n - 1) * out.pixel_size[1], 3)]
    return out, notes


def resample(dem: Dem, height: int, width: int) -> Dem:
    """Bilinear resampling with corners aligned (the outer pixel centres stay in place).

    An output cell is invalid when any input cell with a non-zero weight is invalid.
    """
    h0, w0 = dem.shape
    if (h0, w0) == (height, width):
        return dem
    if min(h0, w0) < 2:
        raise TerrasketchError(f"cannot resample a {w0}x{h0} DEM; it needs 2 px a side")
    elev = resize_corners(np.where(dem.valid, dem.elevation, np.float32(0)), height, width)
    bad = resize_corners((~dem.valid).astype(np.float32), height, width) > 1e-6
    sx, sy = (w0 - 1) / (width - 1), (h0 - 1) / (height - 1)
    tr = None
    if dem.transform is not None:
        tr = (dem.transform @ Affine.translation(0.5, 0.5) @ Affine.scale(sx, sy)
              @ Affine.translation(-0.5, -0.5))
    px = None if dem.pixel_size is None else (dem.pixel_size[0] * sx, dem.pixel_size[1] * sy)
    return Dem.from_array(elev, ~bad, tr, dem.crs, px, dem.name)


# -- heightmaps ---------------------------------------------------------------------------

def _quantise(dem: Dem, fmt: str) -> tuple[np.ndarray, dict]:
    lo, hi = dem.elevation_range()
    nodata = int(dem.valid.size - np.count_nonzero(dem.valid))
    base = 1 if nodata else 0          # with holes, 0 marks them and heights use 1..65535
    scale = (65535.0 - base) / (hi - lo) if hi > lo else 0.0
    with np.errstate(invalid="ignore"):
        q = np.where(dem.valid, base + np.rint((dem.elevation.astype(np.float64) - lo) * scale), 0)
    meta = {"format": fmt, "width": dem.shape[1], "height": dem.shape[0],
            "min_elevation_m": lo, "max_elevation_m": hi,
            "pixel_size_m": list(dem.pixel_size) if dem.pixel_size else None,
            "nodata_cells": nodata}
    if nodata:
        meta["nodata_value"] = 0
    if fmt == "r16":
        meta["byte_order"] = "little"
    return np.clip(q, 0, 65535).astype(np.uint16), meta


def _png16(q: np.ndarray, meta: dict) -> bytes:
    import io

    from PIL import Image, PngImagePlugin
    info = PngImagePlugin.PngInfo()
    for key, value in meta.items():
        info.add_text(f"terrasketch:{key}", json.dumps(value))
    buf = io.BytesIO()
    # uint16 gives mode I;16; zlib level 3 takes half the time of the default 6 for ~1% more bytes
    Image.fromarray(q).save(buf, format="PNG", pnginfo=info, compress_level=3)
    return buf.getvalue()


# -- meshes -------------------------------------------------------------------------------

class _Mesh(NamedTuple):
    """A Y-up triangle mesh (see the module docstring); only vertices used by a face."""

    positions: np.ndarray      # (n, 3) float32: x east, y height, z south, metres
    normals: np.ndarray | None  # (n, 3) float32, unit, area-weighted from the faces
    uv: np.ndarray | None      # (n, 2) float32: u east, v south, 0..1 over the grid
    faces: np.ndarray          # (m, 3) uint32, counter-clockwise from above
    face_normals: np.ndarray   # (m, 3) float32, length twice the triangle's area
    rows: int                  # grid rows and columns the mesh was built from
    cols: int


def _grid_indices(n: int, step: int) -> np.ndarray:
    idx = np.arange(0, n, step)
    return idx if idx[-1] == n - 1 else np.append(idx, n - 1)


def _valid_triangles(valid: np.ndarray) -> np.ndarray:
    """(rows-1, cols-1, 2) bool: which of each quad's two triangles has 3 valid corners."""
    a, b, c, d = valid[:-1, :-1], valid[1:, :-1], valid[:-1, 1:], valid[1:, 1:]
    return np.stack([a & b & c, c & b & d], axis=-1)


def triangle_count(dem: Dem, mesh_step: int = 1) -> int:
    """Triangles of the mesh at a mesh step (without building it)."""
    rows, cols = _grid_indices(dem.shape[0], mesh_step), _grid_indices(dem.shape[1], mesh_step)
    return int(np.count_nonzero(_valid_triangles(dem.valid[np.ix_(rows, cols)])))


def _mesh_step(dem: Dem, opt: ExportOptions) -> int:
    """``mesh_step``, or with ``max_triangles`` the smallest step from it whose mesh has
    1..max_triangles triangles."""
    if opt.max_triangles is None:
        return opt.mesh_step
    fewest = None
    for step in range(opt.mesh_step, max(opt.mesh_step, max(dem.shape) - 1) + 1):
        n = triangle_count(dem, step)
        if 0 < n <= opt.max_triangles:
            return step
        fewest = n if n and (fewest is None or n < fewest) else fewest
    raise TerrasketchError(f"no mesh step fits max triangles {opt.max_triangles}: the smallest "
                           f"mesh has {fewest or 0} triangles")


def _mesh(dem: Dem, step: int, vertical_scale: float, vertex_attributes: bool = True) -> _Mesh:
    """The mesh of the grid (every ``step``-th row and column and the last), built on the
    grid's arrays: no per-triangle gathers or scatters. Without ``vertex_attributes``
    (STL), ``normals`` and ``uv`` are None."""
    h, w = dem.shape
    rows, cols = _grid_indices(h, step), _grid_indices(w, step)
    nr, nc = len(rows), len(cols)
    if nr < 2 or nc < 2:
        raise TerrasketchError(f"a {w}x{h} DEM is too small for a mesh (2 px a side at least)")
    px, py = dem.pixel_size or (1.0, 1.0)
    valid = dem.valid[np.ix_(rows, cols)]
    ok = _valid_triangles(valid)  # quad corners a=(i,j) b=(i+1,j) c=(i,j+1) d=(i+1,j+1)
    if not ok.any():
        raise TerrasketchError(f"{dem.name or 'the DEM'} has no three adjacent valid cells at mesh "
                               f"step {step}; no triangles to export")
    x = (cols * px).astype(np.float32)
    z = (rows * py).astype(np.float32)
    y = np.where(valid, dem.elevation[np.ix_(rows, cols)], 0).astype(np.float32)
    y *= np.float32(vertical_scale)
    dx, dz = np.diff(x)[None, :], np.diff(z)[:, None]
    ya, yb, yc, yd = y[:-1, :-1], y[1:, :-1], y[:-1, 1:], y[1:, 1:]
    # (b - a) x (c - a) and (b - c) x (d - c): counter-clockwise seen from +y, length 2 * area
    fn = np.empty((nr - 1, nc - 1, 2, 3), np.float32)
    fn[..., 0, 0], fn[..., 0, 1], fn[..., 0, 2] = -dz * (yc - ya), dz * dx, -dx * (yb - ya)
    fn[..., 1, 0], fn[..., 1, 1], fn[..., 1, 2] = dz * (yb - yd), dz * dx, -dx * (yd - yc)
    fn[~ok] = 0
    used = np.zeros((nr, nc), bool)
    ok1, ok2 = ok[..., 0], ok[..., 1]
    used[:-1, :-1] |= ok1
    used[1:, :-1] |= ok1 | ok2
    used[:-1, 1:] |= ok1 | ok2
    used[1:, 1:] |= ok2
    ids = (np.cumsum(used, dtype=np.int64) - 1).astype(np.uint32).reshape(nr, nc)
    faces = np.empty((nr - 1, nc - 1, 2, 3), np.uint32)
    a, b, c, d = ids[:-1, :-1], ids[1:, :-1], ids[:-1, 1:], ids[1:, 1:]
    faces[..., 0, 0], faces[..., 0, 1], faces[..., 0, 2] = a, b, c
    faces[..., 1, 0], faces[..., 1, 1], faces[..., 1, 2] = c, b, d
    pos = np.empty((nr, nc, 3), np.float32)
    pos[..., 0], pos[..., 1], pos[..., 2] = x[None, :], y, z[:, None]
    vn = uv = None
    if vertex_attributes:
        vn = np.zeros((nr, nc, 3), np.float32)  # area-weighted sum over each vertex's triangles
        t1, t2 = fn[:, :, 0], fn[:, :, 1]
        vn[:-1, :-1] += t1
        vn[1:, :-1] += t1 + t2
        vn[:-1, 1:] += t1 + t2
        vn[1:, 1:] += t2
        vn = _rows(vn, used)
        vn /= np.sqrt(np.einsum("ij,ij->i", vn, vn))[:, None]
        uv = np.empty((nr, nc, 2), np.float32)
        uv[..., 0] = (cols / (w - 1))[None, :]
        uv[..., 1] = (rows / (h - 1))[:, None]
        uv = _rows(uv, used)
    faces, fn, pos = _rows(faces, ok), _rows(fn, ok), _rows(pos, used)
    return _Mesh(pos, vn, uv, faces, fn, nr, nc)


def tin_mesh(dem: Dem, max_error: float, vertical_scale: float = 1.0,
             vertex_attributes: bool = True) -> _Mesh:
    """A mesh whose height is nowhere more than ``max_error`` metres from the grid's: the
    triangles are large where the ground is plain and small where it is rough (the ``hmm``
    heightmap mesher, through pydelatin). Vertices sit on grid cells, with their exact
    heights; the conventions are the grid mesh's (see the module docstring)."""
    h, w = dem.shape
    if h < 2 or w < 2:
        raise TerrasketchError(f"a {w}x{h} DEM is too small for a mesh (2 px a side at least)")
    holes = int(dem.valid.size - np.count_nonzero(dem.valid))
    if holes:
        raise TerrasketchError(f"{dem.name or 'the DEM'} has {holes} nodata cells; the max-error mesher "
                               "needs a DEM without holes (use mesh step or max triangles instead)")
    from pydelatin import Delatin
    elev = np.ascontiguousarray(dem.elevation, np.float32)
    tin = Delatin(elev, max_error=float(max_error))
    cols = np.rint(tin.vertices[:, 0]).astype(np.intp)
    rows = (h - 1) - np.rint(tin.vertices[:, 1]).astype(np.intp)   # its y runs up from the last row
    px, py = dem.pixel_size or (1.0, 1.0)
    pos = np.stack([cols * px, elev[rows, cols] * np.float32(vertical_scale), rows * py], 1).astype(np.float32)
    faces = np.asarray(tin.triangles, np.int64)
    fn = np.cross(pos[faces[:, 1]] - pos[faces[:, 0]], pos[faces[:, 2]] - pos[faces[:, 0]])
    down = fn[:, 1] < 0                        # wind every triangle counter-clockwise from above
    faces[down] = faces[down][:, [0, 2, 1]]
    fn[down] *= -1
    keep = np.abs(fn[:, 1]) > 0                 # no slivers of zero area
    faces, fn = faces[keep], fn[keep].astype(np.float32)
    vn = uv = None
    if vertex_attributes:
        vn = np.zeros_like(pos)
        for i in range(3):                     # area-weighted, as on the grid
            np.add.at(vn, faces[:, i], fn)
        vn /= np.maximum(np.sqrt(np.einsum("ij,ij->i", vn, vn)), 1e-12)[:, None]
        uv = np.stack([cols / (w - 1), rows / (h - 1)], 1).astype(np.float32)
    return _Mesh(pos, vn, uv, faces.astype(np.uint32), fn, h, w)


def _rows(arr: np.ndarray, keep: np.ndarray) -> np.ndarray:
    """``arr`` as (n, k) rows where ``keep`` (its leading dims) is True; rows are moved as
    single void items, several times faster than boolean indexing with trailing dims."""
    k = arr.shape[-1]
    flat = np.ascontiguousarray(arr).reshape(-1, k)
    if keep.all():
        return flat
    return flat.view(f"V{flat.itemsize * k}")[:, 0][keep.ravel()].view(arr.dtype).reshape(-1, k)


def _obj(mesh: _Mesh, dem: Dem) -> bytes:
    uv = mesh.uv.copy()
    uv[:, 1] = 1 - uv[:, 1]  # OBJ's texture origin is bottom-left
    header = (f"# terrasketch terrain {dem.name}: {mesh.cols}x{mesh.rows} grid, "
              f"{len(mesh.positions)} vertices, {len(mesh.faces)} triangles\n"
              "# metres; x east, y up, z south\no terrain\n").encode()
    return b"".join([header, *_text_rows(b"v ", mesh.positions, 3), *_text_rows(b"vt ", uv, 6),
                     *_text_rows(b"vn ", mesh.normals, 4), *_face_rows(mesh.faces, len(mesh.positions))])


def _glb(mesh: _Mesh, dem: Dem) -> bytes:
    import pygltflib as g
    arrays = [(mesh.positions, g.VEC3, g.FLOAT, g.ARRAY_BUFFER),
              (mesh.normals, g.VEC3, g.FLOAT, g.ARRAY_BUFFER),
              (mesh.uv, g.VEC2, g.FLOAT, g.ARRAY_BUFFER),
              (mesh.faces.reshape(-1, 1), g.SCALAR, g.UNSIGNED_INT, g.ELEMENT_ARRAY_BUFFER)]
    views, accessors, offset = [], [], 0
    for i, (arr, kind, ctype, target) in enumerate(arrays):
        views.append(g.BufferView(buffer=0, byteOffset=offset, byteLength=arr.nbytes, target=target))
        accessors.append(g.Accessor(bufferView=i, componentType=ctype, count=len(arr), type=kind,
                                    min=[c.min().item() for c in arr.T],  # per column: fast
                                    max=[c.max().item() for c in arr.T]))
        offset += arr.nbytes  # every array is of 4-byte items, so views stay aligned
    prim = g.Primitive(attributes=g.Attributes(POSITION=0, NORMAL=1, TEXCOORD_0=2), indices=3,
                       mode=g.TRIANGLES)
    name = dem.name or "terrain"
    gltf = g.GLTF2(asset=g.Asset(generator="terrasketch"), scene=0, scenes=[g.Scene(nodes=[0])],
                   nodes=[g.Node(mesh=0, name=name)], meshes=[g.Mesh(primitives=[prim], name=name)],
                   accessors=accessors, bufferViews=views, buffers=[g.Buffer(byteLength=offset)])
    # The GLB container (header, JSON chunk, BIN chunk) is assembled here rather than by
    # pygltflib's save_to_bytes, which copies the binary blob twice more.
    meta = gltf.gltf_to_json(separators=(",", ":"), indent=None).encode()
    meta += b" " * (-len(meta) % 4)
    total = 12 + 8 + len(meta) + 8 + offset
    return b"".join([struct.pack("<4sII", b"glTF", 2, total), struct.pack("<I4s", len(meta), b"JSON"),
                     meta, struct.pack("<I4s", offset, b"BIN\0"),
                     *(memoryview(np.ascontiguousarray(a, a.dtype.newbyteorder("<"))) for a, *_ in arrays)])


def _stl(mesh: _Mesh, dem: Dem) -> bytes:
    # Y up (x, y, z) -> Z up (x, north, up): a rotation about x, so the winding stays up
    north = (dem.shape[0] - 1) * (dem.pixel_size or (1.0, 1.0))[1]
    p, fn = mesh.positions, mesh.face_normals
    fn = fn / np.sqrt(np.einsum("ij,ij->i", fn, fn))[:, None]
    pos = np.stack([p[:, 0], north - p[:, 2], p[:, 1]], 1).astype("<f4").view("V12")[:, 0]
    rec = np.empty(len(mesh.faces), np.dtype([("n", "V12"), ("v0", "V12"), ("v1", "V12"),
                                              ("v2", "V12"), ("attr", "<u2")]))
    rec["n"] = np.stack([fn[:, 0], -fn[:, 2], fn[:, 1]], 1).astype("<f4").view("V12")[:, 0]
    for i in range(3):  # 12-byte void items: gathers several times faster than float triples
        rec[f"v{i}"] = pos[mesh.faces[:, i]]
    rec["attr"] = 0
    header = f"terrasketch terrain {dem.name}, metres, z up".encode()[:80].ljust(80, b" ")
    return b"".join([header, struct.pack("<I", len(rec)), memoryview(rec)])


# -- fast text ----------------------------------------------------------------------------
# OBJ text is built with numpy, never a Python loop per vertex: lines are laid out at a fixed
# width per column (numbers right-aligned, padded with spaces: OBJ tokens are separated by
# any whitespace), digits written a column of characters at a time, in chunks of rows.

_CHUNK = 1 << 16


def _text_rows(prefix: bytes, table: np.ndarray, decimals: int) -> list[memoryview]:
    """Lines of ``prefix`` and the columns of ``table`` with ``decimals`` fixed decimals,
    separated by spaces (a list of buffers to join)."""
    return [_text_chunk(prefix, table[i:i + _CHUNK], decimals) for i in range(0, len(table), _CHUNK)]


def _numbers(values: np.ndarray, decimals: int) -> np.ndarray:
    """(n, width) ASCII of numbers with ``decimals`` fixed decimals, right-aligned in spaces."""
    ints = np.rint(values.astype(np.float64) * 10.0 ** decimals).astype(np.int64)
    neg = ints < 0
    q = np.abs(ints)
    q = q.astype(np.uint32 if q.max() < 2 ** 32 else np.uint64)  # 32-bit divides faster
    forced = decimals + 1  # digits always written: "0.005", "0"
    most = max(len(str(int(q.max()))), forced)   # digits of the widest number
    least = max(len(str(int(q.min()))), forced)  # and of the narrowest
    has_neg = bool(neg.any())
    width = most + (1 if decimals else 0) + has_neg
    out = np.empty((len(q), width), np.uint8)
    nd = np.maximum(np.searchsorted(_POW10, q, side="right") + 1, forced) if least < most else None
    col = width - 1  # written right to left
    for p in range(most + has_neg):  # digit p from the right, then the sign column
        if decimals and p == decimals:
            out[:, col] = ord(".")
            col -= 1
        if p < most:
            q10 = q // 10
            if p < least:  # every number has this digit
                np.subtract(q + 48, q10 * 10, out=out[:, col], casting="unsafe")
            else:  # digit, or the sign just left of the first digit, or padding
                out[:, col] = np.where(p < nd, (q - q10 * 10 + 48).astype(np.uint8),
                                       np.where(neg & (p == nd), np.uint8(45), np.uint8(32)))
            q = q10
        else:
            out[:, col] = np.where(neg & (True if nd is None else p == nd), np.uint8(45), np.uint8(32))
        col -= 1
    return out


def _text_chunk(prefix: bytes, table: np.ndarray, decimals: int) -> memoryview:
    fields = [np.frombuffer(prefix, np.uint8)[None].repeat(len(table), 0)]
    for j in range(table.shape[1]):
        fields.append(_numbers(table[:, j], decimals))
        fields.append(np.full((len(table), 1), ord(" ") if j < table.shape[1] - 1 else ord("\n"),
                              np.uint8))
    return _join_columns(fields)


def _join_columns(fields: list[np.ndarray]) -> memoryview:
    """Side by side (n, w_i) byte arrays as one buffer of n lines, each field moved as one
    void item per row (much faster than byte-wise strided copies)."""
    rec = np.empty(len(fields[0]), np.dtype([(f"f{i}", f"V{f.shape[1]}") for i, f in enumerate(fields)]))
    for i, f in enumerate(fields):
        rec[f"f{i}"] = np.ascontiguousarray(f).view(f"V{f.shape[1]}")[:, 0]
    return memoryview(rec)


def _face_rows(faces: np.ndarray, n_vertices: int) -> list[memoryview]:
    """``f a/a/a b/b/b c/c/c`` lines (1-based, shared v/vt/vn indices). Each vertex's token
    ``a/a/a`` is formatted once, right-aligned in spaces to the widest, then gathered."""
    width = len(str(n_vertices))
    tw = 3 * width + 2
    tokens = np.full((n_vertices, tw), ord(" "), np.uint8)
    for d in range(1, width + 1):  # vertices whose 1-based index has d digits: a contiguous run
        lo, hi = 10 ** (d - 1) - 1, min(10 ** d - 1, n_vertices)
        q = np.arange(lo + 1, hi + 1, dtype=np.uint32)
        digits = np.empty((hi - lo, d), np.uint8)
        for p in range(d):
            q10 = q // 10
            np.subtract(q + 48, q10 * 10, out=digits[:, d - 1 - p], casting="unsafe")
            q = q10
        t = tokens[lo:hi, tw - (3 * d + 2):]
        t[:, :d], t[:, d + 1:2 * d + 1], t[:, 2 * d + 2:] = digits, digits, digits
        t[:, d] = t[:, 2 * d + 1] = ord("/")
    tokens = tokens.view(f"V{tw}")[:, 0]
    sep = {c: np.full((_CHUNK, 1), ord(c), np.uint8) for c in " \n"}
    head = np.frombuffer(b"f ", np.uint8)[None].repeat(_CHUNK, 0)
    out = []
    for i in range(0, len(faces), _CHUNK):
        fc = faces[i:i + _CHUNK]
        n = len(fc)
        cols = [head[:n]]
        for j in range(3):
            cols += [tokens[fc[:, j]].view(np.uint8).reshape(n, tw), sep[" " if j < 2 else "\n"][:n]]
        out.append(_join_columns(cols))
    return out


_POW10 = 10 ** np.arange(1, 20, dtype=np.uint64)
