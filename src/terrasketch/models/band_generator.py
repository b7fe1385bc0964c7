"""Stage 2 of the default model: a U-Net that places height *inside the drawn band*
(``BandGeneratorConfig``, ``BandGenerator``), and the encoder of its variation latent
(``DemEncoderConfig``, ``DemEncoder``).

**Placing height in the band.** A map's band ``k`` of ``K`` says the height there lies in
``[k/K, (k+1)/K]`` of the terrain's range. The generator never has to learn that: it
predicts a logit ``r`` per pixel and the height is

    h = (k + sigmoid(logit(t) + r)) / K

where ``k`` is the pixel's decoded band (the most likely one; an interpolation passes a
blend of its endpoints' bands instead) and ``t`` its starting position inside the band:
contour interpolation with the strokes burnt in (:mod:`terrasketch.sketch.contour`), a
classical surface the network corrects. With ``r = 0`` the generator *is* that surface;
band edges stay continuous because ``t`` is 0 or 1 there.

**Strokes hold.** Near a drawn stroke the starting surface is the stroke burnt in, and the
residual is damped there: ``r * (1 - stroke_lock * w)``, ``w`` the carving's weight (1 on
the stroke, fading over a few pixels). A network trained for L1 alone learns to fill drawn
valleys back in towards the shallow ones of real terrain, and the drainage then stops
following the drawing; locked, every drawn valley stays a channel and every ridge a crest.

**Inputs**: the soft map (band probabilities, ridge and valley probabilities), ``t``, and
the variation latent ``v`` (``z_channels`` per latent cell), upsampled bilinearly. Encoder
levels use stride-2 convs, decoder levels an x2 upsampling (nearest or bilinear,
``upsample``) followed by a 3x3 conv (transposed convs leave the checkerboard "hatching" of
the old model). Fully
convolutional: any size that is a multiple of ``2 ** levels`` runs in one pass.

**Texture.** Real terrain is rough at the scale of a pixel or two, and nothing in a map says
where each knoll sits: trained for L1 alone, the generator predicts the smooth mean (half
the real terrain's roughness). With ``noise_channels`` it also sees per-pixel Gaussian
noise, the grain it shapes into texture, trained to match the truth's *local roughness*
rather than its exact bumps (:func:`roughness_l1`). Noise is fresh each step in training;
in eval mode it is one fixed field (seed :data:`TEXTURE_SEED`, aligned to the top-left
pixel), so a map always gives the same terrain and an edit changes only what it touches.

**The variation latent.** Given a map, the terrain is not determined: the same bands and
strokes fit many terrains. ``DemEncoder`` sees the map *and* the true DEM during training
and encodes what the map does not say into ``v`` (a conditional VAE, as in BicycleGAN's
cVAE-GAN), regularised towards N(0, I) by a KL term. At inference ``v = 0`` is the typical
terrain and ``v ~ N(0, T^2)`` gives variants that keep the sketch.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import torch
import torch.nn.functional as F
from torch import nn

from terrasketch.models._config import require
from terrasketch.models.fuse import conv_of_concat
from terrasketch.sketch.contour import CARVE_DEPTH, FAR_ENDS, GROUND_CAP

#: ``t`` is clamped to this margin before the logit, so the residual can still move it.
FRACTION_MARGIN = 0.02
#: the seed of the fixed texture noise at inference
TEXTURE_SEED = 0
#: the decoder's upsampling modes
UPSAMPLING = ("nearest", "bilinear")
#: the detail's slope factor stops at this (the steepest ground gets no more grain)
DETAIL_CAP = 2.0
#: the box (px) over which the detail's local slope is averaged
DETAIL_BOX = 9


@dataclass
class BandGeneratorConfig:
    image_size: int = 128
    bands: int = 4
    z_channels: int = 4
    width: int = 16             # channels of the outermost level; inner levels 2x, 4x, 8x (capped)
    levels: int = 4
    use_contour: bool = True
    #: how firmly the carved strokes hold against the residual (0: not at all, 1: fully)
    stroke_lock: float = 0.0
    #: sigma (px) of the strokes burnt into the starting surface it was trained on
    #: (0: the training stroke width); the caller builds the guide with it
    carve_width: float = 0.0
    #: sigma (px) of the Gaussian smoothing of the strokes' distance fields in that surface
    #: (0: none, as every folder before it; ``contour.stroke_distances``)
    carve_smooth: float = 0.0
    #: how far the carving pulls a stroke (``contour.carve_strokes``): on a valley the
    #: fraction is scaled to ``carve_depth`` times itself, on a ridge its distance to the
    #: band's top likewise (0.3, ``contour.CARVE_DEPTH``, in every folder before the option;
    #: nearer 1 is shallower)
    carve_depth: float = CARVE_DEPTH
    #: the ridges' own depth (None: ``carve_depth``, as in every folder before the option)
    ridge_carve_depth: float | None = None
    #: sigma (px) of the smoothing of the strokes' distances that the lock weight (the
    #: surface's second channel, ``stroke_lock``) is made of: a slanted stroke's pixel
    #: staircase otherwise gates the residual in teeth along it (0: the carving's own
    #: distances, as every folder before it; ``contour.carve_strokes``)
    lock_smooth: float = 0.0
    #: how far (px) from a stroke that lock weight stays 1 before it falls off (0: on the
    #: stroke's own pixels only, as every folder before it)
    lock_hold: float = 0.0
    #: where the top and bottom bands of that surface reach their edge
    #: (``contour.contour_fraction``): "map" (the band's farthest pixel in the whole map) or
    #: "region" (each connected region's own; every folder before the option)
    far_end: str = "region"
    #: under "region", the least distance (px per 128 px of the map's side) over which a region
    #: of those bands reaches its edge, so that an island a few pixels wide rises or falls only
    #: part of its band (``contour.contour_fraction``; 0: every region all the way, as every
    #: folder before the option)
    far_reach: float = 0.0
    #: each such region's far end rounded up to a power of this (``contour.far_distance``): a
    #: live edit that moves a region's farthest pixel a little then leaves the rest of the
    #: region's guide as it was (1: the far end at the farthest pixel, as every folder before
    #: the option)
    far_step: float = 1.0
    #: how far (px) from the nearest band edge the ground between the strokes takes over from
    #: contour interpolation in that surface (``contour.ground_fraction``; 0: not at all, as
    #: every folder before the option), and the cap (px) of the stroke distances it reads
    ground_reach: float = 0.0
    ground_cap: float = GROUND_CAP
    #: per-pixel noise inputs, the grain of the texture (0: none, as in older folders)
    noise_channels: int = 0
    #: texture added at inference only (the network is trained without it): a further channel
    #: of the fixed noise added to the logit before the stroke lock, ``detail`` times
    #: ``sqrt(local slope / detail_slope)`` (capped at :data:`DETAIL_CAP`), so that steep ground
    #: gets the grain real terrain has there and flats little (0: none, as every folder before
    #: the option; :meth:`BandGenerator.detail_logit`)
    detail: float = 0.0
    detail_slope: float = 0.01
    #: how decoder levels upsample before their 3x3 conv: "nearest" (every folder so far) or
    #: "bilinear" (tried in docs/results.md: it did not take the teeth off single strokes)
    upsample: str = "nearest"
    leaky_slope: float = 0.2

    def __post_init__(self) -> None:
        require(self.noise_channels >= 0, f"noise_channels must be >= 0, not {self.noise_channels}")
        require(self.carve_width >= 0, f"carve_width must be >= 0, not {self.carve_width}")
        require(self.carve_smooth >= 0, f"carve_smooth must be >= 0, not {self.carve_smooth}")
        require(0.0 <= self.carve_depth < 1.0, f"carve_depth must be in 0..1 (1 excluded), not {self.carve_depth}")
        require(self.ridge_carve_depth is None or 0.0 <= self.ridge_carve_depth < 1.0,
                f"ridge_carve_depth must be in 0..1 (1 excluded), not {self.ridge_carve_depth}")
        require(self.lock_smooth >= 0, f"lock_smooth must be >= 0, not {self.lock_smooth}")
        require(self.lock_hold >= 0, f"lock_hold must be >= 0, not {self.lock_hold}")
        require(self.ground_reach >= 0, f"ground_reach must be >= 0, not {self.ground_reach}")
        require(self.ground_cap > 0, f"ground_cap must be > 0, not {self.ground_cap}")
        require(self.detail >= 0, f"detail must be >= 0, not {self.detail}")
        require(self.detail_slope > 0, f"detail_slope must be > 0, not {self.detail_slope}")
        require(self.far_reach >= 0, f"far_reach must be >= 0, not {self.far_reach}")
        require(self.far_step >= 1, f"far_step must be >= 1, not {self.far_step}")
        require(self.far_end in FAR_ENDS, f"far_end must be one of {', '.join(FAR_ENDS)}, not {self.far_end!r}")
        require(0.0 <= self.stroke_lock <= 1.0, f"stroke_lock must be in 0..1, not {self.stroke_lock}")
        require(self.upsample in UPSAMPLING,
                f"upsample must be one of {', '.join(UPSAMPLING)}, not {self.upsample!r}")
        require(self.levels >= 1, f"levels must be at least 1, not {self.levels}")
        require(self.image_size % 2 ** self.levels == 0,
                f"image_size {self.image_size} must be a multiple of 2**levels = {2 ** self.levels}")
        require(self.width >= 4 and self.z_channels >= 0 and 2 <= self.bands <= 16,
                "width >= 4, z_channels >= 0 and bands 2..16 are required")

    @property
    def map_channels(self) -> int:
        """Channels of the soft map: one per band, then ridge and valley."""
        return self.bands + 2

    @property
    def in_channels(self) -> int:
        """Channels the first layer sees: the soft map, the guide, the variation latent, the noise."""
        return self.map_channels + int(self.use_contour) + self.z_channels + self.noise_channels

    @property
    def texture_channels(self) -> int:
        """Channels of the fixed noise field at inference: the network's, then the detail's."""
        return self.noise_channels + int(self.detail > 0)

    @property
    def widths(self) -> list[int]:
        """Channels per level, outermost first (doubling, capped at 8x ``width``)."""
        return [self.width * min(2 ** i, 8) for i in range(self.levels + 1)]


def _cbl(cin: int, cout: int, slope: float) -> nn.Sequential:
    return nn.Sequential(nn.Conv2d(cin, cout, 3, 1, 1, bias=False), nn.BatchNorm2d(cout),
                         nn.LeakyReLU(slope))


def _upsample(mode: str) -> nn.Upsample:
    if mode == "bilinear":
        return nn.Upsample(scale_factor=2, mode="bilinear", align_corners=False)
    return nn.Upsample(scale_factor=2, mode="nearest")


def texture_noise(n: int, channels: int, height: int, width: int, *, device=None,
                  dtype=torch.float32, seed: int | None = TEXTURE_SEED) -> torch.Tensor:
    """``n x channels x height x width`` standard normal noise: the same field for every
    call with the same size and ``seed`` (``None``: fresh noise, as in training)."""
    if seed is None:
        return torch.randn(n, channels, height, width, device=device, dtype=dtype)
    return _fixed_field(channels, height, width, seed).to(device=device, dtype=dtype).expand(n, -1, -1, -1)


@functools.lru_cache(maxsize=4)
def _fixed_field(channels: int, height: int, width: int, seed: int) -> torch.Tensor:
    """The fixed noise of a size, drawn once (a 2048 px map's takes ~30 ms to draw)."""
    return torch.randn(1, channels, height, width, generator=torch.Generator().manual_seed(seed))


@dataclass(frozen=True)
class TextureByPixelSize:
    """How strong the texture (the fixed noise the network reads and the inference grain,
    ``detail``) is at a ground pixel size: 0 at ``none_at_m`` metres and finer, 1 (as trained)
    at ``full_at_m`` and coarser, linear in log pixel size between (:meth:`strength`). Real
    terrain is smoother at the pixel scale on fine DEMs than on coarse ones, and the map alone
    does not tell them apart (docs/results.md); the pixel size a user gives does.

    Two ways to take the texture out. With ``smooth_px`` 0, the noise is scaled by the
    strength (:meth:`noise`). With ``smooth_px`` > 0, the noise stays as trained and the
    finished terrain is smoothed instead, by a Gaussian of sigma ``smooth_px * (1 -
    strength)`` px (:meth:`sigma`): the generator never saw weaker noise in training, and fed
    it, it draws concentric rings beside strokes and a comb along band edges."""
    none_at_m: float
    full_at_m: float
    smooth_px: float = 0.0

    def __post_init__(self) -> None:
        require(0 < self.none_at_m < self.full_at_m,
                f"texture pixel sizes need 0 < none_at_m < full_at_m, not {self.none_at_m}, {self.full_at_m}")
        require(self.smooth_px >= 0 and math.isfinite(self.smooth_px),
                f"the texture's smoothing must be >= 0 px, not {self.smooth_px}")

    def noise(self, pixel_size_m) -> float:
        """How strong the noise is at a pixel size: the strength, or 1 when the terrain is
        smoothed instead."""
        strength = self.strength(pixel_size_m)
        return 1.0 if self.smooth_px else strength

    def sigma(self, pixel_size_m) -> float:
        """The sigma (px) of the smoothing at a pixel size: 0 without ``smooth_px``."""
        strength = self.strength(pixel_size_m)
        return self.smooth_px * (1.0 - strength) if self.smooth_px else 0.0

    def strength(self, pixel_size_m) -> float:
        """The strength at a pixel size: metres, or (x, y) metres (their mean)."""
        if isinstance(pixel_size_m, (tuple, list)):
            size = sum(float(v) for v in pixel_size_m) / len(pixel_size_m)
        else:
            size = float(pixel_size_m)
        require(size > 0 and math.isfinite(size), f"the pixel size must be positive metres, not {pixel_size_m}")
        if size <= self.none_at_m:
            return 0.0
        if size >= self.full_at_m:
            return 1.0
        return math.log(size / self.none_at_m) / math.log(self.full_at_m / self.none_at_m)


def box_mean(x: torch.Tensor, k: int) -> torch.Tensor:
    """The mean of ``x`` over a ``k`` x ``k`` box around each pixel (``k`` odd), the box cut
    at the edges (``avg_pool2d`` without padding counted): from running sums, in float64
    (rounding 1e-7 of ``avg_pool2d``'s at 1024 px, in a fifth of its time)."""
    r = k // 2
    h, w = x.shape[-2:]
    c = F.pad(x.double(), (r + 1, r, r + 1, r)).cumsum_(-2)
    c = (c[..., k:, :] - c[..., :-k, :]).cumsum_(-1)
    c = c[..., :, k:] - c[..., :, :-k]
    rows, cols = torch.arange(h, device=x.device), torch.arange(w, device=x.device)
    ny = (rows + r + 1).clamp(max=h) - (rows - r).clamp(min=0)
    nx = (cols + r + 1).clamp(max=w) - (cols - r).clamp(min=0)
    return (c / (ny[:, None] * nx[None, :])).to(x.dtype)


def local_slope(height: torch.Tensor) -> torch.Tensor:
    """``B x 1 x H x W``: the slope of heights (per pixel, central differences, the edges
    repeated), as the inference texture reads it (:meth:`BandGenerator.detail_logit`)."""
    hp = F.pad(height, (1, 1, 1, 1), mode="replicate")
    gy = hp[..., 2:, 1:-1] - hp[..., :-2, 1:-1]
    gx = hp[..., 1:-1, 2:] - hp[..., 1:-1, :-2]
    return torch.sqrt(gx * gx + gy * gy + 1e-12) / 2


LAPLACE = torch.tensor([[0.0, 1.0, 0.0], [1.0, -4.0, 1.0], [0.0, 1.0, 0.0]])


def local_roughness(height: torch.Tensor, cell: int = 8) -> torch.Tensor:
    """Mean |Laplacian| (5-point stencil, interior pixels) of ``B x 1 x H x W`` heights over
    ``cell`` x ``cell`` windows: how rough the terrain is where, not where each bump sits."""
    lap = F.conv2d(height, LAPLACE.to(height)[None, None])
    return F.avg_pool2d(lap.abs(), cell, cell, ceil_mode=True)


def roughness_l1(fake: torch.Tensor, target: torch.Tensor, cell: int = 8) -> torch.Tensor:
    """Mean |local roughness of ``fake`` - that of ``target``| (:func:`local_roughness`):
    rewards texture of the truth's strength in the truth's places, whatever its phase."""
    return (local_roughness(fake, cell) - local_roughness(target, cell)).abs().mean()


def band_argmax(soft: torch.Tensor, bands: int) -> torch.Tensor:
    """``B x H x W`` (long): each pixel's most likely band under the soft map. The same as
    ``soft[:, :bands].argmax(1)``, reduced over a contiguous last axis: 15-20x faster on
    the CPU (a strided channel reduction costs ~3 ms at 128 px, ~200 ms at 1024 px)."""
    return soft[:, :bands].permute(0, 2, 3, 1).contiguous().argmax(-1)


def decoded_band(soft: torch.Tensor, bands: int) -> torch.Tensor:
    """``B x 1 x H x W``: each pixel's most likely band under the soft map, as a float."""
    return band_argmax(soft, bands)[:, None].to(soft.dtype)


class BandGenerator(nn.Module):
    """``forward(soft_map, fraction, v) -> height`` in 0..1, ``B x 1 x H x W``."""

    config_class = BandGeneratorConfig
    #: the children called on a concatenation of parts (:func:`~terrasketch.models.fuse.conv_of_concat`)
    concat_inputs = ("inc", "out")

    def __init__(self, config: BandGeneratorConfig | None = None):
        super().__init__()
        self.config = c = config or BandGeneratorConfig()
        w, s = c.widths, c.leaky_slope
        self.inc = _cbl(c.in_channels, w[0], s)
        self.downs = nn.ModuleList(
            nn.Sequential(nn.Conv2d(w[i], w[i + 1], 4, 2, 1, bias=False), nn.BatchNorm2d(w[i + 1]),
                          nn.LeakyReLU(s), _cbl(w[i + 1], w[i + 1], s))
            for i in range(c.levels))
        self.ups = nn.ModuleList(
            nn.Sequential(_upsample(c.upsample),
                          _cbl(w[i + 1] * (1 if i == c.levels - 1 else 2), w[i], s), _cbl(w[i], w[i], s))
            for i in range(c.levels))
        self.out = nn.Conv2d(2 * w[0], 1, 3, 1, 1)
        nn.init.zeros_(self.out.weight)   # start as contour interpolation (r = 0)
        nn.init.zeros_(self.out.bias)

    def inputs(self, soft: torch.Tensor, fraction: torch.Tensor | None, v: torch.Tensor | None,
               noise: torch.Tensor | None = None) -> list:
        """The parts the first layer sees (:func:`~terrasketch.models.fuse.conv_of_concat`): the
        soft map, the guide's fraction, ``v`` upsampled (or, at ``v = 0``, the number of its
        zero channels, which need no conv) and the texture noise (``noise``, else the fixed
        field in eval mode and fresh noise in training)."""
        c = self.config
        parts = [soft]
        if c.use_contour:
            parts.append(fraction[:, :1])
        if c.z_channels:
            parts.append(F.interpolate(v, size=soft.shape[-2:], mode="bilinear", align_corners=False)
                         if self.training or (v is not None and v.any()) else c.z_channels)
        if c.noise_channels:
            parts.append(noise if noise is not None else
                         texture_noise(soft.shape[0], c.noise_channels, *soft.shape[-2:], device=soft.device,
                                       dtype=soft.dtype, seed=None if self.training else TEXTURE_SEED))
        return parts

    def residual(self, soft: torch.Tensor, fraction: torch.Tensor | None,
                 v: torch.Tensor | None, noise: torch.Tensor | None = None) -> torch.Tensor:
        """The network's logit ``r`` (``B x 1 x H x W``); ``fraction`` is the guide's first
        channel; ``noise`` overrides the texture noise (a crop of a larger map's field)."""
        c = self.config
        m = 2 ** c.levels
        if soft.ndim != 4 or soft.shape[1] != c.map_channels or soft.shape[-1] % m or soft.shape[-2] % m:
            raise ValueError(f"BandGenerator expects a B x {c.map_channels} x H x W soft map with H "
                             f"and W multiples of {m}, got {tuple(soft.shape)}")
        h = conv_of_concat(self.inc, self.inputs(soft, fraction, v, noise))
        skips = [h]
        for down in self.downs:
            h = down(h)
            skips.append(h)
        h = skips.pop()
        for i in range(c.levels - 1, -1, -1):
            h = self.ups[i](h if i == c.levels - 1 else torch.cat([h, skips[i + 1]], 1))
        return conv_of_concat(self.out, [h, skips[0]])

    def forward(self, soft: torch.Tensor, guide: torch.Tensor | None = None,
                v: torch.Tensor | None = None, band: torch.Tensor | None = None,
                noise: torch.Tensor | None = None) -> torch.Tensor:
        """Heights 0..1 (``B x 1 x H x W``). ``guide``: the starting fraction ``t`` and the
        strokes' weight ``w`` (``B x 2 x H x W``; ``w`` may be left out); ``band`` overrides
        the decoded band (``B x 1 x H x W``). ``noise``: the texture noise, as in :meth:`residual`."""
        c = self.config
        detail = c.detail > 0 and not self.training
        if detail and noise is None:
            noise = texture_noise(soft.shape[0], c.texture_channels, *soft.shape[-2:], device=soft.device,
                                  dtype=soft.dtype)
        r = self.residual(soft, guide, v, None if noise is None else noise[:, :c.noise_channels])
        k = decoded_band(soft, c.bands) if band is None else band
        return self.heights(r, k, guide, noise)

    def heights(self, r: torch.Tensor, band: torch.Tensor, guide: torch.Tensor | None,
                noise: torch.Tensor | None) -> torch.Tensor:
        """The heights of a residual ``r`` (:meth:`residual`) in the bands ``band``: the guide's
        starting surface moved by ``r``, with the inference texture (``detail``, read from
        ``noise``'s channels after the network's) and the stroke lock. Local: a pixel reads
        its inputs within a few pixels (the texture's slope box)."""
        c = self.config
        if c.use_contour:
            base = torch.logit(guide[:, :1].clamp(FRACTION_MARGIN, 1 - FRACTION_MARGIN))
        else:
            base = torch.zeros_like(r)
        if c.detail > 0 and not self.training:
            r = r + self.detail_logit(base + r, band, noise[:, c.noise_channels:c.noise_channels + 1])
        if c.stroke_lock and guide is not None and guide.shape[1] > 1:
            r = r * (1 - c.stroke_lock * guide[:, 1:2])
        return (band + torch.sigmoid(base + r)) / c.bands

    def detail_logit(self, logit: torch.Tensor, band: torch.Tensor, noise: torch.Tensor) -> torch.Tensor:
        """The inference texture (``config.detail``), in logit units: ``noise`` times ``detail``
        times ``sqrt(s / detail_slope)``, capped at :data:`DETAIL_CAP`, where ``s`` is the
        terrain's slope (height 0..1 per pixel, central differences) averaged over a
        :data:`DETAIL_BOX` px box. Measured on training maps, the roughness the network
        leaves out grows about as the square root of its own local slope (docs/results.md);
        added in the logit, the grain keeps every pixel in its band."""
        c = self.config
        s = box_mean(local_slope((band + torch.sigmoid(logit)) / c.bands), DETAIL_BOX)
        return c.detail * torch.sqrt(s / c.detail_slope).clamp(max=DETAIL_CAP) * noise


@dataclass
class DemEncoderConfig:
    image_size: int = 128
    bands: int = 4
    z_channels: int = 4
    factor: int = 8            # one latent cell per factor x factor pixels
    width: int = 16
    leaky_slope: float = 0.2

    def __post_init__(self) -> None:
        require(self.factor >= 2 and (self.factor & (self.factor - 1)) == 0,
                f"factor must be a power of 2, not {self.factor}")
        require(self.z_channels >= 1 and self.width >= 4, "z_channels and width must be positive")


class DemEncoder(nn.Module):
    """``forward(soft_map, dem) -> (mu, logvar)`` of the variation latent, one cell per
    ``factor`` pixels: what the true terrain adds to its map."""

    config_class = DemEncoderConfig

    def __init__(self, config: DemEncoderConfig | None = None):
        super().__init__()
        self.config = c = config or DemEncoderConfig()
        s, w = c.leaky_slope, c.width
        layers: list[nn.Module] = []
        ch = c.bands + 3
        for i in range(c.factor.bit_length() - 1):
            out = w * min(2 ** i, 4)
            layers += [nn.Conv2d(ch, out, 4, 2, 1, bias=i == 0)]
            if i:
                layers.append(nn.BatchNorm2d(out))
            layers.append(nn.LeakyReLU(s))
            ch = out
        layers.append(nn.Conv2d(ch, 2 * c.z_channels, 3, 1, 1))
        self.net = nn.Sequential(*layers)

    def forward(self, soft: torch.Tensor, dem: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        mu, logvar = self.net(torch.cat([soft, dem], 1)).chunk(2, 1)
        return mu, logvar.clamp(-10.0, 4.0)
