"""Terrain for maps larger than the model's patch: overlapping tiles, aligned and blended.

The model makes one patch of ``S x S`` pixels at a time, with heights normalised to that
patch (0..1). A large map is cut into tiles of ``S`` pixels at the map's own scale, with
a stride of ``S - overlap`` and the last tile flush with the edge. The model runs on each
tile, and the tiles become one DEM in three steps:

1. **Alignment (consistent absolute heights).** The map's bands are global: band ``k`` of
   ``K`` spans heights ``[k/K, (k+1)/K]`` of the whole terrain. So each tile's output ``h``
   gets an affine correction ``a*h + b``, found by one linear least-squares problem over
   all tiles at once. It has three terms:
   - neighbouring tiles agree on their overlap (sums of squared differences, weight
     ``w_overlap``);
   - each tile's mean height per band sits at that band's centre (``w_band``, weighted by
     the band's share of the tile);
   - a weak prior pulls each tile towards the affine map its band range implies
     (``w_prior``). This keeps one-band tiles from going flat.

   Only moments are kept for this (sums of ``h``, ``h^2`` and products over each overlap,
   and per-band means), not the tiles themselves.
2. **Blending.** The corrected tiles are averaged with separable ``sin^2`` ramps over the
   overlaps. The weights add up to one wherever tiles meet at the regular stride, and
   the ramps stay flat at the map's outer edges, so no seams and no edge fall-off.
3. The result is min-max normalised to 0..1, like a single patch.

Memory stays bounded: tiles are run in batches, and rows of tiles are streamed. Tile
outputs are cached for the blending pass while they fit ``cache_bytes``; past that, the
second pass recomputes them (deterministic, so the result is the same).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Iterator

import numpy as np
from scipy import sparse
from scipy.sparse.linalg import spsolve

from terrasketch.arrays import minmax01
from terrasketch.sketch.encoding import BAND, decode_bands


def positions(length: int, size: int, overlap: int) -> list[int]:
    """Tile starts along one axis: regular stride, the last flush with the end."""
    if length <= size:
        return [0]
    stride = size - overlap
    out = list(range(0, length - size, stride))
    out.append(length - size)
    return out


def ramp(size: int, overlap: int, first: bool, last: bool) -> np.ndarray:
    """1-D blending weight of a tile: sin^2 up over the leading overlap, down over the
    trailing one; flat (1) on sides that are the map's edge."""
    w = np.ones(size, np.float64)
    if overlap > 0:
        t = np.sin(0.5 * np.pi * (np.arange(overlap) + 0.5) / overlap) ** 2
        if not first:
            w[:overlap] = t
        if not last:
            w[size - overlap:] = t[::-1]
    return w


@dataclass(frozen=True)
class TileParams:
    overlap_fraction: float = 0.5   # of the tile size
    batch: int = 16                 # tiles per model call
    w_overlap: float = 1.0
    w_band: float = 0.2
    w_prior: float = 0.01
    cache_bytes: int = 512 * 2**20  # tile outputs kept between the passes


@dataclass
class TileReport:
    tiles: int
    grid: tuple[int, int]
    overlap: int
    recomputed: bool
    scale: np.ndarray   # per tile a (grid shape)
    offset: np.ndarray  # per tile b


def band_anchor(topo: np.ndarray, bands: int) -> tuple[np.ndarray, np.ndarray]:
    """Anchor classes of a map: each pixel's band (-1 unset), and each band's global centre."""
    return decode_bands(topo[..., BAND], bands).astype(np.int32), (np.arange(bands) + 0.5) / bands


def blend_anchor(topo_a: np.ndarray, topo_b: np.ndarray, bands: int,
                 g: float) -> tuple[np.ndarray, np.ndarray]:
    """Anchor classes of the blend g*A + (1-g)*B: one class per (band in A, band in B),
    centred at g*centre_A + (1-g)*centre_B."""
    ka, centres = band_anchor(topo_a, bands)
    kb, _ = band_anchor(topo_b, bands)
    classes = np.where((ka >= 0) & (kb >= 0), ka * bands + kb, -1)
    grid_a, grid_b = np.divmod(np.arange(bands * bands), bands)
    return classes, g * centres[grid_a] + (1 - g) * centres[grid_b]


def generate_tiled(topo: np.ndarray, size: int, bands: int,
                   heights: Callable[[list[np.ndarray]], np.ndarray],
                   params: TileParams = TileParams(),
                   progress: Callable[[int, int], None] | None = None,
                   anchor: tuple[np.ndarray, np.ndarray] | None = None) -> tuple[np.ndarray, TileReport]:
    """Heights 0..1 of a map at least ``size`` px a side, from ``heights`` (a batch of
    model-sized tiles of ``topo`` -> their 0..1 heights).

    ``anchor`` (per-pixel class, class -> global height) says where heights belong;
    by default the map's bands (:func:`band_anchor`).  ``topo`` may carry more channels
    than a map (two maps for a blend, with :func:`blend_anchor`): it is only sliced.
    """
    H, W = topo.shape[:2]
    if min(H, W) < size:
        raise ValueError(f"tiling needs a map at least {size} px a side")
    overlap = int(round(params.overlap_fraction * size))
    ys, xs = positions(H, size, overlap), positions(W, size, overlap)
    ny, nx = len(ys), len(xs)
    n = ny * nx
    classes, targets = anchor if anchor is not None else band_anchor(topo, bands)
    half_band = 0.5 / bands

    def tiles_of_row(r: int) -> Iterator[np.ndarray]:
        yield from (topo[ys[r]:ys[r] + size, x:x + size] for x in xs)

    keep = n * size * size * 4 <= params.cache_bytes
    done = [0]
    total_calls = n if keep else 2 * n
    if progress:
        progress(0, total_calls)   # the clock starts before the first tile, not after it

    def run_row(r: int) -> list[np.ndarray]:
        maps = list(tiles_of_row(r))
        out = []
        for i in range(0, len(maps), params.batch):
            out.extend(heights(maps[i:i + params.batch]))
            done[0] += len(maps[i:i + params.batch])
            if progress:
                progress(done[0], total_calls)
        return [np.asarray(h, np.float32) for h in out]   # as cached: both passes agree exactly

    # ---- pass 1: per-tile band statistics and per-overlap moments, rows streamed.
    # The normal equations M x = v of x = (a_0, b_0, a_1, b_1, ...) are sparse: entries
    # are collected as (row, column, value) and summed by scipy.
    mi: list[int] = []
    mj: list[int] = []
    mv: list[float] = []
    v = np.zeros(2 * n)

    def entry(i: int, j: int, val: float) -> None:
        mi.append(i)
        mj.append(j)
        mv.append(val)

    def add(rows: list[tuple[int, float]], target: float, weight: float) -> None:
        # one residual sum_j c_j x_j - target, squared, times weight: into the normal equations
        for i, ci in rows:
            v[i] += weight * ci * target
            for j, cj in rows:
                entry(i, j, weight * ci * cj)

    def add_pair(ti: int, tj: int, hi: np.ndarray, hj: np.ndarray) -> None:
        # sum over the overlap of (a_i h_i + b_i - a_j h_j - b_j)^2, normalised by its size
        k = hi.size
        hi, hj = hi.astype(np.float64), hj.astype(np.float64)
        s = {"ii": (hi * hi).sum(), "jj": (hj * hj).sum(), "ij": (hi * hj).sum(),
             "i": hi.sum(), "j": hj.sum()}
        w = params.w_overlap / k
        ai, bi, aj, bj = 2 * ti, 2 * ti + 1, 2 * tj, 2 * tj + 1
        terms = {(ai, ai): s["ii"], (ai, bi): s["i"], (bi, bi): k, (aj, aj): s["jj"],
                 (aj, bj): s["j"], (bj, bj): k, (ai, aj): -s["ij"], (ai, bj): -s["i"],
                 (bi, aj): -s["j"], (bi, bj): -k}
        for (p, q), val in terms.items():
            entry(p, q, w * val)
            if p != q:
                entry(q, p, w * val)

    cache: dict[int, np.ndarray] = {}
    prev: list[np.ndarray] | None = None
    for r in range(ny):
        row = run_row(r)
        for c, h in enumerate(row):
            t = r * nx + c
            idx = classes[ys[r]:ys[r] + size, xs[c]:xs[c] + size]
            present = [k for k in np.unique(idx) if k >= 0]
            for k in present:
                sel = idx == k
                add([(2 * t, float(h[sel].mean(dtype=np.float64))), (2 * t + 1, 1.0)], targets[k],
                    params.w_band * sel.mean())
            # the prior: the tile's 0..1 spans the bands it holds (all of them when unset)
            lo, hi_ = ((min(targets[k] for k in present), max(targets[k] for k in present))
                       if present else (half_band, 1 - half_band))
            add([(2 * t, 1.0)], hi_ - lo + 2 * half_band, params.w_prior)
            add([(2 * t + 1, 1.0)], lo - half_band, params.w_prior)
            if c > 0:   # left neighbour
                d = xs[c - 1] + size - xs[c]
                if d > 0:
                    add_pair(t - 1, t, row[c - 1][:, size - d:], h[:, :d])
            if r > 0:   # upper neighbour
                d = ys[r - 1] + size - ys[r]
                if d > 0:
                    add_pair(t - nx, t, prev[c][size - d:, :], h[:d, :])
            if keep:
                cache[t] = h
        prev = row

    M = sparse.coo_matrix((mv, (mi, mj)), shape=(2 * n, 2 * n)).tocsc() + 1e-9 * sparse.identity(2 * n)
    x = spsolve(M.tocsc(), v)
    a, b = x[0::2], x[1::2]

    # ---- pass 2: blend the corrected tiles
    num = np.zeros((H, W), np.float32)
    den = np.zeros((H, W), np.float32)
    wy = [ramp(size, overlap, r == 0, r == ny - 1) for r in range(ny)]
    wx = [ramp(size, overlap, c == 0, c == nx - 1) for c in range(nx)]
    if not keep:
        done[0] = n
    for r in range(ny):
        row = [cache.pop(r * nx + c) for c in range(nx)] if keep else run_row(r)
        for c, h in enumerate(row):
            t = r * nx + c
            w = (wy[r][:, None] * wx[c][None, :]).astype(np.float32)
            sl = (slice(ys[r], ys[r] + size), slice(xs[c], xs[c] + size))
            num[sl] += w * (np.float32(a[t]) * h + np.float32(b[t]))
            den[sl] += w
    if progress:
        progress(total_calls, total_calls)
    g = np.divide(num, den, out=num)   # in place: the output is the only full-size array left
    del den
    return minmax01(g, g.dtype), TileReport(n, (ny, nx), overlap, not keep, a.reshape(ny, nx), b.reshape(ny, nx))


def seam_ratio(height: np.ndarray, size: int, overlap: int) -> float:
    """Mean gradient magnitude on the tile borders of a tiled terrain over that of every
    other pixel: about 1 when the borders are invisible, well above 1 at seams.  The
    borders are the interior edges of every tile window (both sides of each edge)."""
    H, W = height.shape
    gy, gx = np.gradient(height.astype(np.float64))
    mag = np.hypot(gx, gy)
    border = np.zeros((H, W), bool)
    for p in positions(H, size, overlap):
        for e in (p, p + size):
            if 0 < e < H:
                border[e - 1:e + 1, :] = True
    for p in positions(W, size, overlap):
        for e in (p, p + size):
            if 0 < e < W:
                border[:, e - 1:e + 1] = True
    if not border.any() or border.all():
        return 1.0
    return float(mag[border].mean() / mag[~border].mean())
