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
  upsampled map is never made (half the time at 1024 px on this CPU). For nearest, each
  phase reads only 2x2 of the input, so the conv is 2x2 (zero-padded by one pixel, each
  phase a shifted window of its output); for bilinear the whole 3x3, and the output's edge
  lines are recomputed the plain way (the conv's zero padding of the upsampled map differs
  there).
* **LeakyReLU fused into the convolution before it**, as a oneDNN post-op
  (``torch.ops.mkldnn._convolution_pointwise``, the op PyTorch's own CPU compiler emits for
  this pattern): the activation is applied while the output is still in cache, instead of
  as another pass over it (a 1024 px, 8-channel layer: 58 -> 37 ms on this CPU). It is used
  for float32 CPU tensors without gradients; anything else takes the plain two-step path.
* **Concatenations not made.** A network's children that it calls on a concatenation of
  parts (``concat_inputs``, through :func:`conv_of_concat`) take the parts as they are: parts
  known to be zero (the variation latent at z = mu) are left out with their weights, and a
  conv with few outputs is summed part by part (at 1024 px the last layer of the default
  generator: 84 -> 32 ms). In NHWC memory a concatenation interleaves every channel, a full
  pass over the inputs and the output.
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
    ``x``'s resolution: one convolution to the four output phases, then the phases
    interleaved.

    ``mode="nearest"``: exact everywhere (zero padding of the upsampled map is zero padding
    of ``x``). Each phase reads a 2x2 neighbourhood of ``x``: rows (columns) -1, 0 for an
    even output row (column), 0, +1 for an odd one. So the conv is 2x2, zero-padded by one
    pixel, which gives every phase at a one-pixel larger grid; phase (a, b) is its window
    shifted by (a, b). That is 16 multiply-adds per input and output channel and pixel instead
    of a 3x3 kernel's 36 (a 64 -> 16 channel layer at 256 px: 30 -> 13 ms on this CPU).
    ``mode="bilinear"`` (half-pixel centres, edges clamped): ``x`` is padded by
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
        bias = conv.bias.detach() if conv.bias is not None else torch.zeros(co, dtype=w.dtype, device=w.device)
        if mode == "nearest":
            # phase-major (channel (2a + b) * co + o), phase (a, b) keeps kernel rows a..a+1
            # and columns b..b+1: the others read nothing (their taps are all zero)
            k2 = torch.stack([k[:, a, b, :, a:a + 2, b:b + 2] for a in (0, 1) for b in (0, 1)])
            self.weight = nn.Parameter(k2.reshape(4 * co, ci, 2, 2).to(w.dtype), requires_grad=False)
            self.bias = nn.Parameter(bias.repeat(4), requires_grad=False)
        else:
            self.weight = nn.Parameter(k.reshape(co * 4, ci, 3, 3).to(w.dtype), requires_grad=False)
            self.bias = nn.Parameter(bias.repeat_interleave(4), requires_grad=False)
        #: nearest only: a LeakyReLU after the conv, fused into it (:func:`fuse_activations`);
        #: applied before the phases are interleaved, which only moves values
        self.slope: float | None = None

    def _plain(self, x: torch.Tensor) -> torch.Tensor:
        """The bilinear path as written: upsample, then the conv (for the edge lines)."""
        return self.conv(F.interpolate(x, scale_factor=2, mode="bilinear", align_corners=False))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        if self.mode == "nearest":
            n, _, h, w = x.shape
            phases = conv_act(x, self.weight, self.bias, (1, 1), (1, 1), (1, 1), 1, self.slope)
            co = phases.shape[1] // 4
            out = torch.empty(n, co, 2 * h, 2 * w, dtype=phases.dtype, device=phases.device,
                              memory_format=torch.channels_last)
            into = out.permute(0, 2, 3, 1).view(n, h, 2, w, 2, co)    # (row, a, col, b, channel)
            src = phases.permute(0, 2, 3, 1)
            for a in (0, 1):
                for b in (0, 1):
                    ph = 2 * a + b
                    into[:, :, a, :, b] = src[:, a:a + h, b:b + w, ph * co:(ph + 1) * co]
            return out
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


# ---------------------------------------------------------------- activations fused into convs


def _act(y: torch.Tensor, slope: float | None) -> torch.Tensor:
    return y if slope is None else F.leaky_relu(y, slope)


#: False once the fused op has failed on this build (it is a private op of PyTorch's CPU
#: backend): everything then takes the plain path
_FUSED_OP_WORKS = True


def _fusable(x: torch.Tensor) -> bool:
    """Whether the oneDNN fused op can run on ``x`` (it has no gradient)."""
    return (_FUSED_OP_WORKS and x.device.type == "cpu" and x.dtype == torch.float32
            and torch.backends.mkldnn.is_available() and not (torch.is_grad_enabled() and x.requires_grad))


def conv_act(x: torch.Tensor, weight: torch.Tensor, bias: torch.Tensor | None, padding, stride, dilation,
             groups: int, slope: float | None) -> torch.Tensor:
    """``leaky_relu(conv2d(x), slope)`` (``slope=None``: the conv alone), in one oneDNN call
    where :func:`_fusable`; the same values as the two steps."""
    global _FUSED_OP_WORKS
    if slope is not None and _fusable(x):
        try:
            return torch.ops.mkldnn._convolution_pointwise(x, weight, bias, list(padding), list(stride),
                                                           list(dilation), groups, "leaky_relu", [slope], "")
        except (RuntimeError, AttributeError, NotImplementedError):
            _FUSED_OP_WORKS = False
    return _act(F.conv2d(x, weight, bias, stride, padding, dilation, groups), slope)


class ConvLeakyReLU(nn.Module):
    """A zero-padded ``nn.Conv2d`` and the ``nn.LeakyReLU`` after it, as one call (:func:`conv_act`)."""

    def __init__(self, conv: nn.Conv2d, slope: float):
        super().__init__()
        self.weight, self.bias = conv.weight, conv.bias
        self.padding, self.stride, self.dilation, self.groups = conv.padding, conv.stride, conv.dilation, conv.groups
        self.slope = float(slope)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return conv_act(x, self.weight, self.bias, self.padding, self.stride, self.dilation, self.groups, self.slope)


def _zero_padded(m: nn.Module) -> bool:
    return type(m) is nn.Conv2d and m.padding_mode == "zeros" and not isinstance(m.padding, str)


def fuse_activations(module: nn.Module) -> int:
    """Replace, in place, every ``nn.LeakyReLU`` of an ``nn.Sequential`` that follows a
    zero-padded ``nn.Conv2d`` or a nearest :class:`SubpixelConv2d` (with only
    ``nn.Identity`` between them, as :func:`fold_batchnorm` leaves them) by that conv with the
    activation fused; returns how many were fused. Run it after the other rewrites."""
    module.eval()
    done = 0
    for seq in [m for m in module.modules() if isinstance(m, nn.Sequential)]:
        names = list(seq._modules)
        for i, name in enumerate(names):
            act = seq._modules[name]
            if type(act) is not nn.LeakyReLU:
                continue
            j = i - 1
            while j >= 0 and isinstance(seq._modules[names[j]], nn.Identity):
                j -= 1
            if j < 0:
                continue
            conv = seq._modules[names[j]]
            if _zero_padded(conv):
                seq._modules[names[j]] = ConvLeakyReLU(conv, act.negative_slope)
            elif isinstance(conv, SubpixelConv2d) and conv.mode == "nearest" and conv.slope is None:
                conv.slope = float(act.negative_slope)
            else:
                continue
            seq._modules[name] = nn.Identity()
            done += 1
    return done


# ---------------------------------------------------------------- concatenations not made


def _zeros_like_parts(parts: list) -> list[torch.Tensor]:
    ref = next(p for p in parts if isinstance(p, torch.Tensor))
    return [p if isinstance(p, torch.Tensor) else ref.new_zeros(ref.shape[0], p, *ref.shape[2:]) for p in parts]


def conv_of_concat(module: nn.Module, parts: list) -> torch.Tensor:
    """``module(torch.cat(parts, 1))``, where a part given as an ``int`` is that many
    channels of zeros. A :class:`ConcatConv` (:func:`split_concat`) takes the parts as they
    are instead."""
    if isinstance(module, ConcatConv):
        return module(parts)
    return module(torch.cat(_zeros_like_parts(parts), 1))


def _cat_nhwc(tensors: list[torch.Tensor]) -> torch.Tensor:
    """``torch.cat(tensors, 1)`` made in NHWC memory. Parts of mixed layouts (a one-channel
    slice of a guide, say) would give an NCHW result, which oneDNN's conv then converts
    itself: a second pass (at 1024 px, the generator's first conv 66 -> 44 ms)."""
    ref = tensors[0]
    out = torch.empty(ref.shape[0], sum(t.shape[1] for t in tensors), *ref.shape[2:], dtype=ref.dtype,
                      device=ref.device, memory_format=torch.channels_last)
    return torch.cat(tensors, 1, out=out)


class ConcatConv(nn.Module):
    """A module that starts with a convolution (a ``Conv2d`` or :class:`ConvLeakyReLU`,
    possibly first in an ``nn.Sequential``), called on a list of parts: the concatenation is
    not made. Zero parts and their weights are left out; the rest are concatenated once, or,
    for a plain conv of at most ``SUM_OUTPUTS`` outputs, convolved one by one and summed."""

    SUM_OUTPUTS = 4

    def __init__(self, module: nn.Module):
        super().__init__()
        self.rest = nn.Identity()
        first = module
        if isinstance(module, nn.Sequential):
            first = module[0]
            self.rest = nn.Sequential(*list(module)[1:])
        if not isinstance(first, (nn.Conv2d, ConvLeakyReLU)) or (isinstance(first, nn.Conv2d) and not _zero_padded(first)):
            raise TypeError(f"ConcatConv needs a module that starts with a zero-padded conv, not {type(first).__name__}")
        self.conv = first
        self._weights: dict = {}

    def _conv(self, x, weight, bias):
        c = self.conv
        slope = c.slope if isinstance(c, ConvLeakyReLU) else None
        return conv_act(x, weight, bias, c.padding, c.stride, c.dilation, c.groups, slope)

    def _summed(self) -> bool:
        return isinstance(self.conv, nn.Conv2d) and self.conv.out_channels <= self.SUM_OUTPUTS

    def _weights_for(self, layout: tuple) -> list[torch.Tensor]:
        """The conv's weight for parts of ``layout`` (channels, or minus that for zeros): one
        cut per non-zero part when summed, else those cuts joined (cached per layout)."""
        w = self.conv.weight
        key = (layout, w.device, w.dtype, w.data_ptr())
        if key not in self._weights:
            cuts, at = [], 0
            for n in layout:
                if n > 0:
                    cuts.append(w[:, at:at + n])
                at += abs(n)
            if at != w.shape[1]:
                raise ValueError(f"the parts have {at} channels; the conv takes {w.shape[1]}")
            if not self._summed():
                cuts = [torch.cat(cuts, 1)]
            self._weights = {key: [c.contiguous(memory_format=torch.channels_last) for c in cuts]}
        return self._weights[key]

    def forward(self, parts: list) -> torch.Tensor:
        tensors = [p for p in parts if isinstance(p, torch.Tensor)]
        if self.conv.groups != 1 or not _fusable(tensors[0]):
            return self.rest(self.conv(torch.cat(_zeros_like_parts(parts), 1)))
        layout = tuple(p.shape[1] if isinstance(p, torch.Tensor) else -int(p) for p in parts)
        weights, bias = self._weights_for(layout), self.conv.bias
        if self._summed():
            y = self._conv(tensors[0], weights[0], bias)
            for x, w in zip(tensors[1:], weights[1:]):
                y = y + self._conv(x, w, None)
        else:
            y = self._conv(tensors[0] if len(tensors) == 1 else _cat_nhwc(tensors), weights[0], bias)
        return self.rest(y)


def split_concat(module: nn.Module) -> int:
    """Wrap, in place, the children that each network of ``module`` names in its
    ``concat_inputs`` in a :class:`ConcatConv`; returns how many were wrapped. Run it last."""
    done = 0
    for m in list(module.modules()):
        for name in getattr(type(m), "concat_inputs", ()):
            child = getattr(m, name)
            if not isinstance(child, ConcatConv):
                setattr(m, name, ConcatConv(child))
                done += 1
    return done
