"""One pix2pix training step: update D on real and fake, then G with D frozen.

The objective is pix2pix's: ``L_G = adv_weight * BCE(D(map, G(map)), real) + l1_weight * |G(map) - dem|_1``
and ``L_D = 0.5 * [BCE(D(map, dem), real) + BCE(D(map, G(map)), fake)]``.

Unlike the authors' code (which called D inside ``torch.no_grad()`` in the generator step,
so G learned from L1 alone), the adversarial term here carries gradient into the generator:
D's parameters are frozen with ``requires_grad_(False)`` during the G step, which stops
gradient *accumulating in D* but not flowing *through* D to G. ``adv_weight=0`` is the
L1-only ablation (D is still trained and its losses reported, so runs compare like for like).

The step leaves the modules' train/eval modes as the caller set them (train mode for
training: the generator's dropout and both networks' BatchNorm depend on it).
"""

from __future__ import annotations

import contextlib
from typing import Iterator

import torch
from torch import nn

from terrasketch.models.losses import adversarial_loss, l1_loss


@contextlib.contextmanager
def frozen(*modules: nn.Module) -> Iterator[None]:
    """``modules``' parameters with ``requires_grad`` off inside the block, restored to what
    they were on the way out, whatever happens: gradient still flows *through* them to what
    feeds them, and none accumulates *in* them."""
    params = [p for m in modules for p in m.parameters()]
    flags = [p.requires_grad for p in params]
    for p in params:
        p.requires_grad_(False)
    try:
        yield
    finally:
        for p, flag in zip(params, flags):
            p.requires_grad_(flag)


def gan_step(generator: nn.Module, discriminator: nn.Module,
             opt_g: torch.optim.Optimizer, opt_d: torch.optim.Optimizer,
             cond: torch.Tensor, target: torch.Tensor,
             l1_weight: float = 100.0, adv_weight: float = 1.0) -> dict[str, float]:
    """One D update then one G update on a batch; returns the named losses as floats.

    ``cond``: the maps, ``B x 3 x S x S`` in 0..1 (for the method, the VAE's decode(mu));
    ``target``: the DEMs **in the generator's range -1..1** (see
    :func:`terrasketch.models.pix2pix.dem_to_signed`). ``discriminator(cond, dem)`` must
    return logits.

    Keys: ``d_real``, ``d_fake`` (D's BCE on each), ``d_loss`` (their mean, what D minimised),
    ``g_adv`` (G's adversarial BCE, unweighted), ``g_l1`` (mean |G - target|, unweighted),
    ``g_loss`` (``adv_weight * g_adv + l1_weight * g_l1``, what G minimised).
    """
    fake = generator(cond)

    # (a) Discriminator: real vs. detached fake, so no gradient reaches G here.
    # cond is detached too: when the conditioning path is trainable (the VAE decoder, in an
    # ablation), D's own update must not push gradient into it.
    opt_d.zero_grad(set_to_none=True)
    cond_d = cond.detach()
    d_real = adversarial_loss(discriminator(cond_d, target), real=True)
    d_fake = adversarial_loss(discriminator(cond_d, fake.detach()), real=False)
    d_loss = 0.5 * (d_real + d_fake)
    d_loss.backward()
    opt_d.step()

    # (b) Generator, with D frozen: gradient flows through D into G, none accumulates in D.
    with frozen(discriminator):
        opt_g.zero_grad(set_to_none=True)
        if adv_weight != 0:
            g_adv = adversarial_loss(discriminator(cond, fake), real=True)
        else:
            with torch.no_grad():  # only reported: skip the backward through D
                g_adv = adversarial_loss(discriminator(cond, fake), real=True)
        g_l1 = l1_loss(fake, target)
        g_loss = l1_weight * g_l1 + (adv_weight * g_adv if adv_weight != 0 else 0.0)
        g_loss.backward()
        opt_g.step()

    return {"d_real": d_real.item(), "d_fake": d_fake.item(), "d_loss": d_loss.item(),
            "g_adv": g_adv.item(), "g_l1": g_l1.item(), "g_loss": float(g_loss.item())}
