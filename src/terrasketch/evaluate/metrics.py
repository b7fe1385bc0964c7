"""Per-patch metrics comparing a generated DEM with the true one, and their summaries.

This module owns the definitions of every number in the results table.  All functions are
pure and take HxW float arrays (the dataset's patches are fully valid, so no masks here);
maps are the HxWx3 uint8 topographic maps of :mod:`terrasketch.sketch.encoding`.

Definitions
-----------
* **Min-max normalisation** (per patch): ``(x - min) / (max - min)`` in float64; a constant
  patch normalises to zeros.
* ``mse_255``: true MSE of the two min-max normalised patches on the 0..255 scale, float64:
  the paper's unit, done right; ``rmse_255`` its square root (per patch, then averaged).
* ``mse_paper_protocol``: the authors' own number, for comparison only (see its docstring:
  uint8 arithmetic that wraps modulo 256, and a 5x5 blur of the prediction).
* ``rmse`` / ``mae`` in metres: the generated height ``h`` (0..1) is mapped to metres with the
  true patch's range, ``min + h * (max - min)`` (:func:`to_metres`).
* ``slope_deg``: ``atan(|grad z|)`` in degrees, ``np.gradient`` with the ground pixel size
  (x, y) in metres (central differences inside, one-sided at the border);
  ``slope_error_deg`` is the mean absolute difference of the two slope rasters.
* ``ssim``: :func:`skimage.metrics.structural_similarity` of the min-max normalised patches,
  ``data_range=1`` (default 7x7 uniform window).
* Sketch fidelity: ridges and valleys are extracted from the generated DEM with the same
  extractor that made the training maps (:func:`terrasketch.sketch.lines.ridge_valley_lines`)
  and scored against the map's R and B strokes with a distance tolerance
  (:func:`stroke_scores`); default tolerance ``max(1, 3 * size / 128)`` px, where size is
  ``sqrt(H * W)`` (3 px at 128, 6 px at 256).
* ``band_agreement``: share of the map's banded pixels whose generated height falls in the
  band the map's G channel gives them, bands cut exactly as
  :func:`terrasketch.sketch.encoding.band_index` cuts them.
* **Stroke obedience** (:func:`stroke_obedience`): does the terrain rise along a drawn ridge
  and sink along a drawn valley? For each stroke pixel, the min-max normalised height is
  compared with the mean of its ring 3..6 px away (ring pixels inside the map). ``*_share``
  is the fraction of stroke pixels above (ridges) / below (valleys) their ring mean, and
  ``*_contrast`` the mean signed difference (normalised height; positive = obeyed). Two
  neighbourhood rules: ``one_band`` counts only stroke pixels whose 6 px disc lies in one
  band (a band edge would tilt the ring), ``all`` counts every stroke pixel.
* ``roughness``: mean absolute Laplacian (5-point, interior pixels) of the min-max normalised height; real
  terrain has its own value, and the old model's hatching shows up as an excess.
* Stage 1 (:func:`reconstruction_scores`): share of pixels decoded to their band (overall
  and per band), and ridge / valley F1 of the decoded strokes (> 0.5) within 2 px.
* :func:`summarise`: mean, median and a 95 % percentile-bootstrap interval of the mean.

Usage::

    from terrasketch.evaluate import patch_metrics, summarise_table
    rows = [patch_metrics(pred01, true_m, topo_map, pixel_size) for ...]
    table = summarise_table(rows)      # {metric: {mean, median, ci_low, ci_high, n}}
"""

from __future__ import annotations

import math
from numbers import Real
from typing import Iterable

import numpy as np
from affine import Affine
from scipy import ndimage
from skimage.metrics import structural_similarity

from terrasketch.arrays import minmax01
from terrasketch.geo import Dem
from terrasketch.sketch.encoding import BAND, DEFAULT_BANDS, RIDGE, VALLEY, band_index, decode_bands
from terrasketch.sketch.lines import LineParams, ridge_valley_lines

#: The 1-D kernel OpenCV's ``GaussianBlur(img, (5, 5), 0)`` really applies.  With sigma <= 0
#: and an odd size up to 7, ``cv::getGaussianKernel`` takes a fixed binomial table instead of
#: the sigma formula (0.3*((5-1)*0.5-1)+0.8 = 1.1 would give 0.073/0.235/0.383).
OPENCV_GAUSS5 = np.array([1, 4, 6, 4, 1], dtype=np.float64) / 16


# ----------------------------------------------------------------------------- helpers

def _as_2d(x, name: str) -> np.ndarray:
    a = np.asarray(x)
    if a.ndim != 2:
        raise ValueError(f"{name} must be a 2-D array, not shape {a.shape}")
    return a


def _pair(a, b) -> tuple[np.ndarray, np.ndarray]:
    a, b = _as_2d(a, "pred"), _as_2d(b, "true")
    if a.shape != b.shape:
        raise ValueError(f"pred and true differ in shape: {a.shape} vs {b.shape}")
    return a, b


def _map(topo_map, shape: tuple[int, int]) -> np.ndarray:
    m = np.asarray(topo_map)
    if m.ndim != 3 or m.shape[2] != 3 or m.shape[:2] != tuple(shape):
        raise ValueError(f"topo_map must be {shape[0]}x{shape[1]}x3, not {m.shape}")
    return m


def _pixel_xy(pixel_size) -> tuple[float, float]:
    if pixel_size is None:
        raise ValueError("pixel_size (x, y) in metres is required")
    if np.isscalar(pixel_size):
        return float(pixel_size), float(pixel_size)
    px, py = pixel_size
    return float(px), float(py)


# ----------------------------------------------------------------------------- 0..255 MSEs

def mse_255(pred, true) -> float:
    """True MSE on the 0..255 scale: both patches min-max normalised, float64 throughout."""
    pred, true = _pair(pred, true)
    d = 255.0 * (minmax01(pred) - minmax01(true))
    return float(np.mean(d * d))


def gaussian_blur5_u8(img: np.ndarray) -> np.ndarray:
    """OpenCV ``GaussianBlur(img, (5, 5), 0)`` of a uint8 image, reproduced with scipy.

    The separable binomial kernel :data:`OPENCV_GAUSS5`, OpenCV's default border
    (BORDER_REFLECT_101 = scipy ``mode="mirror"``), rounded half up to uint8 as OpenCV's
    fixed-point 8-bit path does (its sums are exact multiples of 1/256 for this kernel).
    """
    f = np.asarray(img, dtype=np.float64)
    for axis in (0, 1):
        f = ndimage.correlate1d(f, OPENCV_GAUSS5, axis=axis, mode="mirror")
    return np.clip(np.floor(f + 0.5), 0, 255).astype(np.uint8)


def mse_paper_protocol(pred, true, blur: str = "pred") -> float:
    """The authors' MSE, reproduced quirks and all: for comparison only, never as a result.

    Their notebook (``MSE.ipynb``, ``get_mse`` in Shanthika/TerrainAuthoring-Pytorch) does,
    on uint8 images::

        res = cv2.GaussianBlur(res, (5, 5), 0)    # the prediction only
        mse = np.mean((res - op) ** 2)            # res, op: uint8

    Reproduced here as:

    1. each patch min-max normalised to 0..255 and cast to uint8 (truncation, as
       ``.astype(np.uint8)``; the authors scaled the generator's fixed tanh range rather than
       min-max, which is the same when the output spans its range);
    2. the 5x5 blur (:func:`gaussian_blur5_u8`: OpenCV's real kernel for sigma 0, the
       binomial [1, 4, 6, 4, 1]/16, not a sigma-1.1 Gaussian), kept uint8; ``blur`` says
       which image: ``"pred"`` (the notebook, the default), ``"both"``, or ``"none"``;
    3. ``a - b`` on uint8 arrays, which wraps modulo 256 (10 - 20 -> 246), then ``** 2``
       in uint8, which wraps again (246**2 = 60516 -> 60516 mod 256 = 100);
    4. the mean of those uint8 values.

    Net effect: each pixel contributes ``d**2 mod 256`` instead of ``d**2``.  Errors under 16
    grey levels count correctly, larger ones are folded into 0..255, and any multiple of 16
    counts as 0.  With ``blur="pred"`` a perfect prediction does not score 0 either.
    """
    pred, true = _pair(pred, true)
    if blur not in ("pred", "both", "none"):
        raise ValueError(f"blur must be 'pred', 'both' or 'none', not {blur!r}")
    a = (255.0 * minmax01(pred)).astype(np.uint8)
    b = (255.0 * minmax01(true)).astype(np.uint8)
    if blur in ("pred", "both"):
        a = gaussian_blur5_u8(a)
    if blur == "both":
        b = gaussian_blur5_u8(b)
    diff = a - b                 # uint8: wraps modulo 256, on purpose
    sq = diff * diff             # uint8 again: wraps again, as numpy's uint8 ** 2 does
    return float(np.mean(sq))


# ----------------------------------------------------------------------------- metres

def to_metres(h01, lo: float, hi: float) -> np.ndarray:
    """Generated height 0..1 to metres with an elevation range: ``lo + h * (hi - lo)``."""
    return float(lo) + np.asarray(h01, dtype=np.float64) * (float(hi) - float(lo))


def rmse(a, b) -> float:
    """Root mean squared difference, float64 (in the arrays' unit)."""
    a, b = _pair(a, b)
    d = a.astype(np.float64) - b.astype(np.float64)
    return float(np.sqrt(np.mean(d * d)))


def mae(a, b) -> float:
    """Mean absolute difference, float64 (in the arrays' unit)."""
    a, b = _pair(a, b)
    return float(np.mean(np.abs(a.astype(np.float64) - b.astype(np.float64))))


def pred_in_metres(pred01, true_m) -> np.ndarray:
    """The generated 0..1 height in metres, with the true patch's elevation range."""
    true = _as_2d(true_m, "true_m")
    return to_metres(pred01, float(true.min()), float(true.max()))


def rmse_m(pred01, true_m) -> float:
    """RMSE in metres of a generated 0..1 patch (mapped with the true range); for a
    prediction already in metres use :func:`rmse` directly."""
    return rmse(pred_in_metres(pred01, true_m), true_m)


def mae_m(pred01, true_m) -> float:
    """MAE in metres of a generated 0..1 patch (mapped with the true range); for a
    prediction already in metres use :func:`mae` directly."""
    return mae(pred_in_metres(pred01, true_m), true_m)


def slope_deg(elev_m, pixel_size) -> np.ndarray:
    """Slope in degrees, ``atan(hypot(dz/dx, dz/dy))``; ``pixel_size`` is (x, y) metres or
    one number for square pixels."""
    z = _as_2d(elev_m, "elev_m").astype(np.float64)
    px, py = _pixel_xy(pixel_size)
    dz_dy, dz_dx = np.gradient(z, py, px)   # axis 0 is rows (y), axis 1 columns (x)
    return np.degrees(np.arctan(np.hypot(dz_dx, dz_dy)))


def slope_error_deg(pred_m, true_m, pixel_size) -> float:
    """Mean absolute difference of the two slope rasters, degrees."""
    pred_m, true_m = _pair(pred_m, true_m)
    return float(np.mean(np.abs(slope_deg(pred_m, pixel_size) - slope_deg(true_m, pixel_size))))


def ssim(pred, true) -> float:
    """SSIM of the min-max normalised patches (``data_range=1``)."""
    pred, true = _pair(pred, true)
    return float(structural_similarity(minmax01(pred), minmax01(true), data_range=1.0))


# ----------------------------------------------------------------------------- sketch fidelity

def stroke_scores(pred_mask, true_mask, tolerance_px: float) -> dict:
    """Precision, recall and F1 of stroke pixels with a distance tolerance.

    A predicted stroke pixel is correct when a true stroke pixel lies within
    ``tolerance_px`` (Euclidean, ``<=``); a true pixel is recalled when a predicted one lies
    within it.  Empty cases: both empty -> 1.0 for all three (nothing asked, nothing drawn);
    exactly one empty -> 0.0 for all three (the undefined ratio is set to 0, like
    scikit-learn's ``zero_division=0``, so drawing nothing, or drawing where nothing was
    asked, never scores).
    """
    p = _as_2d(pred_mask, "pred_mask").astype(bool)
    t = _as_2d(true_mask, "true_mask").astype(bool)
    if p.shape != t.shape:
        raise ValueError(f"masks differ in shape: {p.shape} vs {t.shape}")
    np_, nt = int(p.sum()), int(t.sum())
    if np_ == 0 and nt == 0:
        return {"precision": 1.0, "recall": 1.0, "f1": 1.0}
    if np_ == 0 or nt == 0:
        return {"precision": 0.0, "recall": 0.0, "f1": 0.0}
    to_true = ndimage.distance_transform_edt(~t)   # distance of every pixel to a true stroke
    to_pred = ndimage.distance_transform_edt(~p)
    precision = float(np.mean(to_true[p] <= tolerance_px))
    recall = float(np.mean(to_pred[t] <= tolerance_px))
    f1 = 2 * precision * recall / (precision + recall) if precision + recall > 0 else 0.0
    return {"precision": precision, "recall": recall, "f1": float(f1)}


def default_tolerance_px(shape: tuple[int, int]) -> float:
    """3 px at 128 px, proportional to the patch size ``sqrt(H*W)``, at least 1."""
    return max(1.0, 3.0 * math.sqrt(shape[0] * shape[1]) / 128)


def sketch_fidelity(pred, topo_map, pixel_size=None, tolerance_px: float | None = None,
                    params: LineParams = LineParams()) -> dict:
    """Ridges and valleys of the generated DEM against the map's R and B strokes (> 0).

    ``pred`` may be in metres or 0..1: the extractor (depression filling, D8 steepest
    descent, upstream area) depends only on the order of heights and the ratios of slopes,
    which a positive scale and offset keep (up to floating-point ties).  ``pixel_size`` (x, y)
    metres, when given, is used for the D8 slopes, as for the training maps.
    Returns ridge_/valley_ precision, recall, f1, and ``f1``, the mean of the two F1s.
    """
    z = _as_2d(pred, "pred")
    m = _map(topo_map, z.shape)
    transform = None
    if pixel_size is not None:
        px, py = _pixel_xy(pixel_size)
        transform = Affine(px, 0.0, 0.0, 0.0, -py, 0.0)
    dem = Dem.from_array(np.asarray(z, dtype=np.float32), transform=transform,
                         pixel_size=pixel_size)
    ridges, valleys = ridge_valley_lines(dem, params)
    tol = default_tolerance_px(z.shape) if tolerance_px is None else float(tolerance_px)
    out = {}
    for name, mask, channel in (("ridge", ridges, RIDGE), ("valley", valleys, VALLEY)):
        for k, v in stroke_scores(mask, m[..., channel] > 0, tol).items():
            out[f"{name}_{k}"] = v
    out["f1"] = (out["ridge_f1"] + out["valley_f1"]) / 2
    return out


def band_agreement(pred, topo_map, bands: int = DEFAULT_BANDS) -> float:
    """Share of the map's banded pixels whose generated height lies in the map's band.

    The generated height is min-max normalised over those pixels and cut into as many
    equal intervals as the map's bands span (``bands`` for a full map; 2 for a map drawn
    in two adjacent greens, since a map's bands are relative to the terrain's range) by
    :func:`~terrasketch.sketch.encoding.band_index`; the map's bands come from its G channel
    by :func:`~terrasketch.sketch.encoding.decode_bands`.  Pixels the map leaves without a
    band (-1) are ignored; NaN when it has none or only one band.
    """
    z = _as_2d(pred, "pred")
    m = _map(topo_map, z.shape)
    want = decode_bands(m[..., BAND], bands)
    banded = want >= 0
    if not banded.any():
        return float("nan")
    low, high = int(want[banded].min()), int(want[banded].max())
    if high == low:
        return float("nan")
    got = band_index(np.asarray(z, dtype=np.float64), banded, high - low + 1) + low
    return float(np.mean(got[banded] == want[banded]))


#: Ring 3..6 px around a stroke pixel, and the 6 px disc of the one-band rule.
RING_INNER, RING_OUTER = 3, 6
_D2 = np.add.outer(np.arange(-RING_OUTER, RING_OUTER + 1) ** 2, np.arange(-RING_OUTER, RING_OUTER + 1) ** 2)
_RING = ((_D2 >= RING_INNER ** 2) & (_D2 <= RING_OUTER ** 2)).astype(np.float64)
_DISC6 = _D2 <= RING_OUTER ** 2


def ring_difference(height) -> np.ndarray:
    """Each pixel's normalised height minus the mean of its 3..6 px ring (inside the map)."""
    h = minmax01(_as_2d(height, "height"))
    num = ndimage.convolve(h, _RING, mode="constant")
    den = ndimage.convolve(np.ones_like(h), _RING, mode="constant")
    return h - num / np.maximum(den, 1e-12)


def one_band_pixels(topo_map, bands: int = DEFAULT_BANDS) -> np.ndarray:
    """Pixels whose 6 px disc lies in a single band of the map."""
    b = decode_bands(np.asarray(topo_map)[..., BAND], bands)
    return (ndimage.maximum_filter(b, footprint=_DISC6, mode="nearest")
            == ndimage.minimum_filter(b, footprint=_DISC6, mode="nearest"))


def stroke_obedience(pred, topo_map, bands: int = DEFAULT_BANDS) -> dict:
    """Ridge and valley obedience of a terrain to a map's strokes (see the module docstring).

    Keys ``{ridge,valley}_{share,contrast}_{one_band,all}``; NaN where the map has no such
    stroke pixels (so the patch does not count for that number).
    """
    z = _as_2d(pred, "pred")
    m = _map(topo_map, z.shape)
    diff = ring_difference(z)
    rules = {"one_band": one_band_pixels(m, bands), "all": np.ones(z.shape, bool)}
    out = {}
    for name, ch, sign in (("ridge", RIDGE, 1.0), ("valley", VALLEY, -1.0)):
        stroke = m[..., ch] > 0
        for rule, keep in rules.items():
            sel = stroke & keep
            c = sign * diff[sel]
            out[f"{name}_share_{rule}"] = float(np.mean(c > 0)) if sel.any() else float("nan")
            out[f"{name}_contrast_{rule}"] = float(c.mean()) if sel.any() else float("nan")
    return out


def roughness(height) -> float:
    """Mean |Laplacian| of the min-max normalised height (5-point stencil) over the pixels
    that have all four neighbours (a plane scores 0)."""
    lap = ndimage.laplace(minmax01(_as_2d(height, "height")))
    return float(np.abs(lap[1:-1, 1:-1]).mean())


def reconstruction_scores(decoded_map, topo_map, bands: int = DEFAULT_BANDS,
                          tolerance_px: float = 2.0) -> dict:
    """How well a decoded (reconstructed) map keeps its input: ``band_accuracy`` (share of
    pixels decoded to their band), ``band_<k>_pixels`` / ``band_<k>_correct`` (counts per
    band, to pool over patches), and ``ridge_f1`` / ``valley_f1`` of strokes within
    ``tolerance_px`` (1.0 when neither has strokes)."""
    rec, m = np.asarray(decoded_map), np.asarray(topo_map)
    want, got = decode_bands(m[..., BAND], bands), decode_bands(rec[..., BAND], bands)
    banded = want >= 0
    out = {"band_accuracy": float(np.mean(got[banded] == want[banded])) if banded.any() else float("nan")}
    for k in range(bands):
        sel = want == k
        out[f"band_{k}_pixels"] = int(sel.sum())
        out[f"band_{k}_correct"] = int((got[sel] == k).sum())
    for name, ch in (("ridge", RIDGE), ("valley", VALLEY)):
        out[f"{name}_f1"] = stroke_scores(rec[..., ch] > 127, m[..., ch] > 0, tolerance_px)["f1"]
    return out


# ----------------------------------------------------------------------------- one patch

def patch_metrics(pred01, true_m, topo_map, pixel_size, bands: int = DEFAULT_BANDS,
                  tolerance_px: float | None = None) -> dict:
    """Every metric of one patch, as a flat dict of floats.

    ``pred01``: the generated height 0..1; ``true_m``: the true patch in metres;
    ``topo_map``: the input map (HxWx3 uint8); ``pixel_size``: (x, y) metres.
    """
    pred01, true_m = _pair(pred01, true_m)
    pred_m = pred_in_metres(pred01, true_m)
    fid = sketch_fidelity(pred_m, topo_map, pixel_size, tolerance_px)
    mse = mse_255(pred01, true_m)
    row = {
        "rmse_255": math.sqrt(mse),
        "mse_255": mse,
        "mse_paper": mse_paper_protocol(pred01, true_m),
        "rmse_m": rmse(pred_m, true_m),
        "mae_m": mae(pred_m, true_m),
        "slope_err_deg": slope_error_deg(pred_m, true_m, pixel_size),
        "ssim": ssim(pred01, true_m),
    }
    row.update({k: v for k, v in fid.items() if k != "f1"})
    row["sketch_f1"] = fid["f1"]
    row["band_agreement"] = band_agreement(pred01, topo_map, bands)
    row.update(stroke_obedience(pred01, topo_map, bands))
    row["roughness"] = roughness(pred01)
    return row


# ----------------------------------------------------------------------------- summaries

def summarise(values: Iterable[float], n_boot: int = 1000, seed: int = 0) -> dict:
    """Mean, median and a 95 % percentile-bootstrap interval of the mean.

    Non-finite values (e.g. an undefined band agreement) are dropped; ``n`` counts the rest.
    Resampling uses ``numpy.random.default_rng(seed)``, so a seed gives the same interval.
    """
    v = np.asarray(list(values), dtype=np.float64).ravel()
    v = v[np.isfinite(v)]
    n = int(v.size)
    if n == 0:
        nan = float("nan")
        return {"mean": nan, "median": nan, "ci_low": nan, "ci_high": nan, "n": 0}
    rng = np.random.default_rng(seed)
    means = np.empty(n_boot)
    chunk = max(1, 2_000_000 // n)   # bounded memory for large n
    for start in range(0, n_boot, chunk):
        stop = min(n_boot, start + chunk)
        means[start:stop] = v[rng.integers(0, n, size=(stop - start, n))].mean(axis=1)
    lo, hi = np.percentile(means, [2.5, 97.5])
    return {"mean": float(v.mean()), "median": float(np.median(v)),
            "ci_low": float(lo), "ci_high": float(hi), "n": n}


def _is_number(x) -> bool:
    return isinstance(x, (Real, np.integer, np.floating)) and not isinstance(x, (bool, np.bool_))


def summarise_table(rows: list[dict], n_boot: int = 1000, seed: int = 0) -> dict:
    """``{metric: summarise(...)}`` over the numeric keys of the rows (first-seen order);
    non-numeric keys (names, ids) are skipped, and a row lacking a metric does not count."""
    keys: list[str] = []
    for r in rows:
        for k, v in r.items():
            if k not in keys and _is_number(v):
                keys.append(k)
    return {k: summarise([r[k] for r in rows if k in r and _is_number(r[k])], n_boot, seed)
            for k in keys}
