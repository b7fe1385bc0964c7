import numpy as np
import pytest
from scipy import ndimage

from terrasketch.geo import Dem, read_dem
from terrasketch.geo.windows import centre_square, resize_dem
from terrasketch.sketch import (
    BAND,
    RIDGE,
    VALLEY,
    band_index,
    band_levels,
    decode_bands,
    extract_map,
    ridge_valley_lines,
)


def test_band_levels_follow_the_authors_samples():
    assert band_levels(4).tolist() == [63, 127, 191, 255]
    assert band_levels(2).tolist() == [127, 255]
    with pytest.raises(ValueError):
        band_levels(1)


def test_bands_cut_normalised_height_into_equal_intervals():
    ramp = np.tile(np.linspace(100, 900, 400, dtype=np.float32), (10, 1))
    dem = Dem.from_array(ramp, pixel_size=30)
    m = extract_map(dem, bands=4)
    g = m[..., BAND]
    assert set(np.unique(g).tolist()) == {63, 127, 191, 255}
    counts = np.array([(g == v).sum() for v in (63, 127, 191, 255)])
    assert np.all(np.abs(counts - counts.mean()) <= 10)  # 4 equal intervals of a linear ramp
    assert (np.diff(g[0].astype(int)) >= 0).all()  # lowest darkest
    assert decode_bands(g).tolist() == band_index(dem.elevation, dem.valid).tolist()


def test_decode_tolerates_antialiased_drawing():
    g = np.array([[60, 70, 125, 200, 250, 10]], np.uint8)
    assert decode_bands(g).tolist() == [[0, 0, 1, 2, 3, -1]]


def _painted(m: np.ndarray, antialiased: bool = False) -> np.ndarray:
    """A map with its strokes painted over the green, as image editors and the paper's own
    tool paint: pure red / blue (green 0 under a stroke), optionally with soft edges."""
    r, v = m[..., RIDGE] > 0, m[..., VALLEY] > 0
    if not antialiased:
        out = m.copy()
        out[r | v, BAND] = 0
        return out
    cr, cv = (np.clip(1.6 * ndimage.gaussian_filter(s.astype(np.float32), 0.7), 0, 1) for s in (r, v))
    g = m[..., BAND] * (1 - np.maximum(cr, cv))
    return np.round(np.stack([255 * cr, g, 255 * cv], -1)).astype(np.uint8)


@pytest.mark.parametrize("antialiased", [False, True])
def test_strokes_painted_over_the_bands_keep_the_band_they_were_drawn_on(antialiased):
    from terrasketch.app.context import Samples
    from terrasketch.sketch.drawing import TOUCHED, load_map
    for m in Samples().maps[:8]:
        assert np.array_equal(load_map(m), m)   # the encoding: untouched
        painted = _painted(m, antialiased)
        loaded = load_map(painted)
        touched = (painted[..., RIDGE] > TOUCHED) | (painted[..., VALLEY] > TOUCHED)
        got, want = decode_bands(loaded[..., BAND]), decode_bands(m[..., BAND])
        assert np.array_equal(got[~touched], want[~touched])
        assert (got[touched] >= 0).all() and (got[touched] == want[touched]).mean() >= 0.8
        assert np.array_equal(loaded[..., [RIDGE, VALLEY]], painted[..., [RIDGE, VALLEY]])
        before = decode_bands(painted[..., BAND])   # as painted, most of a stroke is in no band or the wrong one
        assert (before[touched] == want[touched]).mean() < 0.5


def test_a_stroke_painted_on_black_stays_on_black():
    from terrasketch.sketch.drawing import load_map
    m = np.zeros((64, 64, 3), np.uint8)
    m[:, 32:, BAND] = 191
    m[10:50, 10:13, RIDGE] = 255    # on the unpainted half
    m[10:50, 45:48] = (0, 0, 255)   # painted over the band: pure blue, green 0
    out = load_map(m)
    assert (out[10:50, 10:13, BAND] == 0).all() and (out[10:50, 45:48, BAND] == 191).all()


def test_a_drawing_on_a_white_canvas_is_refused_saying_what_to_paint():
    from terrasketch.errors import TerrasketchError
    from terrasketch.sketch.drawing import load_map
    m = np.full((64, 64, 3), 255, np.uint8)
    m[16:48, 16:48] = (0, 127, 0)
    with pytest.raises(TerrasketchError, match=r"75% of its pixels are white.*paint unpainted ground black"):
        load_map(m)


def _valley(n=128, inverted=False):
    """A V-shaped valley along column c, its floor sloping down towards row n-1."""
    yy, xx = np.mgrid[:n, :n].astype(np.float32)
    c = n // 2
    z = 10 * np.abs(xx - c) + 2 * (n - yy)
    return Dem.from_array(-z if inverted else z, pixel_size=30), c


@pytest.mark.parametrize("n", [128, 256])
def test_v_valley_gets_a_valley_line_on_its_floor_and_none_on_flanks(n):
    dem, c = _valley(n)
    ridges, valleys = ridge_valley_lines(dem)
    cols = np.nonzero(valleys)[1]
    assert cols.size and np.all(np.abs(cols - c) <= 2)  # stroke half-width
    floor_rows = np.unique(np.nonzero(valleys[:, c])[0])
    assert floor_rows.size > 0.6 * n  # most of the floor carries the line
    assert not ridges[:, c - 3:c + 4].any()  # no ridge along the valley floor


@pytest.mark.parametrize("n", [128, 256])
def test_ridge_gets_a_ridge_line_on_its_crest(n):
    dem, c = _valley(n, inverted=True)
    ridges, valleys = ridge_valley_lines(dem)
    cols = np.nonzero(ridges)[1]
    assert cols.size and np.all(np.abs(cols - c) <= 2)
    assert np.unique(np.nonzero(ridges[:, c])[0]).size > 0.6 * n
    assert not valleys[:, c - 3:c + 4].any()


def test_real_mountain_coverage_thin_lines_no_specks(srtm_path):
    dem = read_dem(srtm_path).window(0, 64, 256, 256)  # Mt Tamalpais, mostly land
    dem = Dem.from_array(np.where(dem.valid, dem.elevation, np.nanmin(dem.elevation)),
                         transform=dem.transform, crs=dem.crs)
    m = extract_map(dem)
    for ch in (RIDGE, VALLEY):
        stroke = m[..., ch] > 0
        assert set(np.unique(m[..., ch]).tolist()) <= {0, 255}
        assert 0.005 < stroke.mean() < 0.06
        labels, n = ndimage.label(stroke, np.ones((3, 3)))
        sizes = np.bincount(labels.ravel())[1:]
        assert sizes.min() >= 256 / 4  # no specks shorter than sqrt(N)/4
        # thin: eroding by the stroke's half width leaves (almost) nothing
        assert ndimage.binary_erosion(stroke, np.ones((5, 5))).mean() < 0.002


def test_same_terrain_same_strokes_at_any_pixel_count(srtm_path):
    dem = read_dem(srtm_path).window(0, 64, 256, 256)
    dem = Dem.from_array(np.where(dem.valid, dem.elevation, np.nanmin(dem.elevation)),
                         transform=dem.transform, crs=dem.crs)
    smooth = Dem.from_array(ndimage.gaussian_filter(dem.elevation, 1.0), transform=dem.transform,
                            crs=dem.crs)
    big = extract_map(smooth)
    small = extract_map(resize_dem(smooth, 128, 128))
    for ch in (RIDGE, VALLEY):
        a = big[..., ch].reshape(128, 2, 128, 2).max(axis=(1, 3)) > 0  # 256 -> 128
        b = small[..., ch] > 0
        near_b = ndimage.binary_dilation(b, iterations=3)
        near_a = ndimage.binary_dilation(a, iterations=3)
        precision, recall = (a & near_b).sum() / a.sum(), (b & near_a).sum() / b.sum()
        assert precision > 0.6 and recall > 0.6, (ch, precision, recall)
        assert 0.5 < a.mean() / b.mean() < 2


def test_invalid_pixels_are_black(srtm_path):
    dem = centre_square(read_dem(srtm_path))
    m = extract_map(dem)
    assert (m[~dem.valid] == 0).all() and (m[dem.valid, BAND] > 0).all()


@pytest.mark.parametrize("bands", [2, 4])
def test_a_map_at_its_own_size_has_every_green_snapped_to_its_bands_level(bands):
    """``resize_map`` (what the model reads a map through) snaps each green value to the level
    of the band ``decode_bands`` gives it, 0 where that is unset, and draws the strokes 255 on
    0; a float map's out-of-range greens belong to the nearest end."""
    from terrasketch.sketch.drawing import resize_map
    g = np.tile(np.arange(256, dtype=np.uint8), (6, 1))
    topo = np.zeros((6, 256, 3), np.uint8)
    topo[..., BAND] = g
    topo[3, 10:200, RIDGE] = 255
    out = resize_map(topo, (6, 256), bands, stroke_width=1)
    idx = decode_bands(g, bands)
    assert np.array_equal(out[..., BAND], np.where(idx >= 0, band_levels(bands)[np.maximum(idx, 0)], 0))
    assert set(np.unique(out[..., RIDGE]).tolist()) == {0, 255} and (out[3, 12:198, RIDGE] == 255).all()
    assert not out[..., VALLEY].any()
    wide = topo.astype(np.float32)
    wide[0, :3, BAND] = [-40.0, 300.0, 1e4]
    snapped = resize_map(wide, (6, 256), bands, stroke_width=1)[0, :3, BAND]
    assert snapped.tolist() == [0, band_levels(bands)[-1], band_levels(bands)[-1]]
