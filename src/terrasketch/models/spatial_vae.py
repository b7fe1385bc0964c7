"""Stage 1 of the default model: a fully convolutional VAE with a *spatial* latent
(``SpatialVAEConfig``, ``SpatialVAE``).

The paper's VAE squeezes a map into one vector; at our widths that bottleneck loses the
strokes (see ``docs/results.md``). Here the latent is a grid, ``latent_channels`` numbers
per ``factor x factor`` pixels (16 x 16 x 8 at 128 px), so it keeps *where* things are,
and the model runs on a map of any size (a multiple of ``factor``) in one pass.

* **Input features**: the map's band as one-hot (``bands`` channels), ridges, valleys.
* **Encoder**: space-to-depth by ``patch`` (the trunk works at 1/``patch`` resolution, which
  keeps training cheap on a CPU), a residual block, then stride-2 convs down to 1/``factor``,
  and a 1x1 conv to the latent's mean and log-variance.
* **Decoder**: the mirror image, ending in a 1x1 conv to ``patch**2 * (bands + 2)`` channels
  and depth-to-space: per pixel, ``bands`` band logits (a categorical distribution, so band
  edges stay sharp) and one logit each for ridge and valley.

:meth:`SpatialVAE.decode_map` turns logits into the *soft map* stage 2 reads: band
probabilities, ridge and valley probabilities (``bands + 2`` channels, all in 0..1).
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
import torch.nn.functional as F
from torch import nn

from terrasketch.models._config import require


@dataclass
class SpatialVAEConfig:
    image_size: int = 128           # the training size (the network is fully convolutional)
    bands: int = 4
    latent_channels: int = 8
    factor: int = 8                 # latent cell size in pixels
    patch: int = 4                  # space-to-depth factor of the trunk
    width: int = 48                 # trunk channels at 1/patch resolution
    inner_width: int = 64           # channels below that
    leaky_slope: float = 0.2

    def __post_init__(self) -> None:
        require(self.factor >= self.patch and self.factor % self.patch == 0
                and ((self.factor // self.patch) & (self.factor // self.patch - 1)) == 0,
                f"factor ({self.factor}) must be patch ({self.patch}) times a power of 2")
        require(self.image_size % self.factor == 0,
                f"image_size {self.image_size} must be a multiple of factor {self.factor}")
        require(2 <= self.bands <= 16, f"bands must be 2..16, not {self.bands}")
        require(self.latent_channels >= 1 and self.width >= 4 and self.inner_width >= 4,
                "latent_channels, width and inner_width must be positive")

    @property
    def in_channels(self) -> int:
        """Channels of the encoder's input: one per band, then ridge and valley."""
        return self.bands + 2

    @property
    def downs(self) -> int:
        """Stride-2 levels after the patch embedding, down to one latent cell per ``factor``
        pixels."""
        return (self.factor // self.patch).bit_length() - 1


def _cbl(cin: int, cout: int, slope: float, k: int = 3) -> nn.Sequential:
    return nn.Sequential(nn.Conv2d(cin, cout, k, 1, k // 2, bias=False), nn.BatchNorm2d(cout),
                         nn.LeakyReLU(slope))


class ResBlock(nn.Module):
    """Two 3x3 conv + BatchNorm layers with an identity skip (LeakyReLU after the sum)."""

    def __init__(self, ch: int, slope: float = 0.2):
        super().__init__()
        self.slope = slope
        self.body = nn.Sequential(_cbl(ch, ch, slope), nn.Conv2d(ch, ch, 3, 1, 1, bias=False),
                                  nn.BatchNorm2d(ch))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return F.leaky_relu(x + self.body(x), self.slope)


class SpatialVAE(nn.Module):
    """``encode(features) -> (mu, logvar)`` grids; ``decode_logits(z)``; ``decode_map(z)``."""

    config_class = SpatialVAEConfig

    def __init__(self, config: SpatialVAEConfig | None = None):
        super().__init__()
        self.config = c = config or SpatialVAEConfig()
        s = c.leaky_slope
        enc: list[nn.Module] = [_cbl(c.in_channels * c.patch ** 2, c.width, s, k=1), ResBlock(c.width, s)]
        ch = c.width
        for _ in range(c.downs):
            enc += [nn.Sequential(nn.Conv2d(ch, c.inner_width, 4, 2, 1, bias=False),
                                  nn.BatchNorm2d(c.inner_width), nn.LeakyReLU(s)),
                    ResBlock(c.inner_width, s)]
            ch = c.inner_width
        self.encoder = nn.Sequential(*enc)
        self.to_latent = nn.Conv2d(ch, 2 * c.latent_channels, 1)
        dec: list[nn.Module] = [_cbl(c.latent_channels, ch, s), ResBlock(ch, s)]
        for _ in range(c.downs):
            dec += [nn.Upsample(scale_factor=2, mode="nearest"), _cbl(ch, c.width, s)]
            ch = c.width
        dec.append(ResBlock(ch, s))
        self.decoder = nn.Sequential(*dec)
        self.head = nn.Conv2d(ch, c.in_channels * c.patch ** 2, 1)

    def features(self, bands: torch.Tensor, ridges: torch.Tensor, valleys: torch.Tensor) -> torch.Tensor:
        """The encoder's input from band indices (``B x H x W`` long, -1 unset = band 0) and
        stroke masks (``B x H x W`` float 0..1)."""
        onehot = F.one_hot(bands.clamp(min=0), self.config.bands).permute(0, 3, 1, 2)
        return torch.cat([onehot.to(ridges.dtype), ridges[:, None], valleys[:, None]], 1)

    def encode(self, x: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """``(mu, logvar)``, each ``B x latent_channels x H/factor x W/factor``."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels or x.shape[-1] % c.factor or x.shape[-2] % c.factor:
            raise ValueError(f"SpatialVAE expects B x {c.in_channels} x H x W features with H and W "
                             f"multiples of {c.factor}, got {tuple(x.shape)}")
        mu, logvar = self.to_latent(self.encoder(F.pixel_unshuffle(x, c.patch))).chunk(2, 1)
        return mu, logvar.clamp(-12.0, 6.0)

    @staticmethod
    def reparameterize(mu: torch.Tensor, logvar: torch.Tensor,
                       generator: torch.Generator | None = None) -> torch.Tensor:
        """``z = mu + exp(logvar / 2) * eps``, ``eps ~ N(0, I)`` drawn from ``generator``."""
        eps = torch.randn(mu.shape, generator=generator, device=mu.device, dtype=mu.dtype)
        return mu + torch.exp(0.5 * logvar) * eps

    def decode_logits(self, z: torch.Tensor) -> torch.Tensor:
        """``B x (bands + 2) x H x W``: band logits, then the ridge and valley logits."""
        return F.pixel_shuffle(self.head(self.decoder(z)), self.config.patch)

    def decode_map(self, z: torch.Tensor) -> torch.Tensor:
        """The soft map: band probabilities (softmax), ridge and valley probabilities."""
        return soft_map(self.decode_logits(z), self.config.bands)

    def forward(self, x: torch.Tensor, generator: torch.Generator | None = None):
        """Encode, sample, decode: ``(logits, mu, logvar)``."""
        mu, logvar = self.encode(x)
        return self.decode_logits(self.reparameterize(mu, logvar, generator)), mu, logvar


def soft_map(logits: torch.Tensor, bands: int) -> torch.Tensor:
    """Decoder logits -> band probabilities + stroke probabilities (``bands + 2`` channels)."""
    return torch.cat([logits[:, :bands].softmax(1), torch.sigmoid(logits[:, bands:])], 1)
