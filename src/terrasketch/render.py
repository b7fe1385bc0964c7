"""Pictures for people: hillshades, map-beside-terrain previews, contact sheets.

Hillshading is matplotlib's ``LightSource`` (sun from the north-west, 45 degrees up), with
the true ground pixel size so that relief looks the same at any resolution.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
from matplotlib import colormaps
from matplotlib.colors import LightSource
from PIL import Image, ImageDraw

from terrasketch.atomic import atomic_path

_LIGHT = LightSource(azdeg=315, altdeg=45)


def hillshade(elevation: np.ndarray, valid: np.ndarray | None = None,
              pixel_size: tuple[float, float] | None = None, colour: bool = True,
              vert_exag: float | None = None,
              limits: tuple[float, float] | None = None) -> np.ndarray:
    """HxWx3 uint8 shaded relief; elevation colours (land part of ``terrain``) when ``colour``.

    ``vert_exag`` None picks one that makes the relief readable: the height range exaggerated
    to at least a sixth of the patch's ground width (at most 10x), never flattened.
    Without a pixel size (relative heights) the height range is taken to span a third of
    the patch's width.  ``limits`` (low, high) fixes the colour scale, so that several
    terrains (animation frames) share one.
    """
    elev = np.asarray(elevation, dtype=np.float64)
    if valid is None:
        valid = np.isfinite(elev)
    if not valid.any():
        return np.zeros(elev.shape + (3,), np.uint8)
    lo, hi = (elev[valid].min(), elev[valid].max()) if limits is None else limits
    filled = np.where(valid, elev, lo)
    span = max(hi - lo, 1e-6)
    if pixel_size is None:
        dx = dy = span * 3 / max(elev.shape)
    else:
        dx, dy = pixel_size
    if vert_exag is None:
        extent = max(elev.shape) * max(dx, dy)
        vert_exag = float(np.clip(extent / 6 / span, 1.0, 10.0))
    norm = np.clip((filled - lo) / span, 0, 1)
    if colour:
        rgb = colormaps["terrain"](0.25 + 0.75 * norm)[..., :3]
        shaded = _LIGHT.shade_rgb(rgb, filled, vert_exag=vert_exag, dx=dx, dy=dy, blend_mode="soft")
    else:
        shaded = _LIGHT.hillshade(filled, vert_exag=vert_exag, dx=dx, dy=dy)[..., None].repeat(3, -1)
    out = (np.clip(shaded, 0, 1) * 255).astype(np.uint8)
    out[~valid] = 0
    return out


def side_by_side(images: list[np.ndarray], gap: int = 4) -> np.ndarray:
    h = max(im.shape[0] for im in images)
    parts = []
    for i, im in enumerate(images):
        if i:
            parts.append(np.full((h, gap, 3), 255, np.uint8))
        pad = np.full((h, im.shape[1], 3), 255, np.uint8)
        pad[: im.shape[0]] = im
        parts.append(pad)
    return np.concatenate(parts, axis=1)


def grid(cells: list[np.ndarray], columns: int, labels: list[str] | None = None,
         gap: int = 6) -> np.ndarray:
    """Cells (equal-sized HxWx3) in a grid on white, each with an optional label below."""
    if not cells:
        raise ValueError("no cells")
    h, w = cells[0].shape[:2]
    label_h = 14 if labels else 0
    rows = (len(cells) + columns - 1) // columns
    sheet = Image.new("RGB", (columns * (w + gap) + gap, rows * (h + label_h + gap) + gap), "white")
    draw = ImageDraw.Draw(sheet)
    for i, cell in enumerate(cells):
        r, c = divmod(i, columns)
        x, y = gap + c * (w + gap), gap + r * (h + label_h + gap)
        sheet.paste(Image.fromarray(cell), (x, y))
        if labels:
            draw.text((x, y + h + 1), labels[i][: w // 6], fill=(40, 40, 40))
    return np.asarray(sheet)


def save_png(path: str | os.PathLike, image: np.ndarray) -> Path:
    path = Path(path)
    with atomic_path(path) as tmp:
        Image.fromarray(image).save(tmp, format="PNG")
    return path
