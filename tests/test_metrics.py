"""Metrics on constructed cases with answers known by hand, and on a real SRTM patch."""

import math
from pathlib import Path

import numpy as np
import pytest

from terrasketch.evaluate import (
    band_agreement,
    gaussian_blur5_u8,
    mae,
    mae_m,
    mse_255,
    mse_paper_protocol,
    patch_metrics,
    rmse,
    rmse_m,
    sketch_fidelity,
    slope_deg,
    slope_error_deg,
    ssim,
    stroke_scores,
    summarise,
    summarise_table,
)
from terrasketch.geo import read_dem
from terrasketch.sketch import extract_map

SRTM = Path(__file__).parent / "fixtures" / "srtm_tamalpais.tif"


@pytest.fixture(scope="module")
def patch():
    dem = read_dem(SRTM).window(0, 128, 128, 128)  # Mt Tamalpais, all land
    assert dem.valid.all()
    true_m = dem.elevation
    lo, hi = float(true_m.min()), float(true_m.max())
    pred01 = ((true_m.astype(np.float64) - lo) / (hi - lo)).astype(np.float32)
    return true_m, pred01, extract_map(dem), dem.pixel_size


def test_identical_dem_scores_perfectly(patch):
    true_m, pred01, topo, px = patch
    assert mse_255(true_m, true_m) == 0
    assert mse_paper_protocol(true_m, true_m, blur="both") == 0
    assert rmse(true_m, true_m) == 0 and mae(true_m, true_m) == 0
    assert slope_error_deg(true_m, true_m, px) == 0
    assert ssim(true_m, true_m) == pytest.approx(1.0)
    assert band_agreement(true_m, topo) == 1.0
    assert sketch_fidelity(true_m, topo, px)["f1"] == 1.0

    # the generated 0..1 height, through the whole per-patch path (float32 round-off only)
    row = patch_metrics(pred01, true_m, topo, px)
    assert row["mse_255"] < 1e-6
    assert row["rmse_m"] < 1e-3 and row["mae_m"] < 1e-3
    assert row["slope_err_deg"] < 1e-3
    assert row["ssim"] == pytest.approx(1.0, abs=1e-6)
    assert row["band_agreement"] == 1.0
    for k in ("ridge_f1", "valley_f1", "sketch_f1", "ridge_precision", "valley_recall"):
        assert row[k] == 1.0
    # the authors' protocol blurs only the prediction: a perfect one still scores > 0
    assert row["mse_paper"] > 0
    assert all(isinstance(v, float) for v in row.values())


def test_constant_offset_is_metres_of_error_but_no_normalised_error(patch):
    true_m, _, _, _ = patch
    c = 7.5
    pred_m = true_m + np.float32(c)
    assert rmse(pred_m, true_m) == pytest.approx(c, abs=1e-9)
    assert mae(pred_m, true_m) == pytest.approx(c, abs=1e-9)
    assert mse_255(pred_m, true_m) == 0  # min-max normalisation removes the offset


def test_alternating_error_gives_known_rmse(patch):
    true_m, _, _, _ = patch
    d = 3.25
    yy, xx = np.indices(true_m.shape)
    pred_m = true_m + np.where((yy + xx) % 2 == 0, d, -d).astype(np.float32)
    assert rmse(pred_m, true_m) == pytest.approx(d, abs=1e-9)
    assert mae(pred_m, true_m) == pytest.approx(d, abs=1e-9)


def test_rmse_m_maps_generated_height_with_the_true_range():
    true_m = np.array([[100.0, 200.0], [300.0, 500.0]], np.float32)
    pred01 = np.array([[0.0, 0.25], [0.5, 1.0]], np.float32)  # 100, 200, 300, 500 m
    assert rmse_m(pred01, true_m) == pytest.approx(0.0, abs=1e-9)
    pred01 = pred01 + np.float32(0.1)  # +40 m everywhere (range 400 m)
    assert rmse_m(pred01, true_m) == pytest.approx(40.0, abs=1e-4)
    assert mae_m(pred01, true_m) == pytest.approx(40.0, abs=1e-4)


def test_slope_of_planes_with_square_and_non_square_pixels():
    yy, xx = np.indices((16, 20)).astype(np.float64)
    # rise 1 m per 1 m pixel -> 45 degrees everywhere (border included: a plane's one-sided
    # differences are exact)
    assert np.allclose(slope_deg(xx, 1.0), 45.0)
    # pixels 2 m wide and 0.5 m tall: 2 m up per column is 1 m per metre -> 45 degrees...
    assert np.allclose(slope_deg(2.0 * xx, (2.0, 0.5)), 45.0)
    # ...and sqrt(3)/2 m up per row is sqrt(3) per metre -> 60 degrees
    assert np.allclose(slope_deg(math.sqrt(3) * 0.5 * yy, (2.0, 0.5)), 60.0)
    # (x, y) order matters: the same plane read with swapped sizes is atan(4)
    assert np.allclose(slope_deg(2.0 * xx, (0.5, 2.0)), math.degrees(math.atan(4.0)))
    # a 45-degree plane against a 60-degree one: 15 degrees of error
    assert slope_error_deg(xx, math.sqrt(3) * xx, 1.0) == pytest.approx(15.0)


def test_paper_protocol_wraps_modulo_256_by_hand():
    # already 0..255 with min 0 and max 255, so min-max normalisation leaves them unchanged
    pred = np.array([[0.0, 255.0, 10.0, 10.0, 10.0]])
    true = np.array([[0.0, 255.0, 20.0, 30.0, 26.0]])
    # uint8 differences: 10-20 -> 246, 10-30 -> 236, 10-26 -> 240
    # uint8 squares:     246**2 = 60516 -> 100, 236**2 = 55696 -> 144, 240**2 = 57600 -> 0
    assert (246 ** 2) % 256 == 100 and (236 ** 2) % 256 == 144 and (240 ** 2) % 256 == 0
    assert mse_paper_protocol(pred, true, blur="none") == pytest.approx((0 + 0 + 100 + 144 + 0) / 5)
    # the true float MSE of the same pixels: 10**2, 20**2, 16**2
    assert mse_255(pred, true) == pytest.approx((100 + 400 + 256) / 5)


def test_paper_protocol_blur_is_opencvs_5x5_kernel_by_hand():
    imp = np.zeros((9, 9))
    imp[4, 4] = 1.0  # normalises to a single 255 pixel
    # OpenCV GaussianBlur((5,5), 0) = outer([1,4,6,4,1])/256; 255*w/256 rounded:
    # w=36 -> 35.86 -> 36, 24 -> 24, 16 -> 16, 6 -> 6, 4 -> 4, 1 -> 1
    expected = np.outer([1, 4, 6, 4, 1], [1, 4, 6, 4, 1])
    blurred = gaussian_blur5_u8((imp * 255).astype(np.uint8))
    assert blurred[2:7, 2:7].tolist() == expected.tolist()
    assert blurred.sum() == expected.sum()  # nothing outside the 5x5
    # prediction blurred, truth not: centre 36 - 255 -> 37, 37**2 = 1369 -> 89;
    # the rest v**2 mod 256: 4x24 -> 64, 4x16 -> 0, 4x6 -> 36, 8x4 -> 16, 4x1 -> 1
    total = 89 + 4 * 64 + 4 * 0 + 4 * 36 + 8 * 16 + 4 * 1
    assert total == 621
    assert mse_paper_protocol(imp, imp) == pytest.approx(621 / 81)
    assert mse_paper_protocol(imp, imp, blur="both") == 0


def _hline(rows, shape=(32, 32)):
    m = np.zeros(shape, bool)
    m[list(rows), 4:28] = True
    return m


def test_stroke_scores_with_tolerance_and_empty_cases():
    true, pred = _hline([10]), _hline([12])  # the same line, 2 px lower
    assert stroke_scores(pred, true, 3) == {"precision": 1.0, "recall": 1.0, "f1": 1.0}
    assert stroke_scores(pred, true, 2)["f1"] == 1.0  # within means <=
    assert stroke_scores(pred, true, 1)["f1"] == 0.0
    # 3 px wide strokes 2 px apart, tolerance 1: rows 12,13 of 12..14 are within 1 of 10..12,
    # and rows 11,12 of 10..12 within 1 of 12..14 -> 2/3 each
    s = stroke_scores(_hline([12, 13, 14]), _hline([10, 11, 12]), 1)
    assert s["precision"] == pytest.approx(2 / 3) and s["recall"] == pytest.approx(2 / 3)
    assert s["f1"] == pytest.approx(2 / 3)
    empty = np.zeros((32, 32), bool)
    assert stroke_scores(empty, empty, 3) == {"precision": 1.0, "recall": 1.0, "f1": 1.0}
    assert stroke_scores(empty, true, 3) == {"precision": 0.0, "recall": 0.0, "f1": 0.0}
    assert stroke_scores(pred, empty, 3) == {"precision": 0.0, "recall": 0.0, "f1": 0.0}


def test_band_agreement_of_inverted_and_identical_dem(patch):
    true_m, pred01, topo, _ = patch
    assert band_agreement(true_m, topo) == 1.0
    assert band_agreement(pred01, topo) == 1.0
    assert band_agreement(-true_m, topo) < 0.5
    unbanded = topo.copy()
    unbanded[..., 1] = 0
    assert math.isnan(band_agreement(true_m, unbanded))


def test_sketch_fidelity_drops_for_another_terrain(patch):
    true_m, _, topo, px = patch
    other = read_dem(SRTM).window(0, 0, 128, 128)
    s = sketch_fidelity(other.elevation, topo, px)
    assert s["f1"] < 0.9
    assert set(s) == {"ridge_precision", "ridge_recall", "ridge_f1", "valley_precision",
                      "valley_recall", "valley_f1", "f1"}


def test_summarise_bootstrap_interval():
    rng = np.random.default_rng(1)
    small = summarise(rng.normal(5, 1, 20))
    large = summarise(rng.normal(5, 1, 2000))
    for s in (small, large):
        assert s["ci_low"] <= s["mean"] <= s["ci_high"]
    assert small["n"] == 20 and large["n"] == 2000
    assert large["ci_high"] - large["ci_low"] < small["ci_high"] - small["ci_low"]
    vals = rng.normal(0, 1, 50)
    assert summarise(vals, seed=3) == summarise(vals, seed=3)
    assert summarise(vals, seed=3)["ci_low"] != summarise(vals, seed=4)["ci_low"]
    assert summarise([1.0, np.nan, 3.0])["n"] == 2
    assert summarise([2.0, 4.0, 9.0])["median"] == 4.0


def test_summarise_table_over_numeric_keys():
    rows = [{"name": "a", "rmse_m": 1.0, "ok": True, "f1": 0.5},
            {"name": "b", "rmse_m": 3.0, "ok": False, "f1": float("nan")}]
    table = summarise_table(rows, n_boot=200)
    assert list(table) == ["rmse_m", "f1"]
    assert table["rmse_m"]["mean"] == 2.0 and table["rmse_m"]["n"] == 2
    assert table["f1"]["n"] == 1


# ---------------------------------------------------------------- obedience, roughness, stage 1

def _field_with_stroke(kind: str, size: int = 64):
    """A plain one-band map with a straight stroke down the middle, and a terrain that
    rises (ridge) or sinks (valley) along it."""
    from terrasketch.sketch.encoding import encode_map
    stroke = np.zeros((size, size), bool)
    stroke[8:-8, size // 2 - 1:size // 2 + 1] = True
    bands = np.full((size, size), 1, np.int8)
    empty = np.zeros_like(stroke)
    topo = encode_map(bands, stroke, empty) if kind == "ridge" else encode_map(bands, empty, stroke)
    x = np.abs(np.arange(size) - (size / 2 - 0.5))
    bump = np.exp(-x ** 2 / 18.0)[None, :].repeat(size, 0)
    return topo, (bump if kind == "ridge" else -bump), stroke


@pytest.mark.parametrize("kind", ["ridge", "valley"])
def test_stroke_obedience_on_a_raised_and_a_sunk_stroke(kind):
    from terrasketch.evaluate.metrics import stroke_obedience
    topo, terrain, _ = _field_with_stroke(kind)
    good = stroke_obedience(terrain, topo)
    bad = stroke_obedience(-terrain, topo)
    for rule in ("one_band", "all"):
        assert good[f"{kind}_share_{rule}"] == 1.0 and good[f"{kind}_contrast_{rule}"] > 0.3
        assert bad[f"{kind}_share_{rule}"] == 0.0 and bad[f"{kind}_contrast_{rule}"] < -0.3
    other = "valley" if kind == "ridge" else "ridge"
    assert math.isnan(good[f"{other}_share_all"])   # no such strokes: the patch does not count


def test_one_band_rule_skips_strokes_on_a_band_edge():
    from terrasketch.evaluate.metrics import one_band_pixels
    from terrasketch.sketch.encoding import encode_map
    bands = np.zeros((40, 40), np.int8)
    bands[:, 20:] = 2
    keep = one_band_pixels(encode_map(bands, np.zeros((40, 40), bool), np.zeros((40, 40), bool)))
    assert not keep[:, 14:26].any() and keep[:, :14].all() and keep[:, 26:].all()


def test_roughness_of_planes_and_noise(patch):
    from terrasketch.evaluate.metrics import roughness
    yy, xx = np.mgrid[:64, :64]
    assert roughness(0.3 * xx + 0.1 * yy) == pytest.approx(0.0, abs=1e-12)
    rng = np.random.default_rng(0)
    assert roughness(rng.random((64, 64))) > 10 * roughness(patch[1])   # noise is rough, terrain is not
    assert 0 < roughness(patch[1]) < 0.2


def test_reconstruction_scores(patch):
    from terrasketch.evaluate.metrics import reconstruction_scores
    topo = patch[2]
    same = reconstruction_scores(topo, topo)
    assert same["band_accuracy"] == 1.0 and same["ridge_f1"] == 1.0 and same["valley_f1"] == 1.0
    assert sum(same[f"band_{k}_pixels"] for k in range(4)) == topo.shape[0] * topo.shape[1]
    shifted = np.roll(topo, 3, axis=1)   # strokes 3 px off: outside the 2 px tolerance
    worse = reconstruction_scores(shifted, topo)
    assert worse["band_accuracy"] < 1.0 and worse["ridge_f1"] < 0.9


def test_band_agreement_follows_the_bands_drawn():
    from terrasketch.sketch.encoding import encode_map
    h = np.linspace(0, 1, 64)[None, :].repeat(8, 0)
    none = np.zeros(h.shape, bool)
    two = encode_map(np.where(h < 0.5, 1, 2).astype(np.int8), none, none)   # two adjacent greens
    assert band_agreement(h, two) == 1.0
    assert math.isnan(band_agreement(h, encode_map(np.ones(h.shape, np.int8), none, none)))
