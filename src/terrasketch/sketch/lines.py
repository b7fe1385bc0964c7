"""Ridge and valley lines from a DEM, with pyflwdir (MIT, Deltares).

Method, the same for valleys and (on the inverted surface) ridges:

1. ``pyflwdir.from_dem``: priority-flood depression filling (Wang & Liu 2006) and D8 flow
   directions; flow may leave across the patch edge and into invalid cells (sea, nodata);
   the transform is passed so that D8 slopes use the true (possibly non-square,
   geographic) cell sizes.
2. Upstream area in cells (flow accumulation).
3. Centrelines: cells whose upstream area is at least ``accum_fraction`` of the patch's valid
   cells.  A fraction of the patch, not a cell count, so the same terrain gives the same
   network at any pixel count (upstream area in cells grows with the square of the size).
4. Specks out: 8-connected components shorter than ``sqrt(N) * min_length_fraction`` cells
   (Lochner et al. use sqrt(N)/4) are dropped.
5. Strokes: centrelines (one D8 path wide) dilated with a disc of diameter
   ``stroke_fraction * sqrt(N)`` pixels (2 px at 128, 4 px at 256, like the authors' 4 px pen
   at 256), also proportional to the size.

The defaults give each of R and B about 1-4 % of the pixels on mountainous patches
(``bench/extract_speed.py`` prints the coverage on real GLOBE patches).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np
from affine import Affine
from scipy import ndimage

from terrasketch.geo import Dem


@dataclass(frozen=True)
class LineParams:
    accum_fraction: float = 0.08
    min_length_fraction: float = 0.25
    stroke_fraction: float = 1 / 64

    def to_dict(self) -> dict:
        """The parameters as a dict (for manifests)."""
        return asdict(self)


_EIGHT = np.ones((3, 3), bool)
_NODATA = -3.0e38  # never present: the sink fills invalid cells


def _disc(diameter: int) -> np.ndarray:
    c = (diameter - 1) / 2
    yy, xx = np.mgrid[:diameter, :diameter]
    return (yy - c) ** 2 + (xx - c) ** 2 <= (diameter / 2) ** 2


def _network(surface: np.ndarray, valid: np.ndarray, transform: Affine, latlon: bool,
             params: LineParams) -> np.ndarray:
    n = int(valid.sum())
    # Flow leaves the patch (and enters the sea or nodata) wherever the terrain says so: the
    # patch is padded by one cell and its invalid cells are filled, both with a sink lower
    # than any valid cell.  Without this, pyflwdir's edge outlets route flow *along* the
    # patch border and coastlines, drawing false valleys there.
    vals = surface[valid]
    sink = np.float32(vals.min() - (vals.max() - vals.min()) - 1)
    data = np.full((surface.shape[0] + 2, surface.shape[1] + 2), sink, np.float32)
    data[1:-1, 1:-1] = np.where(valid, surface, sink)
    import pyflwdir  # here, not at the top: it loads numba (~1 s), and --help should not wait
    flw = pyflwdir.from_dem(data, nodata=_NODATA, transform=transform @ Affine.translation(-1, -1),
                            latlon=latlon, outlets="edge")
    upa = flw.upstream_area(unit="cell")[1:-1, 1:-1]
    centre = (upa >= params.accum_fraction * n) & valid
    labels, count = ndimage.label(centre, structure=_EIGHT)
    if count:
        sizes = np.bincount(labels.ravel())
        keep = sizes >= math.sqrt(n) * params.min_length_fraction
        keep[0] = False
        centre = keep[labels]
    return centre


def ridge_valley_lines(dem: Dem, params: LineParams = LineParams()) -> tuple[np.ndarray, np.ndarray]:
    """Boolean (ridges, valleys) stroke masks of the DEM's shape."""
    valid = dem.valid
    if valid.sum() < 4:
        z = np.zeros(dem.shape, bool)
        return z, z.copy()
    elev = np.where(valid, dem.elevation, 0).astype(np.float32)
    transform = dem.transform or Affine.identity()
    latlon = bool(dem.crs is not None and dem.crs.is_geographic and dem.transform is not None)
    valleys = _network(elev, valid, transform, latlon, params)
    ridges = _network(-elev, valid, transform, latlon, params)
    width = max(1, round(params.stroke_fraction * math.sqrt(valid.size)))
    if width > 1:
        disc = _disc(width)
        valleys = ndimage.binary_dilation(valleys, disc) & valid
        ridges = ndimage.binary_dilation(ridges, disc) & valid
    return ridges, valleys
