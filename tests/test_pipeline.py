"""The inference API and commands on the shipped, trained model."""


import numpy as np
import pytest
import rasterio
from PIL import Image

from terrasketch.arrays import minmax01
from terrasketch.data.store import DatasetStore
from terrasketch.errors import TerrasketchError
from terrasketch.sketch import BAND, RIDGE, VALLEY
from terrasketch.sketch.drawing import load_map, resize_map

from ._cli import run


@pytest.fixture(scope="module")
def val_maps(tiny_dataset):
    store = DatasetStore(tiny_dataset)
    return [store.pair(r)[0] for r in store.records("val")[:2]]


def test_generate_is_deterministic_and_sized_like_the_input(shipped_pipeline, val_maps):
    m = np.asarray(Image.fromarray(val_maps[0]).resize((200, 200), Image.NEAREST))
    a = shipped_pipeline.generate(m)
    b = shipped_pipeline.generate(Image.fromarray(m))
    assert a.height.shape == (200, 200) and a.height.dtype == np.float32
    assert np.array_equal(a.height, b.height)
    assert 0 <= a.height.min() and a.height.max() <= 1 and a.height.std() > 0.01
    metres = a.metres(500, 2500)
    assert metres.dtype == np.float32 and metres.min() >= 500 - 1e-3 and metres.max() <= 2500 + 1e-3


def test_batch_heights_are_the_terrains_of_generate(shipped_pipeline, val_maps):
    p = shipped_pipeline
    maps = [p.runtime.prepare(m) for m in val_maps]
    hs = p.heights(maps)
    hs2, recons = p.heights(maps, reconstructions=True)
    assert hs.shape == (len(maps), *val_maps[0].shape[:2]) and np.array_equal(hs, hs2)
    assert len(recons) == len(maps) and recons[0].shape == val_maps[0].shape
    for m, h in zip(val_maps, hs):
        assert np.allclose(h, p.generate(m).height, atol=1e-5)


def test_seeds_repeat_and_differ(shipped_pipeline, val_maps):
    p = shipped_pipeline
    v1 = p.variants(val_maps[0], 3, seed=5)
    v2 = p.variants(val_maps[0], 3, seed=5)
    v3 = p.variants(val_maps[0], 3, seed=6)
    for x, y in zip(v1, v2):
        assert np.array_equal(x.height, y.height)
    assert np.abs(v1[0].height - v3[0].height).mean() > 1e-4
    assert np.abs(v1[0].height - v1[1].height).mean() > 1e-4
    cold = p.variants(val_maps[0], 2, temperature=0.0, seed=1)
    assert np.allclose(cold[0].height, p.generate(val_maps[0]).height, atol=1e-5)
    assert np.array_equal(p.generate(val_maps[0], seed=3).height, p.variants(val_maps[0], 1, seed=3)[0].height)


def test_interpolation_endpoints_are_the_decoded_means(shipped_pipeline, val_maps):
    p = shipped_pipeline
    a, b = val_maps
    frames = p.interpolate(a, b, [1.0, 0.5, 0.0])
    mu_a, _ = p.encode(a)
    mu_b, _ = p.encode(b)
    da, db = p.decode(mu_a, a.shape[:2])[0], p.decode(mu_b, b.shape[:2])[0]
    assert np.allclose(frames[0].height, da.height, atol=1e-5)
    assert np.allclose(frames[-1].height, db.height, atol=1e-5)
    assert not np.allclose(frames[1].height, da.height, atol=1e-3)


def test_resized_maps_keep_thin_unbroken_strokes(shipped_pipeline, val_maps):
    from scipy import ndimage
    big = np.asarray(Image.fromarray(val_maps[0]).resize((600, 600), Image.NEAREST))
    small = resize_map(big, shipped_pipeline.size)
    checked = 0
    for ch in (RIDGE, VALLEY):
        src = val_maps[0][..., ch] > 0
        if not src.any():
            continue
        checked += 1
        out = small[..., ch] > 0
        _, n_src = ndimage.label(big[..., ch] > 0, np.ones((3, 3)))
        _, n_out = ndimage.label(out, np.ones((3, 3)))
        assert n_out <= n_src  # nothing broken into pieces
        assert out.mean() < 0.08 and ndimage.binary_erosion(out, np.ones((5, 5))).sum() == 0
    assert checked > 0, "the test map has no strokes to check"


def test_a_map_with_strokes_painted_over_its_bands_gets_the_terrain_of_its_encoding(shipped_pipeline):
    from terrasketch.app.context import Samples
    p, diffs, raw = shipped_pipeline, [], []
    for m in Samples().maps[:12]:
        painted = m.copy()
        painted[(m[..., RIDGE] > 0) | (m[..., VALLEY] > 0), BAND] = 0   # pure red / blue paint
        h = p.generate(m).height
        diffs.append(np.abs(p.generate(painted).height - h).mean())
        raw.append(np.abs(p.heights([p.runtime.prepare(painted)])[0] - h).mean())   # read as painted
    assert np.median(diffs) < 0.003 and np.median(raw) > 2 * np.median(diffs)


def test_bad_maps_are_refused(shipped_pipeline, tmp_path):
    with pytest.raises(TerrasketchError, match="HxWx3 uint8"):
        shipped_pipeline.generate(np.zeros((64, 64), np.float32))
    (tmp_path / "x.png").write_text("not an image")
    with pytest.raises(TerrasketchError, match="not a readable image"):
        load_map(tmp_path / "x.png")


def test_generate_cli_writes_geotiff_in_metres(shipped_pipeline, val_maps, tmp_path):
    Image.fromarray(val_maps[0]).save(tmp_path / "a.png")
    Image.fromarray(val_maps[1]).save(tmp_path / "b.png")
    r = run("generate", tmp_path / "a.png", "-o", tmp_path / "a.tif", "--min-elevation", 100,
             "--max-elevation", 1900, "--pixel-size", 30)
    assert r.returncode == 0, r.stderr
    with rasterio.open(tmp_path / "a.tif") as src:
        z = src.read(1)
        assert src.dtypes[0] == "float32" and z.shape == val_maps[0].shape[:2]
        assert src.transform.a == 30 and src.transform.e == -30
    assert abs(z.min() - 100) < 1e-3 and abs(z.max() - 1900) < 1e-3   # the range asked for, exactly
    # a.tif's hillshade would be a.png, the map itself: it goes beside it, the map is kept
    assert (tmp_path / "a.hillshade.png").exists()
    assert np.array_equal(np.asarray(Image.open(tmp_path / "a.png")), val_maps[0])
    r = run("generate", tmp_path / "a.png", tmp_path / "b.png", "-o", tmp_path / "many")
    assert r.returncode == 0, r.stderr
    assert sorted(p.name for p in (tmp_path / "many").glob("*.tif")) == ["a.tif", "b.tif"]
    # the 30 m terrain was made for its pixels: the texture is gone, as the API makes it
    from terrasketch.evaluate.metrics import roughness
    with rasterio.open(tmp_path / "many" / "a.tif") as src:
        typical = src.read(1)
    assert np.allclose((z - 100) / 1800, shipped_pipeline.generate(val_maps[0], pixel_size=30).height, atol=1e-5)
    assert roughness(z) < 0.8 * roughness(typical)
    r = run("variants", tmp_path / "a.png", "-n", 3, "-o", tmp_path / "var", "--seed", 2)
    assert r.returncode == 0 and len(list((tmp_path / "var").glob("*.tif"))) == 3
    assert (tmp_path / "var" / "variants.png").exists()
    r = run("interpolate", tmp_path / "a.png", tmp_path / "b.png", "--steps", 4, "-o", tmp_path / "int")
    assert r.returncode == 0 and len(list((tmp_path / "int").glob("step-*.tif"))) == 4
    # A at 30 m, B at 270 m: the ends are those terrains, the frames between on grids between
    r = run("interpolate", tmp_path / "a.png", tmp_path / "b.png", "--steps", 3, "--uniform", "-o", tmp_path / "own",
            "--pixel-size", 30, "--pixel-size-b", 270)
    assert r.returncode == 0, r.stderr
    steps = []
    for k in range(3):
        with rasterio.open(tmp_path / "own" / f"step-{k:02d}.tif") as src:
            steps.append((src.transform.a, src.read(1)))
    assert [px for px, _ in steps] == pytest.approx([30, 90, 270])
    assert np.allclose(minmax01(steps[0][1]), shipped_pipeline.generate(val_maps[0], pixel_size=30).height, atol=1e-4)
    assert np.allclose(minmax01(steps[2][1]), shipped_pipeline.generate(val_maps[1], pixel_size=270).height, atol=1e-4)
    r = run("interpolate", tmp_path / "a.png", tmp_path / "b.png", "-o", tmp_path / "bad", "--pixel-size-b", -2)
    assert r.returncode == 2 and "--pixel-size-b must be positive" in r.stderr and not (tmp_path / "bad").exists()


def test_generate_cli_errors(tmp_path):
    r = run("generate", tmp_path / "missing.png", "-o", tmp_path / "x.tif", "--max-elevation", -5)
    assert r.returncode == 2 and "no such map file" in r.stderr and "--max-elevation" in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "x.tif").exists()


def test_interpolation_frames_change_evenly(shipped_pipeline, monkeypatch):
    """Frames between the endpoints are normalised min-max, not by the band rule, whose top
    band stretch switches on and off along the way: the frames change more evenly, and the
    endpoints are the same. Over a dozen random pairs: on any four the two means can come within
    a hundredth either way (measured over 24 pairs: 1.65 against 1.92, 16 of them more even)."""
    from terrasketch.app.server import Samples
    from terrasketch.pipeline import evenness
    maps, g, p = Samples().maps, np.linspace(1, 0, 11), shipped_pipeline
    rng = np.random.default_rng(0)
    pairs = [tuple(rng.choice(len(maps), 2, replace=False)) for _ in range(12)]
    now = [[f.height for f in p.interpolate(maps[i], maps[j], g)] for i, j in pairs]
    assert all(f.min() == 0 and f.max() == 1 for fr in now for f in fr)
    rt = p.runtime
    monkeypatch.setattr(rt, "finish", lambda h, recon, blended=False: type(rt).finish(rt, h, recon, False))
    band_rule = [[f.height for f in p.interpolate(maps[i], maps[j], g)] for i, j in pairs]
    for a, b in zip(now, band_rule):
        assert np.array_equal(a[0], b[0]) and np.array_equal(a[-1], b[-1])
    assert np.mean([evenness(f) for f in now]) < np.mean([evenness(f) for f in band_rule]), \
        ([evenness(f) for f in now], [evenness(f) for f in band_rule])


@pytest.mark.slow
def test_even_gammas_even_out_the_frames(shipped_pipeline):
    """Weights spaced for even change: 1 down to 0 exactly, decreasing, and frames that
    change more evenly than at uniform g; a large map is probed on its small copy."""
    from terrasketch.app.server import Samples
    from terrasketch.pipeline import evenness
    from terrasketch.sketch.drawing import resize_map
    maps, p = Samples().maps, shipped_pipeline
    uniform, even = [], []
    for i, j in ((0, 5), (3, 9), (12, 20), (7, 30)):
        g = p.even_gammas(maps[i], maps[j], 9)
        assert g.shape == (9,) and g[0] == 1.0 and g[-1] == 0.0 and (np.diff(g) < 0).all()
        even.append(evenness([f.height for f in p.interpolate(maps[i], maps[j], g)]))
        uniform.append(evenness([f.height for f in p.interpolate(maps[i], maps[j], np.linspace(1, 0, 9))]))
    assert np.mean(even) < np.mean(uniform) and max(even) < 1.5, (even, uniform)
    big_a, big_b = resize_map(maps[0], 384, p.bands), resize_map(maps[5], 384, p.bands)
    g = p.even_gammas(big_a, big_b, 5)
    assert g[0] == 1.0 and g[-1] == 0.0 and (np.diff(g) < 0).all()
    assert np.array_equal(p.even_gammas(maps[0], maps[0], 4), np.linspace(1, 0, 4))   # no change: uniform
    with pytest.raises(TerrasketchError, match="at least 2"):
        p.even_gammas(maps[0], maps[5], 1)


def test_a_live_interpolation_decodes_its_endpoints_once(shipped_pipeline, monkeypatch):
    """The frames between two endpoints need the endpoints' own normalisation: it is kept per
    map, so moving g again decodes only the new frame, and gives what a fresh pipeline gives."""
    from terrasketch.app.server import Samples
    maps, p = Samples().maps, shipped_pipeline
    p._offsets.clear()
    calls = []
    decode = p.runtime.decode
    monkeypatch.setattr(p.runtime, "decode", lambda *a, **k: calls.append(1) or decode(*a, **k))
    first = p.interpolate(maps[2], maps[8], [0.5])[0].height
    n = len(calls)
    again = p.interpolate(maps[2], maps[8], [0.3])[0].height
    assert n == 3 and len(calls) == n + 1
    monkeypatch.setattr(p.runtime, "decode", decode)
    p._offsets.clear()
    np.testing.assert_array_equal(first, p.interpolate(maps[2], maps[8], [0.5])[0].height)
    np.testing.assert_array_equal(again, p.interpolate(maps[2], maps[8], [0.3])[0].height)
    assert len(p._offsets) == 2
    import terrasketch.pipeline as pipeline_module
    monkeypatch.setattr(pipeline_module, "OFFSETS_MAX_BYTES", 1)   # over the memory bound: the newest stays
    p.interpolate(maps[4], maps[9], [0.5])
    assert len(p._offsets) == 1


def test_thinned_strokes_are_remembered_only_for_the_same_mask():
    """Large maps remember their thinned strokes: the same mask gives the same (read-only)
    array, a changed mask its own thinning, and the result equals thinning afresh."""
    from skimage.morphology import skeletonize

    from terrasketch.app.context import Samples
    from terrasketch.sketch import drawing
    m = resize_map(Samples().maps[3], 512, 4)
    stroke = m[..., RIDGE] >= 128
    first = drawing._thin(stroke, 3)
    assert drawing._thin(stroke.copy(), 3) is first and not first.flags.writeable
    assert np.array_equal(first, drawing.ndimage.binary_dilation(skeletonize(stroke), drawing._disc(3)))
    moved = np.roll(stroke, 5, axis=1)
    assert not np.array_equal(drawing._thin(moved, 3), first)
    assert drawing._thin(stroke, 2) is not first                       # the width is part of the key
    small = stroke[:128, :128]
    assert drawing._thin(small, 3) is not drawing._thin(small, 3)     # small maps are not kept


def test_rethinning_around_an_edit_equals_thinning_afresh():
    """A stroke mask that differs from a remembered one in a region is thinned again there
    only, and the result is the whole map's thinning, pixel for pixel: strokes added and
    erased, thin and thick (2-40 px: the depth sets the margin), at the map's edges, and
    over a real map's ridges; an edit too large for a crop takes the whole-map path."""
    from PIL import Image, ImageDraw
    from skimage.morphology import skeletonize

    from terrasketch.app.context import Samples
    from terrasketch.sketch import drawing
    rng = np.random.default_rng(3)

    def lines(n, k, w, span):
        im = Image.fromarray(np.zeros((n, n), np.uint8))
        d = ImageDraw.Draw(im)
        for _ in range(k):
            p0 = rng.integers(-span // 2, n + span // 2, 2)
            d.line([tuple((p0 + rng.integers(-span, span, 2)).tolist()) for _ in range(3)], fill=255,
                   width=int(w), joint="curve")
        return np.asarray(im) > 0

    def afresh(mask, width):
        c = skeletonize(mask)
        return drawing.ndimage.binary_dilation(c, drawing._disc(width)) if width > 1 else c

    real = drawing.resize_map(Samples().maps[3], 512, 4, stroke_width=9)[..., RIDGE] >= 128
    starts = [real] + [lines(512, 8, w, 300) for w in (2, 4, 16, 40)]
    local = 0
    for start in starts:
        drawing._thinned.clear()
        mask, width = start, int(rng.choice([1, 2, 3]))
        drawing._thin(mask, width)
        for _ in range(4):
            extra = lines(512, 1, int(rng.choice([2, 8, 24, 40])), int(rng.choice([20, 60])))
            mask = mask & ~extra if rng.random() < 0.3 else mask | extra
            remembered = [v for k, v in drawing._thinned.items() if k[1] == width]
            local += drawing._rethin(mask, width, remembered) is not None
            np.testing.assert_array_equal(drawing._thin(mask, width), afresh(mask, width))
    assert local >= 12                                   # most of them were re-thinned locally
    drawing._thinned.clear()
    drawing._thin(real, 2)
    everywhere = real | lines(512, 6, 8, 400)
    assert drawing._rethin(everywhere, 2, list(drawing._thinned.values())) is None
    np.testing.assert_array_equal(drawing._thin(everywhere, 2), afresh(everywhere, 2))


def _shipped_with(tmp_path, **generator):
    """The shipped model from a copy of its folder with these generator config values."""
    import json
    import shutil

    from terrasketch.pipeline import TerrainPipeline, shipped_model_dir
    folder = tmp_path / "model"
    shutil.copytree(shipped_model_dir(), folder)
    meta = json.loads((folder / "generator" / "config.json").read_text())
    meta["config"].update(generator)
    (folder / "generator" / "config.json").write_text(json.dumps(meta))
    return TerrainPipeline.from_pretrained(folder)


@pytest.mark.parametrize("smooth, lock, hold, ground, depth, ridge_depth", [
    (0.0, 0.0, 0.0, 0.0, 0.3, None), (1.0, 0.0, 0.0, 0.0, 0.3, None), (0.0, 0.0, 0.0, 80.0, 0.3, None),
    (1.0, 0.0, 0.0, 80.0, 0.3, None), (0.0, 1.25, 0.0, 0.0, 0.3, None), (0.0, 1.25, 0.5, 80.0, 0.3, None),
    (0.0, 1.25, 0.5, 0.0, 0.3, None), (0.0, 1.25, 0.1, 80.0, 0.6, None), (0.0, 0.0, 0.0, 0.0, 0.6, None),
    (0.0, 1.25, 0.3, 80.0, 0.4, 0.5)])
def test_a_stroke_on_a_plain_field_redoes_the_guide_only_around_it(smooth, lock, hold, ground, depth, ridge_depth,
                                                                   tmp_path):
    """A ridge added to a plain field leaves the decoded bands as they were: the edit cache
    then reuses the contour part of the guide and makes the rest again only around the new
    stroke. Exact, with the strokes' distances exact or smoothed (carve_smooth), the lock
    weight's own smoothed or not (lock_smooth, held at 1 near the stroke or not: lock_hold),
    with the ground between the strokes off or on (ground_reach: on a plain field it is all
    ground), and the carving as deep as ever or shallower (carve_depth, and the ridges' own:
    ridge_carve_depth).
    (A valley there can move a few pixels to the band below, 3 of 65536 for this one with the
    shipped stage 1; the cache then recomputes the contour part, also exactly.)"""
    from terrasketch.sketch.encoding import BAND, encode_map
    pipe = _shipped_with(tmp_path, carve_smooth=smooth, lock_smooth=lock, lock_hold=hold, ground_reach=ground,
                         carve_depth=depth, ridge_carve_depth=ridge_depth)
    rule = pipe.runtime.guide
    assert (rule.smooth, rule.lock_smooth, rule.lock_hold, rule.ground_reach, rule.depth, rule.ridge_depth) == (
        smooth, lock, hold, ground, depth, ridge_depth)
    cache = pipe.edit_cache(min_pixels=0)   # small maps too: the edit path is what is tested
    n = 256
    band, ridge, none = np.full((n, n), 1, np.int8), np.zeros((n, n), bool), np.zeros((n, n), bool)
    k = np.arange(30, 200)
    ridge[k // 2 + 40, k] = ridge[k // 2 + 41, k] = True
    first = pipe.generate(encode_map(band, ridge, none, 4), edits=cache)
    base = cache.made[0].base
    more = ridge.copy()
    k = np.arange(60, 180)
    more[k, k // 3 + 120] = more[k, k // 3 + 121] = True
    e = encode_map(band, more, none, 4)
    got = pipe.generate(e, edits=cache)
    assert (got.reconstruction[..., BAND] == first.reconstruction[..., BAND]).all()   # the premise
    assert cache.made[0].base is base                 # the contour part was reused
    assert np.abs(got.height - pipe.generate(e).height).max() < 1e-5


def test_regenerating_only_what_an_edit_reaches_gives_the_whole_terrain(shipped_pipeline):
    """The live editor's path (an edit cache): stroke, erase, band and edge edits of real
    maps give what a full regeneration gives, to float rounding, made from regions."""
    _edits_give_the_whole_terrain(shipped_pipeline)


def test_only_the_newest_terrain_keeps_its_layers_and_an_older_one_is_edited_from_one_crop(shipped_pipeline):
    """The edit cache keeps the generator's layers for the newest terrain only (they take
    ~137 MB at 1024 px); a map edited from an older terrain (one of another canvas size, back
    after a size change) runs stage 2 on one crop instead. Both paths give the whole
    regeneration's terrain, and each other's."""
    from terrasketch.app.context import Samples
    from terrasketch.kinds.spatial import EditCache
    from terrasketch.sketch.drawing import resize_map
    maps = Samples().maps
    a, b = resize_map(maps[3], 256), resize_map(maps[7], 384)
    cache = shipped_pipeline.edit_cache(min_pixels=0)   # small maps too: the edit path is what is tested
    shipped_pipeline.generate(a, edits=cache)
    assert cache.made[0].acts is not None
    shipped_pipeline.generate(b, edits=cache)
    assert cache.made[0].acts is not None and cache.made[1].acts is None
    e = a.copy()
    e[100:104, 40:160, 0] = 255                       # a ridge on the older map
    got = shipped_pipeline.generate(e, edits=cache)   # from a's terrain, by one crop
    assert cache.regions == 1
    want = shipped_pipeline.generate(e)
    assert np.abs(got.height - want.height).max() < 1e-5
    plain = EditCache(shipped_pipeline.runtime, layerwise=False, min_pixels=0)
    shipped_pipeline.generate(a, edits=plain)
    again = shipped_pipeline.generate(e, edits=plain)
    assert plain.regions == 1 and np.abs(again.height - got.height).max() < 1e-5


def test_edits_give_the_whole_terrain_with_the_other_far_end_too(shipped_pipeline, tmp_path):
    """The same with the guide's top and bottom bands reaching their edge by the rule the
    shipped generator does not use (``far_end``): under "map" an edit can move every pixel
    of those bands, and the cache must find them all."""
    other = {"map": "region", "region": "map"}[shipped_pipeline.runtime.guide.far_end]
    pipe = _shipped_with(tmp_path, far_end=other)
    assert pipe.runtime.guide.far_end == other
    _edits_give_the_whole_terrain(pipe)


def test_a_far_reach_makes_a_small_island_of_the_top_band_a_low_bump(shipped_pipeline, tmp_path):
    """The guide's ``far_reach`` (not shipped; docs/results.md): a 2 x 2 px island of the top
    band in the ring below it is the highest point of the whole terrain when every region
    reaches its band's top (the one-pixel spikes of real maps); with ``far_reach`` 2 it rises
    under 0.6 as far, and the wide summit is the highest point."""
    from terrasketch.sketch.encoding import encode_map
    assert shipped_pipeline.runtime.guide.far_reach == 0
    n = 128
    yy, xx = np.mgrid[:n, :n]
    b = np.zeros((n, n), np.int8)
    for k, radius in ((1, 60), (2, 40), (3, 16)):
        b[np.hypot(xx - 64, yy - 64) < radius] = k
    b[90:92, 64:66] = 3
    none = np.zeros((n, n), bool)
    m = encode_map(b, none, none)
    ring = (np.hypot(xx - 64.5, yy - 90.5) >= 3) & (np.hypot(xx - 64.5, yy - 90.5) <= 5)

    def rise(h):
        return h[90:92, 64:66].max() - h[ring].mean()
    h0 = shipped_pipeline.generate(m).height
    h = _shipped_with(tmp_path, far_reach=2.0).generate(m).height
    assert 0 < rise(h) < 0.6 * rise(h0)
    summit = np.hypot(xx - 64, yy - 64) < 16
    assert h0[90:92, 64:66].max() >= h0[summit].max()
    assert h[summit].max() == h.max() > h[90:92, 64:66].max()


def test_a_notch_in_a_hill_redoes_the_guide_only_near_it_when_far_ends_are_rounded(shipped_pipeline, tmp_path):
    """The shipped model rounds its guide's far ends up to a power of 1.1 (``far_step``). A
    notch cut into a hill of the top band moves the hill's farthest pixel a little; with the
    far end exactly there that moves the whole hill's guide, and with it stage 2 everywhere.
    Rounded, the edit cache changes the guide near the notch only. Both ways the edit gives
    a full regeneration's terrain."""
    from terrasketch.sketch.encoding import encode_map
    n = 384
    band = np.full((n, n), 1, np.int8)
    band[60:330, 60:330] = 3
    notch = band.copy()
    notch[60:68, 180:200] = 1
    none = np.zeros((n, n), bool)
    for pipe, step in ((shipped_pipeline, 1.1), (_shipped_with(tmp_path, far_step=1.0), 1.0)):
        assert pipe.runtime.guide.far_step == step
        cache = pipe.edit_cache()
        pipe.generate(encode_map(band, none, none, 4), edits=cache)
        before = cache.made[0].guide.clone()
        got = pipe.generate(encode_map(notch, none, none, 4), edits=cache)
        assert cache.regions == 1
        moved = float((cache.made[0].guide != before).any(1)[0].float().mean())
        assert moved < 0.1 if step > 1 else moved > 0.3, (step, moved)
        assert np.abs(got.height - pipe.generate(encode_map(notch, none, none, 4)).height).max() < 1e-5


def test_edits_give_the_whole_terrain_with_the_strokes_ground_switched(shipped_pipeline, tmp_path):
    """The same with the ground between the strokes switched from the shipped setting
    (``ground_reach``): with it, a stroke moves the guide as far as the ground's cap, and a
    band edit as far as its reach."""
    other = 0.0 if shipped_pipeline.runtime.guide.ground_reach else 80.0
    pipe = _shipped_with(tmp_path, ground_reach=other)
    assert pipe.runtime.guide.ground_reach == other
    _edits_give_the_whole_terrain(pipe)


def test_edits_give_the_whole_terrain_with_the_detail_switched(shipped_pipeline, tmp_path):
    """The same with the generator's inference texture (``detail``) switched from the shipped
    setting: it reads the terrain's slope a few pixels around, which the edit's crop must
    hold, and a noise channel of its own, cut from the whole map's field."""
    other = 0.0 if shipped_pipeline.runtime.generator.config.detail else 0.1
    pipe = _shipped_with(tmp_path, detail=other)
    assert pipe.runtime.generator.config.detail == other
    _edits_give_the_whole_terrain(pipe)


def test_small_maps_are_made_whole_and_not_kept_by_the_edit_cache(shipped_pipeline):
    """Under the cache's ``min_pixels`` a whole pass is the quicker: such a map is made whole,
    its terrain the plain path's bit for bit, and nothing is kept; a larger one is kept."""
    from terrasketch.app.context import Samples
    from terrasketch.sketch.drawing import resize_map
    cache = shipped_pipeline.edit_cache()
    small = Samples().maps[2]
    got = shipped_pipeline.generate(small, edits=cache)
    want = shipped_pipeline.generate(small)
    assert np.array_equal(got.height, want.height) and np.array_equal(got.reconstruction, want.reconstruction)
    assert np.array_equal(got.z, want.z)
    assert cache.made == [] and cache.whole == 0
    shipped_pipeline.generate(resize_map(small, 320), edits=cache)     # 352 px padded: kept
    assert len(cache.made) == 1 and cache.whole == 1


def test_the_padded_map_and_the_box_of_an_edit_hold_what_the_networks_see(shipped_pipeline):
    """Maps are padded as bytes (mirrored context, then edge pixels up to the multiple of 16):
    the same tensor as padding the floats, for maps of every shape, small ones (edge
    padding) too. The box the edit cache redoes holds every pixel of the padded map that an
    edit changed, also where the change is mirrored into the margin or repeated into the
    padding."""
    import torch
    import torch.nn.functional as F

    from terrasketch.kinds.spatial import MULTIPLE
    rt = shipped_pipeline.runtime
    cache = shipped_pipeline.edit_cache()
    rng = np.random.default_rng(3)
    m = rt.margin
    for h, w in ((330, 301), (128, 128), (40, 200), (9, 12)):
        a = rng.integers(0, 256, (h, w, 3), dtype=np.uint8)
        x = torch.from_numpy(a[None].astype(np.float32) / 255.0).permute(0, 3, 1, 2)
        x = F.pad(x, (m, m, m, m), mode="reflect" if min(h, w) > m else "replicate")
        x = F.pad(x, (0, -x.shape[-1] % MULTIPLE, 0, -x.shape[-2] % MULTIPLE), mode="replicate")
        assert torch.equal(rt._padded([a]), x)
        padded = rt._padded_maps([a])
        for _ in range(40):
            r, c = int(rng.integers(h)), int(rng.integers(w))
            e = a.copy()
            e[r:r + int(rng.integers(1, 4)), c:c + int(rng.integers(1, 4)), int(rng.integers(3))] ^= 1
            changed = (rt._padded_maps([e]) != padded).any(-1)[0]
            r0, r1, c0, c1 = cache._changed_box(a, e, padded.shape[1:3])
            inside = np.zeros_like(changed)
            inside[r0:r1, c0:c1] = True
            assert changed.any() and not (changed & ~inside).any()
        assert cache._changed_box(a, a.copy(), padded.shape[1:3]) is None


def test_edits_give_the_whole_terrain_with_the_contour_made_on_a_coarser_grid():
    """The same with the guide's contour interpolation made on every other pixel, as it is for
    maps over ``COARSE_SIDE`` px (here from 160 px, so that the test's 256 and 384 px maps take
    that path): the cache keeps the coarse grid's transforms and redoes them where an edit
    moves the bands the grid sees, and the clip into the bands wherever they move."""
    import dataclasses

    from terrasketch import TerrainPipeline
    pipe = TerrainPipeline.from_pretrained()
    pipe.runtime.guide = dataclasses.replace(pipe.runtime.guide, coarse_side=160)
    _edits_give_the_whole_terrain(pipe)


def _edits_give_the_whole_terrain(shipped_pipeline, pixel_size=None):
    from terrasketch.app.context import Samples
    from terrasketch.sketch.drawing import resize_map
    cache = shipped_pipeline.edit_cache(min_pixels=0)   # small maps too: the edit path is what is tested
    px = {"pixel_size": pixel_size}
    maps = Samples().maps
    for size, src in ((256, maps[5]), (384, maps[9])):
        m = resize_map(src, size)
        edits, e = [], m.copy()
        for rows, cols, ch, value in ((slice(size // 2, size // 2 + 3), slice(size // 4, size // 2), 0, 255),  # ridge
                                      (slice(size // 3, size // 3 + 3), slice(size // 2, size - 20), 2, 255),  # valley
                                      (slice(size // 2, size // 2 + 3), slice(size // 4, size // 3), 0, 0),    # erased
                                      (slice(10, 50), slice(10, 50), 1, 255),                                 # top band
                                      (slice(size - 6, size), slice(0, 40), 1, 63),                           # at the edge
                                      (slice(3, 7), slice(size - 9, size - 2), 0, 255),                        # in the top right
                                      (slice(size // 2, size // 2 + 9), slice(1, 4), 2, 255)):                 # mirrored margin
            e = e.copy()
            e[rows, cols, ch] = value
            edits.append(e)
        shipped_pipeline.generate(m, edits=cache, **px)
        before = cache.regions
        for e in edits:
            got = shipped_pipeline.generate(e, edits=cache, **px)
            want = shipped_pipeline.generate(e, **px)
            assert np.abs(got.height - want.height).max() < 1e-5
            assert np.array_equal(got.reconstruction, want.reconstruction)
        assert cache.regions == before + len(edits)
    # an edit of most of the map is made whole
    whole = cache.whole
    shipped_pipeline.generate(np.ascontiguousarray(m[::-1]), edits=cache, **px)
    assert cache.whole == whole + 1


def test_the_texture_follows_the_ground_pixel_size():
    """Full strength at 500 m pixels and coarser, none at 100 m and finer, linear in log size
    between; sides (x, y) count by their mean; a size that is no size is refused."""
    from terrasketch.models._config import ConfigError
    from terrasketch.models.band_generator import TextureByPixelSize
    rule = TextureByPixelSize(100.0, 500.0)
    assert rule.strength(926) == rule.strength(500) == 1.0
    assert rule.strength(100) == rule.strength(30) == 0.0
    assert rule.strength(np.sqrt(100 * 500)) == pytest.approx(0.5)
    assert rule.strength((200.0, 300.0)) == rule.strength(250.0)
    sizes = np.geomspace(50, 1000, 40)
    assert np.all(np.diff([rule.strength(s) for s in sizes]) >= 0)
    for bad in (0.0, -5.0, float("nan")):
        with pytest.raises(ConfigError):
            rule.strength(bad)
    with pytest.raises(ConfigError):
        TextureByPixelSize(500.0, 100.0)
    # without smoothing the noise fades; with it the noise stays and the sigma grows instead
    assert rule.noise(250) == rule.strength(250) and rule.sigma(30) == 0.0
    smooth = TextureByPixelSize(100.0, 500.0, 0.6)
    assert smooth.noise(30) == smooth.noise(250) == 1.0
    assert smooth.sigma(30) == 0.6 and smooth.sigma(926) == 0.0
    assert smooth.sigma(np.sqrt(100 * 500)) == pytest.approx(0.3)
    with pytest.raises(ConfigError):
        TextureByPixelSize(100.0, 500.0, -1.0)


def test_a_map_of_fine_pixels_gets_a_smoother_terrain_in_the_same_bands(shipped_pipeline, val_maps):
    """The shipped model's texture follows the pixel size (``texture_by_pixel_size`` in its
    folder): its noise stays as trained and a terrain finer than 500 m pixels is smoothed,
    each pixel kept in its band. A map made for 30 m pixels is smoother than the same map at
    the typical size, in the same bands; no pixel size, or the typical one, is the terrain as
    before; the result carries the size it was made for. Batches, samples and frames take it
    too."""
    from scipy import ndimage

    from terrasketch.evaluate.metrics import band_agreement, roughness
    from terrasketch.kinds.spatial import band_space_to_unit, soften_walls
    from terrasketch.sketch.encoding import decode_bands
    p = shipped_pipeline
    assert p.texture() == p.texture(30) == p.texture(250) == 1.0
    assert p.smoothing() == 0.0 and p.smoothing(30) == 0.55 and 0 < p.smoothing(250) < 0.55
    m = val_maps[0]
    plain, typical, fine = p.generate(m), p.generate(m, pixel_size=p.default_pixel_size), p.generate(m, pixel_size=30)
    assert np.array_equal(plain.height, typical.height)
    assert roughness(fine.height) < 0.8 * roughness(plain.height)
    assert band_agreement(fine.height, m) > 0.95 and np.abs(fine.height - plain.height).mean() < 0.02
    # the smoothing as the finish does it, from the raw heights in band space: a Gaussian, each
    # pixel clipped back into its decoded band, then the band rule
    rt, (hh, ww), mg = p.runtime, m.shape[:2], p.runtime.margin
    h, recon = rt.decode(rt.encode_padded(rt._padded([rt.prepare(m)]))[0])
    raw, bands = h[0, mg:mg + hh, mg:mg + ww].numpy(), decode_bands(recon[0, mg:mg + hh, mg:mg + ww, BAND], rt.bands)
    lo = bands.astype(np.float32) / rt.bands
    smoothed = np.clip(ndimage.gaussian_filter(raw, 0.55, mode="nearest"), lo, lo + 1 / rt.bands)
    smoothed = soften_walls(smoothed, bands, rt.bands, rt.wall_sigma)   # where a band is skipped
    assert np.abs(fine.height - band_space_to_unit(smoothed, bands, rt.bands)).max() < 1e-5
    assert fine.default_pixel_size == 30.0 and plain.default_pixel_size == p.default_pixel_size
    assert fine.to_dem(0, 1000).pixel_size == (30.0, 30.0)
    # one model call for maps of different pixel sizes: each its own generate's terrain
    batch = p.generate_batch([m, m, val_maps[1]], pixel_sizes=[30, None, 250])
    for got, (mm, px) in zip(batch, ((m, 30), (m, None), (val_maps[1], 250))):
        assert np.abs(got.height - p.generate(mm, pixel_size=px).height).max() < 1e-5
    hs = p.heights([p.runtime.prepare(mm) for mm in val_maps], pixel_sizes=[30, 250])
    assert np.abs(hs[0] - fine.height).max() < 1e-5
    v = p.variants(m, 2, seed=4, pixel_size=30)
    assert np.array_equal(v[1].height, p.generate(m, seed=5, pixel_size=30).height)
    frames = p.interpolate(m, val_maps[1], [1.0, 0.5, 0.0], pixel_size=30)
    assert np.array_equal(frames[0].height, fine.height)
    with pytest.raises(TerrasketchError, match="pixel size"):
        p.generate(m, pixel_size=0)


def test_an_interpolation_keeps_each_endpoint_at_its_own_pixel_size(shipped_pipeline, val_maps):
    """A at 30 m and B at the typical size: each endpoint is its own map's terrain at its own
    pixel size, and a frame between is made for the pixel size between them (geometrically)."""
    p = shipped_pipeline
    a, b = val_maps
    typical = p.default_pixel_size
    assert p.blend_pixel_size(0.5, 30, typical) == pytest.approx((30 * typical) ** 0.5)
    assert p.blend_pixel_size(0.3, 30) == 30.0 and p.blend_pixel_size(1.0) == typical
    frames = p.interpolate(a, b, [1.0, 0.5, 0.0], pixel_size=30, pixel_size_b=typical)
    assert np.array_equal(frames[0].height, p.generate(a, pixel_size=30).height)
    assert np.array_equal(frames[-1].height, p.generate(b).height)
    assert [f.default_pixel_size for f in frames] == pytest.approx([30, (30 * typical) ** 0.5, typical])
    # the middle frame's texture is that size's, not either end's
    at_30 = p.interpolate(a, b, [0.5], pixel_size=30)[0]
    assert np.abs(frames[1].height - at_30.height).max() > 1e-3
    # and the way is continuous: a frame beside an endpoint is nearly that endpoint
    near = p.interpolate(a, b, [0.995, 0.005], pixel_size=30, pixel_size_b=typical)
    for end, frame in ((frames[0], near[0]), (frames[-1], near[1])):
        assert np.sqrt(np.mean((frame.height - end.height) ** 2)) < 0.1 * np.sqrt(
            np.mean((frames[1].height - end.height) ** 2))
    g = p.even_gammas(a, b, 5, pixel_size=30, pixel_size_b=typical)
    assert g[0] == 1.0 and g[-1] == 0.0 and np.all(np.diff(g) < 0)
    with pytest.raises(TerrasketchError, match="pixel size"):
        p.interpolate(a, b, [0.5], pixel_size_b=-1)


@pytest.mark.slow
def test_an_edit_is_finished_again_where_it_changed_unless_the_terrains_range_moves(shipped_pipeline):
    """The edit cache finishes an edited terrain (smoothing at fine pixels, the walls where a
    band is skipped, band space to 0..1) only around where its raw heights changed, while the
    whole terrain's lowest and highest height and the bands present stay; an edit that moves
    them (a valley carved below the lowest point) is finished whole. Either way the terrain is
    a full regeneration's, here with strokes inside a band and a band patch across a wall (band
    1 drawn against band 3), at the typical pixel size and at 30 m, where it is smoothed."""
    from terrasketch.sketch.encoding import encode_map
    assert shipped_pipeline.runtime.wall_sigma > 0 and shipped_pipeline.smoothing(30) > 0
    n = 384
    yy, xx = np.mgrid[:n, :n]
    band = np.where(xx < 150, 0, 2).astype(np.int8)            # band 1 against band 3: a wall
    band[np.hypot(yy - 250, xx - 280) < 50] = 1
    none = np.zeros((n, n), bool)
    ridge, valley = none.copy(), none.copy()
    ridge[240:243, 250:310] = True                                           # inside the band-2 disc,
    valley[262:265, 250:300] = True                                          # where no extreme lies
    patched = band.copy()
    patched[180:200, 140:160] = 1                                            # band 2 across the wall
    low = valley.copy()
    low[300:303, 20:140] = True                                              # a valley in band 1
    maps = [encode_map(band, none, none), encode_map(band, ridge, none), encode_map(band, ridge, valley),
            encode_map(patched, ridge, valley), encode_map(patched, ridge, low)]
    paths = []
    for px in (None, 30):
        cache = shipped_pipeline.edit_cache()
        shipped_pipeline.generate(maps[0], edits=cache, pixel_size=px)
        for m in maps[1:]:
            before, key = cache.finished_whole, cache.made[0].fin.key
            got = shipped_pipeline.generate(m, edits=cache, pixel_size=px)
            moved = cache.made[0].fin.key != key      # the range, or the bands present
            assert cache.finished_whole == before + moved
            paths.append(moved)
            want = shipped_pipeline.generate(m, pixel_size=px)
            assert np.abs(got.height - want.height).max() < 1e-5, (px, moved)
            assert np.array_equal(got.reconstruction, want.reconstruction)
        assert cache.regions == 4
    assert paths[:4] == [False, False, False, True]   # as the docstring says, at the typical size
    assert False in paths[4:]


def test_edits_give_the_whole_terrain_at_a_finer_pixel_size(shipped_pipeline):
    """The shipped model's edits at 30 m, where its terrain is smoothed; and a model folder
    whose rule fades the noise instead, at a pixel size where it is part-strength: every
    layer's noise is the scaled field, on both of the cache's paths; a terrain made for
    another pixel size is not edited into this one's."""
    from terrasketch import TerrainPipeline
    from terrasketch.app.context import Samples
    from terrasketch.kinds.spatial import EditCache
    from terrasketch.models.band_generator import TextureByPixelSize
    from terrasketch.sketch.drawing import resize_map
    assert shipped_pipeline.smoothing(30) > 0
    _edits_give_the_whole_terrain(shipped_pipeline, pixel_size=30)
    p = TerrainPipeline.from_pretrained()
    p.runtime.texture_rule = TextureByPixelSize(100.0, 500.0)   # the noise fades, no smoothing
    assert 0 < p.texture(250) < 1 and p.smoothing(250) == 0.0
    _edits_give_the_whole_terrain(p, pixel_size=250)
    m = resize_map(Samples().maps[4], 320)
    e = m.copy()
    e[150:153, 60:200, 2] = 255                 # a valley
    for cache in (p.edit_cache(min_pixels=0), EditCache(p.runtime, layerwise=False, min_pixels=0)):
        p.generate(m, edits=cache, pixel_size=250)
        p.generate(m, edits=cache)              # the same map at the typical size: another terrain
        assert cache.whole == 2
        got = p.generate(e, edits=cache, pixel_size=250)   # edited from the 250 m terrain
        assert cache.regions == 1
        assert np.abs(got.height - p.generate(e, pixel_size=250).height).max() < 1e-5
        got = p.generate(e, edits=cache)                  # and from the typical one
        assert cache.regions == 2
        assert np.abs(got.height - p.generate(e).height).max() < 1e-5


@pytest.mark.parametrize("sigma", [0.1, 0.3, 0.55, 1.0, 2.5])
def test_the_quick_gaussian_is_scipys(sigma):
    """``arrays.gaussian_blur`` (the terrain's smoothing on fine pixels) gives what
    ``scipy.ndimage.gaussian_filter`` gives with edges repeated, on a map that is not square."""
    from scipy import ndimage

    from terrasketch.arrays import gaussian_blur
    x = np.random.default_rng(3).random((37, 52)).astype(np.float32)
    got = gaussian_blur(x, sigma)
    assert got.dtype == np.float32 and got.shape == x.shape
    np.testing.assert_allclose(got, ndimage.gaussian_filter(x, sigma, mode="nearest"), atol=2e-6)
