"""Stage 2: the pix2pix networks, map -> DEM (``UNetGenerator``, ``PatchDiscriminator``).

Both follow Isola et al. 2017 (and the layer layout of the reference implementation,
junyanz/pytorch-CycleGAN-and-pix2pix ``unet_256`` / ``basic`` 70x70 PatchGAN):

* **U-Net generator**: ``levels`` down blocks (Conv 4x4 stride 2; LeakyReLU 0.2 before every
  conv but the first; BatchNorm after every conv but the outermost and the innermost), as many
  levels as halve the image down to 1x1 by default (8 at 256, 7 at 128, 6 at 64); widths
  ngf, 2ngf, 4ngf, 8ngf, 8ngf, ... Up blocks mirror them (ReLU, ConvTranspose 4x4 stride 2,
  BatchNorm) with skip connections; dropout 0.5 in the up blocks of the inner levels that
  are 8ngf wide on both sides (3 at 256, 2 at 128, 1 at 64); the output is ``tanh``.
* **PatchGAN discriminator**: C64-C128-C256-C512 (4x4 convs, strides 2, 2, 2, 1, BatchNorm on
  all but the first, LeakyReLU 0.2), then a 1-channel 4x4 conv: one real/fake logit per
  70x70 receptive field. It is conditioned on the map: it sees ``cat(map, dem)``.

**Value range.** The generator's output is in -1..1 (tanh). DEM targets are stored 0..1
(per-patch min-max), so training maps them with :func:`dem_to_signed` (``2*d - 1``) and
outputs go back with :func:`signed_to_dem`. The discriminator is fed DEMs in -1..1 too.

The training step (D update, then G update with D frozen) is :func:`terrasketch.models.gan_step.gan_step`.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
from torch import nn

from terrasketch.models._config import halvings, require, scaled


def dem_to_signed(dem: torch.Tensor) -> torch.Tensor:
    """DEM in 0..1 -> the generator's range -1..1."""
    return dem * 2.0 - 1.0


def signed_to_dem(y: torch.Tensor) -> torch.Tensor:
    """Generator output in -1..1 -> DEM in 0..1."""
    return (y + 1.0) * 0.5


@dataclass
class UNetConfig:
    image_size: int = 256
    in_channels: int = 3
    out_channels: int = 1
    #: Width of the outermost level at width 1.0; inner levels double it, up to 8x.
    ngf: int = 64
    width: float = 1.0
    #: Down/up levels; None = as many as halve image_size exactly (down to 1x1 for a power of 2).
    levels: int | None = None
    dropout: float = 0.5

    def __post_init__(self) -> None:
        require(self.image_size >= 2, f"image_size must be at least 2, not {self.image_size}")
        if self.levels is None:
            self.levels = halvings(self.image_size)
        require(self.levels >= 2, f"the U-Net needs at least 2 levels; image_size "
                                  f"{self.image_size} allows {halvings(self.image_size)}")
        require(self.image_size % 2 ** self.levels == 0,
                f"image_size {self.image_size} must be a multiple of 2**levels = {2 ** self.levels}")
        require(self.width > 0 and self.ngf >= 1, "ngf and width must be positive")
        require(0.0 <= self.dropout < 1.0, f"dropout must be in [0, 1), not {self.dropout}")
        require(self.in_channels >= 1 and self.out_channels >= 1, "channel counts must be at least 1")

    @property
    def widths(self) -> list[int]:
        """Channels of each down block's output, outermost first."""
        base = scaled(self.ngf, self.width)
        return [base * min(2 ** i, 8) for i in range(self.levels)]


class UNetGenerator(nn.Module):
    """pix2pix U-Net: ``B x in_channels x S x S`` map -> ``B x out_channels x S x S`` in -1..1."""

    config_class = UNetConfig

    def __init__(self, config: UNetConfig | None = None):
        super().__init__()
        self.config = config = config or UNetConfig()
        w, n = config.widths, config.levels
        cap = w[0] * 8

        downs = []
        for i in range(n):
            cin = config.in_channels if i == 0 else w[i - 1]
            norm = 0 < i < n - 1
            layers: list[nn.Module] = [] if i == 0 else [nn.LeakyReLU(0.2)]
            layers.append(nn.Conv2d(cin, w[i], 4, stride=2, padding=1, bias=not norm))
            if norm:
                layers.append(nn.BatchNorm2d(w[i]))
            downs.append(nn.Sequential(*layers))

        ups = []
        for i in range(n):
            # The innermost up block sees only the bottleneck; the others also the skip.
            cin = w[i] if i == n - 1 else 2 * w[i]
            if i == 0:
                ups.append(nn.Sequential(nn.ReLU(), nn.ConvTranspose2d(cin, config.out_channels, 4,
                                                                       stride=2, padding=1),
                                         nn.Tanh()))
                continue
            layers = [nn.ReLU(), nn.ConvTranspose2d(cin, w[i - 1], 4, stride=2, padding=1, bias=False),
                      nn.BatchNorm2d(w[i - 1])]
            if i < n - 1 and w[i - 1] == w[i] == cap and config.dropout > 0:
                layers.append(nn.Dropout(config.dropout))
            ups.append(nn.Sequential(*layers))

        self.downs = nn.ModuleList(downs)
        self.ups = nn.ModuleList(ups)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        c = self.config
        m = 2 ** c.levels
        if x.ndim != 4 or x.shape[1] != c.in_channels or x.shape[-1] % m or x.shape[-2] % m:
            raise ValueError(f"UNetGenerator expects B x {c.in_channels} x H x W with H and W "
                             f"multiples of {m}, got {tuple(x.shape)}")
        skips = []
        h = x
        for down in self.downs:
            h = down(h)
            skips.append(h)
        h = self.ups[-1](skips[-1])
        for i in range(c.levels - 2, -1, -1):
            h = self.ups[i](torch.cat([skips[i], h], dim=1))
        return h


@dataclass
class PatchConfig:
    #: The size it is trained at (recorded for the model folder; the network is fully convolutional).
    image_size: int = 256
    #: Channels of the conditioning map.
    in_channels: int = 3
    #: Channels of the DEM (real or generated) judged beside the map.
    target_channels: int = 1
    ndf: int = 64
    width: float = 1.0
    #: Stride-2 layers; 3 gives the 70x70 PatchGAN.
    n_layers: int = 3
    leaky_slope: float = 0.2

    def __post_init__(self) -> None:
        require(self.n_layers >= 1, f"n_layers must be at least 1, not {self.n_layers}")
        require(self.width > 0 and self.ndf >= 1, "ndf and width must be positive")
        smallest = 3 * 2 ** self.n_layers
        require(self.image_size >= smallest,
                f"image_size {self.image_size} is too small for {self.n_layers} layers "
                f"(at least {smallest})")
        require(self.in_channels >= 1 and self.target_channels >= 1, "channel counts must be at least 1")

    @property
    def widths(self) -> list[int]:
        """Channels of the discriminator's conv layers, first to last."""
        base = scaled(self.ndf, self.width)
        return [base * min(2 ** i, 8) for i in range(self.n_layers + 1)]


class PatchDiscriminator(nn.Module):
    """Conditional PatchGAN: ``forward(map, dem)`` -> ``B x 1 x P x P`` real/fake logits."""

    config_class = PatchConfig

    def __init__(self, config: PatchConfig | None = None):
        super().__init__()
        self.config = config = config or PatchConfig()
        w, slope = config.widths, config.leaky_slope
        layers: list[nn.Module] = [
            nn.Conv2d(config.in_channels + config.target_channels, w[0], 4, stride=2, padding=1),
            nn.LeakyReLU(slope)]
        for i in range(1, config.n_layers + 1):
            stride = 2 if i < config.n_layers else 1
            layers += [nn.Conv2d(w[i - 1], w[i], 4, stride=stride, padding=1, bias=False),
                       nn.BatchNorm2d(w[i]), nn.LeakyReLU(slope)]
        layers.append(nn.Conv2d(w[-1], 1, 4, stride=1, padding=1))
        self.net = nn.Sequential(*layers)

    def forward(self, cond: torch.Tensor, dem: torch.Tensor) -> torch.Tensor:
        c = self.config
        if cond.shape[1] != c.in_channels or dem.shape[1] != c.target_channels \
                or cond.shape[-2:] != dem.shape[-2:]:
            raise ValueError(f"PatchDiscriminator expects a B x {c.in_channels} x H x W map and a "
                             f"B x {c.target_channels} x H x W DEM, got {tuple(cond.shape)} and "
                             f"{tuple(dem.shape)}")
        return self.net(torch.cat([cond, dem], dim=1))
