"""Inference-only speed-ups of loaded networks; each gives the same outputs within float
rounding, and the rewritten network can no longer be trained: the pipeline rewrites its own
loaded copies only.

* **BatchNorm folded** into the convolution before it. In eval mode a BatchNorm is a
  per-channel affine map, so ``bn(conv(x))`` is one convolution with rescaled weights and a
  bias (``torch.nn.utils.fusion``). Folding removes a pass over every feature map.
* **Nearest upsampling as sub-pixel convolution.** A 3x3 convolution of a map upsampled x2 by
  nearest neighbour sees, at each of the four output phases, the same input pixel in several
  of its taps. Summing those taps gives, per phase, a 3x3 kernel over the *input* (2x2 of it
  non-zero), so ``conv(up(x)) = pixel_shuffle(conv'(x))`` with four times the output
  channels: the upsampled map is never made (half the time at 1024 px on this CPU).
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn
from torch.nn.utils.fusion import fuse_conv_bn_eval


def fold_batchnorm(module: nn.Module) -> int:
    """Fold, in place, every BatchNorm2d that directly follows a Conv2d or ConvTranspose2d
    in an ``nn.Sequential`` of ``module`` (eval mode); returns how many were folded."""
    module.eval()
    folded = 0
    for seq in [m for m in module.modules() if isinstance(m, nn.Sequential)]:
        names = list(seq._modules)
        for a, b in zip(names, names[1:]):
            conv, bn = seq._modules[a], seq._modules[b]
            if isinstance(bn, nn.BatchNorm2d) and isinstance(conv, (nn.Conv2d, nn.ConvTranspose2d)):
                seq._modules[a] = fuse_conv_bn_eval(conv, bn, transpose=isinstance(conv, nn.ConvTranspose2d))
                seq._modules[b] = nn.Identity()
                folded += 1
    return folded


#: for an output row of phase a (0: even, 1: odd), the input row offset (index 0..2 for
#: -1..1) that each of the kernel's rows dy = -1, 0, 1 reads after nearest upsampling x2
_PHASE_TAP = {0: (0, 1, 1), 1: (1, 1, 2)}


class SubpixelConv2d(nn.Module):
    """``conv(nearest_upsample_x2(x))`` of a 3x3, stride-1, zero-padded convolution, computed
    at ``x``'s resolution: one 3x3 convolution to the four output phases, then a pixel
    shuffle."""

    def __init__(self, conv: nn.Conv2d):
        super().__init__()
        w = conv.weight.detach()
        co, ci = w.shape[:2]
        k = torch.zeros(co, 2, 2, ci, 3, 3, dtype=w.dtype, device=w.device)
        for a in (0, 1):
            for b in (0, 1):
                for dy in range(3):
                    for dx in range(3):
                        k[:, a, b, :, _PHASE_TAP[a][dy], _PHASE_TAP[b][dx]] += w[:, :, dy, dx]
        self.weight = nn.Parameter(k.reshape(co * 4, ci, 3, 3), requires_grad=False)
        bias = conv.bias.detach() if conv.bias is not None else torch.zeros(co, dtype=w.dtype, device=w.device)
        self.bias = nn.Parameter(bias.repeat_interleave(4), requires_grad=False)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return F.pixel_shuffle(F.conv2d(x, self.weight, self.bias, padding=1), 2)


def _first_leaf(seq: nn.Sequential, name: str) -> tuple[nn.Sequential, str]:
    """The Sequential and name of the first leaf module reached from ``seq[name]``."""
    while isinstance(seq._modules[name], nn.Sequential) and len(seq._modules[name]):
        seq = seq._modules[name]
        name = next(iter(seq._modules))
    return seq, name


def _plain_3x3(m: nn.Module) -> bool:
    return (type(m) is nn.Conv2d and m.kernel_size == (3, 3) and m.stride == (1, 1)
            and m.padding == (1, 1) and m.dilation == (1, 1) and m.groups == 1
            and m.padding_mode == "zeros")


def _nearest_x2(m: nn.Module) -> bool:
    return (isinstance(m, nn.Upsample) and m.mode == "nearest" and m.size is None
            and m.scale_factor in (2, 2.0, (2.0, 2.0), (2, 2)))


def subpixel_upsampling(module: nn.Module) -> int:
    """Replace, in place, every nearest x2 ``nn.Upsample`` of an ``nn.Sequential`` that is
    followed by a plain 3x3 convolution (directly, or as the first layer of the next block)
    with a :class:`SubpixelConv2d`; returns how many were replaced."""
    module.eval()
    done = 0
    for seq in [m for m in module.modules() if isinstance(m, nn.Sequential)]:
        names = list(seq._modules)
        for a, b in zip(names, names[1:]):
            if not _nearest_x2(seq._modules[a]):
                continue
            owner, leaf = _first_leaf(seq, b)
            if _plain_3x3(owner._modules[leaf]):
                owner._modules[leaf] = SubpixelConv2d(owner._modules[leaf])
                seq._modules[a] = nn.Identity()
                done += 1
    return done
