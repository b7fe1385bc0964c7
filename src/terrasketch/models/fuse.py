"""Inference-only speed-ups of loaded networks; each gives the same outputs within float
rounding, and the rewritten network can no longer be trained: the pipeline rewrites its own
loaded copies only.

* **BatchNorm folded** into the convolution before it. In eval mode a BatchNorm is a
  per-channel affine map, so ``bn(conv(x))`` is one convolution with rescaled weights and a
  bias (``torch.nn.utils.fusion``). Folding removes a pass over every feature map.
* **Upsampling as sub-pixel convolution.** A 3x3 convolution of a map upsampled x2 (nearest
  or bilinear) sees, at each of the four output phases, fixed combinations of a 3x3
  neighbourhood of the *input*. Composing them gives one 3x3 kernel per phase, so
  ``conv(up(x)) = pixel_shuffle(conv'(x))`` with four times the output channels: the
  upsampled map is never made (half the time at 1024 px on this CPU). For nearest, 2x2 of
  each kernel is non-zero; for bilinear the whole 3x3, and the output's edge lines are
  recomputed the plain way (the conv's zero padding of the upsampled map differs there).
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


#: nearest x2: for an output row of phase a (0: even, 1: odd), the input row offset (index
#: 0..2 for -1..1) that each of the kernel's rows dy = -1, 0, 1 reads
_PHASE_TAP = {0: (0, 1, 1), 1: (1, 1, 2)}

#: bilinear x2 (half-pixel centres): for an output row of phase a, the weights over the
#: input rows at offsets -1, 0, 1 of the upsampled row that each kernel row dy = -1, 0, 1
#: reads (the edge rows replicated, as the upsampling clamps them)
_BILINEAR_TAP = {0: ((0.75, 0.25, 0.0), (0.25, 0.75, 0.0), (0.0, 0.75, 0.25)),
                 1: ((0.25, 0.75, 0.0), (0.0, 0.75, 0.25), (0.0, 0.25, 0.75))}


def _phase_weights(mode: str, a: int) -> torch.Tensor:
    """3 x 3: row dy of the kernel -> its weight on input offsets -1, 0, 1, for phase ``a``."""
    if mode == "bilinear":
        return torch.tensor(_BILINEAR_TAP[a], dtype=torch.float64)
    m = torch.zeros(3, 3, dtype=torch.float64)
    for dy, tap in enumerate(_PHASE_TAP[a]):
        m[dy, tap] += 1.0
    return m


class SubpixelConv2d(nn.Module):
    """``conv(upsample_x2(x))`` of a 3x3, stride-1, zero-padded convolution, computed at
    ``x``'s resolution: one 3x3 convolution to the four output phases, then a pixel shuffle.

    ``mode="nearest"``: exact everywhere (zero padding of the upsampled map is zero padding
    of ``x``). ``mode="bilinear"`` (half-pixel centres, edges clamped): ``x`` is padded by
    replicating its edges, which is the upsampling's own rule, except that the conv's zero
    padding of the *upsampled* map cannot be written that way; the four edge lines of the
    output are therefore recomputed the plain way from two-pixel slabs of ``x``."""

    def __init__(self, conv: nn.Conv2d, mode: str = "nearest"):
        super().__init__()
        if mode not in ("nearest", "bilinear"):
            raise ValueError(f"mode must be nearest or bilinear, not {mode!r}")
        self.mode = mode
        self.conv = conv if mode == "bilinear" else None   # the plain path, for the edges
        w = conv.weight.detach()
        co, ci = w.shape[:2]
        k = torch.zeros(co, 2, 2, ci, 3, 3, dtype=torch.float64, device=w.device)
        for a in (0, 1):
            for b in (0, 1):
                # k[o, a, b, i, :, :] = P_a^T w[o, i] P_b (P: kernel row -> input offset weights)
                k[:, a, b] = torch.einsum("yp,oiyx,xq->oipq", _phase_weights(mode, a).to(w.device),
                                          w.double(), _phase_weights(mode, b).to(w.device))
        self.weight = nn.Parameter(k.reshape(co * 4, ci, 3, 3).to(w.dtype), requires_grad=False)
        bias = conv.bias.detach() if conv.bias is not None else torch.zeros(co, dtype=w.dtype, device=w.device)
        self.bias = nn.Parameter(bias.repeat_interleave(4), requires_grad=False)

    def _plain(self, x: torch.Tensor) -> torch.Tensor:
        """The bilinear path as written: upsample, then the conv (for the edge lines)."""
        return self.conv(F.interpolate(x, scale_factor=2, mode="bilinear", align_corners=False))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        if self.mode == "nearest":
            return F.pixel_shuffle(F.conv2d(x, self.weight, self.bias, padding=1), 2)
        h, w = x.shape[-2:]
        if h < 2 or w < 2:
            return self._plain(x)
        out = F.pixel_shuffle(F.conv2d(F.pad(x, (1, 1, 1, 1), mode="replicate"), self.weight, self.bias), 2)
        out[..., 0, :] = self._plain(x[..., :2, :])[..., 0, :]
        out[..., -1, :] = self._plain(x[..., -2:, :])[..., -1, :]
        out[..., :, 0] = self._plain(x[..., :, :2])[..., :, 0]
        out[..., :, -1] = self._plain(x[..., :, -2:])[..., :, -1]
        return out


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


def _x2_mode(m: nn.Module) -> str | None:
    """``"nearest"`` or ``"bilinear"`` for an x2 ``nn.Upsample`` this module can rewrite."""
    if not (isinstance(m, nn.Upsample) and m.size is None and m.scale_factor in (2, 2.0, (2.0, 2.0), (2, 2))):
        return None
    if m.mode == "nearest":
        return "nearest"
    if m.mode == "bilinear" and not m.align_corners:
        return "bilinear"
    return None


def subpixel_upsampling(module: nn.Module) -> int:
    """Replace, in place, every nearest or bilinear (half-pixel) x2 ``nn.Upsample`` of an
    ``nn.Sequential`` that is followed by a plain 3x3 convolution (directly, or as the first
    layer of the next block) with a :class:`SubpixelConv2d`; returns how many were replaced."""
    module.eval()
    done = 0
    for seq in [m for m in module.modules() if isinstance(m, nn.Sequential)]:
        names = list(seq._modules)
        for a, b in zip(names, names[1:]):
            mode = _x2_mode(seq._modules[a])
            if mode is None:
                continue
            owner, leaf = _first_leaf(seq, b)
            if _plain_3x3(owner._modules[leaf]):
                owner._modules[leaf] = SubpixelConv2d(owner._modules[leaf], mode)
                seq._modules[a] = nn.Identity()
                done += 1
    return done
