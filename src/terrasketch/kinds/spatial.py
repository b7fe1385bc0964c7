"""The default model (``spatial``): a spatial-latent VAE over maps and a cGAN that places
height inside the drawn bands. The paper's framework, rebuilt so the terrain obeys the sketch.

* **Stage 1** (:class:`~terrasketch.models.spatial_vae.SpatialVAE`): the map's latent is a grid
  (8 numbers per 8 x 8 pixels at 128 px), so ridges, valleys and band edges survive the
  bottleneck. Loss: class-weighted cross-entropy of the bands + ``alpha`` x BCE of ridges and
  valleys + ``gamma`` x KL, summed per image as in the paper. Trained on hand-drawn-looking
  maps (:mod:`terrasketch.data.augment`).
* **Stage 2** (:class:`~terrasketch.models.band_generator.BandGenerator`): trained on the frozen
  VAE's decode(mu), like the paper's stage 2. It reads the soft map and the map's
  starting surface (the guide, :class:`GuideRule`: contour interpolation, the ground that the
  strokes shape where no band edge is near, the strokes burnt in) and places height in each
  pixel's band; a variation latent
  ``v`` (:class:`~terrasketch.models.band_generator.DemEncoder`, a conditional VAE) carries
  what the map leaves open. Loss: L1 (heavier near drawn strokes) + adversarial (PatchGAN)
  + ``kl_weight`` x KL(v); the exported generator is an exponential moving average. At
  inference a model folder may add a grain on steep ground that the networks were not
  trained with (``BandGeneratorConfig.detail``).
* **The latent** ``z`` of a map is the stage-1 grid and ``v`` stacked on channels
  (``latent_channels + z_channels`` per 8 x 8 pixels). Its mean is ``(mu, 0)`` and its
  spread ``(sigma, 1)``: variants ``z = mu + T*sigma*eps`` vary the terrain within the
  sketch; interpolation ``z = g*z1 + (1-g)*z2`` blends two maps and their terrains.
* Fully convolutional: a map of any size runs in one pass at its own scale (padded to a
  multiple of 16 px), so large maps need no tiles and have no seams.
"""

from __future__ import annotations

import copy
import dataclasses
import math
from dataclasses import dataclass, field
from typing import Sequence

import numpy as np
import torch
import torch.nn.functional as F

from terrasketch.arrays import box_of, gaussian_blur
from terrasketch.data.augment import AugmentParams, SketchDataset
from terrasketch.errors import TerrasketchError
from terrasketch.kinds.base import Kind, Runtime, StageConfig, TrainConfig, autocast, mean_rows
from terrasketch.models import PatchConfig, PatchDiscriminator, adversarial_loss, load_model
from terrasketch.models.band_generator import (
    BandGenerator,
    BandGeneratorConfig,
    DemEncoder,
    DemEncoderConfig,
    TextureByPixelSize,
    band_argmax,
    decoded_band,
    local_roughness,
    roughness_l1,
    texture_noise,
)
from terrasketch.models.gan_step import frozen
from terrasketch.models.io import unwrap
from terrasketch.models.regions import GeneratorActivations, union
from terrasketch.models.spatial_vae import SpatialVAE, SpatialVAEConfig
from terrasketch.sketch.contour import (
    CARVE_DEPTH,
    COARSE_SIDE,
    GROUND_CAP,
    ContourBase,
    carve_reach,
    carve_strokes,
    coarse_step,
    ground_fraction,
    smooth_reach,
    smoothed_distance,
    stroke_distances,
)
from terrasketch.sketch.drawing import canonical_map, stroke_width
from terrasketch.sketch.encoding import BAND, RIDGE, VALLEY, band_levels, decode_bands

#: Maps are padded to a multiple of this before the networks (the generator's 2**levels).
MULTIPLE = 16


@dataclass
class SpatialVAEStage(StageConfig):
    latent_channels: int = 8
    factor: int = 4
    width: int = 48
    inner_width: int = 64
    alpha: float = 5.0
    gamma: float = 0.65
    #: cross-entropy weight per band, lowest first (inverse square root of the bands'
    #: frequencies in the default dataset, normalised to a mean of 1 per pixel)
    band_weights: list = field(default_factory=lambda: [0.81, 0.91, 1.28, 2.79])
    lr: float = 1e-3
    lr_decay: float = 0.93
    batch_size: int = 32
    epochs: int = 40
    augment: bool = True


@dataclass
class SpatialGANStage(StageConfig):
    width: int = 8
    levels: int = 4
    z_channels: int = 4
    #: the variation latent's cell, in pixels (a multiple of the map latent's factor)
    z_factor: int = 8
    use_contour: bool = True
    #: sigma (px) of the strokes burnt into the starting surface; 0: the training stroke
    #: width (2 px at 128). Wider than the stroke, so a whole drawn stroke stands out, not
    #: only the decoded line's pixels (chosen on the validation split: docs/results.md)
    carve_width: float = 0.0
    #: sigma (px) of the smoothing of the strokes' distances in that surface (0: none), and
    #: of those its lock weight is made of (0: the carving's; ``BandGeneratorConfig.lock_smooth``)
    carve_smooth: float = 0.0
    lock_smooth: float = 0.0
    #: how far the carving pulls a stroke (``BandGeneratorConfig.carve_depth``; nearer 1 is shallower)
    carve_depth: float = CARVE_DEPTH
    #: the ridges' own (``BandGeneratorConfig.ridge_carve_depth``; None: ``carve_depth``)
    ridge_carve_depth: float | None = None
    #: how far (px) from a stroke the lock weight stays 1 (``BandGeneratorConfig.lock_hold``)
    lock_hold: float = 0.0
    #: where that surface's top and bottom bands reach their edge: "map" (the band's farthest
    #: pixel in the whole map) or "region" (each connected region's own, as every run before
    #: the option; ``contour.contour_fraction``)
    far_end: str = "region"
    #: how far (px) from the nearest band edge the ground between the strokes takes over from
    #: contour interpolation, and the cap of its stroke distances (``GuideRule``; 0: not at all)
    ground_reach: float = 0.0
    ground_cap: float = GROUND_CAP
    d_width: float = 0.25
    lr: float = 2e-4
    beta1: float = 0.5
    beta2: float = 0.999
    lr_decay: float = 0.97
    batch_size: int = 16
    epochs: int = 40
    l1_weight: float = 100.0
    #: squared error beside the L1 (0: off, as every run before the option), weighted per pixel
    #: as the L1 is: L1 alone pulls each pixel to the median of what its map allows, the
    #: squared term to the mean, which is what the RMSE scores, and it weighs large misses more
    l2_weight: float = 0.0
    adv_weight: float = 1.0
    kl_weight: float = 0.002
    #: L1 of the height's x and y differences against the truth's (local slope; hatching the
    #: truth lacks costs here, where the adversarial term rewards it)
    grad_weight: float = 0.0
    #: the gradient L1 compares heights averaged over ``grad_scale`` px squares: slopes at the
    #: scale a map can say something about, leaving the pixel-scale texture to ``rough_weight``
    grad_scale: int = 1
    #: per-pixel noise inputs of the generator, the grain of its texture (0: none)
    noise_channels: int = 0
    #: the generator decoder's x2 upsampling: "nearest" or "bilinear" (BandGeneratorConfig)
    upsample: str = "nearest"
    #: L1 of the local roughness (mean |Laplacian| per 8 px cell) against the truth's:
    #: texture of the real strength, wherever its bumps fall (``roughness_l1``)
    rough_weight: float = 0.0
    #: extra L1 weight on pixels within 2 px of a drawn stroke (1 + stroke_weight there)
    stroke_weight: float = 3.0
    #: how firmly the burnt-in strokes hold against the learned residual (0..1)
    stroke_lock: float = 1.0
    #: BicycleGAN's cLR-GAN branch (0: off, as every run before the option): each step also
    #: generates from v ~ N(0, I), the prior the variants sample; the discriminator judges
    #: those terrains too, and the DEM encoder must find v again in them (L1 of its mu to v,
    #: this weight; the generator alone learns from it). Variants are then trained, not only
    #: the terrains of encoded real DEMs (``cvae_gan_step``)
    latent_weight: float = 0.0
    #: the in-band distribution term (0: off, as every run before the option): per patch and
    #: decoded band, the 1-D Wasserstein distance between the generator's positions inside the
    #: band and the truth's (``inband_w1``), against the terraces an L1-trained generator
    #: makes by piling uncertain pixels into the middle of their band
    inband_weight: float = 0.0
    #: a model folder, or a shipped model's name, whose generator this stage distils (""
    #: off, as every run before the option): the generator learns to give the teacher's
    #: heights from the same decoded maps, guides, variation latents (0 half the time, else
    #: ``N(0, s^2)``, s up to :data:`DISTIL_V_SCALE`: what generate and the variants feed it)
    #: and texture noise, by L1 weighted near strokes as ``l1_weight`` is; no discriminator,
    #: no DEM encoder. It takes the teacher's config (guide rule, inputs) with its own
    #: ``width``, ``levels`` and ``upsample``, and starts from the teacher's weights where
    #: their shapes allow (:func:`init_from_teacher`)
    teacher: str = ""
    ema: float = 0.999
    #: the EMA's decay warmed up over the generator's first optimiser steps n, as
    #: ``min(ema, (1 + n) / (10 + n))`` (:func:`ema_decay`; False: ``ema`` from the first step,
    #: as every run before the option). A generator that starts far from where it ends (a
    #: student of another width than its teacher) is otherwise still 14 % its start after
    #: 2,000 steps at 0.999, and the exported (EMA) generator and the validation read that
    ema_warmup: bool = False
    augment: bool = True


# ---------------------------------------------------------------------- shared helpers

def nearest_band(green: torch.Tensor, bands: int) -> torch.Tensor:
    """Band indices (long) of green values in 0..1: the nearest painted level."""
    levels = torch.as_tensor(band_levels(bands), dtype=green.dtype, device=green.device) / 255.0
    return (green[..., None] - levels).abs().argmin(-1)


def split_map(maps: torch.Tensor, bands: int) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """Band indices (nearest painted level) and stroke masks of ``B x 3 x H x W`` maps in 0..1."""
    return (nearest_band(maps[:, BAND], bands), (maps[:, RIDGE] > 0.5).to(maps.dtype),
            (maps[:, VALLEY] > 0.5).to(maps.dtype))


def drawn_ranges(maps: Sequence[np.ndarray], bands: int) -> torch.Tensor:
    """``N x 2`` (long): each ``H x W x 3`` uint8 map's lowest and highest drawn band, as
    :func:`split_map` reads the bands of its tensor (the nearest level is monotone in the
    value: the levels of the lowest and highest green, not of every pixel; read from the
    bytes, not a float copy of every map)."""
    ends = [(g.min(), g.max()) for g in (np.asarray(m)[..., BAND] for m in maps)]
    return nearest_band(torch.tensor(ends, dtype=torch.float32) / 255.0, bands)


def keep_drawn_bands(soft: torch.Tensor, bands: int, ranges: torch.Tensor | None) -> torch.Tensor:
    """Soft maps whose pixels decode to a band their map never drew (stage 1 at a band
    edge: a pixel of band 1 on a map of bands 2 and 4) given, at those pixels only, the most
    likely band of the drawn range (``ranges``: :func:`drawn_ranges`; None: as decoded). One
    such pixel would be the terrain's lowest or highest point and set the whole range."""
    if ranges is None:
        return soft
    out = soft
    for i, (lo, hi) in enumerate(ranges.tolist()):
        if lo == 0 and hi == bands - 1:
            continue             # every band drawn (most maps): nothing to keep out, cheaply
        # a pixel is stray where a band outside the range is at least as likely as every band
        # inside it (channel planes compared one by one: a reduction across the channels is
        # strided, and ~10x slower on a large map)
        inside, outside = soft[i, lo], None
        for c in range(bands):
            if lo < c <= hi:
                inside = torch.maximum(inside, soft[i, c])
            elif not lo <= c <= hi:
                outside = soft[i, c] if outside is None else torch.maximum(outside, soft[i, c])
        y, x = (outside >= inside).nonzero(as_tuple=True)
        if not len(y):
            continue
        if out is soft:
            out = soft.clone()
        p = soft[i, lo:hi + 1, y, x] + 1e-12          # the drawn bands' odds there, renormalised
        out[i, :bands, y, x] = 0.0
        out[i, lo:hi + 1, y, x] = p / p.sum(0, keepdim=True)
    return out


def carve_sigma(carve_width: float, image_size: int) -> float:
    """The carve width a generator was trained with: ``carve_width``, or (0, and folders
    from before it was configurable) the training stroke width at ``image_size``."""
    return carve_width or stroke_width(image_size)


@dataclass(frozen=True)
class GuideRule:
    """How the generator's guide is made from a decoded map, one rule for training, inference
    and live edits: contour interpolation (its top and bottom bands reaching their edge at
    ``far_end``, each region over at least ``far_reach`` px per 128 px of the map's side, its
    far end rounded up to a power of ``far_step``),
    blended towards the ground the strokes shape where no band edge is within
    ``ground_reach`` px (0: not at all; ``contour.ground_fraction``, stroke distances capped at
    ``ground_cap``), then the strokes burnt in, sigma ``carve`` px, to ``depth`` (the ridges
    to ``ridge_depth`` when it is set), their distances smoothed by ``smooth``; the lock
    weight made of the strokes' distances smoothed by ``lock_smooth``, 1 up to ``lock_hold``
    px from a stroke (``contour.carve_strokes``). Maps longer than ``coarse_side`` px get the
    contour interpolation from a coarser grid (``contour.ContourBase``); not a trained value."""
    carve: float
    smooth: float = 0.0
    far_end: str = "region"
    ground_reach: float = 0.0
    ground_cap: float = GROUND_CAP
    lock_smooth: float = 0.0
    lock_hold: float = 0.0
    depth: float = CARVE_DEPTH
    ridge_depth: float | None = None
    coarse_side: int = COARSE_SIDE
    far_reach: float = 0.0
    far_step: float = 1.0

    @classmethod
    def of(cls, config) -> "GuideRule":
        """The rule a generator (its ``BandGeneratorConfig``) was trained with."""
        return cls(carve_sigma(config.carve_width, config.image_size), config.carve_smooth, config.far_end,
                   config.ground_reach, config.ground_cap, config.lock_smooth, config.lock_hold,
                   config.carve_depth, config.ridge_carve_depth, far_reach=config.far_reach,
                   far_step=config.far_step)

    def distances(self, ridges: np.ndarray, valleys: np.ndarray, reuse: tuple | None = None,
                  cap: float | None = None) -> tuple[dict, dict | None]:
        """The strokes' distance transforms as this rule measures them
        (``contour.stroke_distances``): those the carving and the ground read, and those the
        lock weight is made of (None: the same). ``reuse``: such a pair made before."""
        old, old_lock = reuse if reuse is not None else (None, None)
        dist = stroke_distances(ridges, valleys, old, smooth=self.smooth, cap=cap)
        if not self.lock_smooth or self.lock_smooth == self.smooth:
            return dist, None
        if cap is None and not self.smooth:   # the exact distances are at hand: smoothed as they are
            return dist, {k: (m, None if d is None else smoothed_distance(d, self.lock_smooth), None)
                          for k, (m, d, _) in dist.items()}
        return dist, stroke_distances(ridges, valleys, old_lock, smooth=self.lock_smooth, cap=cap)

    @property
    def distance_cap(self) -> float:
        """How far the strokes' distances must be exact (past it they may be capped): the
        carving's reach (+1 px, clear of float rounding; the lock's, ``lock_hold`` further), and
        the ground's cap when it is used."""
        cap = carve_reach(self.carve) + self.lock_hold + 1.0
        return max(cap, self.ground_cap) if self.ground_reach else cap

    @property
    def stroke_reach(self) -> int:
        """How far (px) from a changed stroke the guide can change, the bands unchanged (a
        smoothed distance looks a further ``smooth_reach`` around, and three of those keep an
        edit's crop exact)."""
        reach = carve_reach(self.carve) + self.lock_hold
        if self.ground_reach:   # the ground moves where a capped distance does
            reach = max(reach, self.ground_cap + 1.0)
        return math.ceil(reach) + 3 * smooth_reach(max(self.smooth, self.lock_smooth))

    def grounded(self, base: np.ndarray, edge: np.ndarray | None, distances: dict) -> np.ndarray:
        """The contour fraction ``base`` with the strokes' ground blended in (or ``base``);
        ``edge``: each pixel's distance to the nearest other band (``ContourBase.edge``)."""
        if not self.ground_reach:
            return base
        return ground_fraction(base, edge, distances, self.ground_reach, self.ground_cap)

    def contour(self, bands: np.ndarray, k: int, reuse: ContourBase | None = None) -> ContourBase:
        """The contour interpolation of a band map by this rule (``reuse``: one made before,
        of bands that differ from these in places: what did not move is kept)."""
        return ContourBase(bands, k, self.far_end, coarse_step(bands.shape, self.coarse_side), reuse,
                           self.far_reach, self.far_step)

    def surface(self, bands: np.ndarray, ridges: np.ndarray, valleys: np.ndarray, k: int,
                contour: ContourBase | None = None, distances: tuple | None = None):
        """The guide of one decoded map (``2 x H x W`` float32: the fraction, the lock weight),
        the contour fraction under it, and the contour interpolation and strokes' distance
        transforms it was made of (given ones are used as they are; the strokes' as
        :meth:`distances` gives them)."""
        if contour is None:
            contour = self.contour(bands, k)
        if distances is None:
            distances = self.distances(ridges, valleys)
        dist, lock = distances
        base = contour.fraction(bands)
        t = self.grounded(base, contour.edge, dist)
        return self.carved(t, ridges, valleys, dist, lock), base, contour, distances

    def carved(self, fraction: np.ndarray, ridges: np.ndarray, valleys: np.ndarray,
               distances: dict | None = None, lock: dict | None = None) -> np.ndarray:
        """``fraction`` with the strokes burnt in by this rule, and the lock weight (``2 x H x W``
        float32; ``contour.carve_strokes``). ``distances``, ``lock``: the strokes' distances as
        :meth:`distances` gives them; without them they are made here, smoothed as the rule says."""
        kw = (dict(smooth=self.smooth, lock_smooth=self.lock_smooth) if distances is None
              else dict(distances=distances, lock_distances=lock))
        return np.stack(carve_strokes(fraction, ridges, valleys, self.carve, self.depth, with_weight=True,
                                      lock_hold=self.lock_hold, ridge_depth=self.ridge_depth, **kw))


def fractions(soft: torch.Tensor, bands: int, rule: GuideRule, idx: torch.Tensor | None = None) -> torch.Tensor:
    """The generator's guide, ``B x 2 x H x W``, by ``rule`` from the decoded bands and strokes
    (> 0.5): each pixel's starting position in its band and the carving's weight. ``idx``: the
    decoded bands, when already known."""
    idx = (band_argmax(soft, bands) if idx is None else idx).cpu().numpy()
    strokes = (soft[:, bands:] > 0.5).cpu().numpy()
    out = np.stack([rule.surface(b, s[0], s[1], bands)[0] for b, s in zip(idx, strokes)])
    return torch.from_numpy(out).to(soft.device, soft.dtype)


def stroke_weights(soft: torch.Tensor, bands: int, extra: float) -> torch.Tensor:
    """1 everywhere, 1 + ``extra`` within 2 px of a (decoded) ridge or valley."""
    strokes = (soft[:, bands:] > 0.5).any(1, keepdim=True).to(soft.dtype)
    return 1.0 + extra * F.max_pool2d(strokes, 5, 1, 2)


class SpatialKind(Kind):
    name = "spatial"
    label = "Spatial-latent VAE + band-placing cGAN (the default)"
    stages = ("vae", "gan")
    stage_configs = {"vae": SpatialVAEStage, "gan": SpatialGANStage}
    parts = ("vae", "generator")
    #: stage 2 exports its best epoch by validation L1 of the EMA generator, not its last
    selection = {"gan": "val_l1"}

    @classmethod
    def check(cls, cfg: TrainConfig) -> list[str]:
        problems = []
        if len(cfg.vae.band_weights) != 4:
            problems.append("vae.band_weights must give one weight per band (4)")
        if cfg.gan.grad_scale < 1 or cfg.image_size % cfg.gan.grad_scale:
            problems.append(f"gan.grad_scale ({cfg.gan.grad_scale}) must be >= 1 and divide image_size")
        if cfg.image_size % MULTIPLE:
            problems.append(f"image_size must be a multiple of {MULTIPLE}")
        if cfg.gan.latent_weight < 0 or (cfg.gan.latent_weight and not cfg.gan.z_channels):
            problems.append(f"gan.latent_weight ({cfg.gan.latent_weight}) must be >= 0, and 0 without a "
                            "variation latent (gan.z_channels 0)")
        if cfg.gan.inband_weight < 0:
            problems.append(f"gan.inband_weight ({cfg.gan.inband_weight}) must be >= 0")
        if cfg.gan.l2_weight < 0:
            problems.append(f"gan.l2_weight ({cfg.gan.l2_weight}) must be >= 0")
        r = cfg.gan.z_factor // cfg.vae.factor
        if cfg.gan.z_factor % cfg.vae.factor or cfg.gan.z_channels % (r * r) or cfg.gan.z_factor > MULTIPLE:
            problems.append(f"gan.z_factor ({cfg.gan.z_factor}) must be vae.factor ({cfg.vae.factor}) times "
                            f"r, at most {MULTIPLE}, with gan.z_channels a multiple of r*r")
        return problems

    @property
    def guide(self) -> GuideRule:
        """How stage 2's guide is made (from the generator's config, which carries it)."""
        return GuideRule.of(self.generator_config())

    @property
    def teacher(self) -> BandGenerator | None:
        """The generator stage 2 distils (``gan.teacher``; None: trained as a cGAN), frozen, in
        eval mode, without its inference-only texture."""
        name = self.cfg.gan.teacher
        if not name:
            return None
        if getattr(self, "_teacher", None) is None:
            self._teacher = load_teacher(name, self.device)
        return self._teacher

    # ------------------------------------------------------------------ building
    def vae_config(self) -> SpatialVAEConfig:
        """The stage-1 network's config from the training config."""
        c = self.cfg
        return SpatialVAEConfig(image_size=c.image_size, latent_channels=c.vae.latent_channels,
                                factor=c.vae.factor, width=c.vae.width, inner_width=c.vae.inner_width)

    def generator_config(self) -> BandGeneratorConfig:
        """The stage-2 network's config from the training config (distilling, the teacher's
        with the config's width, levels and upsampling)."""
        c = self.cfg
        if c.gan.teacher:
            return dataclasses.replace(self.teacher.config, image_size=c.image_size, width=c.gan.width,
                                       levels=c.gan.levels, upsample=c.gan.upsample)
        return BandGeneratorConfig(image_size=c.image_size, z_channels=c.gan.z_channels,
                                   width=c.gan.width, levels=c.gan.levels,
                                   use_contour=c.gan.use_contour, stroke_lock=c.gan.stroke_lock,
                                   carve_width=c.gan.carve_width, carve_smooth=c.gan.carve_smooth,
                                   lock_smooth=c.gan.lock_smooth, lock_hold=c.gan.lock_hold,
                                   carve_depth=c.gan.carve_depth, ridge_carve_depth=c.gan.ridge_carve_depth,
                                   far_end=c.gan.far_end,
                                   ground_reach=c.gan.ground_reach, ground_cap=c.gan.ground_cap,
                                   noise_channels=c.gan.noise_channels, upsample=c.gan.upsample)

    def build(self) -> dict:
        c = self.cfg
        g = BandGenerator(self.generator_config())
        if self.teacher is not None:
            init_from_teacher(g, self.teacher)
        nets = {"vae": SpatialVAE(self.vae_config()), "g": g,
                "e": DemEncoder(DemEncoderConfig(image_size=c.image_size, z_channels=max(1, c.gan.z_channels),
                                                 factor=c.gan.z_factor)),
                "d": PatchDiscriminator(PatchConfig(image_size=c.image_size, in_channels=g.config.map_channels,
                                                    width=c.gan.d_width))}
        nets["g_ema"] = copy.deepcopy(g)
        for p in nets["g_ema"].parameters():
            p.requires_grad_(False)
        return nets

    def optimisers(self, nets: dict):
        c = self.cfg
        betas = (c.gan.beta1, c.gan.beta2)
        opts = {"vae": torch.optim.Adam(nets["vae"].parameters(), lr=c.vae.lr),
                "g": torch.optim.Adam([*nets["g"].parameters(), *nets["e"].parameters()], lr=c.gan.lr,
                                      betas=betas),
                "d": torch.optim.Adam(nets["d"].parameters(), lr=c.gan.lr, betas=betas)}
        decay = {"vae": c.vae.lr_decay, "g": c.gan.lr_decay, "d": c.gan.lr_decay}
        return opts, {k: torch.optim.lr_scheduler.ExponentialLR(o, decay[k]) for k, o in opts.items()}

    def step_schedulers(self, stage, scheds):
        # distilling, the discriminator is not trained: its schedule stays where it is
        for k in (("vae",) if stage == "vae" else ("g",) if self.cfg.gan.teacher else ("g", "d")):
            scheds[k].step()

    def lr(self, stage, opts):
        return opts["vae" if stage == "vae" else "g"].param_groups[0]["lr"]

    def dataset(self, root, split: str, stage: str = "vae"):
        aug = self.cfg.section(stage).augment
        return SketchDataset(root, split, AugmentParams() if aug else None)

    def export_parts(self, nets, trained):
        out = {}
        if "vae" in trained:
            out["vae"] = nets["vae"]
        if "gan" in trained:
            out["generator"] = nets["g_ema"]
        return out

    # ------------------------------------------------------------------ stage 1
    def _batches(self, loader, max_steps):
        for step, batch in enumerate(loader):
            if max_steps is not None and step >= max_steps:
                break
            yield [t.to(self.device) for t in batch]

    def vae_losses(self, vae, maps: torch.Tensor, sample: bool = True) -> dict:
        """The stage-1 objective on a batch, per image (``total``), its parts per pixel (for
        logs), and the logits. ``sample=False`` decodes z = mu (validation)."""
        c, K = self.cfg.vae, 4
        bands, ridges, valleys = split_map(maps, K)
        x = unwrap(vae).features(bands, ridges, valleys)
        with autocast(self.cfg, self.device):
            if sample:
                logits, mu, logvar = vae(x)          # through the (possibly DDP) wrapper
            else:
                mu, logvar = unwrap(vae).encode(x)
                logits = unwrap(vae).decode_logits(mu)
        logits, mu, logvar = logits.float(), mu.float(), logvar.float()
        n, px = maps.shape[0], maps.shape[-1] * maps.shape[-2]
        w = torch.as_tensor(c.band_weights, dtype=logits.dtype, device=logits.device)
        ce = F.cross_entropy(logits[:, :K], bands, weight=w, reduction="sum") / n
        bce_r = F.binary_cross_entropy_with_logits(logits[:, K], ridges, reduction="sum") / n
        bce_b = F.binary_cross_entropy_with_logits(logits[:, K + 1], valleys, reduction="sum") / n
        kl = (-0.5 * (1 + logvar - mu ** 2 - logvar.exp())).sum() / n
        total = ce + c.alpha * (bce_r + bce_b) + c.gamma * kl
        return {"total": total, "ce_bands": ce / px, "bce_r": bce_r / px, "bce_b": bce_b / px,
                "kl": kl / px, "logits": logits.detach(), "bands": bands, "ridges": ridges,
                "valleys": valleys}

    def train_epoch(self, stage, nets, loader, opts, bar=None):
        return (self.train_vae_epoch if stage == "vae" else self.train_gan_epoch)(nets, loader, opts, bar)

    def train_vae_epoch(self, nets, loader, opts, bar=None) -> dict:
        """One epoch of the spatial VAE (band cross-entropy, stroke BCE, KL); mean losses."""
        vae = nets["vae"]
        vae.train()
        rows = []
        for maps, _, _ in self._batches(loader, self.cfg.vae.max_steps_per_epoch):
            losses = self.vae_losses(vae, maps)
            opts["vae"].zero_grad(set_to_none=True)
            (losses["total"] / (maps.shape[-1] * maps.shape[-2])).backward()
            opts["vae"].step()
            rows.append({k: float(losses[k].detach()) for k in ("total", "ce_bands", "bce_r", "bce_b", "kl")})
            if bar is not None:
                bar.update(1)
                bar.set_postfix(ce=f"{rows[-1]['ce_bands']:.4f}", kl=f"{rows[-1]['kl']:.4f}")
        return mean_rows(rows)

    # ------------------------------------------------------------------ stage 2
    @torch.no_grad()
    def condition(self, vae, maps: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """Stage 2's input: the frozen VAE's soft decode(mu) of the maps, and its contour
        fractions."""
        v = unwrap(vae)
        mu, _ = v.encode(v.features(*split_map(maps, 4)))
        soft = v.decode_map(mu)
        return soft, fractions(soft, 4, self.guide)

    def train_gan_epoch(self, nets, loader, opts, bar=None) -> dict:
        """One epoch of stage 2 on the frozen VAE's decoded maps (cvae_gan_step), the EMA generator
        updated after each step; mean losses."""
        c = self.cfg.gan
        vae, g, e, d, ema = nets["vae"], nets["g"], nets["e"], nets["d"], unwrap(nets["g_ema"])
        vae.eval()
        for m in (g, e, d):
            m.train()
        rows = []
        for maps, target, weight in self._batches(loader, c.max_steps_per_epoch):
            soft, frac = self.condition(vae, maps)
            pixel_weight = weight[:, None, None, None] * stroke_weights(soft, 4, c.stroke_weight)
            with autocast(self.cfg, self.device):
                losses = (distil_step(g, self.teacher, opts["g"], soft, frac, target, pixel_weight,
                                      l1_weight=c.l1_weight, z_factor=c.z_factor) if self.teacher is not None else
                          cvae_gan_step(g, e, d, opts["g"], opts["d"], soft, frac, target, pixel_weight,
                                        l1_weight=c.l1_weight, adv_weight=c.adv_weight,
                                        kl_weight=c.kl_weight, grad_weight=c.grad_weight,
                                        rough_weight=c.rough_weight, grad_scale=c.grad_scale,
                                        use_latent=c.z_channels > 0, latent_weight=c.latent_weight,
                                        inband_weight=c.inband_weight, l2_weight=c.l2_weight))
            ema_update(ema, unwrap(g), ema_decay(c.ema, _steps(opts["g"]), c.ema_warmup))
            rows.append(losses)
            if bar is not None:
                bar.update(1)
                shown = {"teacher_l1": "g_teacher_l1", "l1": "g_l1", "adv": "g_adv", "d": "d_loss",
                         "rough": "g_rough_ratio"}
                bar.set_postfix({k: f"{losses[v]:.4f}" for k, v in shown.items() if v in losses})
        return mean_rows(rows)

    # ------------------------------------------------------------------ validation
    @torch.no_grad()
    def validate(self, stage, nets, loader):
        for m in nets.values():
            m.eval()
        vae = unwrap(nets["vae"])
        rows, first = [], None
        for i, (maps, target, _) in enumerate(loader):
            if i >= self.cfg.val_batches:
                break
            maps, target = maps.to(self.device), target.to(self.device)
            losses = self.vae_losses(vae, maps, sample=False)
            logits = losses.pop("logits")
            bands, ridges, valleys = losses.pop("bands"), losses.pop("ridges"), losses.pop("valleys")
            row = {f"val_{k}": float(v) for k, v in losses.items()}
            row["val_band_accuracy"] = float((logits[:, :4].argmax(1) == bands).float().mean())
            for name, ch, truth in (("ridge", 4, ridges), ("valley", 5, valleys)):
                pred = (logits[:, ch] > 0).float()
                tp = float((pred * truth).sum())
                row[f"val_{name}_f1_0px"] = 2 * tp / max(float(pred.sum() + truth.sum()), 1.0)
            gen = None
            soft = vae.decode_map(vae.encode(vae.features(bands, ridges, valleys))[0])
            if stage == "gan":
                frac = fractions(soft, 4, self.guide)
                z = torch.zeros(soft.shape[0], max(1, self.cfg.gan.z_channels),
                                *latent_shape(soft.shape[-2:], self.cfg.gan.z_factor), device=soft.device)
                gen = unwrap(nets["g_ema"])(soft, frac, z)
                err = gen - target
                row["val_l1"] = float(err.abs().mean())
                if self.teacher is not None:
                    row["val_teacher_l1"] = float((gen - self.teacher(soft, frac, z)).abs().mean())
                row["val_rmse"] = float(err.pow(2).mean().sqrt())
                # generated / true roughness (1: the truth's texture; < 1 smoother)
                row["val_rough_ratio"] = float(local_roughness(gen).mean() / local_roughness(target).mean())
            rows.append(row)
            if first is None:
                first = tuple(t.cpu() if t is not None else None
                              for t in (maps, soft_to_map(soft, 4), gen, target))
        return mean_rows(rows), first

    def folder_extra(self) -> dict:
        c = self.cfg
        r = c.gan.z_factor // c.vae.factor
        return {"latent": {"layout": "channels: the stage-1 grid, then the variation latent v packed "
                                     "onto the same grid (depth-to-space)",
                           "map_channels": c.vae.latent_channels, "variation_channels": c.gan.z_channels,
                           "packed_variation_channels": c.gan.z_channels // (r * r),
                           "factor": c.vae.factor, "variation_factor": c.gan.z_factor, "multiple": MULTIPLE}}


def latent_shape(hw, factor: int) -> tuple[int, int]:
    """The latent grid of a ``(height, width)`` map at one cell per ``factor`` pixels."""
    return hw[0] // factor, hw[1] // factor


def soft_to_map(soft: torch.Tensor, bands: int, idx: torch.Tensor | None = None) -> torch.Tensor:
    """A soft map as a ``B x 3 x H x W`` map in the usual encoding (argmax band, strokes > 0.5);
    ``idx``: the argmax bands, when already known."""
    levels = torch.as_tensor(band_levels(bands), dtype=soft.dtype, device=soft.device) / 255.0
    out = torch.zeros(soft.shape[0], 3, *soft.shape[-2:], dtype=soft.dtype, device=soft.device)
    out[:, BAND] = levels[band_argmax(soft, bands) if idx is None else idx]
    out[:, RIDGE] = (soft[:, bands] > 0.5).to(soft.dtype)
    out[:, VALLEY] = (soft[:, bands + 1] > 0.5).to(soft.dtype)
    return out


def ema_decay(decay: float, steps: int, warmup: bool) -> float:
    """The EMA's decay after ``steps`` optimiser steps: ``decay``, or with ``warmup``
    ``min(decay, (1 + steps) / (10 + steps))`` (0.18 after the first step, 0.9 after 81,
    and 0.999 from about 9,000 on)."""
    return min(decay, (1 + steps) / (10 + steps)) if warmup else decay


def _steps(opt: torch.optim.Optimizer) -> int:
    """How many steps ``opt`` (Adam) has taken: its state's count, saved and resumed with it."""
    for state in opt.state.values():
        if "step" in state:
            return int(state["step"])
    return 0


@torch.no_grad()
def ema_update(ema: torch.nn.Module, model: torch.nn.Module, decay: float) -> None:
    """``ema = decay * ema + (1 - decay) * model`` for parameters; buffers copied."""
    for pe, pm in zip(ema.parameters(), model.parameters()):
        pe.mul_(decay).add_(pm.detach(), alpha=1 - decay)
    for be, bm in zip(ema.buffers(), model.buffers()):
        be.copy_(bm)


def gradient_l1(fake: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """Mean |d/dx (fake - target)| + mean |d/dy (fake - target)| (forward differences)."""
    err = fake - target
    return (err[..., :, 1:] - err[..., :, :-1]).abs().mean() + (err[..., 1:, :] - err[..., :-1, :]).abs().mean()


def inband_w1(fake: torch.Tensor, target: torch.Tensor, band: torch.Tensor, bands: int = 4,
              min_pixels: int = 16) -> torch.Tensor:
    """Mean over patches and the bands they hold of the 1-D Wasserstein-1 distance between
    the positions inside the band (``bands * h - k``, clamped to 0..1) of ``fake`` and of
    ``target`` (``B x 1 x H x W`` band-space heights) at the pixels of decoded band ``k``
    (``band``, ``B x H x W``): the mean gap of their sorted values. Where each pixel sits does
    not count, only how the band is filled; bands of fewer than ``min_pixels`` are skipped."""
    f = (fake[:, 0] * bands - band).clamp(0, 1)
    t = (target[:, 0] * bands - band).clamp(0, 1)
    terms = []
    for i in range(f.shape[0]):
        for k in range(bands):
            m = band[i] == k
            if int(m.sum()) >= min_pixels:
                terms.append((torch.sort(f[i][m])[0] - torch.sort(t[i][m])[0]).abs().mean())
    return torch.stack(terms).mean() if terms else fake.sum() * 0


def cvae_gan_step(g, e, d, opt_g, opt_d, soft, frac, target, pixel_weight, *, l1_weight: float,
                  adv_weight: float, kl_weight: float, grad_weight: float = 0.0,
                  rough_weight: float = 0.0, grad_scale: int = 1, use_latent: bool = True,
                  latent_weight: float = 0.0, inband_weight: float = 0.0,
                  l2_weight: float = 0.0) -> dict[str, float]:
    """One D update, then one G (+ its DEM encoder) update with D frozen; named losses.

    G sees ``v ~ q(v | map, dem)`` from the encoder (reparameterised); its loss is
    ``l1_weight * mean(pixel_weight * |G - dem|) + adv_weight * BCE(D(map, G), real)
    + kl_weight * KL(q || N(0, I)) + grad_weight * gradient_l1(pool(G), pool(dem))
    + rough_weight * roughness_l1(G, dem)`` (KL summed over the latent, averaged over the batch;
    ``pool``: means over ``grad_scale`` px squares).

    ``latent_weight`` > 0 adds BicycleGAN's cLR-GAN branch: G also makes ``G_r = G(map, v_r)``
    from ``v_r ~ N(0, I)``, which D judges as fake beside ``G`` (the two halves of its fake
    term), and G's loss gains ``adv_weight * BCE(D(map, G_r), real) + latent_weight *
    mean|E_mu(map, G_r) - v_r|``, E frozen in that term (the generator must put v_r where
    the encoder reads it; the encoder must not learn to read it from fakes).
    ``inband_weight`` > 0 adds ``inband_weight * inband_w1(G, dem, decoded bands)``, and
    ``l2_weight`` > 0 adds ``l2_weight * mean(pixel_weight * (G - dem)^2)``.
    D judges heights mapped to -1..1 beside the soft map. ``requires_grad`` of D (and of E)
    is restored whatever happens.
    """
    if use_latent:
        mu, logvar = e(soft, target)
        v = mu + torch.randn_like(mu) * torch.exp(0.5 * logvar)
        kl = (-0.5 * (1 + logvar - mu.pow(2) - logvar.exp())).flatten(1).sum(1).mean()
    else:
        v, kl = None, torch.zeros((), device=soft.device)
    fake = g(soft, frac, v)
    prior = use_latent and latent_weight > 0
    if prior:
        v_r = torch.randn_like(mu)
        fake_r = g(soft, frac, v_r)

    opt_d.zero_grad(set_to_none=True)
    d_real = adversarial_loss(d(soft, target * 2 - 1), real=True)
    d_fake = adversarial_loss(d(soft, fake.detach() * 2 - 1), real=False)
    if prior:
        d_fake = 0.5 * (d_fake + adversarial_loss(d(soft, fake_r.detach() * 2 - 1), real=False))
    d_loss = 0.5 * (d_real + d_fake)
    d_loss.backward()
    opt_d.step()

    with frozen(d):
        opt_g.zero_grad(set_to_none=True)
        g_adv = adversarial_loss(d(soft, fake * 2 - 1), real=True)
        g_l1 = ((fake - target).abs() * pixel_weight).mean()
        g_grad = (gradient_l1(F.avg_pool2d(fake, grad_scale), F.avg_pool2d(target, grad_scale))
                  if grad_weight else torch.zeros((), device=fake.device))
        g_rough = roughness_l1(fake, target) if rough_weight else torch.zeros((), device=fake.device)
        g_inband = (inband_w1(fake, target, band_argmax(soft, 4)) if inband_weight
                    else torch.zeros((), device=fake.device))
        g_l2 = (((fake - target) ** 2 * pixel_weight).mean() if l2_weight
                else torch.zeros((), device=fake.device))
        g_loss = (l1_weight * g_l1 + adv_weight * g_adv + kl_weight * kl + grad_weight * g_grad
                  + rough_weight * g_rough + inband_weight * g_inband + l2_weight * g_l2)
        if prior:
            with frozen(e):
                g_latent = (e(soft, fake_r)[0] - v_r).abs().mean()
            g_adv_r = adversarial_loss(d(soft, fake_r * 2 - 1), real=True)
            g_loss = g_loss + adv_weight * g_adv_r + latent_weight * g_latent
        g_loss.backward()
        opt_g.step()
    extra = {"g_adv_prior": g_adv_r.item(), "g_latent": float(g_latent.detach())} if prior else {}
    return {**extra, "d_real": d_real.item(), "d_fake": d_fake.item(), "d_loss": d_loss.item(),
            "g_adv": g_adv.item(), "g_l1": float((fake - target).abs().mean().detach()), "g_kl": float(kl.detach()),
            "g_grad": float(g_grad.detach()), "g_rough": float(g_rough.detach()),
            **({"g_inband": float(g_inband.detach())} if inband_weight else {}),
            **({"g_l2": float(g_l2.detach())} if l2_weight else {}),
            # the generated terrain's roughness over the truth's (1: as rough as real terrain)
            "g_rough_ratio": float(local_roughness(fake.detach()).mean() / local_roughness(target).mean()),
            "g_loss": float(g_loss.detach())}


#: distilling, the variation latents fed to teacher and student are 0 half the time, else
#: ``N(0, s^2)`` with s uniform up to this (the variants' temperatures)
DISTIL_V_SCALE = 1.5


def load_teacher(name: str, device="cpu") -> BandGenerator:
    """The generator of a model folder or of a shipped model (by name), frozen, in eval mode,
    its inference-only texture (``detail``) off: what ``gan.teacher`` names."""
    from terrasketch.pipeline import model_folder  # here: the pipeline imports the kinds
    folder = model_folder(name)
    if not (folder / "generator").is_dir():
        raise TerrasketchError(f"gan.teacher: {name} is neither a model folder with a generator/ nor a "
                               "shipped model's name")
    g = load_model(folder / "generator", device)
    if not isinstance(g, BandGenerator):
        raise TerrasketchError(f"gan.teacher: {folder}'s generator is a {type(g).__name__}, not a BandGenerator")
    g.config = dataclasses.replace(g.config, detail=0.0)
    for p in g.parameters():
        p.requires_grad_(False)
    return g.eval()


def init_from_teacher(student: BandGenerator, teacher: BandGenerator) -> int:
    """Copy into ``student`` every weight of ``teacher`` that has its name and shape; with
    fewer levels, the deepest up-block the student keeps takes the half of the teacher's first
    conv that reads the skip connection (the student's only input there): the teacher with
    its deepest levels left out. Returns how many tensors were copied."""
    mine, theirs = student.state_dict(), teacher.state_dict()
    deepest = f"ups.{student.config.levels - 1}.1.0.weight"
    copied = 0
    with torch.no_grad():
        for k, t in mine.items():
            src = theirs.get(k)
            if src is None:
                continue
            if src.shape == t.shape:
                t.copy_(src)
            elif k == deepest and student.config.levels < teacher.config.levels and src.shape[1] == 2 * t.shape[1]:
                t.copy_(src[:, t.shape[1]:])       # [upsampled deeper level, skip]: the skip half
            else:
                continue
            copied += 1
    return copied


def distil_step(g, teacher, opt, soft, frac, target, pixel_weight, *, l1_weight: float,
                z_factor: int) -> dict[str, float]:
    """One update of the student ``g`` towards the frozen ``teacher``'s heights (``gan.teacher``):
    the same soft maps, guides, decoded bands, texture noise and variation latents (0 for half
    the batch, else ``N(0, s^2)``, ``s`` uniform in ``[0, DISTIL_V_SCALE]``); loss
    ``l1_weight * mean(pixel_weight * |G - teacher|)``; ``z_factor``: the latent's cell (px).
    Named losses, ``g_l1`` against the truth."""
    n, (h, w) = soft.shape[0], soft.shape[-2:]
    c = teacher.config
    scale = torch.rand(n, 1, 1, 1, device=soft.device) * DISTIL_V_SCALE
    scale = torch.where(torch.rand(n, 1, 1, 1, device=soft.device) < 0.5, torch.zeros_like(scale), scale)
    v = torch.randn(n, max(1, c.z_channels), h // z_factor, w // z_factor, device=soft.device) * scale
    noise = torch.randn(n, c.noise_channels, h, w, device=soft.device) if c.noise_channels else None
    band = decoded_band(soft, c.bands)
    with torch.no_grad():
        want = teacher(soft, frac, v, band, noise)
    fake = g(soft, frac, v, band, noise)
    loss = l1_weight * ((fake - want).abs() * pixel_weight).mean()
    opt.zero_grad(set_to_none=True)
    loss.backward()
    opt.step()
    return {"g_teacher_l1": float((fake - want).abs().mean().detach()),
            "g_l1": float((fake - target).abs().mean().detach()), "g_loss": float(loss.detach()),
            "g_rough_ratio": float(local_roughness(fake.detach()).mean() / local_roughness(target).mean())}


# ---------------------------------------------------------------------- inference

class SpatialRuntime(Runtime):
    """The default model at inference: any map size in one pass, a grid latent."""

    latent = True
    fully_convolutional = True
    margin = MULTIPLE

    def __init__(self, parts, info):
        super().__init__(parts, info)
        self.vae: SpatialVAE = self.parts["vae"]
        self.generator: BandGenerator = self.parts["generator"]
        self.map_channels = self.vae.config.latent_channels
        self.v_channels = self.generator.config.z_channels
        self.factor = self.vae.config.factor
        lat = info.get("latent", {})
        # v lives on a coarser grid than the map latent; it travels packed onto the map's
        # grid (depth-to-space), which keeps eps i.i.d. per coarse cell when sampling
        self.pack = int(lat.get("variation_factor", self.factor)) // self.factor
        self.v_packed = self.v_channels // (self.pack * self.pack)
        self.guide = GuideRule.of(self.generator.config)
        tex = info.get("texture_by_pixel_size")
        #: how the texture's strength follows the ground pixel size (None: always as trained)
        self.texture_rule = (TextureByPixelSize(float(tex["none_at_m"]), float(tex["full_at_m"]),
                                                float(tex.get("smooth_px", 0.0)))
                             if tex else None)
        #: the Gaussian sigma (px) of the walls where the map skips a band (0: none; :func:`soften_walls`)
        self.wall_sigma = float(info.get("walls", {}).get("smooth_px", 0.0))

    def texture(self, pixel_size: float) -> float:
        """The noise's strength for a map of this ground pixel size (metres): 1 as trained,
        0 none (``TextureByPixelSize.noise``; 1 at every size for a folder without the rule)."""
        return 1.0 if self.texture_rule is None else self.texture_rule.noise(pixel_size)

    def smoothing(self, pixel_size: float) -> float:
        """The sigma (px) the finished terrain of a map of this ground pixel size is smoothed
        by (``TextureByPixelSize.sigma``; 0 for a folder without the rule)."""
        return 0.0 if self.texture_rule is None else self.texture_rule.sigma(pixel_size)

    def noise(self, soft: torch.Tensor, texture: Sequence[float] | float | None) -> torch.Tensor | None:
        """The generator's texture noise for ``soft``'s maps at these strengths (one per map, or
        one for all): the fixed field scaled, or None (the generator's own field, strength 1)
        where every strength is 1."""
        c = self.generator.config
        if texture is None or not c.texture_channels:
            return None
        t = torch.as_tensor(texture, dtype=soft.dtype, device=soft.device).reshape(-1, 1, 1, 1)
        if bool((t == 1).all()):
            return None
        return texture_noise(soft.shape[0], c.texture_channels, *soft.shape[-2:], device=soft.device,
                             dtype=soft.dtype) * t

    def prepare(self, topo: np.ndarray) -> np.ndarray:
        """The map at its own size and scale: bands snapped, strokes redrawn at training width."""
        return canonical_map(topo, self.size, self.bands)

    def _padded(self, maps: Sequence[np.ndarray]) -> torch.Tensor:
        """Maps as a tensor with ``margin`` px of mirrored context on every side (the networks
        see no border inside the map: without it the generator drew a frame along the edges),
        then edge pixels repeated up to a multiple of 16 px."""
        return self.tensor(self._padded_maps(maps))

    def _padded_maps(self, maps: Sequence[np.ndarray]) -> np.ndarray:
        """:meth:`_padded` before the conversion to a float tensor: ``N x H x W x 3`` uint8
        (padding the bytes is 2.5x quicker than padding the floats at 2048 px)."""
        a = np.stack([np.asarray(m) for m in maps])
        m = self.margin
        a = np.pad(a, ((0, 0), (m, m), (m, m), (0, 0)), mode="reflect" if min(a.shape[1:3]) > m else "edge")
        ph, pw = (-a.shape[1]) % MULTIPLE, (-a.shape[2]) % MULTIPLE
        return np.pad(a, ((0, 0), (0, ph), (0, pw), (0, 0)), mode="edge") if ph or pw else a

    @torch.inference_mode()
    def encode(self, maps):
        return self.encode_padded(self._padded(maps))

    @torch.inference_mode()
    def encode_padded(self, x: torch.Tensor):
        """:meth:`encode` of maps already padded (:meth:`_padded`)."""
        mu, logvar = self.vae.encode(self.vae.features(*split_map(x, self.bands)))
        zeros = torch.zeros(mu.shape[0], self.v_packed, *mu.shape[-2:], dtype=mu.dtype, device=mu.device)
        return torch.cat([mu, zeros], 1), torch.cat([torch.exp(0.5 * logvar), torch.ones_like(zeros)], 1)

    def band_ranges(self, maps: Sequence[np.ndarray]) -> torch.Tensor:
        """Each prepared map's lowest and highest drawn band (:func:`drawn_ranges`)."""
        return drawn_ranges(maps, self.bands)

    @torch.inference_mode()
    def decode(self, z, fraction: torch.Tensor | None = None, band: torch.Tensor | None = None,
               strokes: torch.Tensor | None = None, texture: Sequence[float] | float | None = None,
               ranges: torch.Tensor | None = None):
        """Heights and reconstructed maps of latents, at the padded size (the pipeline crops).
        ``fraction``, ``band`` and ``strokes`` override the decoded map's starting surface,
        bands and stroke probabilities (see :meth:`blend`); ``texture``: the texture's
        strength per map (:meth:`texture`; None: 1); ``ranges``: the bands each latent's map
        drew (:meth:`band_ranges`; the decoded map is kept inside them, :func:`keep_drawn_bands`)."""
        soft = keep_drawn_bands(self.vae.decode_map(z[:, :self.map_channels]), self.bands, ranges)
        if strokes is not None:
            soft = torch.cat([soft[:, :self.bands], strokes], 1)
        v = F.pixel_unshuffle(z[:, self.map_channels:], self.pack) if self.v_channels else None
        idx = band_argmax(soft, self.bands)   # once: the guide, the generator and the map share it
        if fraction is None and self.generator.config.use_contour:
            fraction = fractions(soft, self.bands, self.guide, idx)
        band = idx[:, None].to(soft.dtype) if band is None else band
        h = self.generator(soft, fraction, v, band, self.noise(soft, texture))[:, 0]
        recon = soft_to_map(soft, self.bands, idx).permute(0, 2, 3, 1).cpu().numpy()
        return h, (recon * 255).round().astype(np.uint8)

    @torch.inference_mode()
    def blend(self, z_a, z_b, gammas, texture: Sequence[float] | float | None = None,
              ranges: tuple[torch.Tensor, torch.Tensor] | None = None):
        """``z = g*z_a + (1-g)*z_b``, with each pixel's band and starting surface blended
        alongside: taken from the half-way map itself they would jump where a pixel's band
        flips, and the terrain with them; blended, the frames change evenly. Strokes are not
        averaged (half of each endpoint's stroke probability falls under 0.5, and both sets
        would vanish half-way): each endpoint's strokes keep full strength over its half of
        the way and fade out over the other, ``max(min(1, 2g) p_a, min(1, 2(1-g)) p_b)``, so
        the half-way map holds the strokes of both. The endpoints are exact (they are
        ``decode`` of each latent); the endpoints' maps and guides are made once for all g.
        ``texture``: the texture's strength, as in :meth:`decode`: one for every frame, or one
        per g (frames made for different ground pixel sizes)."""
        gammas = list(gammas)
        # each endpoint kept in its map's drawn bands (``ranges``: A's and B's), a frame between
        # in the bands either drew
        r_a, r_b = ranges if ranges is not None else (None, None)
        both = None if ranges is None else torch.stack([torch.minimum(r_a[:, 0], r_b[:, 0]),
                                                        torch.maximum(r_a[:, 1], r_b[:, 1])], 1)
        per = list(texture) if isinstance(texture, Sequence) else [texture] * len(gammas)
        if len(per) != len(gammas):
            raise ValueError(f"{len(per)} texture strengths for {len(gammas)} weights")
        ends = None
        for g, texture in zip(gammas, per):
            if g in (0.0, 1.0):
                yield self.decode(z_a if g == 1.0 else z_b, texture=texture, ranges=r_a if g == 1.0 else r_b)
                continue
            if ends is None:
                ends = [self._guide(z, r) for z, r in ((z_a, r_a), (z_b, r_b))]
            (f_a, k_a, s_a), (f_b, k_b, s_b) = ends
            frac = None if f_a is None else g * f_a + (1 - g) * f_b
            strokes = torch.maximum(min(1.0, 2 * g) * s_a, min(1.0, 2 * (1 - g)) * s_b)
            yield self.decode(g * z_a + (1 - g) * z_b, fraction=frac, band=g * k_a + (1 - g) * k_b,
                              strokes=strokes, texture=texture, ranges=both)

    def _guide(self, z, ranges=None):
        """A latent's starting surface (or None), decoded band and stroke probabilities."""
        soft = keep_drawn_bands(self.vae.decode_map(z[:, :self.map_channels]), self.bands, ranges)
        idx = band_argmax(soft, self.bands)
        frac = (fractions(soft, self.bands, self.guide, idx)
                if self.generator.config.use_contour else None)
        return frac, idx[:, None].to(soft.dtype), soft[:, self.bands:]

    def edit_cache(self, size: int = 4, **options) -> "EditCache":
        """A cache of the last terrains made at z = mu, for regenerating only what an edit
        changed (:class:`EditCache`, with these options)."""
        return EditCache(self, size, **options)

    def finish(self, height, recon, blended: bool = False, smooth: float = 0.0):
        """Band space to exactly 0..1 without moving any pixel out of its band (see
        :func:`band_space_to_unit`); the bands are those the terrain was placed in. The one
        exception, in a folder that asks for it (``walls`` in ``pipeline.json``): the pixels
        either side of a skipped band, which reach into it (:func:`soften_walls`).

        ``blended``: a frame between two interpolation endpoints, whose heights were placed
        in the endpoints' blended bands, not in its decoded map's: min-max normalised. The
        band rule would jump there (its stretch of the top band switches on and off as the
        highest pixel crosses the band edge: the largest interpolation step was 2.0x the
        mean with it, 1.35x without, on the validation split).

        ``smooth``: first smooth the heights by a Gaussian of this sigma (px; the texture on
        fine pixels, :meth:`smoothing`), each pixel then held inside its band."""
        bands = None if blended else decode_bands(recon[..., BAND], self.bands)
        height = self._smoothed(height, bands, smooth)
        if blended:
            return super().finish(height, recon)
        return self._placed(height, bands, unit_mapping(height, bands, self.bands))

    def _smoothed(self, height: np.ndarray, bands: np.ndarray | None, smooth: float) -> np.ndarray:
        """:meth:`finish`'s first step: the heights smoothed by ``smooth`` px, each pixel held
        in its band (``bands``; None: not held); the heights as they are at 0."""
        if not smooth > 0:
            return height
        height = gaussian_blur(height, smooth)
        if bands is not None:   # each pixel back inside its band, [k/K, (k+1)/K]
            lo = bands.astype(np.float32) * np.float32(1.0 / self.bands)
            np.maximum(height, lo, out=height)
            lo += np.float32(1.0 / self.bands)
            np.minimum(height, lo, out=height)
        return height

    def _placed(self, height: np.ndarray, bands: np.ndarray, mapping, extremes=None) -> np.ndarray:
        """:meth:`finish`'s last steps on smoothed heights: the walls softened, then band space
        to 0..1 by ``mapping`` (:func:`unit_mapping` of the whole terrain). ``extremes``: the
        whole terrain's lowest and highest height, when ``height`` is a part of it."""
        if self.wall_sigma > 0:
            height = soften_walls(height, bands, self.bands, self.wall_sigma, extremes)
        return mapping(height)

    @property
    def walls_reach(self) -> int:
        """How far (px) a change of the smoothed heights or of the bands can move the softened
        walls (:func:`soften_walls`: a pixel's neighbours set whether it is on a wall, and its
        height there reads the heights 4 sigma around); 0 without walls."""
        return int(4.0 * self.wall_sigma + 0.5) + 1 if self.wall_sigma > 0 else 0


SpatialKind.runtime_class = SpatialRuntime


def soften_walls(height: np.ndarray, band_idx: np.ndarray, bands: int, sigma: float,
                 extremes: tuple[float, float] | None = None) -> np.ndarray:
    """The walls where a map skips a band, spread over the pixels either side.

    Where two neighbouring pixels (4-neighbours) are two or more bands apart (band 1 drawn
    beside band 3: a cliff), each kept in its band would make the terrain jump across the
    pixel edge: a one-pixel face that follows the map's pixel staircase, often with the
    generator's lowest heights in a moat at its foot. There, and only there, each side's
    pixels may reach half-way into the skipped bands (a pixel of band k below a pixel
    j bands up: up to (k + 1 + (j - 1) / 2) / K; likewise down), and take the heights
    smoothed by a Gaussian of ``sigma`` px, clipped into that range. Band space in and out
    (band k in [k/K, (k+1)/K]); pixels off a wall, pixels without a band, and the terrain's
    lowest and highest pixels keep their height (no pixel passes those two: they set where
    every pixel lands in 0..1, so the walls change nothing else). Local (a pixel reads its
    4 sigma neighbourhood), so an edit's terrain is still a whole regeneration's: a part of
    the map softened with the whole map's lowest and highest height (``extremes``) is the
    whole map's softened there, a reach (4 sigma + 1 px) inside the part's cut edges."""
    b = np.asarray(band_idx).astype(np.int16)
    skip0 = np.abs(np.diff(b, axis=0)) >= 2          # neighbour pairs two or more bands apart
    skip1 = np.abs(np.diff(b, axis=1)) >= 2
    if not (skip0.any() or skip1.any()):
        return height            # no band skipped (most maps): nothing to do, cheaply
    # every wall pixel lies in the box of those pairs' pixels, and so do its neighbours across
    skip = np.zeros(b.shape, bool)
    skip[:-1] |= skip0
    skip[1:] |= skip0
    skip[:, :-1] |= skip1
    skip[:, 1:] |= skip1
    r_lo, r_hi, c_lo, c_hi = box_of(skip)
    box = (slice(r_lo, r_hi), slice(c_lo, c_hi))
    bb = b[box]
    valid = bb >= 0
    up = np.zeros(bb.shape, np.int16)     # how many bands the highest neighbour is above
    down = np.zeros(bb.shape, np.int16)   # ... the lowest below
    for axis in (0, 1):
        here = (slice(1, None), slice(None)) if axis == 0 else (slice(None), slice(1, None))
        there = (slice(None, -1), slice(None)) if axis == 0 else (slice(None), slice(None, -1))
        d = np.where(valid[here] & valid[there], bb[there] - bb[here], 0).astype(np.int16)
        np.maximum(up[here], d, out=up[here])
        np.maximum(down[here], -d, out=down[here])
        np.maximum(up[there], -d, out=up[there])
        np.maximum(down[there], d, out=down[there])
    out = np.array(height, np.float32)
    # the terrain's lowest and highest pixels keep their heights, and no pixel passes them:
    # they set where every pixel lands in 0..1 (a canyon floor raised would move them all)
    lowest, highest = (out.min(), out.max()) if extremes is None else (np.float32(e) for e in extremes)
    part = out[box]
    wall = ((up >= 2) | (down >= 2)) & (part > lowest) & (part < highest)
    if not wall.any():
        return out
    # smoothed on the box around the walls only, grown by the kernel's reach: exact there
    w0, w1, v0, v1 = box_of(wall)
    reach = int(4.0 * sigma + 0.5)
    g0, g1 = max(w0 + r_lo - reach, 0), min(w1 + r_lo + reach, b.shape[0])
    h0, h1 = max(v0 + c_lo - reach, 0), min(v1 + c_lo + reach, b.shape[1])
    full = np.zeros(b.shape, bool)
    full[box] = wall
    smooth = gaussian_blur(out[g0:g1, h0:h1], sigma)[full[g0:g1, h0:h1]]
    k, bw = bb[wall].astype(np.float32), np.float32(1.0 / bands)
    lo = np.maximum((k - np.maximum(down[wall] - 1, 0) * np.float32(0.5)) * bw, lowest)
    hi = np.minimum((k + 1 + np.maximum(up[wall] - 1, 0) * np.float32(0.5)) * bw, highest)
    part[wall] = np.clip(smooth, lo, hi)
    return out


def band_space_to_unit(height: np.ndarray, band_idx: np.ndarray, bands: int) -> np.ndarray:
    """Heights placed in bands (band k in [k/K, (k+1)/K]) to a terrain spanning exactly 0..1.

    The bands present span the terrain's range, so the span of the lowest to the highest
    band present is first mapped onto 0..1 (a map drawn in two greens covers the whole
    range). Then only the lowest and the highest band are stretched, linearly, so that the
    lowest pixel lands at 0 and the highest at 1: every band edge stays where it was, so no
    pixel leaves its band (a plain min-max normalisation would move them all).

    The whole mapping is piecewise linear in the height, with knots at the lowest and
    highest pixel and at the inner edges of the stretched bands: one ``np.interp`` pass
    (float64 inside, as the steps one by one were; half their time at 2048 px).
    """
    return unit_mapping(height, band_idx, bands)(height)


def unit_mapping(height: np.ndarray, band_idx: np.ndarray, bands: int):
    """:func:`band_space_to_unit`'s mapping of this terrain, as a function of heights: it
    depends on the terrain only through its lowest and highest height and the bands present
    (:func:`unit_mapping_of`), and maps each pixel alone, so a part of the terrain mapped by
    it is the whole terrain mapped, there."""
    h = np.asarray(height)
    return unit_mapping_of(float(h.min()), float(h.max()), bands_present(band_idx, bands), bands)


def bands_present(band_idx: np.ndarray, bands: int) -> tuple[int, int]:
    """The lowest and highest band of a band map (all ``bands`` when it has none set)."""
    b = np.asarray(band_idx)
    return (int(b.min()), int(b.max())) if (b >= 0).any() else (0, bands - 1)


def unit_mapping_of(raw_mn: float, raw_mx: float, present: tuple[int, int], bands: int):
    """:func:`unit_mapping` from a terrain's lowest and highest height and its lowest and
    highest band present."""
    lo_b, hi_b = present
    n = hi_b - lo_b + 1
    shift, scale = lo_b / bands, bands / n          # the bands present onto 0..1
    mn, mx = (raw_mn - shift) * scale, (raw_mx - shift) * scale

    def zeros(h):
        return np.zeros(np.shape(h), np.float32)
    if mx <= mn:   # flat
        return zeros
    if n == 1:   # one band: the band is the whole range
        return lambda h: (((np.asarray(h, np.float64) - shift) * scale - mn) / (mx - mn)).astype(np.float32)
    lo_edge, hi_edge = 1.0 / n, 1.0 - 1.0 / n
    knots = [mn] + [e for e in (lo_edge, hi_edge) if mn < e < mx] + [mx]
    # where each knot goes: the lowest pixel to 0 when it lies in the stretched lowest band,
    # the highest to 1 likewise; the band edges stay
    to = [0.0 if mn < lo_edge else mn, *knots[1:-1], 1.0 if mx > hi_edge else mx]
    if to[-1] <= to[0]:
        return zeros
    fp = [(v - to[0]) / (to[-1] - to[0]) for v in to]   # exact ends (terrains that stay off an end)
    xp = [raw_mn, *(k / scale + shift for k in knots[1:-1]), raw_mx]
    return lambda h: np.interp(h, xp, fp).astype(np.float32)


# ---------------------------------------------------------------------- editing


def _reach(fn, inputs: list[torch.Tensor], size: int) -> int:
    """How far (pixels, Chebyshev) the output of ``fn`` at the centre of a ``size`` px input
    looks: the extent of the nonzero gradient of that output pixel over every input."""
    xs = [t.detach().clone().requires_grad_(True) for t in inputs]
    with torch.enable_grad():
        out = fn(*xs)
        out[..., size // 2, size // 2].sum().backward()
    reach = 0
    for x in xs:
        g = x.grad.abs().sum(dim=tuple(range(x.ndim - 2)))
        ys, cols = torch.nonzero(g, as_tuple=True)
        if len(ys):
            reach = max(reach, int((ys - size // 2).abs().max()), int((cols - size // 2).abs().max()))
    return reach


class _Finished:
    """A made terrain as :meth:`SpatialRuntime.finish` finished it, at one smoothing, cropped
    to the map, with what its steps were made of, so that an edit finishes again only where
    its raw heights changed."""

    def __init__(self, smooth: float, bands: np.ndarray, smoothed: np.ndarray, height: np.ndarray, key: tuple):
        self.smooth = smooth
        self.bands = bands          # H x W: the decoded map's bands
        self.smoothed = smoothed    # H x W float32: the raw heights after finish's smoothing
        self.height = height        # H x W float32: the finished terrain
        self.key = key              # what the mapping to 0..1 depends on (_Finished.key_of)

    @staticmethod
    def key_of(smoothed: np.ndarray, bands: np.ndarray, k: int) -> tuple:
        """The smoothed heights' lowest and highest value and the bands present (of ``k``): all
        that the walls and the mapping to 0..1 read of the whole terrain
        (:func:`unit_mapping_of` takes them as they are)."""
        return float(smoothed.min()), float(smoothed.max()), bands_present(bands, k)

    @property
    def arrays(self) -> list[np.ndarray]:
        return [self.bands, self.smoothed, self.height]


@dataclass(eq=False)   # found by identity: comparing tensors field by field is meaningless
class _Made:
    """What a map's terrain was made of, at the padded size: the map (``prepared``, as
    :meth:`SpatialRuntime.prepare` made it, not padded), the stage-1 latent and soft map, the
    generator's guide, and the raw (band-space) heights."""
    prepared: np.ndarray            # H x W x 3 uint8 (a copy: the caller's may change)
    mu: torch.Tensor
    soft: torch.Tensor
    guide: torch.Tensor | None
    h: torch.Tensor
    idx: np.ndarray                 # the decoded bands
    base: np.ndarray | None         # contour interpolation of them, before the strokes are carved
    contour: ContourBase | None = None  # what it was made of (its distance transforms)
    dist: tuple | None = None       # the decoded strokes' (GuideRule.distances: the carving's, the lock's)
    recon: np.ndarray | None = None  # the decoded map (H x W x 3 uint8, the map encoding)
    acts: dict | None = None        # every generator layer's output (GeneratorActivations; newest only)
    texture: float = 1.0            # the texture's strength it was made at (SpatialRuntime.texture)
    ranges: torch.Tensor | None = None  # the map's drawn bands (drawn_ranges): a map with others is made whole
    fin: _Finished | None = None    # the terrain finished (EditCache.terrain)

    @property
    def nbytes(self) -> int:
        arrays = [self.prepared, self.idx, self.base, self.recon,
                  *(self.contour.arrays if self.contour is not None else ()),
                  *(self.fin.arrays if self.fin is not None else ())]
        for kinds in self.dist or ():
            for mask, d, raw in (kinds or {}).values():
                arrays += [mask, d, raw]
        arrays = sum(a.nbytes for a in {id(a): a for a in arrays if a is not None}.values())
        return arrays + sum(t.element_size() * t.nelement() for t in (self.mu, self.soft, self.guide, self.h)
                            if t is not None)


class EditCache:
    """The last terrains made at z = mu, so that a map differing from one of them in a region
    is regenerated there only: exact, because every network here is convolutional.

    An edit changes the stage-1 soft map only within the VAE's reach of the changed pixels,
    so stage 1 runs on a crop around them (twice the reach: the crop's own edges are a reach
    away from what is kept). The guide (contour interpolation) is global, so it is made for
    the whole map. Stage 2 is then redone where the soft map or the guide changed: for the
    newest terrain, which keeps every generator layer's output, layer by layer, each on a
    crop around what changed in its own inputs (:mod:`terrasketch.models.regions`); for an
    older one, the whole generator on one crop twice its reach around the change, with the
    texture noise cut from the whole map's field. Crops are aligned to the networks'
    strides, so every kept value is what a full regeneration computes (to float rounding).
    Edits larger than ``max_share`` of the map are regenerated whole. At most ``size``
    terrains are kept, and fewer when they would take over ``max_bytes`` (the newest one's
    layers not counted: one map's worth, 137 MB at 1024 px). Maps under ``min_pixels`` (padded)
    are made whole and not kept: there a whole pass is the quicker (bench/edits.py's
    strokes, alternated: 6-8 ms quicker at 128 and 192 px, 1-6 at 256, 13 slower at 320).
    ``layerwise=False``: every edit takes the one-crop path (for comparing them)."""

    def __init__(self, runtime: "SpatialRuntime", size: int = 4, max_share: float = 0.4,
                 max_bytes: int = 256 * 2 ** 20, layerwise: bool = True, min_pixels: int = 300 * 300):
        self.rt, self.size, self.max_share, self.max_bytes = runtime, size, max_share, max_bytes
        self.min_pixels = min_pixels
        #: the newest terrain keeps its generator's layers, and its edits redo each layer
        #: where it changed (:mod:`terrasketch.models.regions`); else stage 2 runs on one crop
        self.layers = GeneratorActivations(runtime.generator) if layerwise else None
        self.made: list[_Made] = []
        self.regions = 0          # edits made by regenerating a region
        self.whole = 0            # maps made whole
        self.finished_whole = 0   # terrains finished whole (the others: where their heights changed)
        rt = runtime
        g = rt.generator.config
        self.align = math.lcm(2 ** g.levels, rt.factor * rt.pack)

        def vae(f):
            return rt.vae.decode_map(rt.vae.encode(f)[0])

        def gen(soft, guide, noise=None):
            return rt.generator(soft, guide, self._zero_v(soft), None, noise)

        def reach(fn, channels: list[int]) -> int:
            n = 8 * self.align
            while True:   # an input too small to hold the reach would cut it short
                got = _reach(fn, [torch.rand(1, c, n, n, device=rt.device) for c in channels], n)
                if got < n // 2 - self.align:
                    return got
                n *= 2
        self.vae_reach = reach(vae, [rt.vae.config.in_channels])
        self.gen_reach = reach(gen, [g.map_channels, 2] + ([g.texture_channels] if g.texture_channels else []))

    def _zero_v(self, soft):
        rt = self.rt
        if not rt.v_channels:
            return None
        return torch.zeros(soft.shape[0], rt.v_channels, soft.shape[-2] // (rt.factor * rt.pack),
                           soft.shape[-1] // (rt.factor * rt.pack), device=soft.device, dtype=soft.dtype)

    # -- regions
    def _crop(self, box, reach: int, shape) -> tuple[slice, slice, slice, slice]:
        """The aligned crop around ``box`` (r0, r1, c0, c1) that holds ``box`` grown by two
        reaches, and the part of it that is kept (grown by one reach), as slices."""
        a, (h, w) = self.align, shape
        r0, r1, c0, c1 = box

        def grow(lo, hi, n, k):
            return max(0, (lo - k) // a * a), min(n, -(-(hi + k) // a) * a)
        cr0, cr1 = grow(r0, r1, h, 2 * reach)
        cc0, cc1 = grow(c0, c1, w, 2 * reach)
        kr0, kr1 = max(cr0, r0 - reach), min(cr1, r1 + reach)
        kc0, kc1 = max(cc0, c0 - reach), min(cc1, c1 + reach)
        return slice(cr0, cr1), slice(cc0, cc1), slice(kr0, kr1), slice(kc0, kc1)

    def _changed_box(self, old: np.ndarray, new: np.ndarray, padded: tuple[int, int]) -> tuple | None:
        """The box (r0, r1, c0, c1) of the padded map (``padded``: its shape) holding every
        pixel that differs between two prepared maps of one shape, or None when they are
        equal. A change within the margin of an edge is mirrored into the padding, and the
        last rows and columns are repeated up to the multiple of 16: the box then reaches the
        padded map's edge (a larger box only costs time)."""
        d = old != new
        b = box_of(d[..., 0] | d[..., 1] | d[..., 2])
        if b is None:
            return None
        (h, w), m = old.shape[:2], self.rt.margin
        r0, r1, c0, c1 = b
        return (0 if r0 <= m else r0 + m, padded[0] if r1 >= h - m else r1 + m,
                0 if c0 <= m else c0 + m, padded[1] if c1 >= w - m else c1 + m)

    @staticmethod
    def _box(changed: torch.Tensor) -> tuple[int, int, int, int] | None:
        ys, xs = torch.nonzero(changed, as_tuple=True)
        if not len(ys):
            return None
        return int(ys.min()), int(ys.max()) + 1, int(xs.min()), int(xs.max()) + 1

    # -- making
    def _guide(self, soft: torch.Tensor, idx: torch.Tensor, prev: _Made | None = None,
               bands_moved: bool = False, stroke_box=None):
        """The generator's guide (as :func:`fractions`), its uncarved contour part, the distance
        transforms both are made of, and where the guide changed (an ``H x W`` bool tensor, or
        None: everywhere). The contour part is global, but it depends on the decoded bands
        only: when they are those of ``prev`` (``bands_moved`` False), it is reused and only the
        strokes' carving, which fades within a few sigma, is redone around ``stroke_box``,
        where the decoded strokes changed; ``prev``'s guide is then updated in place. When
        they are not, each distance transform whose mask (a band boundary on the contour's
        grid, a stroke kind) is unchanged is still reused, and one that moved is redone around
        the move (``GuideRule.contour``)."""
        rt, rule = self.rt, self.rt.guide
        if not rt.generator.config.use_contour:
            return None, None, None, None, None
        bands = idx[0].cpu().numpy()
        strokes = (soft[0, rt.bands:] > 0.5).cpu().numpy()
        if prev is None or prev.base is None or bands_moved:
            contour = rule.contour(bands, rt.bands, prev.contour if prev is not None else None)
            # distances past rule.distance_cap are not needed: capped there, a stroke's edit
            # redoes them around the stroke only
            dist = rule.distances(strokes[0], strokes[1], prev.dist if prev is not None else None,
                                  cap=rule.distance_cap)
            if prev is not None:
                made = self._surface_where_moved(prev, bands, strokes, contour, dist, stroke_box)
                if made is not None:
                    guide, base, changed = made
                    return guide, base, contour, dist, changed
            guide, base, _, _ = rule.surface(bands, strokes[0], strokes[1], rt.bands, contour, dist)
            guide = torch.from_numpy(guide[None]).to(soft.device, soft.dtype)
            changed = None if prev is None else (guide != prev.guide).any(1)[0]
            return guide, base, contour, dist, changed
        guide, dist = prev.guide, prev.dist
        changed = torch.zeros(bands.shape, dtype=torch.bool, device=soft.device)
        if stroke_box is None:
            return guide, prev.base, prev.contour, dist, changed
        # a pixel farther than rule.stroke_reach from every change keeps its guide
        cr, cc, kr, kc = self._crop(stroke_box, rule.stroke_reach, bands.shape)
        if rule.ground_reach:
            # the ground reads the strokes' distances everywhere they are under its cap: they
            # are brought up to date (around the change only) and read in the kept part
            dist = rule.distances(strokes[0], strokes[1], prev.dist, cap=rule.distance_cap)
            sub, lock = ({k: (m[kr, kc], None if d is None else d[kr, kc], None) for k, (m, d, _) in kinds.items()}
                         if kinds is not None else None for kinds in dist)
            edge = prev.contour.edge
            t = rule.grounded(prev.base[kr, kc], None if edge is None else edge[kr, kc], sub)
            keep = rule.carved(t, strokes[0][kr, kc], strokes[1][kr, kc], sub, lock)
        else:
            # the carving fades out within the reach: a pixel that far from every change sees
            # only distances past it, before and after, so its weight stays 0; the crop's own
            # transforms are exact in the kept part (dist keeps its own, older masks)
            part = rule.carved(prev.base[cr, cc], strokes[0][cr, cc], strokes[1][cr, cc])
            keep = part[:, kr.start - cr.start:kr.stop - cr.start, kc.start - cc.start:kc.stop - cc.start]
        keep = torch.from_numpy(np.ascontiguousarray(keep)).to(guide.device, guide.dtype)
        changed[kr, kc] = (keep != guide[0, :, kr, kc]).any(0)
        guide[0, :, kr, kc] = keep
        return guide, prev.base, prev.contour, dist, changed

    def _surface_where_moved(self, prev: _Made, bands: np.ndarray, strokes: np.ndarray, contour: ContourBase,
                             dist: tuple, stroke_box) -> tuple | None:
        """The guide of moved bands made again only where its inputs moved: ``prev``'s guide
        (updated in place), the new contour fraction and where the guide changed; None when
        that is most of the map (the whole surface is then made instead).

        The surface is made pixel by pixel from the contour fraction, the distance to the
        nearest other band (which the ground reads), the strokes and their distances
        (:meth:`GuideRule.surface`). The first two are compared with ``prev``'s; the strokes'
        can have moved only within the rule's ``stroke_reach`` of ``stroke_box``. An edit
        whose bands move in one place keeps the guide everywhere the contour interpolation
        did not move with them."""
        rule = self.rt.guide
        base = contour.fraction(bands)
        moved = base != prev.base
        if rule.ground_reach:
            edge, old = contour.edge, prev.contour.edge
            if (edge is None) != (old is None):
                return None
            if edge is not None:
                moved |= edge != old
        box = box_of(moved)
        if stroke_box is not None:
            _, _, kr, kc = self._crop(stroke_box, rule.stroke_reach, bands.shape)
            box = union(box, (kr.start, kr.stop, kc.start, kc.stop))
        guide = prev.guide
        changed = torch.zeros(bands.shape, dtype=torch.bool, device=guide.device)
        if box is None:
            return guide, base, changed
        r, c = slice(box[0], box[1]), slice(box[2], box[3])
        if (r.stop - r.start) * (c.stop - c.start) > self.max_share * bands.size:
            return None
        sub, lock = ({k: (m[r, c], None if d is None else d[r, c], None) for k, (m, d, _) in kinds.items()}
                     if kinds is not None else None for kinds in dist)
        edge = contour.edge if rule.ground_reach else None
        t = rule.grounded(base[r, c], None if edge is None else edge[r, c], sub)
        keep = rule.carved(t, strokes[0][r, c], strokes[1][r, c], sub, lock)
        keep = torch.from_numpy(np.ascontiguousarray(keep)).to(guide.device, guide.dtype)
        changed[r, c] = (keep != guide[0, :, r, c]).any(0)
        guide[0, :, r, c] = keep
        return guide, base, changed

    def _whole(self, prepared: np.ndarray, xp: np.ndarray, texture: float = 1.0,
               ranges: torch.Tensor | None = None) -> _Made:
        rt = self.rt
        x = rt.tensor(xp)
        mu, _ = rt.vae.encode(rt.vae.features(*split_map(x, rt.bands)))
        soft = keep_drawn_bands(rt.vae.decode_map(mu), rt.bands, ranges)
        idx = band_argmax(soft, rt.bands)
        guide, base, contour, dist, _ = self._guide(soft, idx)
        band = idx[:, None].to(soft.dtype)
        acts = None
        if self.layers is not None:
            acts = self.layers.full(soft, guide, band, texture)
            h = acts["h"]
        else:
            h = rt.generator(soft, guide, self._zero_v(soft), band, rt.noise(soft, texture))
        self.whole += 1
        return _Made(prepared.copy(), mu, soft, guide, h, idx[0].cpu().numpy(), base, contour, dist,
                     self._recon(soft, idx), acts,
                     texture, ranges)

    def _recon(self, soft: torch.Tensor, idx: torch.Tensor) -> np.ndarray:
        """The decoded map of a soft map (and its argmax bands), ``H x W x 3`` uint8."""
        m = soft_to_map(soft, self.rt.bands, idx)[0].permute(1, 2, 0).cpu().numpy()
        return (m * 255).round().astype(np.uint8)

    def _edit(self, prev: _Made, prepared: np.ndarray, xp: np.ndarray, box) -> tuple[_Made, tuple | None]:
        """``prev`` (out of the cache: its arrays are updated in place) edited to the map
        ``prepared`` (padded: ``xp``, :meth:`SpatialRuntime._padded_maps`), which differs from
        ``prev.prepared`` within ``box`` (of the padded map); and the box of raw heights stage 2
        rewrote (None: none changed)."""
        rt = self.rt
        shape = xp.shape[1:3]
        # stage 1 on a crop around the changed pixels (only the crop made a float tensor)
        cr, cc, kr, kc = self._crop(box, self.vae_reach, shape)
        mu_c, _ = rt.vae.encode(rt.vae.features(*split_map(rt.tensor(xp[:, cr, cc]), rt.bands)))
        soft_c = keep_drawn_bands(rt.vae.decode_map(mu_c), rt.bands, prev.ranges)   # the same drawn bands
        new_part = soft_c[..., kr.start - cr.start:kr.stop - cr.start, kc.start - cc.start:kc.stop - cc.start]
        soft = prev.soft
        # what changed in the soft map, its bands and its strokes are found in the kept part only
        changed = torch.zeros(shape, dtype=torch.bool, device=soft.device)
        changed[kr, kc] = (new_part != soft[..., kr, kc]).any(1)[0]
        b = rt.bands
        moved = ((new_part[0, b:] > 0.5) != (soft[0, b:, kr, kc] > 0.5)).any(0)
        stroke_box = self._box(moved)
        if stroke_box is not None:
            stroke_box = (stroke_box[0] + kr.start, stroke_box[1] + kr.start,
                          stroke_box[2] + kc.start, stroke_box[3] + kc.start)
        soft[..., kr, kc] = new_part
        new_idx = band_argmax(new_part, b)[0].cpu().numpy()
        bands_moved = not np.array_equal(new_idx, prev.idx[kr, kc])
        prev.idx[kr, kc] = new_idx
        idx = torch.from_numpy(prev.idx)[None].to(soft.device)
        prev.recon[kr, kc] = self._recon(new_part, idx[:, kr, kc])
        f = rt.factor      # the latent grid: keep the cells whose pixels are kept
        mu = prev.mu
        lr = slice(-(-kr.start // f), kr.stop // f)
        lc = slice(-(-kc.start // f), kc.stop // f)
        mu[..., lr, lc] = mu_c[..., lr.start - cr.start // f:lr.stop - cr.start // f,
                               lc.start - cc.start // f:lc.stop - cc.start // f]
        guide, base, contour, dist, moved_guide = self._guide(soft, idx, prev, bands_moved, stroke_box)
        if guide is not None:
            changed |= moved_guide
        box2 = self._box(changed)
        h = prev.h
        rewritten = None
        if box2 is not None and prev.acts is not None:   # stage 2 redone layer by layer where it changed
            rewritten = self.layers.update(prev.acts, soft, guide, idx[:, None].to(soft.dtype), box2,
                                                prev.texture)["h"]
        elif box2 is not None:   # stage 2 on a crop around what changed in its inputs
            cr, cc, kr, kc = self._crop(box2, self.gen_reach, shape)
            soft_c = soft[..., cr, cc]
            noise = None
            g = rt.generator.config
            if g.texture_channels:
                noise = texture_noise(1, g.texture_channels, *shape, device=soft.device,
                                      dtype=soft.dtype)[..., cr, cc] * prev.texture
            h_c = rt.generator(soft_c, None if guide is None else guide[..., cr, cc], self._zero_v(soft_c),
                               idx[:, None, cr, cc].to(soft.dtype), noise)
            h[..., kr, kc] = h_c[..., kr.start - cr.start:kr.stop - cr.start, kc.start - cc.start:kc.stop - cc.start]
            rewritten = (kr.start, kr.stop, kc.start, kc.stop)
        self.regions += 1
        return _Made(prepared.copy(), mu, soft, guide, h, prev.idx, base, contour, dist, prev.recon, prev.acts,
                     prev.texture, prev.ranges, prev.fin), rewritten

    @torch.inference_mode()
    def terrain(self, prepared: np.ndarray, texture: float = 1.0,
                smooth: float = 0.0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The terrain of one prepared map at z = mu, as the pipeline gives it: heights
        finished (:meth:`SpatialRuntime.finish` at ``smooth``), the reconstructed map, both at
        the map's size, and z (copies: the cache edits its own in place). ``texture``: the
        texture's strength (:meth:`SpatialRuntime.texture`; a terrain made at another is not
        edited). An edited terrain is finished again only where its raw heights changed,
        grown by the finish's reach, while the whole terrain's lowest and highest height and
        the bands present stay (else whole, its smoothing still kept where nothing moved)."""
        rt, m = self.rt, self.rt.margin
        rows, cols = prepared.shape[:2]
        made, h, recon, z, rewritten = self._made_mu(prepared, texture)
        if made is None:   # made whole and not kept
            recon = recon[0, m:m + rows, m:m + cols]
            return rt.finish(h[0].cpu().numpy()[m:m + rows, m:m + cols], recon, smooth=smooth), recon, z
        raw = made.h[0, 0, m:m + rows, m:m + cols].cpu().numpy()
        recon = made.recon[m:m + rows, m:m + cols]
        fin = made.fin
        if fin is None or fin.smooth != smooth:
            self.finished_whole += 1
            bands = decode_bands(recon[..., BAND], rt.bands)
            smoothed = rt._smoothed(raw, bands, smooth)
            if smoothed is raw:   # not smoothed: a copy, as the cache edits its heights in place
                smoothed = raw.copy()
            key = _Finished.key_of(smoothed, bands, rt.bands)
            made.fin = _Finished(smooth, bands, smoothed, rt._placed(smoothed, bands, unit_mapping_of(*key, rt.bands)),
                                 key)
        elif rewritten is not None:
            self._finish_region(fin, raw, recon, rewritten, m)
        return made.fin.height.copy(), recon.copy(), z

    def _finish_region(self, fin: _Finished, raw: np.ndarray, recon: np.ndarray, box, margin: int) -> None:
        """``fin`` brought up to date, in place, with raw heights (and decoded bands) that
        changed only within ``box`` (of the padded map): each step redone on a crop around
        what its input changed, kept a reach inside the crop's cut edges (exact there)."""
        rt = self.rt
        rows, cols = raw.shape
        r0, r1 = max(box[0] - margin, 0), min(box[1] - margin, rows)
        c0, c1 = max(box[2] - margin, 0), min(box[3] - margin, cols)
        if r0 >= r1 or c0 >= c1:
            return   # the change lies in the padding only

        def grown(b, k):
            return (max(b[0] - k, 0), min(b[1] + k, rows), max(b[2] - k, 0), min(b[3] + k, cols))

        def part(b, inner):   # ``inner`` as slices of the crop ``b``
            return (slice(inner[0] - b[0], inner[1] - b[0]), slice(inner[2] - b[2], inner[3] - b[2]))

        def at(b):
            return slice(b[0], b[1]), slice(b[2], b[3])
        changed = (r0, r1, c0, c1)
        fin.bands[at(changed)] = decode_bands(recon[at(changed) + (BAND,)], rt.bands)
        rs = smooth_reach(fin.smooth)     # gaussian_blur's: its kernel's half-width
        moved, crop = grown(changed, rs), grown(changed, 2 * rs)
        fin.smoothed[at(moved)] = rt._smoothed(raw[at(crop)], fin.bands[at(crop)], fin.smooth)[part(crop, moved)]
        key = _Finished.key_of(fin.smoothed, fin.bands, rt.bands)
        if key != fin.key:   # the mapping to 0..1 moved: every pixel with it
            self.finished_whole += 1
            fin.key = key
            fin.height = rt._placed(fin.smoothed, fin.bands, unit_mapping_of(*key, rt.bands))
            return
        rw = rt.walls_reach
        moved, crop = grown(moved, rw), grown(moved, 2 * rw)
        fin.height[at(moved)] = rt._placed(fin.smoothed[at(crop)], fin.bands[at(crop)], unit_mapping_of(*key, rt.bands),
                                           key[:2])[part(crop, moved)]

    def _made_mu(self, prepared: np.ndarray, texture: float):
        """(the cache's made terrain of a prepared map, or None where it was made whole and not
        kept, with its raw heights and reconstructed map at the padded size; z; and the box of
        raw heights an edit rewrote, None where none was rewritten or the map made whole)."""
        rt = self.rt
        xp = rt._padded_maps([prepared])
        ranges = rt.band_ranges([prepared])
        if xp.shape[1] * xp.shape[2] < self.min_pixels:
            z = rt.encode_padded(rt.tensor(xp))[0]
            h, recon = rt.decode(z, texture=texture, ranges=ranges)
            return None, h, recon, z.cpu().numpy()[0].copy(), None
        best, box = None, None
        for made in self.made:
            if made.prepared.shape != prepared.shape or made.texture != texture or not torch.equal(made.ranges, ranges):
                continue
            b = self._changed_box(made.prepared, prepared, xp.shape[1:3])
            if b is None:
                best, box = made, None
                break
            if best is None or (b[1] - b[0]) * (b[3] - b[2]) < (box[1] - box[0]) * (box[3] - box[2]):
                best, box = made, b
        n_pixels = xp.shape[1] * xp.shape[2]
        rewritten = None
        if best is not None and box is None:
            out = best
            self.made.remove(best)
        elif best is not None and (box[1] - box[0]) * (box[3] - box[2]) <= self.max_share * n_pixels:
            self.made.remove(best)   # edited in place: out of the cache until it is made
            out, rewritten = self._edit(best, prepared, xp, box)
        else:
            if best is not None:
                self.made.remove(best)
            out = self._whole(prepared, xp, texture, ranges)
        self.made = [out, *self.made][:self.size]
        for older in self.made[1:]:
            older.acts = None    # the layers are kept for the newest terrain only (137 MB at 1024 px)
        while len(self.made) > 1 and sum(m.nbytes for m in self.made) > self.max_bytes:
            self.made.pop()   # a 2048 px map's parts take ~425 MB: none beside it is kept
        v = torch.zeros(1, self.rt.v_packed, *out.mu.shape[-2:], dtype=out.mu.dtype, device=out.mu.device)
        return out, None, None, torch.cat([out.mu, v], 1).cpu().numpy()[0].copy(), rewritten
