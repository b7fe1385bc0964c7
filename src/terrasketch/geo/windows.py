"""Patches: square windows over a raster, grouped into spatial blocks, and resampling.

Spatial split (used by dataset building): the raster is cut into blocks of ``block`` pixels;
a window is a candidate only if it lies inside one block shrunk by ``buffer // 2`` on every
side.  Windows of different blocks are therefore at least ``buffer`` pixels apart, so once
whole blocks are assigned to train / val / test no test patch overlaps (or touches, within
the buffer) any training patch.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from terrasketch.arrays import resize_cells
from terrasketch.errors import TerrasketchError
from terrasketch.geo.dem import Dem, Georef


@dataclass(frozen=True, order=True)
class PatchWindow:
    row: int
    col: int
    size: int
    block: tuple[int, int]

    def overlaps(self, other: "PatchWindow", gap: int = 0) -> bool:
        """True if the two windows overlap or come closer than ``gap`` pixels."""
        return not (self.row + self.size + gap <= other.row or other.row + other.size + gap <= self.row
                    or self.col + self.size + gap <= other.col or other.col + other.size + gap <= self.col)


def block_windows(shape: tuple[int, int], size: int, stride: int, block: int,
                  buffer: int) -> list[PatchWindow]:
    """All candidate windows, each inside one block shrunk by ``buffer // 2``."""
    if size <= 0 or stride <= 0:
        raise ValueError("size and stride must be positive")
    margin = buffer // 2
    if block - 2 * margin < size:
        raise TerrasketchError(
            f"a block of {block} px minus a {buffer} px buffer cannot hold a {size} px patch; "
            "use larger blocks or a smaller buffer")
    out = []
    h, w = shape
    for bi in range(0, (h + block - 1) // block):
        for bj in range(0, (w + block - 1) // block):
            r0, c0 = bi * block + margin, bj * block + margin
            r1 = min((bi + 1) * block - margin, h)
            c1 = min((bj + 1) * block - margin, w)
            for r in range(r0, r1 - size + 1, stride):
                for c in range(c0, c1 - size + 1, stride):
                    out.append(PatchWindow(r, c, size, (bi, bj)))
    return out


def resize_dem(dem: Dem, height: int, width: int) -> Dem:
    """Resample to ``height x width`` (area averaging when shrinking, bilinear when growing).

    Invalid pixels stay invalid: any output pixel touched by an invalid input pixel is invalid.
    """
    if dem.shape == (height, width):
        return dem
    elev = resize_cells(np.where(dem.valid, dem.elevation, 0), height, width)
    inval = resize_cells((~dem.valid).astype(np.float32), height, width) > 1e-6
    tr = None
    if dem.transform is not None:
        from affine import Affine
        tr = dem.transform @ Affine.scale(dem.shape[1] / width, dem.shape[0] / height)
    px = None
    if dem.pixel_size is not None:
        px = (dem.pixel_size[0] * dem.shape[1] / width, dem.pixel_size[1] * dem.shape[0] / height)
    return Dem.from_array(elev, ~inval, tr, dem.crs, px, dem.name)


def georef_over(dem: Dem, shape: tuple[int, int]) -> Georef:
    """The georeference of a ``shape`` grid laid over ``dem`` as maps are made from it: over
    the whole DEM when the shapes agree in aspect (within a pixel), over its largest centred
    square when the grid is square (``extract --size``, the app's DEM upload)."""
    if dem.georef is None:
        raise TerrasketchError(f"{dem.name or 'the DEM'} has no CRS and transform to place terrain with")
    h, w = dem.shape
    rows, cols = shape
    if abs(h * cols / rows - w) > 1 and rows == cols:
        dem = centre_square(dem)
    elif abs(h * cols / rows - w) > 1:
        raise TerrasketchError(f"a {cols}x{rows} map does not fit the {w}x{h} DEM's shape; "
                               "give a DEM of the map's aspect")
    from affine import Affine
    return Georef(dem.crs, dem.transform @ Affine.scale(dem.shape[1] / cols, dem.shape[0] / rows))


def centre_square(dem: Dem) -> Dem:
    """The largest centred square window of the DEM."""
    h, w = dem.shape
    s = min(h, w)
    return dem.window((h - s) // 2, (w - s) // 2, s, s)
