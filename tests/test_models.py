"""Tests of terrasketch.models on tiny CPU configs: shapes, losses, the GAN step, model folders."""

from __future__ import annotations

import copy
import json

import pytest
import torch
from safetensors.torch import load_file
from torch import nn

from terrasketch.errors import TerrasketchError
from terrasketch.models import (
    ConfigError,
    PatchConfig,
    PatchDiscriminator,
    TopoVAE,
    UNetConfig,
    UNetGenerator,
    VAEConfig,
    adversarial_loss,
    dem_to_signed,
    gan_step,
    load_model,
    read_model_info,
    save_model,
    signed_to_dem,
    vae_dem_loss,
    vae_loss,
)
from terrasketch.sketch.encoding import BAND, RIDGE, VALLEY

W = 0.125  # toy width: 4..128 VAE channels, ngf 8


def tiny_vae(size=64, **kw):
    return TopoVAE(VAEConfig(image_size=size, width=W, latent_dim=16, **kw))


def tiny_unet(size=64, **kw):
    return UNetGenerator(UNetConfig(image_size=size, width=W, **kw))


def tiny_patch(size=64, **kw):
    return PatchDiscriminator(PatchConfig(image_size=size, width=W, **kw))


def maps(n=4, size=64, seed=0):
    """Map-like batch: binary ridge/valley strokes, 4-level bands."""
    g = torch.Generator().manual_seed(seed)
    x = torch.zeros(n, 3, size, size)
    x[:, RIDGE] = (torch.rand(n, size, size, generator=g) < 0.05).float()
    x[:, VALLEY] = (torch.rand(n, size, size, generator=g) < 0.05).float()
    ramp = torch.linspace(0, 1, size).view(1, 1, size).expand(n, size, size)
    x[:, BAND] = (torch.clamp((ramp * 4).floor(), max=3) + 1) * 64 / 255
    return x


# ---------------------------------------------------------------- shapes and architecture

@pytest.mark.parametrize("size", [64, 128])
def test_output_shapes(size):
    torch.manual_seed(0)
    x = torch.rand(2, 3, size, size)
    vae = tiny_vae(size)
    recon, mu, logvar = vae(x)
    assert recon.shape == x.shape and mu.shape == logvar.shape == (2, 16)
    assert vae.decode(mu).shape == x.shape

    only_vae = tiny_vae(size, out_channels=1)  # "Only VAE": map in, DEM out
    assert only_vae(x)[0].shape == (2, 1, size, size)

    dem = tiny_unet(size)(x)
    assert dem.shape == (2, 1, size, size)
    assert dem.min() >= -1 and dem.max() <= 1

    patches = tiny_patch(size)(x, dem)
    side = size // 8 - 2  # 70x70 PatchGAN: three stride-2 convs, two stride-1 4x4 convs
    assert patches.shape == (2, 1, side, side)


def test_vae_decode_is_a_probability_and_reparameterisation_uses_the_generator():
    vae = tiny_vae().eval()
    z = torch.randn(3, 16) * 100  # saturating latents still decode inside 0..1
    out = vae.decode(z)
    assert out.min() >= 0 and out.max() <= 1
    assert torch.allclose(out, torch.sigmoid(vae.decode_logits(z)))

    x = maps(2)
    with torch.no_grad():
        a = vae(x, torch.Generator().manual_seed(7))[0]
        b = vae(x, torch.Generator().manual_seed(7))[0]
        c = vae(x, torch.Generator().manual_seed(8))[0]
        logits = vae(x, torch.Generator().manual_seed(7), return_logits=True)[0]
    assert torch.equal(a, b) and not torch.equal(a, c)
    assert torch.allclose(torch.sigmoid(logits), a)


def test_vae_width_and_bottleneck():
    cfg = VAEConfig(image_size=256)
    assert cfg.channels == [32, 64, 128, 256, 512, 1024] and cfg.bottleneck_size == 4
    assert VAEConfig(image_size=128, width=0.1).channels[0] == 4  # never narrower than 4
    vae = TopoVAE(cfg)
    assert vae.to_mu.in_features == 1024 * 4 * 4 and vae.to_mu.out_features == 128
    with pytest.raises(ConfigError):
        VAEConfig(image_size=100)
    with pytest.raises(ValueError, match="expects"):
        tiny_vae(64).encode(torch.rand(1, 3, 128, 128))


def test_unet_levels_dropout_and_norms():
    assert [UNetConfig(image_size=s).levels for s in (64, 128, 256)] == [6, 7, 8]
    assert UNetConfig(image_size=256).widths == [64, 128, 256, 512, 512, 512, 512, 512]
    for size, n_dropout in [(64, 1), (128, 2)]:
        g = tiny_unet(size)
        assert sum(isinstance(m, nn.Dropout) for m in g.modules()) == n_dropout
        bn_in = [any(isinstance(m, nn.BatchNorm2d) for m in d) for d in g.downs]
        assert bn_in[0] is False and bn_in[-1] is False and all(bn_in[1:-1])
    assert not any(isinstance(m, nn.Dropout) for m in tiny_unet(64, dropout=0.0).modules())
    with pytest.raises(ConfigError):
        UNetConfig(image_size=64, levels=7)


def test_patch_discriminator_layout():
    d = PatchDiscriminator(PatchConfig())
    convs = [m for m in d.modules() if isinstance(m, nn.Conv2d)]
    assert [c.out_channels for c in convs] == [64, 128, 256, 512, 1]
    assert [c.stride[0] for c in convs] == [2, 2, 2, 1, 1]
    assert convs[0].in_channels == 4  # map (3) + DEM (1)
    assert sum(isinstance(m, nn.BatchNorm2d) for m in d.modules()) == 3


def test_dem_range_mapping_round_trips():
    d = torch.rand(2, 1, 8, 8)
    assert torch.allclose(signed_to_dem(dem_to_signed(d)), d)
    assert dem_to_signed(torch.tensor([0.0, 1.0])).tolist() == [-1.0, 1.0]


# ---------------------------------------------------------------- VAE losses

def test_vae_loss_perfect_reconstruction_is_near_zero():
    target = (torch.rand(2, 3, 16, 16) < 0.3).float()
    mu, logvar = torch.zeros(2, 8), torch.zeros(2, 8)
    parts = vae_loss((2 * target - 1) * 40, target, mu, logvar)  # saturated logits
    for name in ("bce_g", "bce_r", "bce_b", "kl", "total"):
        assert parts[name].item() < 1e-6, name
    probs = vae_loss(target, target, mu, logvar, from_logits=False)
    assert probs["total"].item() < 1e-6


def test_vae_loss_channels_weighting_and_reductions():
    torch.manual_seed(0)
    target = maps(2, 16)
    logits = torch.randn(2, 3, 16, 16)
    mu, logvar = torch.randn(2, 8), torch.randn(2, 8) * 0.1
    a1 = vae_loss(logits, target, mu, logvar, alpha=1.0)
    a5 = vae_loss(logits, target, mu, logvar, alpha=5.0)
    for k in ("bce_g", "bce_r", "bce_b", "kl"):
        assert torch.equal(a1[k], a5[k])
    expected = a5["bce_g"] + 5 * (a5["bce_r"] + a5["bce_b"]) + 0.65 * a5["kl"]
    assert torch.allclose(a5["total"], expected)
    assert torch.allclose(a5["total"] - a1["total"], 4 * (a1["bce_r"] + a1["bce_b"]))

    # Sum over the pixels of each channel, mean over the batch; "mean" is that / (H*W).
    per_pixel = vae_loss(logits, target, mu, logvar, reduction="mean")
    for k in a5:
        assert torch.allclose(per_pixel[k] * 256, a5[k], rtol=1e-5)
    by_hand = nn.functional.binary_cross_entropy_with_logits(
        logits[:, BAND], target[:, BAND], reduction="sum") / 2
    assert torch.allclose(a5["bce_g"], by_hand)


def test_vae_loss_uses_the_encoding_channel_order():
    target = maps(1, 16)
    logits = (2 * target - 1) * 40
    logits[:, RIDGE] = -logits[:, RIDGE]  # get only the ridges wrong
    parts = vae_loss(logits, target, torch.zeros(1, 4), torch.zeros(1, 4))
    assert parts["bce_r"] > 100 and parts["bce_b"] < 1e-6
    right = vae_loss((2 * target - 1) * 40, target, torch.zeros(1, 4), torch.zeros(1, 4))
    assert torch.allclose(parts["bce_g"], right["bce_g"])  # bands untouched


def test_kl_term_and_one_channel_loss():
    mu, logvar = torch.ones(3, 10), torch.zeros(3, 10)  # KL = 0.5 * sum(mu^2) = 5 per image
    target = torch.rand(3, 1, 8, 8)
    out = vae_dem_loss(torch.zeros(3, 1, 8, 8), target, mu, logvar, gamma=0.5)
    assert out["kl"].item() == pytest.approx(5.0)
    assert out["bce"].item() == pytest.approx(64 * torch.log(torch.tensor(2.0)).item(), rel=1e-5)
    assert out["total"].item() == pytest.approx(out["bce"].item() + 2.5)
    with pytest.raises(ValueError):
        vae_loss(torch.zeros(1, 1, 8, 8), torch.zeros(1, 1, 8, 8), mu, logvar)


def test_vae_training_steps_lower_the_loss():
    torch.manual_seed(0)
    vae = tiny_vae().train()
    opt = torch.optim.Adam(vae.parameters(), lr=3e-3)
    x, gen = maps(4), torch.Generator().manual_seed(0)
    losses = []
    for _ in range(20):
        logits, mu, logvar = vae(x, gen, return_logits=True)
        loss = vae_loss(logits, x, mu, logvar)["total"]
        opt.zero_grad()
        loss.backward()
        opt.step()
        losses.append(loss.item())
    assert losses[-1] < 0.85 * losses[0]


# ---------------------------------------------------------------- the GAN step

def gan_batch(n=4, size=64):
    cond = maps(n, size, seed=3)
    target = dem_to_signed(cond[:, BAND:BAND + 1])  # a learnable map -> DEM relation
    return cond, target


def adam(module):
    return torch.optim.Adam(module.parameters(), lr=2e-4, betas=(0.5, 0.999))


def run_step(g0, d0, adv_weight, seed=123):
    """gan_step on fresh copies; returns (G, D, the losses)."""
    g, d = copy.deepcopy(g0), copy.deepcopy(d0)
    cond, target = gan_batch()
    torch.manual_seed(seed)  # the same dropout masks in every run
    out = gan_step(g, d, adam(g), adam(d), cond, target, adv_weight=adv_weight)
    return g, d, out


def d_step_by_hand(g0, d0, seed=123):
    """The discriminator update alone, as gan_step should do it: (fake, D after, D's grads)."""
    g, d = copy.deepcopy(g0), copy.deepcopy(d0)
    cond, target = gan_batch()
    torch.manual_seed(seed)
    fake = g(cond)
    opt = adam(d)
    loss = 0.5 * (adversarial_loss(d(cond, target), True)
                  + adversarial_loss(d(cond, fake.detach()), False))
    loss.backward()
    grads = [p.grad.clone() for p in d.parameters()]
    opt.step()
    return g, fake, d, grads


def test_adversarial_term_carries_gradient_into_the_generator():
    torch.manual_seed(0)
    g0, d0 = tiny_unet().train(), tiny_patch().train()
    grads = {}
    for key, w in [("l1_only", 0.0), ("l1_only_again", 0.0), ("with_adv", 1.0)]:
        g, _, _ = run_step(g0, d0, w)
        grads[key] = [p.grad.clone() for p in g.parameters()]
    assert all(torch.equal(a, b) for a, b in zip(grads["l1_only"], grads["l1_only_again"]))
    diff = torch.cat([(a - b).flatten() for a, b in zip(grads["with_adv"], grads["l1_only"])])
    assert diff.norm() > 1e-4

    # The difference is exactly the gradient of the adversarial term through the updated D.
    g, fake, d, _ = d_step_by_hand(g0, d0)
    cond, _ = gan_batch()
    adv = adversarial_loss(d(cond, fake), True)
    expected = torch.cat([e.flatten() for e in torch.autograd.grad(adv, list(g.parameters()))])
    scale = max(x.abs().max() for x in grads["l1_only"])
    assert torch.allclose(diff, expected, atol=1e-5 * scale + 1e-7, rtol=1e-3)


def test_discriminator_is_updated_by_its_step_and_frozen_in_the_generator_step():
    torch.manual_seed(1)
    g0, d0 = tiny_unet().train(), tiny_patch().train()
    _, _, d_expected, d_grads = d_step_by_hand(g0, d0)
    _, d, out = run_step(g0, d0, adv_weight=1.0)
    before, after = list(d0.parameters()), list(d.parameters())
    # Changed by the D step...
    assert any(not torch.equal(a, b) for a, b in zip(before, after))
    # ...and by nothing else: parameters as after the D update alone, and no G-step gradient
    # accumulated in D (its .grad is the D step's own).
    for p, q in zip(after, d_expected.parameters()):
        assert torch.allclose(p, q, atol=1e-7)
    for p, gd in zip(after, d_grads):
        assert torch.allclose(p.grad, gd, atol=1e-7)
    assert all(p.requires_grad for p in after)
    assert set(out) == {"d_real", "d_fake", "d_loss", "g_adv", "g_l1", "g_loss"}
    assert out["g_loss"] == pytest.approx(out["g_adv"] + 100 * out["g_l1"], rel=1e-5)


def test_gan_step_restores_requires_grad_flags():
    g, d = tiny_unet().train(), tiny_patch().train()
    frozen = next(d.parameters())
    frozen.requires_grad_(False)
    cond, target = gan_batch()
    gan_step(g, d, adam(g), torch.optim.Adam([p for p in d.parameters() if p.requires_grad]),
             cond, target)
    assert frozen.requires_grad is False
    assert all(p.requires_grad for p in list(d.parameters())[1:])


def test_gan_steps_lower_the_l1_loss():
    torch.manual_seed(0)
    g, d = tiny_unet().train(), tiny_patch().train()
    opt_g, opt_d = adam(g), adam(d)
    for group in opt_g.param_groups:
        group["lr"] = 2e-3
    cond, target = gan_batch()
    l1 = [gan_step(g, d, opt_g, opt_d, cond, target)["g_l1"] for _ in range(12)]
    assert l1[-1] < 0.7 * l1[0]


# ---------------------------------------------------------------- model folders

def _warm_batchnorm(model, *inputs):
    """A few train-mode passes so BatchNorm running stats differ from their defaults."""
    model.train()
    with torch.no_grad():
        for _ in range(2):
            model(*inputs)
    return model.eval()


FAMILIES = {
    "vae": (tiny_vae, lambda m, x, y: m.decode(m.encode(x)[0])),
    "unet": (tiny_unet, lambda m, x, y: m(x)),
    "patch": (tiny_patch, lambda m, x, y: m(x, y)),
}


@pytest.mark.parametrize("family", FAMILIES)
def test_save_load_gives_identical_outputs(family, tmp_path):
    build, run = FAMILIES[family]
    torch.manual_seed(0)
    model = build()
    x, y = maps(2), torch.rand(2, 1, 64, 64)
    _warm_batchnorm(model, *((x, y) if family == "patch" else (x,)))
    extra = {"sketch": {"channels": ["ridges", "bands", "valleys"], "bands": 4},
             "dem_range": [0.0, 1.0]}
    save_model(model, tmp_path / "m", extra=extra)
    assert sorted(p.name for p in (tmp_path / "m").iterdir()) == ["config.json", "model.safetensors"]

    loaded = load_model(tmp_path / "m")
    assert type(loaded) is type(model) and not loaded.training
    assert loaded.config == model.config
    with torch.no_grad():
        assert torch.equal(run(loaded, x, y), run(model, x, y))
    info = read_model_info(tmp_path / "m")
    assert info.class_name == type(model).__name__ and info.extra == extra
    assert info.num_parameters == sum(p.numel() for p in model.parameters())


@pytest.mark.filterwarnings("ignore::DeprecationWarning")  # raised inside torch.compile's imports
def test_save_strips_wrapper_prefixes(tmp_path):
    model = tiny_unet().eval()
    inner = tiny_vae().eval()
    inner.decoder = torch.compile(inner.decoder)  # a compiled submodule: "decoder._orig_mod.0..."
    assert any("_orig_mod" in k for k in inner.state_dict())
    save_model(inner, tmp_path / "inner")
    assert isinstance(load_model(tmp_path / "inner"), TopoVAE)
    for i, wrapped in enumerate([nn.DataParallel(model), torch.compile(model)]):
        save_model(wrapped, tmp_path / str(i))
        keys = load_file(str(tmp_path / str(i) / "model.safetensors")).keys()
        assert not any(k.startswith(("module.", "_orig_mod.")) for k in keys)
        assert set(keys) == set(model.state_dict())
        assert isinstance(load_model(tmp_path / str(i)), UNetGenerator)


def test_load_errors(tmp_path):
    with pytest.raises(TerrasketchError, match="does not exist"):
        load_model(tmp_path / "nowhere")
    (tmp_path / "empty").mkdir()
    with pytest.raises(TerrasketchError, match="config.json"):
        load_model(tmp_path / "empty")

    folder = save_model(tiny_patch(), tmp_path / "m")
    cfg_path = folder / "config.json"
    original = json.loads(cfg_path.read_text())

    cfg_path.write_text(json.dumps({**original, "class": "Transformer"}))
    with pytest.raises(TerrasketchError, match="unknown model class 'Transformer'"):
        load_model(folder)

    # A config whose architecture differs from the stored weights.
    cfg_path.write_text(json.dumps({**original, "config": {**original["config"], "width": 0.25}}))
    with pytest.raises(TerrasketchError, match="weights do not match config"):
        load_model(folder)

    cfg_path.write_text(json.dumps({**original, "config": {**original["config"], "dpi": 3}}))
    with pytest.raises(TerrasketchError, match="unknown fields"):
        load_model(folder)

    # Weights of another model of the same class under this config: caught by the checksum.
    other = save_model(tiny_patch(), tmp_path / "other")
    cfg_path.write_text(json.dumps(original))
    (folder / "model.safetensors").write_bytes((other / "model.safetensors").read_bytes())
    with pytest.raises(TerrasketchError, match="weights do not match config"):
        load_model(folder)

    (folder / "model.safetensors").unlink()
    with pytest.raises(TerrasketchError, match="no model.safetensors"):
        load_model(folder)

    cfg_path.write_text("{not json")
    with pytest.raises(TerrasketchError, match="cannot read"):
        load_model(folder)


def test_save_rejects_unknown_modules_and_bad_extra(tmp_path):
    with pytest.raises(TerrasketchError, match="cannot save"):
        save_model(nn.Linear(2, 2), tmp_path / "x")
    with pytest.raises(TypeError, match="JSON"):
        save_model(tiny_patch(), tmp_path / "y", extra={"bad": object()})


def test_texture_noise_is_fixed_at_inference_and_fresh_in_training():
    import torch

    from terrasketch.models.band_generator import BandGenerator, BandGeneratorConfig, texture_noise
    assert torch.equal(texture_noise(2, 1, 32, 48), texture_noise(1, 1, 32, 48).expand(2, -1, -1, -1))
    assert not torch.equal(texture_noise(1, 1, 32, 32, seed=None), texture_noise(1, 1, 32, 32, seed=None))
    torch.manual_seed(0)
    g = BandGenerator(BandGeneratorConfig(image_size=32, width=4, levels=2, z_channels=0, noise_channels=1))
    torch.nn.init.normal_(g.out.weight, std=0.5)            # a residual that shows the noise
    soft = torch.softmax(torch.randn(1, 6, 32, 32), 1)
    guide = torch.rand(1, 2, 32, 32)
    g.eval()
    assert torch.equal(g(soft, guide), g(soft, guide))      # one map, one terrain
    g.train()
    assert not torch.equal(g(soft, guide), g(soft, guide))  # training sees fresh grain


def test_the_inference_detail_keeps_bands_and_strokes_and_grains_steep_ground_most():
    """``detail``: at inference a further channel of the fixed noise, in the logit, scaled by
    the square root of the local slope (averaged by ``box_mean``). Every pixel stays in its
    band, a locked stroke keeps its height, steep ground gets more grain than flat ground, the
    network's own noise channel is the same field as before, and training never sees it."""
    from terrasketch.models._config import ConfigError
    from terrasketch.models.band_generator import (
        BandGenerator,
        BandGeneratorConfig,
        box_mean,
        local_roughness,
        texture_noise,
    )
    torch.manual_seed(0)
    cfg = dict(image_size=64, width=4, levels=2, z_channels=0, noise_channels=1, stroke_lock=1.0)
    plain = BandGenerator(BandGeneratorConfig(**cfg)).eval()
    torch.nn.init.normal_(plain.out.weight, std=0.05)
    grained = BandGenerator(BandGeneratorConfig(**cfg, detail=0.5)).eval()
    grained.load_state_dict(plain.state_dict())
    assert grained.config.texture_channels == 2 and plain.config.texture_channels == 1
    # one band; the guide a ramp steep on the right half, flat on the left, a locked stroke down column 8
    soft = torch.zeros(1, 6, 64, 64)
    soft[:, 1] = 1.0
    ramp = torch.cat([torch.full((32,), 0.5), torch.linspace(0.1, 0.9, 32)])
    guide = torch.stack([ramp.expand(64, 64), torch.zeros(64, 64)])[None].clone()
    guide[0, 1, :, 8] = 1.0
    h0, h1 = plain(soft, guide), grained(soft, guide)
    two = texture_noise(1, 2, 64, 64)
    assert torch.equal(two[:, :1], texture_noise(1, 1, 64, 64))   # the network's own grain as before
    assert ((h1 >= 0.25) & (h1 <= 0.5)).all()                   # band 1 of 4: [1/4, 2/4]
    assert torch.allclose(h1[..., 8], h0[..., 8])               # the lock holds the stroke
    extra = local_roughness(h1, 8) - local_roughness(h0, 8)
    assert extra[..., 1:-1, 5:7].mean() > 2 * extra[..., 1:-1, 1:3].mean() > 0
    grained.train()
    torch.manual_seed(1)
    a = grained(soft, guide)
    torch.manual_seed(1)
    plain.train()
    assert torch.equal(a, plain(soft, guide))                  # training: the network alone
    x = torch.rand(2, 1, 37, 50)
    for k in (1, 3, 9):                                        # the box cut at the edges, as avg_pool2d's
        want = torch.nn.functional.avg_pool2d(x, k, 1, k // 2, count_include_pad=False)
        assert torch.allclose(box_mean(x, k), want, atol=1e-6)
    for bad in (dict(detail=-0.1), dict(detail_slope=0.0)):
        with pytest.raises(ConfigError, match="must be"):
            BandGeneratorConfig(**bad)


def test_roughness_l1_ignores_where_bumps_sit_but_not_how_strong_they_are():
    import torch

    from terrasketch.models.band_generator import roughness_l1
    torch.manual_seed(0)
    rough = torch.randn(1, 1, 64, 64) * 0.05
    moved = torch.randn(1, 1, 64, 64) * 0.05                 # the same strength, other bumps
    assert roughness_l1(moved, rough) < 0.25 * roughness_l1(torch.zeros_like(rough), rough)
    assert roughness_l1(rough, rough) == 0
    assert roughness_l1(2 * rough, rough) > 0.5 * roughness_l1(torch.zeros_like(rough), rough)


@pytest.mark.parametrize("model", ["spatial-128", "cpu-128"])
def test_folding_batchnorm_keeps_the_shipped_networks_outputs(model):
    from terrasketch.models import load_model
    from terrasketch.models.fuse import fold_batchnorm
    from terrasketch.pipeline import TerrainPipeline, shipped_model_dir
    folder = shipped_model_dir(model)
    pipe = TerrainPipeline.from_pretrained(folder)
    for name, folded in pipe.runtime.parts.items():
        assert not any(isinstance(m, nn.BatchNorm2d) for m in folded.modules())   # the pipeline folds
        plain = load_model(folder / name).eval()
        again = copy.deepcopy(plain)
        assert fold_batchnorm(again) > 0
        torch.manual_seed(0)
        for m_plain, m_fold in ((plain, again), (plain, folded)):
            if name == "generator" and model == "spatial-128":
                c = plain.config
                soft = torch.softmax(torch.randn(2, c.map_channels, 64, 64), 1)
                args = (soft, torch.rand(2, 2, 64, 64), torch.randn(2, c.z_channels, 8, 8))
            elif name == "vae" and model == "spatial-128":
                args = (torch.randn(2, plain.config.in_channels, 64, 64),)
                m_plain, m_fold = m_plain.encode, m_fold.encode
            elif name == "generator":                      # the paper's pix2pix U-Net
                args = (torch.rand(2, plain.config.in_channels, 128, 128),)
            else:
                continue
            with torch.no_grad():
                a, b = m_plain(*args), m_fold(*args)
            for x, y in zip(a if isinstance(a, tuple) else (a,), b if isinstance(b, tuple) else (b,)):
                # the paper's 8-level U-Net on noise: float rounding grows to ~1e-5 by its tanh
                assert torch.allclose(x, y, atol=1e-5 if model == "spatial-128" else 1e-4)


def test_subpixel_upsampling_keeps_outputs():
    """Nearest x2 upsampling + a 3x3 conv, rewritten as one sub-pixel conv at the input's
    resolution: the same outputs, on random layers and on the shipped model's decoders."""
    from terrasketch.models import load_model
    from terrasketch.models.fuse import SubpixelConv2d, subpixel_upsampling
    from terrasketch.pipeline import TerrainPipeline, shipped_model_dir
    torch.manual_seed(0)
    block = nn.Sequential(nn.Upsample(scale_factor=2, mode="nearest"),
                          nn.Sequential(nn.Conv2d(6, 5, 3, padding=1), nn.LeakyReLU(0.2)),
                          nn.Upsample(scale_factor=2, mode="bilinear"), nn.Conv2d(5, 3, 3, padding=1, bias=False),
                          nn.Upsample(scale_factor=2, mode="bilinear", align_corners=True),
                          nn.Conv2d(3, 3, 3, padding=1))
    fast = copy.deepcopy(block)
    assert subpixel_upsampling(fast) == 2          # the corner-aligned bilinear one is left alone
    assert isinstance(fast[1][0], SubpixelConv2d) and isinstance(fast[3], SubpixelConv2d)
    assert isinstance(fast[4], nn.Upsample)
    with torch.no_grad():
        for shape in [(2, 6, 9, 7), (1, 6, 1, 5), (1, 6, 2, 2), (1, 6, 3, 16)]:   # edges, odd, 1 px
            x = torch.randn(*shape)
            assert torch.allclose(block(x), fast(x), atol=1e-5), shape
    from terrasketch.models.band_generator import BandGenerator, BandGeneratorConfig
    for mode in ("nearest", "bilinear"):           # a whole generator of each kind, trained a little
        g = BandGenerator(BandGeneratorConfig(width=4, levels=3, z_channels=2, noise_channels=1, upsample=mode))
        torch.nn.init.normal_(g.out.weight, std=0.1)
        g.eval()
        fast_g = copy.deepcopy(g)
        assert subpixel_upsampling(fast_g) == 3
        soft = torch.softmax(torch.randn(1, 6, 40, 24), 1)
        args = (soft, torch.rand(1, 2, 40, 24), torch.randn(1, 2, 5, 3))
        with torch.no_grad():
            assert torch.allclose(g(*args), fast_g(*args), atol=1e-5), mode
    with pytest.raises(ConfigError, match="upsample must be one of nearest, bilinear"):
        BandGeneratorConfig(upsample="cubic")
    folder = shipped_model_dir("spatial-128")
    pipe = TerrainPipeline.from_pretrained(folder)
    plain_g, plain_v = load_model(folder / "generator").eval(), load_model(folder / "vae").eval()
    assert subpixel_upsampling(copy.deepcopy(plain_g)) == plain_g.config.levels
    assert not any(isinstance(m, nn.Upsample) for p in pipe.runtime.parts.values() for m in p.modules())
    c = plain_g.config
    soft = torch.softmax(torch.randn(2, c.map_channels, 64, 64), 1)
    args = (soft, torch.rand(2, 2, 64, 64), torch.randn(2, c.z_channels, 8, 8))
    mu = torch.randn(2, plain_v.config.latent_channels, 16, 16)
    with torch.no_grad():
        assert torch.allclose(plain_g(*args), pipe.runtime.generator(*args), atol=1e-5)
        assert torch.allclose(plain_v.decode_logits(mu), pipe.runtime.vae.decode_logits(mu), atol=1e-4)


def test_fused_activations_and_unmade_concatenations_keep_outputs():
    """LeakyReLUs fused into their convs and the generator's concatenations not made (zero
    parts skipped, the last conv summed part by part): the same outputs as the plain
    network, for v = 0 and v != 0, and the plain path (with gradients) where fusing cannot run."""
    from terrasketch.models.band_generator import BandGenerator, BandGeneratorConfig
    from terrasketch.models.fuse import (
        ConcatConv,
        ConvLeakyReLU,
        conv_of_concat,
        fold_batchnorm,
        fuse_activations,
        split_concat,
        subpixel_upsampling,
    )
    torch.manual_seed(0)
    g = BandGenerator(BandGeneratorConfig(width=4, levels=3, z_channels=2, noise_channels=1))
    torch.nn.init.normal_(g.out.weight, std=0.1)
    g.eval()
    fast = copy.deepcopy(g)
    fold_batchnorm(fast)
    subpixel_upsampling(fast)
    assert fuse_activations(fast) == 1 + 2 * 3 + 3 + 3   # inc; each down's two convs; each up's two
    assert fuse_activations(fast) == 0                   # nothing left to fuse
    assert split_concat(fast) == 2 and isinstance(fast.inc, ConcatConv) and isinstance(fast.out, ConcatConv)
    assert not any(isinstance(m, nn.LeakyReLU) for m in fast.modules())
    assert sum(isinstance(m, ConvLeakyReLU) for m in fast.modules()) == 1 + 2 * 3 + 3
    fast.to(memory_format=torch.channels_last)
    soft = torch.softmax(torch.randn(2, 6, 40, 24), 1)
    guide = torch.rand(2, 2, 40, 24)
    for v in (torch.zeros(2, 2, 5, 3), torch.randn(2, 2, 5, 3)):
        with torch.inference_mode():
            assert torch.allclose(g(soft, guide, v), fast(soft, guide, v), atol=1e-5)
    # with gradients the plain path runs, and the gradient reaches the inputs
    x = soft.clone().requires_grad_(True)
    y = fast(x, guide, torch.zeros(2, 2, 5, 3))
    y.sum().backward()
    assert x.grad is not None and x.grad.abs().sum() > 0
    with torch.no_grad():
        assert torch.allclose(y, g(soft, guide, torch.zeros(2, 2, 5, 3)), atol=1e-5)
    # a part given as a channel count is that many zeros, wrapped or not
    conv = nn.Conv2d(5, 3, 3, padding=1).eval()
    a, b = torch.randn(1, 2, 8, 8), torch.randn(1, 1, 8, 8)
    want = conv(torch.cat([a, torch.zeros(1, 2, 8, 8), b], 1))
    with torch.inference_mode():
        assert torch.allclose(conv_of_concat(conv, [a, 2, b]), want, atol=1e-6)
        assert torch.allclose(conv_of_concat(ConcatConv(conv), [a, 2, b]), want, atol=1e-6)
        with pytest.raises(ValueError, match="the parts have 4 channels; the conv takes 5"):
            ConcatConv(conv)([a, 1, b])
    with pytest.raises(TypeError, match="starts with a zero-padded conv"):
        ConcatConv(nn.LeakyReLU())


@pytest.mark.parametrize("upsample, levels, detail, lock", [("nearest", 4, 0.1, 1.0), ("bilinear", 3, 0.0, 0.0)])
def test_a_generator_redone_layer_by_layer_where_its_inputs_changed_equals_the_whole_pass(upsample, levels, detail,
                                                                                           lock):
    """The edit path of stage 2 (``models.regions``): every layer redone on a crop around
    what changed in its own inputs gives the whole pass's terrain, and every kept layer the
    whole pass's output, for edits in the middle, at the edges and corners, of one pixel or a
    strip, with the networks plain or rewritten for inference, nearest or bilinear upsampling,
    and the texture and stroke lock on or off; and a small edit in the middle of a large map
    redoes the heights only around it."""
    from terrasketch.models.band_generator import BandGenerator, BandGeneratorConfig
    from terrasketch.models.fuse import fold_batchnorm, fuse_activations, split_concat, subpixel_upsampling
    from terrasketch.models.regions import GeneratorActivations
    torch.manual_seed(0)
    g = BandGenerator(BandGeneratorConfig(width=4, levels=levels, upsample=upsample, noise_channels=1,
                                          detail=detail, stroke_lock=lock))
    torch.nn.init.normal_(g.out.weight, std=0.02)
    for m in g.modules():   # BatchNorm statistics that are not the identity
        if isinstance(m, nn.BatchNorm2d):
            m.running_mean.uniform_(-0.2, 0.2)
            m.running_var.uniform_(0.5, 2.0)
    g.eval()
    fast = copy.deepcopy(g)
    for rewrite in (fold_batchnorm, subpixel_upsampling, fuse_activations, split_concat):
        rewrite(fast)
    fast.to(memory_format=torch.channels_last)
    n = 160

    def inputs():
        # a gentle guide and two bands, so that the texture's slope is under its cap and
        # every pixel's height reads its neighbours' (a random guide saturates it)
        guide = torch.nn.functional.avg_pool2d(torch.rand(1, 2, n + 8, n + 8), 9, 1)
        band = (torch.arange(n) >= n // 2).float().expand(1, 1, n, n)
        return torch.softmax(3 * torch.randn(1, 6, n, n), 1), 0.3 + 0.4 * guide, band

    for net in (g, fast):
        layers = GeneratorActivations(net)
        soft, guide, band = inputs()
        acts = layers.full(soft, guide, band)
        with torch.inference_mode():
            assert torch.equal(acts["h"], net(soft, guide, None, band))
        for box in ((70, 71, 80, 81), (0, 3, 0, 160), (150, 160, 157, 160), (0, 1, 159, 160), (33, 77, 90, 97)):
            new = inputs()
            r0, r1, c0, c1 = box
            soft, guide, band = (torch.where(_inside(n, box), a, b) for a, b in zip(new, (soft, guide, band)))
            redone = layers.update(acts, soft, guide, band, box)
            with torch.inference_mode():
                want = net(soft, guide, None, band)
            assert (acts["h"] - want).abs().max() < 1e-5, box
            fresh = layers.full(soft, guide, band)   # and every layer kept is the whole pass's
            for name, kept in acts.items():
                assert torch.allclose(kept, fresh[name], rtol=1e-5, atol=1e-5), (name, box)
            h0, h1, w0, w1 = redone["h"]
            assert h0 <= r0 and h1 >= r1 and w0 <= c0 and w1 >= c1
    # on a larger map a one-pixel edit in the middle redoes the heights only around it
    n = 512
    layers = GeneratorActivations(fast)
    soft, guide, band = inputs()
    acts = layers.full(soft, guide, band)
    soft2 = soft.clone()
    soft2[..., 256, 256] = soft2[..., 256, 256].flip(1)
    redone = layers.update(acts, soft2, guide, band, (256, 257, 256, 257))
    h0, h1, w0, w1 = redone["h"]
    assert h1 - h0 < n // 2 and w1 - w0 < n // 2 and h0 <= 256 < h1 and w0 <= 256 < w1
    with torch.inference_mode():
        assert (acts["h"] - fast(soft2, guide, None, band)).abs().max() < 1e-5
    fresh = layers.full(soft2, guide, band)
    for name, kept in acts.items():
        assert torch.allclose(kept, fresh[name], rtol=1e-5, atol=1e-5), name


def _inside(n: int, box) -> torch.Tensor:
    """A 1 x 1 x n x n mask of ``box`` (r0, r1, c0, c1)."""
    m = torch.zeros(1, 1, n, n, dtype=torch.bool)
    m[..., box[0]:box[1], box[2]:box[3]] = True
    return m


def test_the_shipped_generator_is_a_distilled_student_of_the_shipped_teacher(shipped_pipeline):
    """The default model's stage 2 was distilled (``gan.teacher``) from the generator shipped
    beside it: its config names that teacher, both share stage 1, the student has fewer levels
    and parameters, the teacher's guide rule (its far ends rounded up at inference), and on
    real held-out maps, on one guide, gives the teacher's terrain to a few thousandths of the
    relief, at z = mu and for a seeded variant."""
    import dataclasses

    import numpy as np

    from terrasketch import TerrainPipeline
    from terrasketch.app.context import SAMPLES
    from terrasketch.kinds.spatial import GuideRule
    from terrasketch.pipeline import model_folder, shipped_model_dir
    from terrasketch.train import load_config
    student_dir, teacher_dir = shipped_model_dir(), shipped_model_dir("spatial-128-teacher")
    cfg = load_config(shipped_pipeline.info["training"]["config"])
    assert cfg.gan.teacher == "spatial-128-teacher" and model_folder(cfg.gan.teacher) == teacher_dir
    assert model_folder(student_dir) == student_dir          # a path is taken as it is
    a, b = (load_file(d / "vae" / "model.safetensors") for d in (student_dir, teacher_dir))
    assert a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a)
    teacher = TerrainPipeline.from_pretrained("spatial-128-teacher")   # a shipped model, by its name
    assert teacher.folder == teacher_dir
    s, t = load_model(student_dir / "generator"), load_model(teacher_dir / "generator")
    assert s.config.levels < t.config.levels
    assert sum(p.numel() for p in s.parameters()) < 0.5 * sum(p.numel() for p in t.parameters())
    # the teacher's guide rule, but for the far ends rounded up at inference (set when shipped)
    assert s.config.far_step == 1.1 and t.config.far_step == 1.0
    assert dataclasses.replace(GuideRule.of(s.config), far_step=1.0) == GuideRule.of(t.config)
    teacher.runtime.guide = shipped_pipeline.runtime.guide     # the networks compared on one guide
    for m in np.load(SAMPLES)["maps"][:3]:
        gap = np.abs(shipped_pipeline.generate(m).height - teacher.generate(m).height)
        assert gap.mean() < 0.006 and gap.max() < 0.1
        gap = np.abs(shipped_pipeline.generate(m, seed=3).height - teacher.generate(m, seed=3).height)
        assert gap.mean() < 0.008
