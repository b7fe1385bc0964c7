"""Stage 1: the VAE over topographic maps (``VAEConfig``, ``TopoVAE``).

Architecture as in the paper (Naik et al. 2022, sec. 4): the encoder is ``n_blocks`` x
[Conv 3x3 stride 2 pad 1, BatchNorm, LeakyReLU] with 32, 64, ... 1024 channels (times
``width``), flattened and mapped by two linear layers to the mean and log-variance of a
``latent_dim`` Gaussian. The decoder mirrors it: a linear layer back to the encoder's last
feature map, ``n_blocks`` x [ConvTranspose 3x3 stride 2 pad 1 output_padding 1, BatchNorm,
LeakyReLU] (channels 1024 -> ... -> 32 -> 32), then Conv 3x3 to ``out_channels`` and a sigmoid.

Input: a topographic map ``B x 3 x S x S`` in 0..1 (see :mod:`terrasketch.sketch.encoding`).
``out_channels=3`` reconstructs the map (the method); ``out_channels=1`` decodes a DEM in 0..1
directly (the paper's "Only VAE" ablation).

The decoder's pre-sigmoid output is available from :meth:`TopoVAE.decode_logits` (or
``forward(..., return_logits=True)``) so the loss can use BCE-with-logits.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
from torch import nn

from terrasketch.models._config import require, scaled

#: Channels of the encoder blocks at width 1.0 (the paper's); block i has ``32 * 2**i``.
BASE_CHANNELS = 32


@dataclass
class VAEConfig:
    image_size: int = 256
    #: Multiplier on the channel counts 32, 64, ... 1024 (each rounded, at least 4).
    width: float = 1.0
    latent_dim: int = 128
    in_channels: int = 3
    out_channels: int = 3
    n_blocks: int = 6
    leaky_slope: float = 0.2

    def __post_init__(self) -> None:
        require(self.n_blocks >= 1, f"n_blocks must be at least 1, not {self.n_blocks}")
        require(self.image_size >= 2 ** self.n_blocks and self.image_size % 2 ** self.n_blocks == 0,
                f"image_size {self.image_size} must be a multiple of 2**n_blocks = {2 ** self.n_blocks}")
        require(self.width > 0, f"width must be positive, not {self.width}")
        require(self.latent_dim >= 1, f"latent_dim must be at least 1, not {self.latent_dim}")
        require(self.in_channels >= 1 and self.out_channels >= 1, "channel counts must be at least 1")
        require(self.leaky_slope >= 0, f"leaky_slope must be >= 0, not {self.leaky_slope}")

    @property
    def channels(self) -> list[int]:
        """Encoder block widths, outermost first."""
        return [scaled(BASE_CHANNELS * 2 ** i, self.width) for i in range(self.n_blocks)]

    @property
    def bottleneck_size(self) -> int:
        """Side of the encoder's last feature map (4 at 256 with 6 blocks)."""
        return self.image_size // 2 ** self.n_blocks


def _down(cin: int, cout: int, slope: float) -> nn.Sequential:
    return nn.Sequential(nn.Conv2d(cin, cout, 3, stride=2, padding=1, bias=False),
                         nn.BatchNorm2d(cout), nn.LeakyReLU(slope))


def _up(cin: int, cout: int, slope: float) -> nn.Sequential:
    return nn.Sequential(nn.ConvTranspose2d(cin, cout, 3, stride=2, padding=1, output_padding=1,
                                            bias=False),
                         nn.BatchNorm2d(cout), nn.LeakyReLU(slope))


class TopoVAE(nn.Module):
    """The stage-1 VAE. ``forward(x, generator)`` returns ``(recon, mu, logvar)``."""

    config_class = VAEConfig

    def __init__(self, config: VAEConfig | None = None):
        super().__init__()
        self.config = config = config or VAEConfig()
        ch, slope, s = config.channels, config.leaky_slope, config.bottleneck_size
        self._feature_shape = (ch[-1], s, s)
        flat = ch[-1] * s * s

        self.encoder = nn.Sequential(*[_down(cin, cout, slope)
                                       for cin, cout in zip([config.in_channels] + ch[:-1], ch)])
        self.to_mu = nn.Linear(flat, config.latent_dim)
        self.to_logvar = nn.Linear(flat, config.latent_dim)

        self.from_latent = nn.Linear(config.latent_dim, flat)
        rev = ch[::-1]
        self.decoder = nn.Sequential(*[_up(cin, cout, slope)
                                       for cin, cout in zip(rev, rev[1:] + [rev[-1]])])
        self.head = nn.Conv2d(rev[-1], config.out_channels, 3, padding=1)

    def encode(self, x: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """``(mu, logvar)``, each ``B x latent_dim``, of a ``B x C x S x S`` map."""
        c = self.config
        if x.ndim != 4 or tuple(x.shape[1:]) != (c.in_channels, c.image_size, c.image_size):
            raise ValueError(f"TopoVAE expects B x {c.in_channels} x {c.image_size} x "
                             f"{c.image_size} input, got {tuple(x.shape)}")
        h = self.encoder(x).flatten(1)
        return self.to_mu(h), self.to_logvar(h)

    @staticmethod
    def reparameterize(mu: torch.Tensor, logvar: torch.Tensor,
                       generator: torch.Generator | None = None) -> torch.Tensor:
        """``z = mu + exp(logvar / 2) * eps``, ``eps ~ N(0, I)`` drawn from ``generator``."""
        eps = torch.randn(mu.shape, generator=generator, device=mu.device, dtype=mu.dtype)
        return mu + torch.exp(0.5 * logvar) * eps

    def decode_logits(self, z: torch.Tensor) -> torch.Tensor:
        """Pre-sigmoid decoder output, ``B x out_channels x S x S``."""
        h = self.from_latent(z).view(z.shape[0], *self._feature_shape)
        return self.head(self.decoder(h))

    def decode(self, z: torch.Tensor) -> torch.Tensor:
        """Decoded image in 0..1 (sigmoid of :meth:`decode_logits`)."""
        return torch.sigmoid(self.decode_logits(z))

    def forward(self, x: torch.Tensor, generator: torch.Generator | None = None,
                return_logits: bool = False) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """Encode, sample z by reparameterisation, decode: ``(recon, mu, logvar)``.

        ``recon`` is in 0..1, or pre-sigmoid logits with ``return_logits=True`` (for the loss).
        """
        mu, logvar = self.encode(x)
        logits = self.decode_logits(self.reparameterize(mu, logvar, generator))
        return (logits if return_logits else torch.sigmoid(logits)), mu, logvar
