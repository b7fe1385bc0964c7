"""The hand-drawn protocol: held-out maps redrawn the way people draw, and single strokes.

Test-split maps are drawn again, each way below from the same map (the perturbations are
:mod:`terrasketch.sketch.handdrawn`; seeds fixed per map, so the protocol is repeatable):

| case | what changes |
|---|---|
| ``thin`` | strokes 1 px wide |
| ``thick`` | strokes 5 px wide |
| ``jitter`` | strokes displaced by a smooth field of up to 2 px |
| ``dropped`` | 40 % of the strokes left out |
| ``blobs`` | band edges smoothed into blobs (sigma 3 px) |
| ``two_bands`` | bands recut into two adjacent greens |
| ``one_band`` | a plain field: one green, every stroke |
| ``messy`` | blobs + jitter + dropped + thick at once |

Each generated terrain is scored against the map *as drawn*: sketch F1 (ridges and valleys
re-extracted from the terrain, 3 px tolerance), stroke obedience (one-band rule) and band
agreement (against the drawn bands; undefined for a one-band map), plus RMSE against the
real DEM the map came from (0..255), for reference. Sketch F1 is the mean of the ridge and
the valley F1, and a kind the drawing leaves out entirely scores 0 there for any terrain that
has lines of that kind (every terrain the extractor reads does): dropping 40 % of the strokes
(``dropped``, ``messy``) leaves a quarter of the test maps with no ridge and a quarter with
no valley (46 % without one kind or the other). ``drawn_f1`` is the mean
over the kinds the drawing has (undefined where it has neither): how well the terrain keeps
what was drawn.

The real DEM is scored the same way against each drawn map (``real`` in the result): what
real terrain itself gets when the drawing leaves things out. Where strokes are dropped, the
real terrain's undrawn ridges and valleys count against its precision, so its sketch F1
falls well below 1; a model that keeps the terrain real cannot be expected above it.

**Single strokes**: a plain field (one band) with one smooth random curve drawn as a ridge,
or as a valley. A stroke is *continuous* when at least 90 % of its pixels stand above
(ridge) / below (valley) their 3..6 px ring by at least 0.03 of the normalised range;
``single_*_continuous`` is the share of such strokes, ``single_*_pixels`` the mean share of
pixels that pass.
"""

from __future__ import annotations

import math

import numpy as np
from scipy import ndimage
from tqdm import tqdm

from terrasketch.data.store import DatasetStore
from terrasketch.evaluate.metrics import (
    band_agreement,
    minmax01,
    ring_difference,
    sketch_fidelity,
    stroke_obedience,
    summarise_table,
)
from terrasketch.evaluate.run import patch_pixel_size
from terrasketch.sketch import handdrawn as hd
from terrasketch.sketch.encoding import BAND, RIDGE, VALLEY, decode_bands, encode_map

CASES = ("thin", "thick", "jitter", "dropped", "blobs", "two_bands", "one_band", "messy")
#: A single stroke passes where it stands out from its ring by this much (normalised height).
CONTRAST = 0.03
CONTINUOUS_SHARE = 0.9


def redraw(topo: np.ndarray, dem01: np.ndarray, case: str, rng: np.random.Generator,
           bands: int = 4) -> np.ndarray:
    """A test map drawn again as ``case`` (see the module docstring)."""
    b = decode_bands(topo[..., BAND], bands)
    r, v = topo[..., RIDGE] > 0, topo[..., VALLEY] > 0
    if case == "thin":
        r, v = hd.thin(r), hd.thin(v)
    elif case == "thick":
        r, v = hd.thicken(r, 5), hd.thicken(v, 5)
    elif case == "jitter":
        r, v = hd.jitter(r, 2.0, rng), hd.jitter(v, 2.0, rng)
    elif case == "dropped":
        r, v = hd.drop_strokes(r, 0.4, rng), hd.drop_strokes(v, 0.4, rng)
    elif case == "blobs":
        b = hd.blob_bands(b, bands, 3.0)
    elif case == "two_bands":
        b = hd.reband(dem01, bands, 2, 1)
    elif case == "one_band":
        b = np.full(b.shape, 1, np.int8)
    elif case == "messy":
        b = hd.blob_bands(b, bands, 3.0)
        r, v = hd.drop_strokes(r, 0.4, rng), hd.drop_strokes(v, 0.4, rng)
        r, v = hd.thicken(hd.jitter(r, 2.0, rng), 5), hd.thicken(hd.jitter(v, 2.0, rng), 5)
    else:
        raise ValueError(f"unknown case {case!r}; cases: {', '.join(CASES)}")
    return encode_map(b, r, v, bands)


def random_curve(size: int, rng: np.random.Generator, width: int = 2) -> np.ndarray:
    """A smooth random stroke across most of a ``size`` px field: a sum of a few sines
    around a random straight line, ``width`` px wide."""
    from terrasketch.sketch.lines import _disc
    t = np.linspace(0.1, 0.9, 4 * size)
    angle = rng.uniform(0, np.pi)
    wobble = sum(rng.uniform(-0.08, 0.08) * np.sin(2 * np.pi * (k + 1) * t + rng.uniform(0, 2 * np.pi))
                 for k in range(3))
    along, across = (t - 0.5), wobble
    x = 0.5 + along * math.cos(angle) - across * math.sin(angle)
    y = 0.5 + along * math.sin(angle) + across * math.cos(angle)
    mask = np.zeros((size, size), bool)
    ix = np.clip(np.round(x * (size - 1)).astype(int), 0, size - 1)
    iy = np.clip(np.round(y * (size - 1)).astype(int), 0, size - 1)
    mask[iy, ix] = True
    return ndimage.binary_dilation(mask, _disc(width)) if width > 1 else mask


def single_stroke_map(size: int, kind: str, rng: np.random.Generator, band: int = 1,
                      bands: int = 4) -> np.ndarray:
    """A plain field of one band with one ridge (``kind='ridge'``) or valley stroke."""
    stroke = random_curve(size, rng)
    empty = np.zeros_like(stroke)
    b = np.full((size, size), band, np.int8)
    return encode_map(b, stroke, empty, bands) if kind == "ridge" else encode_map(b, empty, stroke, bands)


def stroke_continuity(height: np.ndarray, stroke: np.ndarray, kind: str) -> float:
    """Share of a stroke's pixels that stand out from their ring by at least CONTRAST."""
    sign = 1.0 if kind == "ridge" else -1.0
    return float(np.mean(sign * ring_difference(height)[stroke] >= CONTRAST))


def evaluate_handdrawn(pipe, dataset, split: str = "test", limit: int | None = None,
                       single_strokes: int = 40, seed: int = 0, progress: bool = True,
                       pixel_sizes: bool = True) -> dict:
    """Scores of every case (means with 95 % intervals) and of the single strokes (made for
    the model's typical pixel size; the redrawn maps for their patch's, unless not
    ``pixel_sizes``)."""
    store = DatasetStore(dataset)
    recs = store.records(split)[:limit] if limit else store.records(split)
    rows = {c: [] for c in CASES}
    real = {c: [] for c in CASES}
    with tqdm(total=len(recs) * len(CASES), desc="hand-drawn protocol", unit="map",
              disable=not progress) as bar:
        for i, rec in enumerate(recs):
            topo, elev = store.pair(rec)
            dem01 = minmax01(elev)
            px = patch_pixel_size(rec, pixel_sizes)
            for j, case in enumerate(CASES):
                drawn = redraw(topo, dem01, case, np.random.default_rng([seed, i, j]), pipe.bands)
                h = pipe.generate(drawn, pixel_size=px).height
                rows[case].append(score_drawn(h, drawn, dem01, pipe.bands))
                real[case].append(score_drawn(dem01, drawn, dem01, pipe.bands))
                bar.update(1)
    out = {"cases": {c: summarise_table(r) for c, r in rows.items()}, "patches": len(recs),
           "real": {c: summarise_table(r) for c, r in real.items()}}
    out["single_strokes"] = single_stroke_study(pipe, single_strokes, seed)
    return out


def score_drawn(height: np.ndarray, drawn: np.ndarray, dem01: np.ndarray, bands: int = 4) -> dict:
    """One redrawn map's scores (see the module docstring)."""
    fid = sketch_fidelity(height, drawn)
    ob = stroke_obedience(height, drawn, bands)
    drawn_f1 = [fid[f"{k}_f1"] for k, c in (("ridge", RIDGE), ("valley", VALLEY)) if (drawn[..., c] > 0).any()]
    row = {"sketch_f1": fid["f1"], "ridge_f1": fid["ridge_f1"], "valley_f1": fid["valley_f1"],
           "drawn_f1": float(np.mean(drawn_f1)) if drawn_f1 else float("nan"),
           "ridge_share": ob["ridge_share_one_band"], "valley_share": ob["valley_share_one_band"],
           "band_agreement": band_agreement(height, drawn, bands),
           "rmse_255": 255.0 * float(np.sqrt(np.mean((minmax01(height) - dem01) ** 2)))}
    shares = [x for x in (row["ridge_share"], row["valley_share"]) if np.isfinite(x)]
    row["obedience"] = float(np.mean(shares)) if shares else float("nan")
    return row


def single_stroke_study(pipe, n: int = 40, seed: int = 0, size: int | None = None) -> dict:
    """Plain fields with one ridge or one valley: continuity of the crest / channel."""
    size = size or pipe.size
    out = {}
    for kind in ("ridge", "valley"):
        passed, pixels, contrast = [], [], []
        for i in range(n):
            rng = np.random.default_rng([seed, 7, i, kind == "ridge"])
            m = single_stroke_map(size, kind, rng, band=int(rng.integers(pipe.bands)), bands=pipe.bands)
            stroke = m[..., RIDGE if kind == "ridge" else VALLEY] > 0
            h = pipe.generate(m).height
            share = stroke_continuity(h, stroke, kind)
            pixels.append(share)
            passed.append(float(share >= CONTINUOUS_SHARE))
            contrast.append(float((1 if kind == "ridge" else -1) * ring_difference(h)[stroke].mean()))
        out[kind] = {"continuous": float(np.mean(passed)), "pixels_passing": float(np.mean(pixels)),
                     "mean_contrast": float(np.mean(contrast)), "strokes": n}
    return out


def protocol_picture(pipe, dataset, path, split: str = "test", maps: int = 2, seed: int = 0) -> None:
    """Each case's drawn map beside its terrain, for a few test maps, and single strokes."""
    from terrasketch.render import grid, hillshade, save_png
    store = DatasetStore(dataset)
    recs = store.records(split)
    pick = np.random.default_rng(seed).choice(len(recs), size=min(maps, len(recs)), replace=False)
    cells, labels = [], []
    for i in sorted(pick):
        topo, elev = store.pair(recs[i])
        dem01 = minmax01(elev)
        cells += [topo, hillshade(pipe.generate(topo).height)]
        labels += ["test map", "its terrain"]
        for j, case in enumerate(CASES):
            drawn = redraw(topo, dem01, case, np.random.default_rng([seed, int(i), j]), pipe.bands)
            cells += [drawn, hillshade(pipe.generate(drawn).height)]
            labels += [case, ""]
    for kind in ("ridge", "valley"):
        for k in range(3):
            m = single_stroke_map(pipe.size, kind, np.random.default_rng([seed, 7, k, kind == "ridge"]),
                                  band=1, bands=pipe.bands)
            cells += [m, hillshade(pipe.generate(m).height)]
            labels += [f"single {kind}", ""]
    save_png(path, grid(cells, 6, labels))
