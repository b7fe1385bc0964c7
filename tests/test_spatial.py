"""The default model kind on tiny configs: networks, band placement, training, sampling."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from safetensors.torch import load_file

from terrasketch.data.store import DatasetStore
from terrasketch.models import load_model, save_model
from terrasketch.models.band_generator import BandGenerator, BandGeneratorConfig, DemEncoder, DemEncoderConfig
from terrasketch.models.spatial_vae import SpatialVAE, SpatialVAEConfig
from terrasketch.sketch.contour import contour_fraction, contour_surface
from terrasketch.sketch.encoding import BAND, band_levels, decode_bands


def _vae():
    return SpatialVAE(SpatialVAEConfig(image_size=64, width=8, inner_width=8, latent_channels=4))


def _gen(**kw):
    return BandGenerator(BandGeneratorConfig(image_size=64, width=4, z_channels=2, **kw))


def _soft(bands: torch.Tensor, k: int = 4) -> torch.Tensor:
    onehot = torch.nn.functional.one_hot(bands, k).permute(0, 3, 1, 2).float()
    return torch.cat([onehot, torch.zeros(bands.shape[0], 2, *bands.shape[1:])], 1)


def _bands(n=2, size=64, seed=0):
    g = torch.Generator().manual_seed(seed)
    ramp = torch.linspace(0, 1, size).view(1, size, 1) + 0.3 * torch.rand(n, 1, size, generator=g)
    return torch.clamp((ramp.expand(n, size, size) * 4).long(), 0, 3)


def test_spatial_vae_is_fully_convolutional_with_a_grid_latent():
    vae = _vae().eval()
    for h, w in ((64, 64), (96, 160)):
        b = _bands(1, 64)[:, :1].expand(1, h, 64)[..., :1].expand(1, h, w).contiguous()
        x = vae.features(b, torch.zeros(1, h, w), torch.zeros(1, h, w))
        mu, logvar = vae.encode(x)
        assert mu.shape == logvar.shape == (1, 4, h // 8, w // 8)
        soft = vae.decode_map(mu)
        assert soft.shape == (1, 6, h, w)
        assert torch.allclose(soft[:, :4].sum(1), torch.ones(1, h, w), atol=1e-5)


def test_generator_heights_stay_inside_the_drawn_band():
    torch.manual_seed(0)
    g = _gen().train()
    with torch.no_grad():   # random weights, so the residual is far from zero
        for p in g.parameters():
            p.normal_(0, 0.5)
    g.eval()
    bands = _bands(2)
    soft = _soft(bands)
    frac = torch.from_numpy(np.stack([contour_fraction(b.numpy(), 4) for b in bands]))[:, None]
    h = g(soft, frac, torch.randn(2, 2, 8, 8))[:, 0]
    lo, hi = bands.float() / 4, (bands.float() + 1) / 4
    assert ((h >= lo - 1e-6) & (h <= hi + 1e-6)).all()
    assert h.std() > 0.05


def test_an_untrained_generator_is_contour_interpolation():
    g = _gen().eval()   # the output layer starts at zero: r = 0
    bands = _bands(1)
    frac = torch.from_numpy(contour_fraction(bands[0].numpy(), 4))[None, None]
    h = g(_soft(bands), frac, torch.zeros(1, 2, 8, 8))[0, 0].detach().numpy()
    expected = contour_surface(bands[0].numpy(), 4)
    clamped = (bands[0].numpy() + np.clip(frac[0, 0].numpy(), 0.02, 0.98)) / 4
    np.testing.assert_allclose(h, clamped, atol=1e-5)
    assert np.abs(h - expected).max() <= 0.02 / 4 + 1e-6


@pytest.mark.parametrize("make", [_vae, _gen, lambda: DemEncoder(DemEncoderConfig(z_channels=2, width=4))])
def test_save_load_gives_identical_outputs(make, tmp_path):
    torch.manual_seed(0)
    model = make().eval()
    save_model(model, tmp_path / "m")
    loaded = load_model(tmp_path / "m")
    bands = _bands(1)
    soft = _soft(bands)
    if isinstance(model, SpatialVAE):
        x = model.features(bands, torch.zeros(1, 64, 64), torch.zeros(1, 64, 64))
        a, b = model.encode(x)[0], loaded.encode(x)[0]
    elif isinstance(model, BandGenerator):
        f = torch.rand(1, 1, 64, 64)
        v = torch.randn(1, 2, 8, 8)
        a, b = model(soft, f, v), loaded(soft, f, v)
    else:
        d = torch.rand(1, 1, 64, 64)
        a, b = model(soft, d)[0], loaded(soft, d)[0]
    assert torch.equal(a, b)


def test_tiny_training_writes_a_complete_spatial_model(tiny_spatial):
    run_dir, pipe = tiny_spatial
    assert pipe.kind == "spatial" and pipe.latent and pipe.runtime.fully_convolutional
    for part in ("vae", "generator"):
        assert (run_dir / "model" / part / "model.safetensors").exists()
    import csv
    rows = list(csv.DictReader(open(run_dir / "gan_log.csv")))
    assert {"g_l1", "g_adv", "g_kl", "d_loss", "val_l1", "val_band_accuracy"} <= set(rows[0])
    assert (run_dir / "val" / "gan-epoch-002.png").exists()


def test_spatial_resume_is_exact(tiny_dataset, tmp_path):
    from terrasketch.train import load_config, run
    cfg = load_config("tiny-spatial")
    cfg.dataset = str(tiny_dataset)
    cfg.vae.epochs = cfg.gan.epochs = 2
    run(cfg, tmp_path / "straight", progress=False)
    run(cfg, tmp_path / "stopped", progress=False, stop_after=("gan", 1))
    run(cfg, tmp_path / "stopped", progress=False, resume=True)
    for part in ("vae", "generator"):
        a = load_file(tmp_path / "straight" / "model" / part / "model.safetensors")
        b = load_file(tmp_path / "stopped" / "model" / part / "model.safetensors")
        assert a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a), part


@pytest.fixture(scope="module")
def val_map(tiny_dataset):
    store = DatasetStore(tiny_dataset)
    return store.pair(store.records("val")[0])[0]


def test_one_sampling_rule_at_every_size(tiny_spatial, val_map):
    _, pipe = tiny_spatial
    big = np.kron(val_map, np.ones((3, 3, 1), np.uint8))[:150, :170]   # not a multiple of 16
    for m in (val_map, big):
        many = pipe.samples(m, [4, 5, 6], temperature=0.8)
        assert [r.height.shape for r in many] == [m.shape[:2]] * 3
        for s, r in zip((4, 5, 6), many):
            assert np.array_equal(r.height, pipe.generate(m, seed=s, temperature=0.8).height)
        v = pipe.variants(m, 3, temperature=0.8, seed=4)
        assert all(np.array_equal(a.height, b.height) for a, b in zip(v, many))
        assert np.abs(many[0].height - many[1].height).mean() > 1e-4
        cold = pipe.generate(m, seed=9, temperature=0.0)
        assert np.allclose(cold.height, pipe.generate(m).height, atol=1e-5)


def test_interpolation_endpoints_and_mismatched_sizes(tiny_spatial, val_map):
    _, pipe = tiny_spatial
    other = val_map[::-1].copy()
    frames = pipe.interpolate(val_map, other, [1.0, 0.5, 0.0])
    assert np.array_equal(frames[0].height, pipe.generate(val_map).height)
    assert np.array_equal(frames[2].height, pipe.generate(other).height)
    wide = np.kron(other, np.ones((2, 2, 1), np.uint8))
    assert pipe.interpolate(val_map, wide, [0.5])[0].height.shape == val_map.shape[:2]


def test_half_way_maps_keep_the_strokes_of_both_ends(shipped_pipeline, val_map):
    from terrasketch.sketch.encoding import RIDGE, VALLEY
    other = np.ascontiguousarray(val_map[::-1, ::-1])
    a, mid, b = shipped_pipeline.interpolate(val_map, other, [1.0, 0.5, 0.0])

    def strokes(r):
        return int((r.reconstruction[..., RIDGE] > 127).sum() + (r.reconstruction[..., VALLEY] > 127).sum())
    assert strokes(a) > 0 and strokes(b) > 0
    assert strokes(mid) >= 0.5 * (strokes(a) + strokes(b)) / 2   # averaged latents alone lose most


@pytest.mark.parametrize("size", [40, 64, 150])
def test_the_elevation_range_asked_for_is_exact(tiny_spatial, val_map, size):
    from PIL import Image
    _, pipe = tiny_spatial
    m = np.asarray(Image.fromarray(val_map).resize((size, size), Image.NEAREST))
    dem = pipe.generate(m).to_dem(0, 2500, 30)
    assert dem.elevation.min() == pytest.approx(0, abs=1e-3)
    assert dem.elevation.max() == pytest.approx(2500, abs=1e-2)


def test_reconstruction_is_a_valid_map(tiny_spatial, val_map):
    _, pipe = tiny_spatial
    rec = pipe.generate(val_map).reconstruction
    assert rec.shape == val_map.shape and rec.dtype == np.uint8
    assert set(np.unique(rec[..., BAND])) <= set(band_levels(4).tolist())
    assert (decode_bands(rec[..., BAND]) >= 0).all()


def _tiny_step(latent_weight: float, maps: torch.Tensor, target: torch.Tensor, **weights):
    """One cvae_gan_step of fresh tiny nets (seeded) with the adversarial term off and
    learning rates 0, so the gradients it leaves are comparable: the nets' .grad after it."""
    from terrasketch.kinds.spatial import GuideRule, cvae_gan_step, fractions, split_map
    from terrasketch.models.pix2pix import PatchConfig, PatchDiscriminator
    torch.manual_seed(0)
    vae, g = _vae().eval(), _gen(noise_channels=0)
    e = DemEncoder(DemEncoderConfig(image_size=64, z_channels=2, factor=8, width=4))
    d = PatchDiscriminator(PatchConfig(image_size=64, in_channels=g.config.map_channels, width=0.125))
    with torch.no_grad():
        soft = vae.decode_map(vae.encode(vae.features(*split_map(maps, 4)))[0])
    frac = fractions(soft, 4, GuideRule(carve=2.0))

    def sgd(*nets):
        return torch.optim.SGD([p for n in nets for p in n.parameters()], lr=0.0)
    losses = cvae_gan_step(g, e, d, sgd(g, e), sgd(d), soft, frac, target, torch.ones_like(target),
                           l1_weight=100.0, adv_weight=0.0, kl_weight=0.002, latent_weight=latent_weight, **weights)
    return losses, [p.grad.clone() for p in g.parameters()], [p.grad.clone() for p in e.parameters()]


def test_the_prior_branch_trains_the_generator_and_not_the_encoder(tiny_dataset):
    # BicycleGAN's cLR-GAN branch: v ~ N(0, I) in, the encoder's mu must find it again; only
    # the generator may learn from that (the encoder reading it from fakes would cheat)
    from terrasketch.data.augment import SketchDataset
    ds = SketchDataset(tiny_dataset, "train", None)
    maps, target = (torch.stack(t) for t in zip(*[ds[i][:2] for i in range(4)]))
    off, g_off, e_off = _tiny_step(0.0, maps, target)
    on, g_on, e_on = _tiny_step(1.0, maps, target)
    assert "g_latent" not in off and on["g_latent"] > 0 and np.isfinite(on["g_adv_prior"])
    assert all(torch.equal(a, b) for a, b in zip(e_off, e_on))            # the encoder: untouched by it
    assert any(not torch.equal(a, b) for a, b in zip(g_off, g_on))        # the generator: taught by it


def test_the_squared_error_term_adds_its_weight_times_the_mean_squared_miss(tiny_dataset):
    from terrasketch.data.augment import SketchDataset
    ds = SketchDataset(tiny_dataset, "train", None)
    maps, target = (torch.stack(t) for t in zip(*[ds[i][:2] for i in range(4)]))
    off, g_off, _ = _tiny_step(0.0, maps, target)
    on, g_on, _ = _tiny_step(0.0, maps, target, l2_weight=50.0)
    assert "g_l2" not in off and 0 < on["g_l2"] < on["g_l1"]   # heights 0..1: a squared miss is the smaller
    assert on["g_l1"] == off["g_l1"]                              # the same nets, the same terrain
    assert on["g_loss"] - off["g_loss"] == pytest.approx(50.0 * on["g_l2"], rel=1e-4)
    assert any(not torch.equal(a, b) for a, b in zip(g_off, g_on))   # and the generator learns from it


def test_a_run_with_the_optional_generator_terms_logs_them(tiny_dataset, tmp_path):
    import csv

    from terrasketch.train import load_config, run
    cfg = load_config("tiny-spatial")
    cfg.dataset = str(tiny_dataset)
    cfg.vae.epochs, cfg.gan.epochs, cfg.gan.latent_weight, cfg.gan.inband_weight = 1, 1, 0.5, 10.0
    cfg.gan.l2_weight = 20.0
    run(cfg, tmp_path / "run", progress=False)
    rows = list(csv.DictReader(open(tmp_path / "run" / "gan_log.csv")))
    # the three terms wired into training
    assert float(rows[0]["g_latent"]) > 0 and float(rows[0]["g_inband"]) > 0 and float(rows[0]["g_l2"]) > 0
    cfg.gan.z_channels = 0   # no variation latent: no prior to sample, a clear error
    from terrasketch.kinds import get_kind
    assert any("latent_weight" in p for p in get_kind("spatial").check(cfg))
    cfg.gan.l2_weight = -1.0
    assert any("l2_weight" in p for p in get_kind("spatial").check(cfg))


def test_the_in_band_term_sees_how_a_band_is_filled_not_where():
    from terrasketch.kinds.spatial import inband_w1
    torch.manual_seed(0)
    band = _bands(2)
    target = ((band + torch.rand(band.shape)) / 4)[:, None]
    shuffled = target.clone()
    for i in range(2):                          # the same values inside each band, elsewhere
        for k in range(4):
            m = band[i] == k
            vals = shuffled[i, 0][m]
            shuffled[i, 0][m] = vals[torch.randperm(len(vals))]
    assert float(inband_w1(shuffled, target, band)) < 1e-6
    middle = ((band + 0.5 + 0.2 * (torch.rand(band.shape) - 0.5)) / 4)[:, None].requires_grad_(True)
    loss = inband_w1(middle, target, band)      # the middle fifth of each band: W1 0.2 against a uniform fill
    assert 0.15 < float(loss.detach()) < 0.3
    loss.backward()
    assert middle.grad.abs().sum() > 0


def test_band_space_to_unit_spans_0_to_1_and_keeps_every_pixel_in_its_band():
    """Heights placed in bands to a terrain spanning exactly 0..1: the bands present fill the
    range, inner bands are only shifted and scaled, the lowest and highest stretched to the
    ends, the order of heights kept; a flat terrain is 0, one band is min-max normalised."""
    from terrasketch.kinds.spatial import band_space_to_unit
    rng = np.random.default_rng(4)
    for k, lo_b, hi_b in ((4, 0, 3), (4, 1, 2), (6, 1, 4), (2, 0, 1)):
        b = rng.integers(lo_b, hi_b + 1, (30, 30)).astype(np.int8)
        b[0, 0], b[0, 1] = lo_b, hi_b
        h = ((b + 0.1 + 0.8 * rng.random(b.shape)) / k).astype(np.float32)
        out = band_space_to_unit(h, b, k)
        n = hi_b - lo_b + 1
        assert out.dtype == np.float32 and out.min() == 0.0 and out.max() == 1.0
        pos = b - lo_b
        assert ((out >= pos / n - 1e-6) & (out <= (pos + 1) / n + 1e-6)).all()      # in its band
        inner = (b > lo_b) & (b < hi_b)
        np.testing.assert_allclose(out[inner], ((h[inner] - lo_b / k) * k / n), atol=1e-6)
        order = np.argsort(h.ravel(), kind="stable")
        assert (np.diff(out.ravel()[order]) >= 0).all()                              # monotone
    assert (band_space_to_unit(np.full((5, 5), 0.3, np.float32), np.ones((5, 5), np.int8), 4) == 0).all()
    one = np.array([[0.30, 0.40], [0.45, 0.35]], np.float32)
    np.testing.assert_allclose(band_space_to_unit(one, np.ones((2, 2), np.int8), 4), (one - 0.30) / 0.15, atol=1e-6)


def test_walls_where_a_band_is_skipped_become_a_slope_and_nothing_else_moves():
    """``soften_walls``: the pixels either side of a skipped band reach half-way into it (a
    jump of three bands: a whole band each) and take smoothed heights; every other pixel,
    a band edge of one step included, pixels without a band, and the terrain's lowest and
    highest pixels keep their height."""
    from terrasketch.kinds.spatial import soften_walls
    k = 4
    b = np.zeros((24, 24), np.int8)
    b[:, 12:] = 2                 # a cliff: band 0 beside band 2, band 1 skipped
    b[:6, 12:] = 3                # ... and band 0 beside band 3 up there: two skipped
    b[18:, :9] = 1                # band 1 beside band 0: one step, no wall
    b[20, 3] = -1                 # a pixel without a band
    rng = np.random.default_rng(0)
    h = ((np.maximum(b, 0) + 0.3 + 0.4 * rng.random(b.shape)) / k).astype(np.float32)
    h[10, 11] = 0.01              # the terrain's lowest pixel, at the foot of the cliff
    out = soften_walls(h, b, k, 0.7)
    assert out[10, 11] == 0.01 and out.min() == h.min() and out.max() == h.max()   # its range stays
    wall = np.zeros(b.shape, bool)
    wall[:, 11:13] = True         # the two columns either side of the cliff
    assert out.dtype == np.float32 and np.array_equal(out[~wall], h[~wall])
    low, high = out[:, 11], out[:, 12]
    reach = np.where(np.arange(24) < 6, 1.0, 0.5)        # half of the skipped bands
    assert (low >= 0).all() and (low <= (1 + reach) / k + 1e-6).all()
    assert (high <= (b[:, 12] + 1) / k + 1e-6).all() and (high >= (b[:, 12] - reach) / k - 1e-6).all()
    assert low.mean() > h[:, 11].mean() + 0.02 and high.mean() < h[:, 12].mean() - 0.02   # toward each other
    assert (low > 1 / k).any() and (high < b[:, 12] / k).any()                          # into the skipped bands
    step = lambda x: np.abs(np.diff(x, axis=1))[:, 11].mean()   # noqa: E731 (the jump across the edge)
    assert step(out) < 0.7 * step(h)
    # a cliff in one corner of a larger map: the same as smoothing the whole map (the walls
    # are smoothed on a box around them)
    from terrasketch.arrays import gaussian_blur
    big = np.ones((80, 90), np.int8)
    big[50:70, 60:75] = 3
    hb = ((big + 0.2 + 0.6 * rng.random(big.shape)) / k).astype(np.float32)
    got = soften_walls(hb, big, k, 0.7)
    moved = got != hb
    assert moved.any() and not moved[:45].any() and not moved[:, :55].any()
    whole = gaussian_blur(hb, 0.7)
    lo = np.where(big == 3, 2.5 / k, 1 / k)
    hi = np.where(big == 3, 4 / k, 2.5 / k)
    np.testing.assert_array_equal(got[moved], np.clip(whole, lo, hi)[moved])
    steps = np.array([[0, 1, 2, 3]] * 4, np.int8)        # one band at a time: no wall
    assert np.array_equal(soften_walls(h[:4, :4], steps, k, 0.7), h[:4, :4])


def test_a_drawn_cliff_is_a_slope_along_its_outline_and_edits_still_give_the_whole_terrain(shipped_pipeline):
    """The shipped model on a mesa drawn in band 4 on a band-2 plain (band 3 skipped): the
    jump across its outline (between pixels the decoded map puts two bands apart) is spread
    over the pixels either side (``walls`` in the folder), at the typical pixel size and at
    30 m, and nothing else moves; an edit's terrain is still the whole regeneration's."""
    from terrasketch import TerrainPipeline
    from terrasketch.evaluate.metrics import band_agreement
    from terrasketch.sketch.encoding import encode_map
    p = shipped_pipeline
    assert p.runtime.wall_sigma == 0.7
    s = 192
    yy, xx = np.mgrid[:s, :s]
    bands = np.ones((s, s), np.int8)
    bands[np.hypot(yy - 96, xx - 90) < 50 + 8 * np.sin(3 * np.arctan2(yy - 96, xx - 90))] = 3
    none = np.zeros((s, s), bool)
    m = encode_map(bands, none, none)
    sheer = TerrainPipeline.from_pretrained()
    sheer.runtime.wall_sigma = 0.0                     # every pixel held in its band
    assert p.runtime.band_ranges([p.runtime.prepare(m)]).tolist() == [[1, 3]]   # the bands drawn
    for px in (None, 30):
        got, before = p.generate(m, pixel_size=px), sheer.generate(m, pixel_size=px)
        decoded = decode_bands(got.reconstruction[..., BAND], p.bands).astype(int)
        # stage 1 decodes a pixel of the mesa's edge as band 1, never drawn; kept to the drawn
        # bands, the plain lies at the bottom of the range (that pixel was its lowest point,
        # the plain at 35 % of the range: band agreement 0.21)
        assert set(np.unique(decoded)) == {1, 3} and band_agreement(got.height, m) > 0.95
        across = np.abs(np.diff(decoded, axis=1)) >= 2   # pixel pairs either side of the cliff
        assert across.sum() > 50
        jumps = [np.abs(np.diff(h, axis=1))[across].mean() for h in (got.height, before.height)]
        assert jumps[0] < 0.8 * jumps[1], (px, jumps)
        wall = np.zeros(decoded.shape, bool)             # pixels with a 4-neighbour two bands away
        wall[:, 1:] |= across
        wall[:, :-1] |= across
        down = np.abs(np.diff(decoded, axis=0)) >= 2
        wall[1:] |= down
        wall[:-1] |= down
        assert np.array_equal(got.height[~wall], before.height[~wall])   # nothing else moves
        assert got.height.min() == 0 and got.height.max() == 1
    e = m.copy()
    e[60:63, 20:170, 0] = 255                          # a ridge across the plain and the mesa
    cache = p.edit_cache(min_pixels=0)
    p.generate(m, edits=cache)
    assert np.abs(p.generate(e, edits=cache).height - p.generate(e).height).max() < 1e-5 and cache.regions == 1


def test_decoded_maps_keep_to_the_bands_their_map_drew():
    """``keep_drawn_bands``: a pixel whose most likely band lies outside its map's drawn
    range gets the most likely band inside it; every other pixel, and every map without
    ranges, is left as decoded."""
    from terrasketch.kinds.spatial import drawn_ranges, keep_drawn_bands
    from terrasketch.models.band_generator import band_argmax
    from terrasketch.sketch.encoding import band_levels
    torch.manual_seed(0)
    soft = torch.softmax(torch.randn(2, 4, 6, 7), 1)
    soft = torch.cat([soft, torch.rand(2, 2, 6, 7)], 1)          # the band and stroke channels
    maps = np.zeros((2, 6, 7, 3), np.uint8)
    levels = band_levels(4)
    maps[0, ..., BAND] = levels[1]
    maps[0, :, 4:, BAND] = levels[2]                              # map 0 drew bands 1 and 2
    maps[1, ..., BAND] = levels[0]
    maps[1, 3:, :, BAND] = levels[3]                              # map 1 drew bands 0 to 3
    ranges = drawn_ranges(list(maps), 4)
    assert ranges.tolist() == [[1, 2], [0, 3]]
    out = keep_drawn_bands(soft, 4, ranges)
    before, after = band_argmax(soft, 4), band_argmax(out, 4)
    stray = (before[0] < 1) | (before[0] > 2)
    assert stray.any() and ((after[0] >= 1) & (after[0] <= 2)).all()
    assert torch.equal(out[0][:, ~stray], soft[0][:, ~stray]) and torch.equal(out[1], soft[1])
    assert torch.equal(out[:, 4:], soft[:, 4:])                   # strokes untouched
    torch.testing.assert_close(out[0, :4].sum(0), torch.ones(6, 7))
    two = soft[0, 1:3, stray]                                     # the drawn bands' odds kept
    torch.testing.assert_close(out[0, 1:3, stray], two / two.sum(0), rtol=1e-5, atol=1e-6)
    assert keep_drawn_bands(soft, 4, None) is soft


def test_a_student_starts_from_the_teacher_with_its_deepest_levels_left_out():
    from terrasketch.kinds.spatial import init_from_teacher
    torch.manual_seed(0)
    teacher = _gen(levels=4)
    torch.nn.init.normal_(teacher.out.weight, std=0.1)   # a teacher that is not contour interpolation
    teacher.eval()
    soft, guide = _soft(_bands()), torch.rand(2, 2, 64, 64) * 0.8 + 0.1
    v = torch.randn(2, 2, 8, 8)
    twin = _gen(levels=4)
    assert init_from_teacher(twin, teacher) == len(twin.state_dict())
    with torch.no_grad():
        assert torch.equal(twin.eval()(soft, guide, v), teacher(soft, guide, v))
    student = _gen(levels=3)
    copied = init_from_teacher(student, teacher)
    assert copied == len(student.state_dict())         # every tensor it has, the deepest conv by half
    w = student.state_dict()["ups.2.1.0.weight"]
    assert torch.equal(w, teacher.state_dict()["ups.2.1.0.weight"][:, w.shape[1]:])
    with torch.no_grad():
        assert not torch.equal(student.eval()(soft, guide, v), _gen(levels=3).eval()(soft, guide, v))


def test_distilling_brings_the_student_to_the_teachers_heights():
    from terrasketch.kinds.spatial import distil_step
    torch.manual_seed(0)
    teacher = _gen(levels=4)
    torch.nn.init.normal_(teacher.out.weight, std=0.1)
    teacher.eval()
    for p in teacher.parameters():
        p.requires_grad_(False)
    student = _gen(levels=3)     # from scratch: contour interpolation
    opt = torch.optim.Adam(student.parameters(), lr=3e-3)
    soft, guide = _soft(_bands(4)), torch.rand(4, 2, 64, 64) * 0.8 + 0.1
    target = torch.rand(4, 1, 64, 64)
    losses = [distil_step(student, teacher, opt, soft, guide, target, torch.ones(4, 1, 64, 64),
                          l1_weight=100.0, z_factor=8) for _ in range(40)]
    assert losses[-1]["g_teacher_l1"] < 0.5 * losses[0]["g_teacher_l1"]
    assert all(p.grad is None for p in teacher.parameters())      # the teacher stays as it is
    assert {"g_teacher_l1", "g_l1", "g_loss", "g_rough_ratio"} <= set(losses[0])


def test_the_emas_decay_warms_up_over_the_first_steps_when_asked():
    """``gan.ema_warmup``: the EMA's decay rises from 0.1 to ``ema`` over the optimiser's first
    steps (counted by Adam's own state, which a resumed run restores), so that after 2,000
    steps nothing of a distant start is left; without it the decay is ``ema`` from the first
    step, and 13.5 % of the start is left."""
    from terrasketch.kinds.spatial import _steps, ema_decay
    assert ema_decay(0.999, 0, False) == ema_decay(0.999, 5000, False) == 0.999
    assert ema_decay(0.999, 0, True) == pytest.approx(0.1)
    decays = [ema_decay(0.999, n, True) for n in range(0, 20000, 50)]
    assert all(a <= b for a, b in zip(decays, decays[1:])) and decays[-1] == 0.999
    assert np.prod([ema_decay(0.999, n, True) for n in range(2000)]) < 1e-6 < 0.13 < 0.999 ** 2000
    net = torch.nn.Linear(3, 1)
    opt = torch.optim.Adam(net.parameters())
    assert _steps(opt) == 0
    for _ in range(3):
        opt.zero_grad()
        net(torch.ones(1, 3)).sum().backward()
        opt.step()
    assert _steps(opt) == 3


def test_a_distilled_run_exports_the_students_shape_with_the_teachers_guide(tiny_spatial, tiny_dataset, tmp_path):
    import csv

    from terrasketch.errors import TerrasketchError
    from terrasketch.train import load_config, run
    teacher_dir, teacher_pipe = tiny_spatial
    cfg = load_config("tiny-spatial")
    cfg.dataset = str(tiny_dataset)
    cfg.vae.epochs, cfg.gan.epochs = 1, 1
    cfg.gan.teacher, cfg.gan.levels, cfg.gan.ground_reach = str(teacher_dir / "model"), 3, 0.0
    cfg.gan.ema_warmup = True
    run(cfg, tmp_path / "run", progress=False)
    g = load_model(tmp_path / "run" / "model" / "generator")
    t = teacher_pipe.runtime.generator.config
    assert g.config.levels == 3 and g.config.width == t.width
    assert (g.config.ground_reach, g.config.far_end, g.config.noise_channels) == (t.ground_reach, t.far_end,
                                                                                  t.noise_channels)
    rows = list(csv.DictReader(open(tmp_path / "run" / "gan_log.csv")))
    assert float(rows[0]["g_teacher_l1"]) > 0 and float(rows[0]["val_teacher_l1"]) > 0
    assert "d_loss" not in rows[0]                                   # no discriminator
    cfg.gan.teacher = str(tmp_path / "nowhere")
    with pytest.raises(TerrasketchError, match="gan.teacher"):
        run(cfg, tmp_path / "bad", progress=False)
