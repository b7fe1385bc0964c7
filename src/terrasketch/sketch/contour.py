"""Classical surfaces from a map's elevation bands, with no training.

* :func:`contour_fraction`: where each pixel sits inside its own band, 0 (the band's lower
  edge) .. 1 (its upper edge), by distances to the bands around it: a pixel of band ``k``
  gets ``d_lo / (d_lo + d_hi)``, with ``d_lo`` / ``d_hi`` its Euclidean distances to the
  nearest pixel of a lower / higher band.  Where no higher band exists anywhere (the top
  band), ``d_hi`` is replaced by the distance still to go to a far end (``far_end``):
  ``"region"`` (the default, and the classical rows' rule), each connected region's own
  farthest pixel from a lower band, so every region, however small, peaks at the band's top;
  ``"map"``, the top band's farthest pixel anywhere in the map, so the whole top band rises
  at one rate and only its widest region reaches the band's top. Likewise at the bottom. On
  real terrain a small island of the top band barely crosses into it: as contour
  interpolation, ``"map"`` scores RMSE 15.67 / 15.46 / 15.20 against 16.32 / 16.14 / 15.77
  for ``"region"`` on the default dataset's train / val / test splits (``docs/results.md``).
  ``far_reach`` keeps ``"region"`` for every region but the small ones: a region whose
  farthest pixel is nearer its edge than that reaches only part of the band. ``far_step``
  rounds each far end up to a power of itself (:func:`far_distance`), so that an edit moving a
  region's farthest pixel a little leaves the rest of the region as it was.
  A map of one band gets 0.5 everywhere.
* :func:`contour_surface`: ``(k + fraction) / K``, heights 0..1: classical contour
  interpolation, a floor any learned model must beat (``evaluate`` scores it as the model
  kind ``contour``).
* :func:`ground_fraction`: the fraction blended, away from the band edges, towards the ground
  the strokes shape (:func:`stroke_ground`: 0 on valleys, 1 on ridges, ``d_v / (d_v + d_r)``
  between, distances capped). Contour interpolation is flat on a map of one band and a guess
  of the far end inside a wide top or bottom band; there the strokes say which way the
  ground falls, and a drainage extractor then finds them again in the terrain: with the
  shipped generator, sketch F1 of the test split's one-band drawings 0.630 -> 0.857
  (``docs/results.md``).
* :func:`carve_strokes`: the fraction with the drawn strokes burnt in, the way GIS "stream
  burning" forces drainage along mapped rivers: near a valley stroke the fraction is scaled
  down towards ``depth`` times itself, near a ridge its distance to the band's top likewise
  (a Gaussian of the distance to the stroke, sigma ``width`` px). Heights stay inside their
  band, and a valley still falls along its length as the fraction does. The default
  model's generator starts from this surface; ``contour_strokes`` scores it alone.
* :func:`band_blur_surface`: each pixel at its band's midpoint ``(k + 0.5) / K``, blurred
  (Gaussian, sigma ``blur_fraction`` of the map's size): the simplest stroke-blind floor.

Unset pixels (band -1) take the nearest set pixel's band first.

Distances are exact Euclidean distance transforms from the ``edt`` package (float32, several
times faster than scipy's on large maps): one multi-label transform per band boundary, and
one per stroke kind for the carving. After an edit, each is redone only where the edit can
have moved it, to the same values. On maps over :data:`COARSE_SIDE` px the band boundaries'
are made on every other pixel (:class:`ContourBase`), a quarter of the work.
"""

from __future__ import annotations

import math
import os

import edt
import numpy as np
from scipy import ndimage

from terrasketch.arrays import box_of

#: Sigma of the band-midpoint blur as a fraction of sqrt(H*W) (4 px at 128 px).
BLUR_FRACTION = 1 / 32

#: Maps of at least this many pixels get their distance transforms on every core (the same
#: result: 26 against 34 ms at 1024 px on 2 cores); smaller ones on one, where threads cost more
#: than they save.
PARALLEL_PIXELS = 512 * 512


#: Boundaries of maps of at least this many pixels are redone around an edit
#: (:func:`_across_update`); on smaller ones a whole transform is as quick (alternated in one
#: process: 1.4 ms slower per edit at 128 px with it, 2 ms faster at 384 px).
LOCAL_PIXELS = 320 * 320


def _threads(size: int) -> int:
    return (os.cpu_count() or 1) if size >= PARALLEL_PIXELS else 1


def fill_unset(bands: np.ndarray) -> np.ndarray:
    """Band indices with every unset pixel (-1) given its nearest set pixel's band (int8;
    ``bands`` itself when it is int8 with none unset: do not write to the result)."""
    unset = bands < 0
    if not unset.any() and bands.dtype == np.int8:
        return bands
    if not unset.any() or unset.all():
        return np.where(unset, 0, bands).astype(np.int8)
    _, (iy, ix) = ndimage.distance_transform_edt(unset, return_indices=True)
    return bands[iy, ix].astype(np.int8)


def distance_to(mask: np.ndarray) -> np.ndarray:
    """Euclidean distance of every pixel to the nearest pixel of ``mask`` (float32; 0 on it)."""
    return edt.edt(np.ascontiguousarray(~mask), black_border=False, parallel=_threads(mask.size))


#: The far ends of the top and bottom bands (:func:`contour_fraction`).
FAR_ENDS = ("map", "region")


#: :func:`contour_fraction`'s ``far_reach`` is in pixels per this many pixels of the map's side
#: (the side of the patches the models learnt from)
REACH_SIDE = 128


def far_distance(largest: np.ndarray, step: float = 1.0) -> np.ndarray:
    """Where a region's far end lies (px from its edge), given its farthest pixel's distance
    ``largest``: there (``step`` 1), or that distance rounded up to a power of ``step``
    (``step`` > 1: the far end at most that factor beyond the farthest pixel). Rounded, a
    region's far end stays put while an edit moves its farthest pixel a little, and with it
    the whole region's contour fraction (:func:`contour_fraction`): the edit stays local."""
    largest = np.asarray(largest, np.float64)
    if step == 1.0:
        return largest
    out = largest.copy()
    pos = largest > 0
    out[pos] = step ** np.ceil(np.log(largest[pos]) / math.log(step))
    return out


def _set_far_end(out: np.ndarray, d: np.ndarray, region: np.ndarray, far_end: str,
                 least: float = 0.0, step: float = 1.0) -> None:
    """Set ``out`` at each pixel of ``region`` to the distance still to go to the largest
    ``d`` of the whole region (``"map"``) or of its connected component (``"region"``; a
    component whose largest ``d`` is under ``least`` goes on to ``least``), rounded up to a
    power of ``step`` (:func:`far_distance`): the far end. Computed at the region's pixels
    only (a band is a part of the map)."""
    at = np.flatnonzero(region)
    vals = d.ravel()[at]
    if far_end == "map":
        out.ravel()[at] = np.maximum(far_distance(vals.max(), step) - vals, 0.0)
        return
    labels, n = ndimage.label(region)
    lab = labels.ravel()[at]
    top = np.full(n + 1, least, np.float64)        # each component's largest d, at least ``least``
    np.maximum.at(top, lab, vals)
    out.ravel()[at] = np.maximum(far_distance(top, step)[lab] - vals, 0.0)


def _across(above: np.ndarray) -> np.ndarray:
    """For every pixel, the Euclidean distance to the nearest pixel on the other side of the
    boundary between ``above`` and the rest: one multi-label transform for both sides."""
    return edt.edt(np.ascontiguousarray(above, np.uint8) + np.uint8(1), black_border=False,
                   parallel=_threads(above.size))


#: float32 distances are within this of the exact ones on maps up to 4096 px (their rounding
#: is under 3e-4 there)
SLACK = 0.01


def _across_update(above: np.ndarray, changed: np.ndarray, old_d: np.ndarray,
                   max_share: float = 0.5) -> np.ndarray | None:
    """:func:`_across` of ``above``, from ``old_d`` (the same of a mask that differs from it
    in the pixels ``changed``, at least one), redone only where it can have changed; None
    when that would cover more than ``max_share`` of the map (one whole transform is then
    made instead).

    Exact: a pixel whose side did not change and whose old distance is shorter than its
    distance to the box around the changes keeps its nearest pixel across (that one did not
    change sides), and nothing that changed sides is nearer. The others (``todo``) get a
    transform of a crop around them, grown until every one of them has its nearest pixel
    across nearer than the crop's cut edges (the map's own edges cut nothing)."""
    h, w = above.shape
    r0, r1, c0, c1 = box_of(changed)
    if (r1 - r0) * (c1 - c0) > max_share * h * w:
        return None
    rows, cols = np.arange(h), np.arange(w)
    dy = np.maximum(np.maximum(r0 - rows, rows - (r1 - 1)), 0).astype(np.float64)
    dx = np.maximum(np.maximum(c0 - cols, cols - (c1 - 1)), 0).astype(np.float64)
    # rows and columns with no pixel whose old distance reaches the box hold nothing to redo
    live_r = np.flatnonzero(dy <= old_d.max(1) + SLACK)
    live_c = np.flatnonzero(dx <= old_d.max(0) + SLACK)
    sr, sc = slice(live_r[0], live_r[-1] + 1), slice(live_c[0], live_c[-1] + 1)
    # a pixel as far from the box as from its old nearest pixel across may have lost that one
    # to the change: the float32 distances are compared with some slack (more pixels are
    # redone, none is missed)
    todo = np.zeros((h, w), bool)
    todo[sr, sc] = (old_d[sr, sc].astype(np.float64) + SLACK) ** 2 >= dy[sr, None] ** 2 + dx[None, sc] ** 2
    todo |= changed
    t0, t1, u0, u1 = box_of(todo)
    grow = int(math.ceil(float(old_d[todo].max()))) + 2
    while True:
        cr = slice(max(0, t0 - grow), min(h, t1 + grow))
        cc = slice(max(0, u0 - grow), min(w, u1 + grow))
        if (cr.stop - cr.start) * (cc.stop - cc.start) > max_share * h * w:
            return None
        part = _across(above[cr, cc])
        # each pixel's distance to the nearest pixel outside the crop (inf where the crop is the map's edge)
        inf = np.float32(np.inf)
        py = np.arange(cr.start, cr.stop, dtype=np.float32)
        px = np.arange(cc.start, cc.stop, dtype=np.float32)
        out_y = np.minimum(py - cr.start + 1 if cr.start > 0 else inf, cr.stop - py if cr.stop < h else inf)
        out_x = np.minimum(px - cc.start + 1 if cc.start > 0 else inf, cc.stop - px if cc.stop < w else inf)
        mine = todo[cr, cc]
        reach = np.minimum(out_y[:, None], out_x[None, :])
        if np.all(part[mine] <= reach[mine]):
            d = old_d.copy()
            d[cr, cc][mine] = part[mine]
            return d
        grow *= 2


def _present(b: np.ndarray) -> np.ndarray:
    """The bands present in a band map that :func:`fill_unset` made (int8, none unset),
    ascending: ``np.unique`` by counting, ~10x faster."""
    return np.flatnonzero(np.bincount(b.ravel().view(np.uint8)))


def _boundaries(b: np.ndarray, present: np.ndarray, reuse: dict | None, old: np.ndarray | None) -> dict:
    out = {}
    for c in present[1:].tolist():
        above = b >= c
        if old is None or c not in reuse or old.shape != b.shape:
            out[c] = _across(above)
            continue
        changed = above != (old >= c)
        if not changed.any():
            out[c] = reuse[c]
            continue
        d = _across_update(above, changed, reuse[c]) if b.size >= LOCAL_PIXELS else None
        out[c] = _across(above) if d is None else d
    return out


def band_boundaries(bands: np.ndarray, reuse: dict | None = None,
                    reuse_bands: np.ndarray | None = None) -> dict[int, np.ndarray]:
    """``{c: distances across the boundary between bands >= c and the rest}`` for each present
    band ``c`` above the lowest: what :func:`contour_fraction` is made of. A boundary that is
    the same in ``reuse_bands`` (the bands ``reuse`` was made from) is taken from ``reuse``,
    and one that moved in a region is redone around it only (:func:`_across_update`): an
    edit that repaints one band redoes one transform, or a part of one."""
    b = fill_unset(np.asarray(bands))
    old = None if reuse is None or reuse_bands is None else fill_unset(np.asarray(reuse_bands))
    return _boundaries(b, _present(b), reuse, old)


def contour_fraction(bands: np.ndarray, k: int, boundaries: dict | None = None,
                     far_end: str = "region", far_reach: float = 0.0, far_step: float = 1.0) -> np.ndarray:
    """Each pixel's position 0..1 inside its band (see the module docstring), float32.

    One distance transform per boundary between present bands gives both sides' distances:
    band ``c``'s distance to the bands below it, and the band below's distance up to it.
    ``boundaries``: :func:`band_boundaries` of these bands, when already made. ``far_end``:
    where the top and bottom bands reach their edge, ``"map"`` or ``"region"`` (module
    docstring). ``far_reach`` (``"region"`` only): the least distance, in pixels per
    :data:`REACH_SIDE` px of the map's side, over which a region of the top or bottom band
    reaches its edge: a smaller region (an island a few pixels wide) rises or falls only part
    of its band, as such an island of real terrain barely crosses its contour; 0: every
    region reaches its edge. ``far_step``: each far end rounded up to a power of it
    (:func:`far_distance`; 1: where the farthest pixel is)."""
    if far_end not in FAR_ENDS:
        raise ValueError(f"far_end must be one of {FAR_ENDS}, not {far_end!r}")
    if not far_reach >= 0:
        raise ValueError(f"far_reach must be >= 0, not {far_reach}")
    if not far_step >= 1:
        raise ValueError(f"far_step must be >= 1, not {far_step}")
    b = fill_unset(np.asarray(bands))
    present = _present(b)
    out = np.full(b.shape, 0.5, np.float32)
    if present.size < 2:
        return out
    if boundaries is None:
        boundaries = _boundaries(b, present, None, None)
    lo = np.zeros(b.shape, np.float64)
    hi = np.zeros(b.shape, np.float64)
    inside = [b == c for c in present]       # each present band's pixels
    for i, c in enumerate(present[1:].tolist()):
        d = boundaries[c]
        np.copyto(lo, d, where=inside[i + 1])
        np.copyto(hi, d, where=inside[i])
    least = far_reach * math.sqrt(b.size) / REACH_SIDE
    _set_far_end(lo, hi, inside[0], far_end, least, far_step)    # no lower band: down to the far end
    _set_far_end(hi, lo, inside[-1], far_end, least, far_step)   # no higher band: up to the far end
    tot = lo + hi
    return np.where(tot > 0, lo / np.maximum(tot, 1e-9), 0.5).astype(np.float32)


#: A map longer than this (px) on a side has its contour fraction made on a grid of every
#: other pixel (:class:`ContourBase`): the transforms grow with the map, and a band's edge
#: placed to within a pixel of a 1024 px map is an eighth of a pixel of the 128 px patches the
#: model learnt from. Smaller maps, those of training and of the evaluation among them, get
#: it pixel for pixel. Coarser grids lose the small regions of ragged real bands (a 384 px
#: SRTM map at every fourth pixel: distances to the nearest other band off by 27 px at the
#: 99th percentile, against 2 px at every other pixel; ``docs/results.md``).
COARSE_SIDE = 576


def coarse_step(shape: tuple[int, ...], side: int = COARSE_SIDE) -> int:
    """How many map pixels one pixel of the grid the contour fraction is made on spans: 2 for
    a map longer than ``side`` px on a side, else 1."""
    return 2 if max(shape[:2]) > side else 1


def _subsample(b: np.ndarray, step: int) -> np.ndarray:
    """Every ``step``-th pixel of ``b`` (from ``step // 2``: each one the pixel at its block's
    middle), the map's last row and column repeated up to a whole block."""
    h, w = b.shape
    ph, pw = -h % step, -w % step
    if ph or pw:
        b = np.pad(b, ((0, ph), (0, pw)), mode="edge")
    return np.ascontiguousarray(b[step // 2::step, step // 2::step])


def _upsample(a: np.ndarray, step: int, shape: tuple[int, int]) -> np.ndarray:
    """A coarse grid (:func:`_subsample`'s) interpolated back to ``shape``, bilinearly between
    the pixels it was taken at (held flat past the first and last), float32."""
    return _lerp(_lerp(np.asarray(a, np.float32), step, shape[0], 0), step, shape[1], 1)


def _lerp(a: np.ndarray, step: int, n: int, axis: int) -> np.ndarray:
    """:func:`_upsample` along one axis (0 or 1 of a 2-D array), to ``n``: pixel ``j`` sits at
    ``(j - step // 2) / step`` on the coarse axis, so the pixels of one phase ``j % step``
    share their weight and read two slices of it (``a`` padded by its edge values: held flat
    at the ends). C-ordered, as what reads it expects."""
    def cut(x, sl):
        return x[sl] if axis == 0 else x[:, sl]
    ap = np.concatenate([cut(a, slice(0, 1)), a, cut(a, slice(-1, None))], axis)
    shape = list(a.shape)
    shape[axis] = n
    out = np.empty(shape, np.float32)
    for p in range(min(step, n)):
        count = len(range(p, n, step))        # at most the coarse axis's length: inside ap
        off = (p - step // 2) / step          # -0.5 .. 0.5 of a coarse pixel
        lo = 1 if off >= 0 else 0             # ap's index of the coarse pixel at or before q = 0
        w = np.float32(off if off >= 0 else 1 + off)
        lo_v, hi_v = cut(ap, slice(lo, lo + count)), cut(ap, slice(lo + 1, lo + 1 + count))
        dst = cut(out, slice(p, None, step))
        np.multiply(hi_v - lo_v, w, out=dst)
        dst += lo_v
    return out


class ContourBase:
    """What the contour fraction of a band map is made of, kept so that an edit redoes only
    what it moved: the bands the transforms were made from (the map's own, or every
    ``step``-th pixel's), their :func:`band_boundaries`, and each map pixel's distance to the
    nearest other band (:func:`band_edge_distance`, in map pixels; None for one band).

    At ``step`` 1 it holds the fraction itself. Coarser, it holds the coarse grid's band +
    fraction, a surface continuous across the band edges, interpolated back to the map; a
    pixel's fraction is that less its own band, clipped to 0..1 (:meth:`fraction`), so it
    stays inside its band wherever the coarse grid put the band's edge."""

    def __init__(self, bands: np.ndarray, k: int, far_end: str = "region", step: int = 1,
                 reuse: "ContourBase | None" = None, far_reach: float = 0.0, far_step: float = 1.0):
        b = fill_unset(np.asarray(bands))
        self.step, self.shape = step, b.shape
        grid = np.array(b) if step == 1 else _subsample(b, step)   # a copy: the caller's bands may change
        like = reuse is not None and reuse.step == step and reuse.shape == b.shape
        if like and np.array_equal(grid, reuse.bands):
            self.bands, self.bounds, self._f, self.surface, self.edge = (
                reuse.bands, reuse.bounds, reuse._f, reuse.surface, reuse.edge)
            return
        self.bands = grid
        self.bounds = band_boundaries(grid, *((reuse.bounds, reuse.bands) if like else ()))
        f = contour_fraction(grid, k, self.bounds, far_end, far_reach, far_step)
        edge = band_edge_distance(self.bounds)
        if step == 1:
            self._f, self.surface, self.edge = f, None, edge
        else:
            self._f = None
            self.surface = _upsample(grid + f, step, b.shape)
            self.edge = None if edge is None else _upsample(edge * np.float32(step), step, b.shape)

    def fraction(self, bands: np.ndarray) -> np.ndarray:
        """Each pixel's position 0..1 inside its band in ``bands`` (the full map's bands this
        was made from), float32."""
        if self._f is not None:
            return self._f
        f = fill_unset(np.asarray(bands)).astype(np.float32)
        np.subtract(self.surface, f, out=f)
        return np.clip(f, 0, 1, out=f)

    @property
    def arrays(self) -> list[np.ndarray]:
        """The arrays it holds (for a memory count)."""
        return [a for a in (self.bands, self._f, self.surface, self.edge, *self.bounds.values()) if a is not None]


#: How far a stroke pulls the fraction: to DEPTH times itself (valleys) at the stroke. The
#: classical ``contour_strokes`` surface and generators from before their ``carve_depth``
#: option carve this deep; the default model's guide carves shallower (its generator config).
CARVE_DEPTH = 0.3
#: The carving, exp(-d^2 / 2 sigma^2), is under 1e-9 past this many sigma (below float32
#: rounding of the guide): it stops there
CARVE_REACH = 6.5


def smooth_reach(smooth: float) -> int:
    """How far (px) the smoothing of a distance field with sigma ``smooth`` looks (the
    Gaussian's truncation, 4 sigma, as ``scipy.ndimage.gaussian_filter`` cuts it)."""
    return int(4.0 * smooth + 0.5) if smooth > 0 else 0


def carve_reach(width: float) -> float:
    """The distance (px) from a stroke at which its carving, of sigma ``width``, stops."""
    return CARVE_REACH * width


def _capped_update(changed: np.ndarray, old_d: np.ndarray, mask: np.ndarray, cap: float,
                   max_share: float = 0.5) -> np.ndarray | None:
    """The distance to ``mask`` clipped to ``cap``, from ``old_d`` (the same of the mask
    before the pixels ``changed``, at least one) redone around those pixels; None when the
    crop around them would cover more than ``max_share`` of the map (one whole transform is
    then made instead).

    Exact: a pixel more than ``cap`` from every change keeps its value (a stroke pixel
    nearer than ``cap`` to it is unchanged, and every changed one is farther), and a pixel
    within ``cap`` of a change has every stroke pixel nearer than ``cap`` inside the crop,
    which reaches ``cap`` further."""
    r0, r1, c0, c1 = box_of(changed)
    r = int(math.ceil(cap))
    h, w = mask.shape
    cr, cc = slice(max(0, r0 - 2 * r), min(h, r1 + 2 * r)), slice(max(0, c0 - 2 * r), min(w, c1 + 2 * r))
    if (cr.stop - cr.start) * (cc.stop - cc.start) > max_share * h * w:
        return None
    kr, kc = slice(max(0, r0 - r), min(h, r1 + r)), slice(max(0, c0 - r), min(w, c1 + r))
    part = mask[cr, cc]
    d = old_d.copy()
    if part.any():
        near = distance_to(part)[kr.start - cr.start:kr.stop - cr.start, kc.start - cc.start:kc.stop - cc.start]
        d[kr, kc] = np.minimum(near, np.float32(cap))
    else:
        d[kr, kc] = np.float32(cap)
    return d


def smoothed_distance(d: np.ndarray, smooth: float) -> np.ndarray:
    """A stroke's distance field ``d`` smoothed by a Gaussian of sigma ``smooth`` px (float32);
    each value reads ``d`` within :func:`smooth_reach` of its pixel only."""
    return ndimage.gaussian_filter(d, smooth, mode="nearest", output=np.float32)


def stroke_distances(ridges: np.ndarray, valleys: np.ndarray, reuse: dict | None = None,
                     smooth: float = 0.0, cap: float | None = None) -> dict:
    """``{"ridges": (mask, distance to it or None, raw or None), "valleys": ...}``: what
    :func:`carve_strokes` measures; a kind whose mask is the one in ``reuse`` (made with the
    same ``smooth`` and ``cap``) keeps its distances.

    ``smooth`` > 0: each distance field is smoothed by a Gaussian of that sigma (px). A stroke
    drawn at a slant is a staircase of pixels, and its exact distance ripples with the steps;
    carved as it is, or made into the weight that locks the stroke against the generator's
    residual, the ripple comes out as teeth along the stroke.

    ``cap``: the distances need to be right up to it only (the carving cannot tell the rest
    apart when ``cap`` is at least :func:`carve_reach` of its width, nor the ground when it is
    at least its own cap). A kind whose mask differs from the one in ``reuse`` only in a
    region is then redone around that region only, as a stroke drawn on a large map is:
    exact distances clipped to ``cap`` (:func:`_capped_update`); smoothed ones from the exact
    distances clipped two smoothing reaches + 1 px further (``raw``, kept for the next edit),
    smoothed again around where those changed. Each smoothed value is then the one smoothing
    the unclipped distances gives, or both are over ``cap`` + 1: where a clipped distance is
    within a smoothing reach of a pixel, that pixel's own distance is over ``cap`` + 1 + a
    reach, so nothing within its reach is under ``cap`` + 1."""
    out = {}
    reach = smooth_reach(smooth)
    raw_cap = None if cap is None else float(cap) + (2 * reach + 1 if smooth > 0 else 0)
    for name, mask in (("ridges", ridges), ("valleys", valleys)):
        mask = np.asarray(mask, bool)
        old = reuse[name] if reuse is not None and reuse[name][0].shape == mask.shape else None
        changed = None if old is None else old[0] != mask
        if changed is not None and not changed.any():
            out[name] = old
            continue
        if not mask.any():
            out[name] = (mask, None, None)
            continue
        old_raw = None if old is None else (old[2] if smooth > 0 else old[1])
        raw = (_capped_update(changed, old_raw, mask, raw_cap)
               if raw_cap is not None and old_raw is not None else None)
        local = raw is not None
        if raw is None:
            raw = distance_to(mask)
            if raw_cap is not None:
                np.minimum(raw, np.float32(raw_cap), out=raw)
        if smooth == 0:
            out[name] = (mask, raw, None)
            continue
        d = (_smoothed_update(raw, old[1], changed, math.ceil(raw_cap), smooth) if local
             else smoothed_distance(raw, smooth))
        out[name] = (mask, d, raw if cap is not None else None)
    return out


def _smoothed_update(raw: np.ndarray, old_d: np.ndarray, changed: np.ndarray, moved: int,
                     smooth: float) -> np.ndarray:
    """:func:`smoothed_distance` of ``raw``, from ``old_d`` (the same of distances that
    differ from ``raw`` only within ``moved`` px of the pixels ``changed``), redone around
    them: a value reads ``raw`` within a smoothing reach, so the crop read reaches two
    further and the part kept one (the map's own edges are the filter's, as for the whole)."""
    h, w = raw.shape
    r0, r1, c0, c1 = box_of(changed)
    k = moved + smooth_reach(smooth)
    kr, kc = slice(max(0, r0 - k), min(h, r1 + k)), slice(max(0, c0 - k), min(w, c1 + k))
    k += smooth_reach(smooth)
    cr, cc = slice(max(0, r0 - k), min(h, r1 + k)), slice(max(0, c0 - k), min(w, c1 + k))
    part = smoothed_distance(raw[cr, cc], smooth)
    d = old_d.copy()
    d[kr, kc] = part[kr.start - cr.start:kr.stop - cr.start, kc.start - cc.start:kc.stop - cc.start]
    return d


def carve_strokes(fraction: np.ndarray, ridges: np.ndarray, valleys: np.ndarray, width: float,
                  depth: float = CARVE_DEPTH, with_weight: bool = False, distances: dict | None = None,
                  smooth: float = 0.0, lock_distances: dict | None = None, lock_smooth: float = 0.0,
                  lock_hold: float = 0.0, ridge_depth: float | None = None):
    """The in-band fraction with ridges raised and valleys lowered (module docstring), float32.
    With ``with_weight``, also the carving's weight (1 on a stroke, falling off with distance,
    0 from ``CARVE_REACH`` sigma on). ``distances``: :func:`stroke_distances` of these strokes,
    when already made; otherwise they are made, smoothed by ``smooth`` (see there).
    ``lock_distances``, or with ``lock_smooth`` > 0 the exact distances smoothed by that
    sigma: what the weight is made of instead of the carving's distances (the default model's
    generator locks its residual to the weight, so a staircase in it comes out as teeth).
    ``lock_hold``: the weight stays 1 that far (px) out from the stroke, and falls off past it
    (a smoothed distance is over 0 on the stroke itself, which would loosen the lock there).
    ``ridge_depth``: the ridges' own depth (None: ``depth``, as for the valleys)."""
    t = np.array(fraction, np.float64)
    weight = np.zeros(t.shape, np.float32)
    if distances is None:
        distances = stroke_distances(ridges, valleys, smooth=smooth)
    if lock_distances is None and lock_smooth > 0 and with_weight:
        lock_distances = stroke_distances(ridges, valleys, smooth=lock_smooth)
    reach = carve_reach(width)
    for name in ("valleys", "ridges"):
        d = distances[name][1]
        if d is None:
            continue
        near = d < reach                        # only there is the weight above float rounding
        w = np.exp(-d[near].astype(np.float64) ** 2 / (2.0 * width ** 2))
        keep = 1.0 - (1.0 - (depth if name == "valleys" or ridge_depth is None else ridge_depth)) * w
        t[near] = t[near] * keep if name == "valleys" else 1.0 - (1.0 - t[near]) * keep
        if lock_distances is not None or lock_hold:
            d = (lock_distances[name][1] if lock_distances is not None else d) - np.float32(lock_hold)
            near = d < reach
            w = np.exp(-np.maximum(d[near].astype(np.float64), 0.0) ** 2 / (2.0 * width ** 2))
        weight[near] = np.maximum(weight[near], w.astype(np.float32))
    return (t.astype(np.float32), weight) if with_weight else t.astype(np.float32)


#: Stroke distances past this (px) count as this in :func:`stroke_ground`: a lone stroke shapes
#: the ground within it only (chosen on the validation split: ``docs/results.md``).
GROUND_CAP = 40.0


def stroke_ground(distances: dict, shape: tuple[int, int], cap: float = GROUND_CAP) -> np.ndarray:
    """The ground between the strokes, 0 (on a valley) .. 1 (on a ridge): ``d_v / (d_v + d_r)``,
    each distance capped at ``cap`` px, a kind not drawn counting as ``cap`` away; so ground
    ``cap`` from every stroke sits at 0.5, and beside a lone valley the ground rises to 0.5
    at ``cap``; a pixel on both kinds is at 0.5. ``distances``: :func:`stroke_distances`
    (capped at ``cap`` or more), float32."""
    capped = {}
    for name in ("ridges", "valleys"):
        d = distances[name][1]
        capped[name] = (np.full(shape, cap, np.float32) if d is None
                        else np.minimum(d, np.float32(cap)))
    dv, dr = capped["valleys"], capped["ridges"]
    tot = dv + dr
    # a pixel on both kinds (a decoded map can have it) is half-way, as ground far from both
    return np.where(tot > 0, dv / np.maximum(tot, np.float32(1e-6)), np.float32(0.5)).astype(np.float32)


def band_edge_distance(boundaries: dict) -> np.ndarray | None:
    """Each pixel's distance to the nearest pixel of another band: the least of the band
    boundaries' distances across (:func:`band_boundaries`); None for a map of one band."""
    if not boundaries:
        return None
    it = iter(boundaries.values())
    out = np.array(next(it), np.float32)
    for d in it:
        np.minimum(out, d, out=out)
    return out


def ground_fraction(fraction: np.ndarray, edge: np.ndarray | None, distances: dict, reach: float,
                    cap: float = GROUND_CAP) -> np.ndarray:
    """The contour fraction blended towards the :func:`stroke_ground` where the bands say
    little: with weight ``min(1, d / reach)``, ``d`` the distance to the nearest other band
    (``edge``: :func:`band_edge_distance`, or :attr:`ContourBase.edge`; None, a map of one
    band: weight 1). Contour interpolation knows nothing of the strokes; far
    from any band edge it is flat or a guess of the far end, and the strokes are then what
    says which way the ground falls: down to the valleys, up to the ridges (the way the
    drainage extractor reads a terrain's lines). float32."""
    s = stroke_ground(distances, fraction.shape, cap)
    if edge is None:
        return s
    lam = np.minimum(edge / np.float32(reach), np.float32(1.0))
    return (fraction + lam * (s - fraction)).astype(np.float32)


def contour_surface(bands: np.ndarray, k: int, far_end: str = "region") -> np.ndarray:
    """Contour interpolation of a band-index map: heights 0..1, float32 (``far_end``: see
    :func:`contour_fraction`)."""
    b = fill_unset(np.asarray(bands))
    return ((b + contour_fraction(b, k, far_end=far_end)) / k).astype(np.float32)


def carved_surface(bands: np.ndarray, ridges: np.ndarray, valleys: np.ndarray, k: int,
                   width: float) -> np.ndarray:
    """Contour interpolation with the strokes burnt in: heights 0..1, float32."""
    b = fill_unset(np.asarray(bands))
    return ((b + carve_strokes(contour_fraction(b, k), ridges, valleys, width)) / k).astype(np.float32)


def band_blur_surface(bands: np.ndarray, k: int, blur_fraction: float = BLUR_FRACTION) -> np.ndarray:
    """Band midpoints, Gaussian-blurred: heights 0..1, float32."""
    b = fill_unset(np.asarray(bands))
    sigma = blur_fraction * math.sqrt(b.size)
    return ndimage.gaussian_filter((b + 0.5) / k, sigma, mode="nearest").astype(np.float32)
