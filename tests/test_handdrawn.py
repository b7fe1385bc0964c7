"""Classical surfaces, hand-drawn perturbations, augmentation and the hand-drawn protocol."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import ndimage

from terrasketch.data.augment import AugmentParams, SketchDataset, augment_pair
from terrasketch.data.store import DatasetStore
from terrasketch.evaluate.metrics import minmax01
from terrasketch.sketch import handdrawn as hd
from terrasketch.sketch.contour import (
    CARVE_REACH,
    GROUND_CAP,
    band_blur_surface,
    band_boundaries,
    band_edge_distance,
    carve_reach,
    carve_strokes,
    carved_surface,
    contour_fraction,
    contour_surface,
    distance_to,
    ground_fraction,
    stroke_distances,
    stroke_ground,
)
from terrasketch.sketch.encoding import BAND, RIDGE, VALLEY, band_index, decode_bands


@pytest.fixture(scope="module")
def real(tiny_dataset):
    store = DatasetStore(tiny_dataset)
    topo, elev = store.pair(store.records("train")[0])
    return topo, minmax01(elev).astype(np.float32)


def test_contour_surface_keeps_every_pixel_in_its_band(real):
    topo, _ = real
    b = decode_bands(topo[..., BAND])
    for surface in (contour_surface(b, 4),
                    carved_surface(b, topo[..., RIDGE] > 0, topo[..., VALLEY] > 0, 4, 2.0)):
        assert surface.dtype == np.float32
        assert ((surface >= b / 4 - 1e-6) & (surface <= (b + 1) / 4 + 1e-6)).all()
    f = contour_fraction(b, 4)
    assert f.min() >= 0 and f.max() <= 1 and f.std() > 0.1
    assert (contour_fraction(np.full((16, 16), 2, np.int8), 4) == 0.5).all()   # one band: mid-band


def test_contour_fraction_matches_its_definition(real):
    # d_lo / (d_lo + d_hi), each pixel's distances to the nearest lower / higher band, for the
    # middle bands (the transforms are shared across each boundary)
    topo, _ = real
    b = decode_bands(topo[..., BAND])
    f = contour_fraction(b, 4)
    for band in (1, 2):
        region = b == band
        lo, hi = distance_to(b < band)[region], distance_to(b > band)[region]
        np.testing.assert_allclose(f[region], lo / np.maximum(lo + hi, 1e-9), atol=1e-6)


def _top_and_bottom(b, far_end):
    """Per end band (the top, 3, and the bottom, 0): its pixels, their distance to the other
    bands, their region's label, and each region's farthest distance (the whole band's under
    "map"), computed directly."""
    for band, other in ((3, b < 3), (0, b > 0)):
        region = b == band
        d = distance_to(other)
        labels, n = ndimage.label(region)
        top = (np.full(n + 1, d[region].max()) if far_end == "map"
               else ndimage.maximum(d, labels, np.arange(n + 1)))
        yield band, region, d, labels, top


@pytest.mark.parametrize("far_end", ["map", "region"])
def test_the_top_and_bottom_bands_reach_their_edge_at_the_far_end(real, far_end):
    # the top band: d_lo over the distance from the band below to the far end, the farthest
    # top-band pixel in the whole map ("map") or in the pixel's own region ("region");
    # the bottom band the same way down
    topo, _ = real
    b = decode_bands(topo[..., BAND])
    f = contour_fraction(b, 4, far_end=far_end)
    for band, region, d, labels, far in _top_and_bottom(b, far_end):
        t = d[region] / far[labels[region]]
        np.testing.assert_allclose(f[region], t if band == 3 else 1 - t, atol=1e-6)
    # a wide hill and a one-pixel island of the top band: under "map" the island barely rises
    # into it, under "region" it peaks at the band's top as the hill does
    plain = np.zeros((64, 64), np.int8)
    plain[8:40, 8:40] = 3
    plain[55, 55] = 3
    f = contour_fraction(plain, 4, far_end=far_end)
    assert f[8:40, 8:40].max() == pytest.approx(1.0)
    assert f[55, 55] == (pytest.approx(1.0) if far_end == "region" else pytest.approx(1 / 16))
    with pytest.raises(ValueError, match="far_end"):
        contour_fraction(plain, 4, far_end="nowhere")


@pytest.mark.parametrize("far_end", ["map", "region"])
def test_a_far_step_rounds_each_far_end_up_and_keeps_it_where_an_edit_moves_the_farthest_pixel(real, far_end):
    # as without it, each far end at the power of the step at or above the farthest pixel's
    # distance: a region peaks at most that factor short of its band's top, the middle bands
    # as before
    from terrasketch.sketch.contour import far_distance
    topo, _ = real
    b = decode_bands(topo[..., BAND])
    q = 1.1
    f0, f = contour_fraction(b, 4, far_end=far_end), contour_fraction(b, 4, far_end=far_end, far_step=q)
    for band, region, d, labels, top in _top_and_bottom(b, far_end):
        far = far_distance(top, q)
        assert np.all((far >= top) & (far <= q * top + 1e-9))
        t = d[region] / far[labels[region]]
        np.testing.assert_allclose(f[region], t if band == 3 else 1 - t, atol=1e-6)
        peak = f[region].max() if band == 3 else 1 - f[region].min()
        assert 1 / q - 1e-6 <= peak <= 1 + 1e-6
    middle = (b == 1) | (b == 2)
    np.testing.assert_array_equal(f[middle], f0[middle])
    assert np.array_equal(contour_fraction(b, 4, far_end=far_end, far_step=1.0), f0)
    # a hill of the top band; a few pixels of its foot repainted: the farthest pixel moves a
    # fraction of a pixel, which, exact, moves the whole hill's fraction; rounded up, the far
    # end stays, and only the pixels whose own distance to the foot changed move
    plain = np.ones((160, 160), np.int8)
    plain[20:140, 20:140] = 3
    edited = plain.copy()
    edited[20:24, 76:84] = 1                      # a notch in the middle of one side
    hill = (plain == 3) & (edited == 3)
    nearer = distance_to(edited < 3) != distance_to(plain < 3)
    for step in (1.0, q):
        a = contour_fraction(plain, 4, far_end=far_end, far_step=step)
        e = contour_fraction(edited, 4, far_end=far_end, far_step=step)
        moved = hill & (a != e)
        if step == 1.0:
            assert moved.sum() > 0.9 * hill.sum()
        else:
            assert moved.any() and not (moved & ~nearer).any() and moved.sum() < 0.25 * hill.sum()
    with pytest.raises(ValueError, match="far_step"):
        contour_fraction(plain, 4, far_step=0.5)


def test_a_far_reach_stops_only_the_small_regions_of_the_top_and_bottom_bands_short(real):
    # each region reaches its edge over its own far end or far_reach px per 128 px of the
    # map's side, whichever is longer: wide regions as under "region", islands part-way
    topo, _ = real
    b = decode_bands(topo[..., BAND])
    f0, f = contour_fraction(b, 4), contour_fraction(b, 4, far_reach=3.0)
    least = 3.0 * b.shape[0] / 128      # a square map
    for band, other in ((3, b < 3), (0, b > 0)):
        region = b == band
        d = distance_to(other)
        labels, n = ndimage.label(region)
        far = np.maximum(ndimage.maximum(d, labels, np.arange(n + 1)), least)
        t = d[region] / far[labels[region]]
        np.testing.assert_allclose(f[region], t if band == 3 else 1 - t, atol=1e-6)
        wide = region & (far[labels] > least)
        assert wide.any() and (region & ~wide).any()
        np.testing.assert_array_equal(f[wide], f0[wide])
    middle = (b == 1) | (b == 2)
    np.testing.assert_array_equal(f[middle], f0[middle])
    # a wide hill, a 3 px island of the top band and a 3 px pit of the bottom band, drawn at
    # 128 px and four times larger: the island and the pit stop part-way into their band, at
    # nearly the same place (the pixels' centres are half a pixel further in at 128 px)
    plain = np.ones((128, 128), np.int8)
    plain[10:60, 10:60] = 2
    plain[100:103, 100:103] = 2
    plain[100:103, 20:23] = 0
    plain[:, 120:] = 0
    big = np.kron(plain, np.ones((4, 4), np.int8))
    for m, scale in ((plain, 1), (big, 4)):
        f = contour_fraction(m, 4, far_reach=3.0)
        assert f[10 * scale:60 * scale, 10 * scale:60 * scale].max() == pytest.approx(1.0)
        assert f[:, 120 * scale:].min() == pytest.approx(0.0)
        island = f[100 * scale:103 * scale, 100 * scale:103 * scale].max()
        pit = f[100 * scale:103 * scale, 20 * scale:23 * scale].min()
        assert 0.45 <= island <= 0.7 and 0.3 <= pit <= 0.55, (scale, island, pit)
    assert contour_fraction(plain, 4)[101, 101] == pytest.approx(1.0)   # 0: all the way, as "region"
    with pytest.raises(ValueError, match="far_reach"):
        contour_fraction(plain, 4, far_reach=-1.0)


def test_distance_transforms_are_reused_only_where_their_masks_are_unchanged(real):
    topo, _ = real
    b = decode_bands(topo[..., BAND])
    ridges, valleys = topo[..., RIDGE] > 0, topo[..., VALLEY] > 0
    before, strokes = band_boundaries(b), stroke_distances(ridges, valleys)
    edited = b.copy()
    edited[5:12, 5:20] = 3                      # paint the top band: the boundaries below it move too
    edited2 = b.copy()
    edited2[b == 3] = 2                         # one boundary gone, the others as they were
    for new in (edited, edited2):
        reused = band_boundaries(new, before, b)
        fresh = band_boundaries(new)
        assert reused.keys() == fresh.keys()
        for c in fresh:
            np.testing.assert_array_equal(reused[c], fresh[c])
        np.testing.assert_array_equal(contour_fraction(new, 4, reused), contour_fraction(new, 4))
    kept = band_boundaries(edited2, before, b)
    assert all(kept[c] is before[c] for c in kept)   # only boundary 3 changed, and it is gone
    more = ridges.copy()
    more[30, 10:30] = True
    d = stroke_distances(more, valleys, strokes)
    assert d["valleys"] is strokes["valleys"] and d["ridges"] is not strokes["ridges"]
    np.testing.assert_array_equal(carve_strokes(contour_fraction(b, 4), more, valleys, 2.0, distances=d),
                                  carve_strokes(contour_fraction(b, 4), more, valleys, 2.0))


def test_capped_stroke_distances_are_redone_only_around_an_edit_and_carve_the_same(real):
    """With a cap past the carving's reach, a stroke edit (added, erased, at the edge, all
    gone) redoes its distances around the edit only, to exactly the capped whole transform,
    and the carving is the uncapped one, bit for bit."""
    from terrasketch.sketch.contour import _capped_update
    topo, _ = real
    b = decode_bands(topo[..., BAND])
    ridges, valleys = topo[..., RIDGE] > 0, topo[..., VALLEY] > 0
    width = 1.0                                  # the 64 px fixture: a crop is a small part of it
    cap = carve_reach(width) + 1.0
    before = stroke_distances(ridges, valleys, cap=cap)
    assert before["ridges"][1].max() == np.float32(cap)
    added, erased, edge = ridges.copy(), ridges.copy(), ridges.copy()
    added[30, 10:24] = True
    ys, xs = np.nonzero(ridges)
    erased[max(0, ys[0] - 3):ys[0] + 4, max(0, xs[0] - 3):xs[0] + 4] = False
    edge[-2:, :12] = True
    f = contour_fraction(b, 4)
    for new in (added, erased, edge):
        assert not np.array_equal(new, ridges)
        assert _capped_update(ridges != new, before["ridges"][1], new, cap) is not None   # the region path
        got = stroke_distances(new, valleys, before, cap=cap)
        assert got["valleys"] is before["valleys"]
        np.testing.assert_array_equal(got["ridges"][1], np.minimum(distance_to(new), np.float32(cap)))
        np.testing.assert_array_equal(np.stack(carve_strokes(f, new, valleys, width, with_weight=True, distances=got)),
                                      np.stack(carve_strokes(f, new, valleys, width, with_weight=True)))
    assert stroke_distances(np.zeros_like(ridges), valleys, before, cap=cap)["ridges"][1] is None
    wide = ridges.copy()
    wide[4:60, 4:60] = ~wide[4:60, 4:60]      # most of the map: one whole transform
    assert _capped_update(ridges != wide, before["ridges"][1], wide, cap) is None
    np.testing.assert_array_equal(stroke_distances(wide, valleys, before, cap=cap)["ridges"][1],
                                  np.minimum(distance_to(wide), np.float32(cap)))


def test_smoothed_stroke_distances_are_redone_around_an_edit_to_what_the_whole_map_gives():
    """Smoothed and capped, a stroke edit redoes the distances around the edit only; up to the
    cap they are what smoothing the whole map's exact distances gives, past it both are over
    the cap, and the carving and its weight (made of them) are the same bit for bit."""
    from terrasketch.sketch.contour import _capped_update, smoothed_distance
    n, width, smooth = 256, 3.0, 1.5
    cap = carve_reach(width) + 1.0
    ridges = np.zeros((n, n), bool)
    t = np.arange(20, 236)
    ridges[np.round(128 + 40 * np.sin(t / 30)).astype(int), t] = True
    valleys = np.zeros((n, n), bool)
    valleys[t, np.round(60 + t * np.tan(np.deg2rad(12))).astype(int)] = True
    before = stroke_distances(ridges, valleys, smooth=smooth, cap=cap)
    assert before["ridges"][2] is not None and before["ridges"][2].max() > cap
    added, erased, edge = ridges.copy(), ridges.copy(), ridges.copy()
    k = np.arange(40, 90)
    added[k, k // 2 + 20] = True
    erased[:, 100:118] = False
    edge[-2:, 200:230] = True
    f = np.full((n, n), 0.4, np.float32)
    for new in (added, erased, edge):
        raw_cap = cap + 2 * 6 + 1                               # smooth_reach(1.5) = 6
        assert _capped_update(ridges != new, before["ridges"][2], new, raw_cap) is not None   # the region path
        got = stroke_distances(new, valleys, before, smooth=smooth, cap=cap)
        assert got["valleys"] is before["valleys"]
        whole = smoothed_distance(distance_to(new), smooth)
        c = np.float32(cap)
        np.testing.assert_array_equal(np.minimum(got["ridges"][1], c), np.minimum(whole, c))
        np.testing.assert_array_equal(
            np.stack(carve_strokes(f, new, valleys, width, with_weight=True, distances=got)),
            np.stack(carve_strokes(f, new, valleys, width, with_weight=True, smooth=smooth)))


def test_a_rule_with_a_smoothed_lock_gives_the_distances_separate_transforms_give():
    """GuideRule.distances with an exact carving and a smoothed lock, capped (live edits, over
    a sequence of edits that reuse what was made) or not (where the lock is made of the
    carving's own transforms): the carving's and the lock's distances are the ones separate
    transforms give, bit for bit."""
    from terrasketch.kinds.spatial import GuideRule
    n = 256
    rule = GuideRule(carve=3.0, ground_reach=80.0, lock_smooth=1.25, lock_hold=0.1)
    cap = rule.distance_cap
    ridges, valleys = np.zeros((n, n), bool), np.zeros((n, n), bool)
    t = np.arange(20, 236)
    ridges[np.round(128 + 40 * np.sin(t / 30)).astype(int), t] = True
    valleys[t, np.round(60 + t * np.tan(np.deg2rad(12))).astype(int)] = True
    pair = None
    for step in range(4):
        ridges, valleys = ridges.copy(), valleys.copy()   # a new decode each time, as in the edit cache
        if step == 1:
            ridges[np.arange(40, 90), np.arange(40, 90) // 2 + 20] = True
        if step == 2:
            valleys[:, 100:118] = False
        pair = rule.distances(ridges, valleys, pair, cap=cap)
        dist, lock = pair
        carving = stroke_distances(ridges, valleys, cap=cap)
        smoothed = stroke_distances(ridges, valleys, smooth=1.25, cap=cap)
        for k in ("ridges", "valleys"):
            np.testing.assert_array_equal(dist[k][1], carving[k][1])
            np.testing.assert_array_equal(lock[k][1], smoothed[k][1])
    whole, whole_lock = rule.distances(ridges, valleys)
    for k in ("ridges", "valleys"):
        np.testing.assert_array_equal(whole[k][1], distance_to(ridges if k == "ridges" else valleys))
        np.testing.assert_array_equal(whole_lock[k][1], stroke_distances(ridges, valleys, smooth=1.25)[k][1])


def test_band_boundaries_are_redone_around_an_edit_to_the_whole_transform():
    """A repainted patch of bands redoes each boundary's distances around it only, and they
    equal the whole transform bit for bit: patches small and large, at the map's edges,
    making islands, and ties where a pixel is as far from the edit as from its old nearest
    pixel across (float32 distances compared with slack). An edit over most of the map takes
    one whole transform."""
    from PIL import Image, ImageDraw

    from terrasketch.app.context import Samples
    from terrasketch.sketch.contour import _across, _across_update
    rng = np.random.default_rng(5)
    local = 0
    for i in range(12):
        size = (256, 512)[i % 2]
        b = decode_bands(Samples().maps[i][..., BAND])
        b = np.asarray(Image.fromarray(b.astype(np.uint8)).resize((size, size), Image.NEAREST)).astype(np.int8)
        for _ in range(3):
            im = Image.fromarray(b.view(np.uint8).copy())
            p0 = rng.integers(0, size, 2)
            end = p0 + rng.integers(-80, 80, 2)
            ImageDraw.Draw(im).line([tuple(p0.tolist()), tuple(end.tolist())], fill=int(rng.integers(0, 4)),
                                    width=int(rng.choice([1, 3, 8, 30])))
            new = np.asarray(im).astype(np.int8)
            before = band_boundaries(b)
            got = band_boundaries(new, before, b)
            for c, d in band_boundaries(new).items():
                np.testing.assert_array_equal(got[c], d)
                above, old = new >= c, b >= c
                if c in before and (above != old).any():
                    redone = _across_update(above, above != old, before[c])
                    if redone is not None:                 # at every size, not only through band_boundaries
                        np.testing.assert_array_equal(redone, d)
                        local += 1
            b = new
    assert local >= 20
    b = decode_bands(Samples().maps[0][..., BAND])
    flipped = b.copy()
    flipped[8:120, 8:120] = 3 - flipped[8:120, 8:120]
    assert _across_update(flipped >= 2, (flipped >= 2) != (b >= 2), _across(b >= 2)) is None



def test_the_contour_of_a_large_map_is_made_on_every_other_pixel_and_stays_in_its_bands():
    """Maps longer than COARSE_SIDE get the contour fraction from a grid of every other pixel,
    interpolated back and clipped into each pixel's own band. Pixel for pixel below it
    (the fraction itself, and the nearest other band's distance). On a real map enlarged
    from 128 px, as the app enlarges it, the coarse grid's fraction is within 0.01 of the
    exact one on average and its band-edge distance within 2 px; the interpolation is
    np.interp's, the ends held flat."""
    from PIL import Image

    from terrasketch.app.context import Samples
    from terrasketch.sketch.contour import COARSE_SIDE, ContourBase, _upsample, coarse_step
    assert coarse_step((COARSE_SIDE, 100)) == 1 and coarse_step((100, COARSE_SIDE + 1)) == 2
    b = decode_bands(Samples().maps[3][..., BAND])
    exact = ContourBase(b, 4)
    assert exact.step == 1
    np.testing.assert_array_equal(exact.fraction(b), contour_fraction(b, 4))
    np.testing.assert_array_equal(exact.edge, band_edge_distance(band_boundaries(b)))
    big = np.asarray(Image.fromarray(b.astype(np.uint8)).resize((512, 512), Image.NEAREST)).astype(np.int8)
    fine, coarse = ContourBase(big, 4), ContourBase(big, 4, step=2)
    f = coarse.fraction(big)
    assert f.dtype == np.float32 and f.shape == big.shape and f.min() >= 0 and f.max() <= 1
    assert np.abs(f - fine.fraction(big)).mean() < 0.01
    assert np.abs(coarse.edge - fine.edge).max() < 2.0
    rng = np.random.default_rng(0)
    for n0, n1 in ((64, 64), (67, 61), (1, 5)):
        a = rng.random((-(-n0 // 2), -(-n1 // 2))).astype(np.float32)

        def interp(x, n, axis):
            u = np.clip((np.arange(n) - 1) / 2, 0, x.shape[axis] - 1)
            return np.apply_along_axis(lambda v: np.interp(u, np.arange(x.shape[axis]), v), axis, x)
        got = _upsample(a, 2, (n0, n1))
        assert got.dtype == np.float32 and got.flags.c_contiguous
        np.testing.assert_allclose(got, interp(interp(a.astype(np.float64), n0, 0), n1, 1), atol=1e-6)


def test_a_contour_made_again_after_an_edit_reuses_what_did_not_move_and_equals_one_made_afresh():
    """``ContourBase(new, reuse=old)``: bands repainted where the coarse grid does not see it
    (only the clip into the bands changes: the rest is the old one's), and where it does
    (its boundaries redone around the change); both equal a contour made afresh, bit for bit."""
    from PIL import Image

    from terrasketch.app.context import Samples
    from terrasketch.sketch.contour import ContourBase
    b = decode_bands(Samples().maps[5][..., BAND])
    b = np.asarray(Image.fromarray(b.astype(np.uint8)).resize((640, 640), Image.NEAREST)).astype(np.int8)
    old = ContourBase(b, 4, step=2)
    unseen = b.copy()
    unseen[100, 100:140:2] = (unseen[100, 100:140:2] + 1) % 4     # even rows and columns only
    seen = b.copy()
    seen[200:260, 300:360] = 3
    for new in (unseen, seen):
        again, afresh = ContourBase(new, 4, step=2, reuse=old), ContourBase(new, 4, step=2)
        np.testing.assert_array_equal(again.fraction(new), afresh.fraction(new))
        np.testing.assert_array_equal(again.edge, afresh.edge)
        for c, d in afresh.bounds.items():
            np.testing.assert_array_equal(again.bounds[c], d)
    assert ContourBase(unseen, 4, step=2, reuse=old).surface is old.surface
    assert not np.array_equal(ContourBase(unseen, 4, step=2).fraction(unseen), old.fraction(b))

def test_contour_fraction_of_a_ramp_is_linear():
    b = np.repeat((np.arange(40)[None, :] // 10).astype(np.int8), 5, 0)   # four 10 px bands
    h = contour_surface(b, 4)[2]
    inner = h[10:30]   # the two middle bands interpolate between their edges
    assert np.all(np.diff(inner) > 0)


def test_carving_lowers_valleys_and_raises_ridges():
    t = np.full((32, 32), 0.5, np.float32)
    v = np.zeros((32, 32), bool)
    v[:, 10] = True
    r = np.zeros((32, 32), bool)
    r[:, 22] = True
    c = carve_strokes(t, r, v, 2.0)
    assert c[:, 10].max() < 0.2 and c[:, 22].min() > 0.8 and abs(c[0, 16] - 0.5) < 0.05
    assert c.min() >= 0 and c.max() <= 1
    # the carving stops at CARVE_REACH sigma: nothing changes from there on
    wide = np.zeros((32, 64), bool)
    wide[:, 5] = True
    c, w = carve_strokes(np.full((32, 64), 0.5, np.float32), np.zeros_like(wide), wide, 2.0, with_weight=True)
    far = np.arange(64) - 5 >= CARVE_REACH * 2.0
    assert (w[:, far] == 0).all() and (c[:, far] == 0.5).all() and (w[:, ~far] > 0).all()


def test_the_ground_falls_from_the_ridges_to_the_valleys_within_its_cap():
    n = 160
    r, v = np.zeros((n, n), bool), np.zeros((n, n), bool)
    r[:, 20] = True
    v[:, 50] = True
    s = stroke_ground(stroke_distances(r, v), (n, n))
    assert s.dtype == np.float32
    assert (s[:, 20] == 1).all() and (s[:, 50] == 0).all()
    row = s[0]
    assert np.all(np.diff(row[20:51]) < 0)                         # down from the ridge to the valley
    assert row[35] == pytest.approx(0.5)                           # half-way: half-way up
    assert row[50 + 10] == pytest.approx(10 / (10 + 40))           # past the valley both distances count
    assert np.allclose(row[50 + int(GROUND_CAP) + 20:], 0.5)       # both capped: level ground
    # a lone valley: the ground rises from it to 0.5 at the cap; a lone ridge falls to it
    lone = stroke_ground(stroke_distances(np.zeros_like(v), v), (n, n))[0]
    assert lone[50] == 0 and lone[50 + 20] == pytest.approx(20 / 60) and lone[50 + 45] == pytest.approx(0.5)
    none = stroke_ground(stroke_distances(np.zeros_like(v), np.zeros_like(v)), (n, n))
    assert (none == 0.5).all()
    # a pixel drawn as both (decoded maps can have it) is half-way, not undefined
    both = stroke_ground(stroke_distances(r, r), (n, n))
    assert np.isfinite(both).all() and (both[:, 20] == 0.5).all()


def test_the_ground_takes_over_from_the_bands_only_away_from_their_edges(real):
    topo, _ = real
    b = decode_bands(topo[..., BAND])
    r, v = topo[..., RIDGE] > 0, topo[..., VALLEY] > 0
    bounds, dist = band_boundaries(b), stroke_distances(r, v)
    t = contour_fraction(b, 4, bounds)
    edge = band_edge_distance(bounds)
    g = ground_fraction(t, edge, dist, 6.0)
    # the distance to the nearest other band, against its definition (a pixel's own band out)
    want = np.full(b.shape, np.inf)
    for k in np.unique(b):
        want = np.where(b == k, np.minimum(want, distance_to(b != k)), want)
    assert np.allclose(edge, want)
    s = stroke_ground(dist, b.shape)
    lam = np.minimum(edge / 6.0, 1.0)
    assert np.allclose(g, (1 - lam) * t + lam * s, atol=1e-6)
    assert (edge >= 6).any() and np.allclose(g[edge >= 6], s[edge >= 6])     # far from edges: the ground
    near = edge <= 1                                                           # at an edge: mostly the bands
    assert np.abs(g - t)[near].max() <= np.abs(s - t)[near].max() / 6 + 1e-6
    # a map of one band: the strokes' ground everywhere
    one = np.ones_like(b)
    ob = band_boundaries(one)
    assert band_edge_distance(ob) is None
    assert np.array_equal(ground_fraction(contour_fraction(one, 4, ob), band_edge_distance(ob), dist, 6.0), s)


def test_smoothed_stroke_distances_take_the_staircase_out_of_a_slanted_stroke():
    """A stroke at 10 degrees is a staircase of pixels; 4 px to its side its exact distance
    ripples with the steps, the smoothed one much less, and a straight stroke stays as it was."""
    n = 96
    t = np.arange(-40, 41)
    slanted = np.zeros((n, n), bool)
    slanted[np.round(48 + t * np.tan(np.deg2rad(10))).astype(int), 48 + t] = True
    straight = np.zeros((n, n), bool)
    straight[48, 8:88] = True
    none = np.zeros((n, n), bool)

    def ripple(mask, smooth):
        """The distance's wiggle along a line parallel to the stroke, 4 px to its side."""
        from scipy.ndimage import map_coordinates
        d = stroke_distances(mask, none, smooth=smooth)["ridges"][1]
        a = np.deg2rad(10 if mask is slanted else 0)
        u = np.arange(-25.0, 25.5, 0.5)
        side = map_coordinates(d, [48 + u * np.sin(a) + 4 * np.cos(a), 48 + u * np.cos(a) - 4 * np.sin(a)], order=1)
        return float(np.std((side - np.convolve(side, np.ones(25) / 25, mode="same"))[12:-12])), d
    raw, d0 = ripple(slanted, 0.0)
    smooth, d1 = ripple(slanted, 1.0)
    assert smooth < 0.7 * raw and d1.dtype == np.float32   # ~0.58: a 5.7 px ripple under sigma 1
    np.testing.assert_array_equal(d0, stroke_distances(slanted, none)["ridges"][1])   # 0: the exact transform
    s0, _ = ripple(straight, 1.0)
    assert s0 < 1e-3                                       # nothing to smooth along a straight stroke
    assert stroke_distances(slanted, none, smooth=1.0)["valleys"][1] is None
    # the lock weight alone made of smoothed distances: the carving as with exact ones, the
    # weight as with smoothed ones, and its ripple 4 px out lower than the exact weight's
    f = np.full((n, n), 0.5, np.float32)
    t_exact, w_exact = carve_strokes(f, slanted, none, 3.0, with_weight=True)
    t_smooth, w_smooth = carve_strokes(f, slanted, none, 3.0, with_weight=True, smooth=1.0)
    t_lock, w_lock = carve_strokes(f, slanted, none, 3.0, with_weight=True, lock_smooth=1.0)
    np.testing.assert_array_equal(t_lock, t_exact)
    np.testing.assert_array_equal(w_lock, w_smooth)
    given = stroke_distances(slanted, none, smooth=1.0)
    np.testing.assert_array_equal(np.stack(carve_strokes(f, slanted, none, 3.0, with_weight=True, lock_distances=given)),
                                  np.stack((t_lock, w_lock)))
    a = np.deg2rad(10)
    u = np.arange(-25.0, 25.5, 0.5)

    def side_ripple(w):
        from scipy.ndimage import map_coordinates
        side = map_coordinates(w, [48 + u * np.sin(a) + 4 * np.cos(a), 48 + u * np.cos(a) - 4 * np.sin(a)], order=1)
        return np.std((side - np.convolve(side, np.ones(25) / 25, mode="same"))[12:-12])
    assert side_ripple(w_lock) < 0.7 * side_ripple(w_exact)
    # held: the weight is 1 up to lock_hold px out, and the same fall-off from there
    t_held, w_held = carve_strokes(f, slanted, none, 3.0, with_weight=True, lock_smooth=1.0, lock_hold=0.5)
    np.testing.assert_array_equal(t_held, t_exact)
    dl = given["ridges"][1]
    assert (w_held[dl <= 0.5] == 1).all() and (w_lock[dl > 0] < 1).all()
    out = (dl > 0.5) & (dl < 6.5 * 3.0 + 0.5)
    np.testing.assert_allclose(w_held[out], np.exp(-(dl[out].astype(np.float64) - 0.5) ** 2 / 18.0), rtol=1e-6)
    # made with the distances or without, the carving is the same
    np.testing.assert_array_equal(carve_strokes(f, slanted, none, 3.0, smooth=1.0),
                                  carve_strokes(f, slanted, none, 3.0, distances=stroke_distances(slanted, none, smooth=1.0)))


def test_band_blur_is_stroke_blind_and_smooth(real):
    topo, _ = real
    b = decode_bands(topo[..., BAND])
    s = band_blur_surface(b, 4)
    assert np.abs(np.diff(s, axis=1)).max() < 0.1


def test_rebanding_describes_the_same_dem(real):
    topo, dem01 = real
    for count, offset in ((1, 2), (2, 1), (3, 0), (4, 0)):
        b = hd.reband(dem01, 4, count, offset)
        assert b.min() >= offset and b.max() <= offset + count - 1
        target = hd.band_space(dem01, 4, count, offset)
        np.testing.assert_allclose(minmax01(target), dem01, atol=1e-5)
        assert ((target >= b / 4 - 1e-6) & (target <= (b + 1) / 4 + 1e-6)).all()   # in band
    np.testing.assert_array_equal(hd.reband(dem01, 4, 4, 0), band_index(dem01, np.ones(dem01.shape, bool)))


def test_perturbations_change_what_they_say(real):
    topo, _ = real
    rng = np.random.default_rng(0)
    r = topo[..., RIDGE] > 0
    b = decode_bands(topo[..., BAND])
    assert hd.thin(r).sum() < r.sum() and hd.thicken(r, 5).sum() > r.sum()
    _, n = ndimage.label(r, np.ones((3, 3)))
    _, n_dropped = ndimage.label(hd.drop_strokes(r, 1.0, rng), np.ones((3, 3)))
    assert n > 0 and n_dropped == 0
    one_r, one_v = hd.keep_one_stroke(r, topo[..., VALLEY] > 0, rng)
    assert ndimage.label(one_r | one_v, np.ones((3, 3)))[1] == 1
    moved = hd.jitter(r, 2.0, rng)
    assert moved.any() and not np.array_equal(moved, r)
    blob = hd.blob_bands(b, 4, 3.0)
    assert set(np.unique(blob)) <= set(np.unique(b)) and (blob != b).mean() < 0.3


def test_augmented_pairs_are_valid_and_repeatable(tiny_dataset):
    ds = SketchDataset(tiny_dataset, "train", AugmentParams(p_reband=0.5, p_single=0.2, p_blob=0.5, p_drop=0.5))
    ds.reseed(3)
    a = [ds[i] for i in range(len(ds))]
    ds.reseed(3)
    b = [ds[i] for i in range(len(ds))]
    assert all(all(np.array_equal(x, y) for x, y in zip(p, q)) for p, q in zip(a, b))
    weights = {float(w) for _, _, w in a}
    assert 1.0 in weights and len(weights) > 1   # some maps were rebanded
    for m, d, _ in a:
        bands = decode_bands((m[BAND].numpy() * 255).round().astype(np.uint8))
        assert (bands >= 0).all()
        assert 0 <= float(d.min()) and float(d.max()) <= 1 + 1e-6
    val = SketchDataset(tiny_dataset, "val")
    m, d, w = val[0]
    assert float(w) == 1.0 and float(d.min()) == 0.0 and float(d.max()) == pytest.approx(1.0)


def test_augment_pair_single_stroke_case(real):
    topo, dem01 = real
    out, target, weight = augment_pair(topo, dem01, 4, AugmentParams(p_single=1.0, p_drop=0.0),
                                       np.random.default_rng(1))
    bands = decode_bands(out[..., BAND])
    assert len(np.unique(bands)) == 1 and weight == 4.0
    strokes = (out[..., RIDGE] > 0) | (out[..., VALLEY] > 0)
    assert ndimage.label(strokes, np.ones((3, 3)))[1] <= 1


def test_protocol_cases_and_single_strokes(tiny_spatial, tiny_dataset):
    from terrasketch.evaluate.handdrawn import (
        CASES,
        evaluate_handdrawn,
        redraw,
        score_drawn,
        single_stroke_map,
        stroke_continuity,
    )
    _, pipe = tiny_spatial
    store = DatasetStore(tiny_dataset)
    topo, elev = store.pair(store.records("test")[0])
    for case in CASES:
        drawn = redraw(topo, minmax01(elev), case, np.random.default_rng(0))
        assert drawn.shape == topo.shape and (decode_bands(drawn[..., BAND]) >= 0).all()
    m = single_stroke_map(64, "ridge", np.random.default_rng(0))
    stroke = m[..., RIDGE] > 0
    assert ndimage.label(stroke, np.ones((3, 3)))[1] == 1 and stroke.sum() > 60
    assert len(np.unique(decode_bands(m[..., BAND]))) == 1
    yy, xx = np.mgrid[:64, :64]
    ridge_terrain = -ndimage.distance_transform_edt(~stroke)
    assert stroke_continuity(ridge_terrain, stroke, "ridge") > 0.9
    assert stroke_continuity(-ridge_terrain, stroke, "ridge") == 0.0
    out = evaluate_handdrawn(pipe, tiny_dataset, "test", limit=1, single_strokes=2, progress=False)
    assert set(out["cases"]) == set(CASES)
    assert 0 <= out["cases"]["thin"]["sketch_f1"]["mean"] <= 1
    # the real DEM against the same drawings: its own lines come back; dropped ones count against it
    real = out["real"]
    assert set(real) == set(CASES) and real["thin"]["rmse_255"]["mean"] == 0.0
    assert real["thin"]["sketch_f1"]["mean"] > 0.9
    assert real["dropped"]["sketch_f1"]["mean"] <= real["thin"]["sketch_f1"]["mean"]
    half = topo.copy()
    half[:, : topo.shape[1] // 2, RIDGE] = 0            # the left half's ridges left undrawn
    full, left_out = score_drawn(minmax01(elev), topo, minmax01(elev)), score_drawn(minmax01(elev), half, minmax01(elev))
    assert left_out["ridge_f1"] < full["ridge_f1"] and left_out["valley_f1"] == full["valley_f1"]
    # a kind not drawn at all scores 0 in sketch F1, and is left out of drawn_f1
    assert full["drawn_f1"] == full["sketch_f1"]
    no_ridges = topo.copy()
    no_ridges[..., RIDGE] = 0
    only_valleys = score_drawn(minmax01(elev), no_ridges, minmax01(elev))
    assert only_valleys["ridge_f1"] == 0.0 and only_valleys["drawn_f1"] == only_valleys["valley_f1"] > 0.9
    no_ridges[..., VALLEY] = 0
    assert np.isnan(score_drawn(minmax01(elev), no_ridges, minmax01(elev))["drawn_f1"])
    assert "drawn_f1" in out["cases"]["dropped"] and "drawn_f1" in real["dropped"]
    assert set(out["single_strokes"]) == {"ridge", "valley"}


@pytest.mark.parametrize("depth, ridge_depth", [(0.3, None), (0.6, None), (0.4, 0.5)])
def test_a_rules_carve_depth_is_how_far_a_stroke_is_pulled(depth, ridge_depth):
    """On a plain field (fraction 0.5), a ridge's own pixels are pulled to 1 - 0.5 * depth of
    the band (its own ``ridge_depth`` when set) and a valley's to 0.5 * depth; the lock weight
    is 1 on both, whatever the depth, and the guide far from the strokes stays contour
    interpolation."""
    from terrasketch.kinds.spatial import GuideRule
    n = 128
    bands = np.zeros((n, n), np.int8)
    ridges, valleys = np.zeros((n, n), bool), np.zeros((n, n), bool)
    ridges[30, 10:118] = True
    valleys[90, 10:118] = True
    guide, base, _, _ = GuideRule(carve=3.0, depth=depth, ridge_depth=ridge_depth).surface(bands, ridges, valleys, 4)
    np.testing.assert_allclose(guide[0][ridges], 1 - 0.5 * (depth if ridge_depth is None else ridge_depth), atol=1e-6)
    np.testing.assert_allclose(guide[0][valleys], 0.5 * depth, atol=1e-6)
    assert (guide[1][ridges | valleys] == 1).all()
    np.testing.assert_array_equal(guide[0][60], base[60])     # 30 px from both: untouched
