"""Tiled generation of maps larger than the model's patch."""

import numpy as np
import pytest

from terrasketch.geo import read_dem
from terrasketch.mosaic import TileParams, generate_tiled, positions, ramp, seam_ratio
from terrasketch.sketch import extract_map
from terrasketch.sketch.encoding import band_levels


def test_positions_cover_and_ramps_sum_to_one():
    assert positions(128, 128, 64) == [0]
    assert positions(300, 128, 64) == [0, 64, 128, 172]
    ps = positions(512, 128, 64)
    assert ps[0] == 0 and ps[-1] == 384 and np.all(np.diff(ps) == 64)
    total = np.zeros(512)
    for i, p in enumerate(ps):
        total[p:p + 128] += ramp(128, 64, i == 0, i == len(ps) - 1)
    np.testing.assert_allclose(total, 1.0, atol=1e-12)   # a partition of unity, edges included


def _global_field(h, w):
    yy, xx = np.mgrid[0:h, 0:w] / max(h, w)
    return 0.5 * xx + 0.3 * yy + 0.2 * np.sin(7 * xx) * np.cos(5 * yy)


def test_alignment_recovers_absolute_heights_from_per_tile_normalised_patches():
    # A "model" that knows the true global terrain but, like the real one, only answers
    # each tile in its own 0..1: tiling must put the tiles back on one height scale.
    H, W, S, K = 320, 448, 128, 4
    truth = _global_field(H, W)
    truth = (truth - truth.min()) / (truth.max() - truth.min())
    bands = np.minimum((truth * K).astype(int), K - 1)
    topo = np.zeros((H, W, 3), np.uint8)
    topo[..., 1] = band_levels(K)[bands]
    where = {}
    for y in positions(H, S, 64):
        for x in positions(W, S, 64):
            where[topo[y:y + S, x:x + S].tobytes()] = (y, x)

    def per_tile(maps):
        out = []
        for m in maps:
            y, x = where[m.tobytes()]
            t = truth[y:y + S, x:x + S]
            out.append((t - t.min()) / (t.max() - t.min()))
        return np.stack(out)

    h, report = generate_tiled(topo, S, K, per_tile)
    assert h.shape == (H, W) and report.tiles == 4 * 6
    err = np.abs(h - truth)   # one height scale again, up to where in its band each tile sits
    assert err.mean() < 0.025 and err.max() < 0.08, (err.mean(), err.max())
    assert seam_ratio(h, S, 64) < 1.1
    # streaming (no cache, tiles recomputed) gives the same terrain
    h2, r2 = generate_tiled(topo, S, K, per_tile, TileParams(cache_bytes=0))
    assert r2.recomputed and np.array_equal(h, h2)


@pytest.fixture
def big_real_map(srtm_path):
    dem = read_dem(srtm_path)            # 384 x 384 real SRTM
    return extract_map(dem)


def test_the_paper_model_tiles_a_real_map_seamlessly(paper_pipeline, big_real_map):
    calls = []
    r = paper_pipeline.generate(big_real_map, progress=lambda d, t: calls.append((d, t)))
    h = r.height
    assert h.shape == (384, 384) and h.dtype == np.float32 and h.min() == 0 and h.max() == 1
    assert calls[-1][0] == calls[-1][1] == 25   # 5 x 5 tiles
    assert seam_ratio(h, 128, 64) < 1.3
    # the global bands hold across tiles: higher bands are higher everywhere on average
    idx = np.abs(big_real_map[..., 1][..., None].astype(int) - band_levels(4)).argmin(-1)
    means = [h[idx == k].mean() for k in range(4)]
    assert all(a < b for a, b in zip(means, means[1:])), means
    # a seed changes the terrain, reproducibly
    s1 = paper_pipeline.generate(big_real_map, seed=5).height
    assert not np.array_equal(s1, h) and np.array_equal(s1, paper_pipeline.generate(big_real_map, seed=5).height)


def test_non_square_and_thin_maps(paper_pipeline, big_real_map):
    wide = paper_pipeline.generate(big_real_map[:160, :])
    assert wide.height.shape == (160, 384)
    thin = paper_pipeline.generate(big_real_map[:100, :])   # under one patch high: resized whole
    assert thin.height.shape == (100, 384)
    whole = paper_pipeline.generate(big_real_map, tiled=False)
    assert whole.height.shape == (384, 384)


def test_large_variants_and_interpolation_are_tiled_and_consistent(paper_pipeline, big_real_map):
    p = paper_pipeline
    m = big_real_map[:256, :256]
    other = np.ascontiguousarray(big_real_map[128:, 128:])
    v = p.samples(m, [3, 4], 1.0)
    assert np.array_equal(v[0].height, p.generate(m, seed=3).height)   # adopting a variant is exact
    ends = p.interpolate(m, other, [1.0, 0.0, 0.5])
    assert np.array_equal(ends[0].height, p.generate(m).height)
    assert np.array_equal(ends[1].height, p.generate(other).height)
    mid = ends[2].height
    assert mid.shape == (256, 256) and seam_ratio(mid, 128, 64) < 1.3
    assert np.abs(mid - ends[0].height).mean() > 0.01 and np.abs(mid - ends[1].height).mean() > 0.01
    with pytest.raises(Exception, match="same size"):
        p.interpolate(m, big_real_map, [0.5])


def test_the_default_model_takes_large_maps_in_one_pass(shipped_pipeline, big_real_map):
    assert shipped_pipeline.runtime.fully_convolutional and not shipped_pipeline.tiles((384, 384))
    calls = []
    h = shipped_pipeline.generate(big_real_map, progress=lambda d, t: calls.append((d, t))).height
    assert h.shape == (384, 384) and h.min() == 0 and h.max() == 1 and calls == [(1, 1)]
    idx = np.abs(big_real_map[..., 1][..., None].astype(int) - band_levels(4)).argmin(-1)
    means = [h[idx == k].mean() for k in range(4)]
    assert all(a < b for a, b in zip(means, means[1:])), means
    assert seam_ratio(h, 128, 64) < 1.3   # nothing happens at patch borders: there are none


def _edge_over_inside(h: np.ndarray, band: int = 6) -> float:
    """Mean |Laplacian| of the outer ``band`` px (the outermost pixel left out) over the inside's."""
    from scipy import ndimage
    lap = np.abs(ndimage.laplace(h.astype(np.float64)))
    inside = np.zeros(h.shape, bool)
    inside[band:-band, band:-band] = True
    edge = ~inside
    edge[[0, -1]] = False
    edge[:, [0, -1]] = False
    return float(lap[edge].mean() / lap[inside].mean())


def test_no_frame_along_the_map_border(shipped_pipeline, big_real_map):
    # the networks see mirrored context beyond the border; without it (margin 0) the
    # generator drew a frame there: on these crops the border came out ~3.9x as rough as the
    # inside (the real terrain's own ratio here is ~1.0); with it ~1.5
    crops = [big_real_map[y:y + 128, x:x + 128] for y in (0, 128, 256) for x in (0, 128, 256)]
    ratios = [_edge_over_inside(shipped_pipeline.generate(c).height) for c in crops]
    assert np.median(ratios) < 2.0, ratios
