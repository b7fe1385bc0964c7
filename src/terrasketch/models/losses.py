"""Loss functions: the channel-weighted VAE loss of the paper, its 1-channel variant, and the
pix2pix adversarial terms (used by :func:`terrasketch.models.gan_step.gan_step`).

Reduction (all VAE terms alike, so ``alpha`` and ``gamma`` keep their meaning whatever the
image size): each BCE term is **summed over the pixels of its channel** and the KL term
**summed over the latent dimensions**, both per image, then **averaged over the batch**.
This is the usual per-image ELBO, with ``gamma`` acting as a beta-VAE weight on the KL term.
``reduction="mean"`` divides every term (KL included) by the pixel count ``H*W``: the same
objective up to a constant factor, in nats per pixel, handier for logs. (Averaging the BCE
over pixels while summing the KL would make the KL ~H*W times heavier and collapse the latent.)
"""

from __future__ import annotations

import torch
import torch.nn.functional as F

from terrasketch.sketch.encoding import BAND, RIDGE, VALLEY

REDUCTIONS = ("sum", "mean")


def _bce_per_image(pred: torch.Tensor, target: torch.Tensor, from_logits: bool) -> torch.Tensor:
    """Elementwise BCE summed over all but the batch dimension -> ``B``."""
    if from_logits:
        e = F.binary_cross_entropy_with_logits(pred, target, reduction="none")
    else:
        e = F.binary_cross_entropy(pred, target, reduction="none")
    return e.flatten(1).sum(1)


def kl_per_image(mu: torch.Tensor, logvar: torch.Tensor) -> torch.Tensor:
    """KL(N(mu, exp(logvar)) || N(0, I)) summed over latent dims -> ``B``:
    ``-0.5 * sum(1 + logvar - mu^2 - exp(logvar))``."""
    return -0.5 * (1 + logvar - mu.pow(2) - logvar.exp()).flatten(1).sum(1)


def _check(recon: torch.Tensor, target: torch.Tensor, channels: int, reduction: str) -> float:
    if reduction not in REDUCTIONS:
        raise ValueError(f"reduction must be one of {REDUCTIONS}, not {reduction!r}")
    if recon.shape != target.shape or recon.ndim != 4 or recon.shape[1] != channels:
        raise ValueError(f"expected reconstruction and target both B x {channels} x H x W, got "
                         f"{tuple(recon.shape)} and {tuple(target.shape)}")
    return float(recon.shape[-2] * recon.shape[-1]) if reduction == "mean" else 1.0


def vae_loss(recon: torch.Tensor, target: torch.Tensor, mu: torch.Tensor, logvar: torch.Tensor,
             alpha: float = 5.0, gamma: float = 0.65, *, from_logits: bool = True,
             reduction: str = "sum") -> dict[str, torch.Tensor]:
    """The paper's ``L = BCE(G) + alpha * (BCE(R) + BCE(B)) + gamma * KL`` on a 3-channel map.

    ``recon`` is the decoder's pre-sigmoid output (``from_logits=True``, the default, which is
    numerically stable) or probabilities in 0..1 (``from_logits=False``); ``target`` is the map
    in 0..1. Channels are picked by :mod:`terrasketch.sketch.encoding` (``RIDGE``, ``BAND``,
    ``VALLEY``). ``alpha=1`` is the paper's "without modified VAE loss" ablation.

    Returns ``total, bce_g, bce_r, bce_b, kl`` (scalars, in the unit of ``reduction``, see the
    module docstring), with ``total = bce_g + alpha * (bce_r + bce_b) + gamma * kl``.
    """
    scale = _check(recon, target, 3, reduction)
    bce = {name: _bce_per_image(recon[:, c], target[:, c], from_logits).mean() / scale
           for name, c in (("bce_g", BAND), ("bce_r", RIDGE), ("bce_b", VALLEY))}
    kl = kl_per_image(mu, logvar).mean() / scale
    total = bce["bce_g"] + alpha * (bce["bce_r"] + bce["bce_b"]) + gamma * kl
    return {"total": total, **bce, "kl": kl}


def vae_dem_loss(recon: torch.Tensor, target: torch.Tensor, mu: torch.Tensor, logvar: torch.Tensor,
                 gamma: float = 0.65, *, from_logits: bool = True,
                 reduction: str = "sum") -> dict[str, torch.Tensor]:
    """Plain ``BCE + gamma * KL`` on a 1-channel output: the "Only VAE" ablation, where the VAE
    decodes the DEM (0..1) straight from the map. Same reductions as :func:`vae_loss`.

    Returns ``total, bce, kl``. (With a continuous target the BCE's minimum is the target's
    entropy, not 0.)
    """
    scale = _check(recon, target, 1, reduction)
    bce = _bce_per_image(recon, target, from_logits).mean() / scale
    kl = kl_per_image(mu, logvar).mean() / scale
    return {"total": bce + gamma * kl, "bce": bce, "kl": kl}


def adversarial_loss(logits: torch.Tensor, real: bool) -> torch.Tensor:
    """BCE-with-logits of discriminator outputs against an all-real or all-fake label
    (the vanilla GAN loss of pix2pix), averaged over patches and batch."""
    label = torch.ones_like(logits) if real else torch.zeros_like(logits)
    return F.binary_cross_entropy_with_logits(logits, label)


def l1_loss(fake: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """Mean absolute error (pix2pix's L1 term, before ``lambda_L1``)."""
    return (fake - target).abs().mean()
