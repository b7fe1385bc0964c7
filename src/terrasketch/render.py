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
from terrasketch.limits import MAX_EXAGGERATION, MIN_EXAGGERATION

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
        vert_exag = float(np.clip(extent / 6 / span, MIN_EXAGGERATION, MAX_EXAGGERATION))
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
    """RGB images in a row, top-aligned, with white gaps."""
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


def save_png(path: str | os.PathLike, image: np.ndarray, text: dict[str, str] | None = None) -> Path:
    """Write ``image`` as a PNG, atomically; ``text``: tEXt chunks (key -> value)."""
    from PIL import PngImagePlugin
    path = Path(path)
    info = None
    if text:
        info = PngImagePlugin.PngInfo()
        for k, v in text.items():
            info.add_text(k, v)
    with atomic_path(path) as tmp:
        Image.fromarray(image).save(tmp, format="PNG", pnginfo=info)
    return path


def animation_frames(dems) -> list[Image.Image]:
    """Hillshaded frames of a sequence of DEMs (an interpolation) on one colour scale and one
    exaggeration, so heights compare across frames; small maps upscaled to 256 px to be
    seen, large ones reduced to at most 512 px."""
    lo = min(float(np.nanmin(d.elevation)) for d in dems)
    hi = max(float(np.nanmax(d.elevation)) for d in dems)
    frames = [Image.fromarray(hillshade(d.elevation, d.valid, d.pixel_size, vert_exag=2.0, limits=(lo, hi)))
              for d in dems]
    if frames[0].width < 256:
        k = 256 // frames[0].width
        frames = [f.resize((f.width * k, f.height * k), Image.Resampling.NEAREST) for f in frames]
    elif max(frames[0].size) > 512:
        k = 512 / max(frames[0].size)
        size = (round(frames[0].width * k), round(frames[0].height * k))
        frames = [f.resize(size, Image.Resampling.BOX) for f in frames]
    return frames


def animation_bytes(frames: list[Image.Image], fmt: str, gammas, duration_ms: int = 80) -> bytes:
    """An animated GIF (``fmt='gif'``), or a ZIP of PNG frames named by their g."""
    import io
    import zipfile
    buf = io.BytesIO()
    if fmt == "gif":
        frames[0].save(buf, format="GIF", save_all=True, append_images=frames[1:], duration=duration_ms, loop=0)
        return buf.getvalue()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as z:
        for i, (f, g) in enumerate(zip(frames, gammas)):
            png = io.BytesIO()
            f.save(png, format="PNG")
            z.writestr(f"frame-{i:03d}-g{g:.3f}.png", png.getvalue())
    return buf.getvalue()
